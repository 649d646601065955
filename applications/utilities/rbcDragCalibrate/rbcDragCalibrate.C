/*---------------------------------------------------------------------------*\
    rbcLbmFoam

Application
    rbcDragCalibrate

Description
    Calibration of the mass m_ib of the immersed-boundary points against
    the drag decay of a spheroid (Cimrak et al. 2012, Sect. 4.1).

    A spheroid of transverse radius b and axial radius a starts at v0 in
    fluid at rest and slows down. Its velocity v_sim(t_i), sampled at each
    of `samples` lattice steps, is compared with
        v_ex(t) = v0 exp(-6 pi mu b K t/m),   m = rho V,  mu = rho nu
    (K the exact Stokes shape factor, stokesShapeFactor.H) by the distance
        D(m_ib) = (sum_i (v_ex(t_i) - v_sim(t_i))^2)^(1/2).
    For each a, D is scanned on a logarithmic grid of m_ib and its minimum
    refined by golden-section search. Then m_ib is fitted linearly against
    the volume.

    Input: the case (mesh, 0/, lbmProperties, transportProperties), the
    cell type constant/cellTypes/<cellType> (moduli, friction, mesh
    density; its shape is replaced by each spheroid) and
    system/dragCalibrationDict:
    \verbatim
    cellType         ellipsoid;           // template type
    transverseRadius 4;                   // b (type's length unit)
    axialRadii       (2 3 4 5 6 7 8);     // a (type's length unit)
    position         (20e-6 12.5e-6 12.5e-6);   // centroid (m)
    rotation         (0 90 0);            // body z axis along the motion
    velocity         (0.1 0 0);           // v0 (m/s)
    samples          300;                 // time samples = lattice steps
    massRange        (0.004 0.1);         // m_ib scan (type's mass unit)
    scanPoints       13;
    paperMass        (0.0133 0.0190 0.0240 0.0285 0.0325 0.0365 0.0400);
    \endverbatim

    Output in postProcessing/dragCalibration/: table1.dat (a, K, surface,
    volume, nodes, fitted m_ib, relative residual D/|v_ex|, paper's m_ib),
    distance.dat (the scans), velocity_a<a>.dat (t, v_sim, v_ex at the
    best m_ib), and the plots velocity.png, massVolume.png, distance.png.

    -check: fail (exit 1) unless for every shape D has one minimum on the
    scan and is convex on [0.75, 1.25] times the fitted m_ib (D is bounded,
    so it is not convex far from the minimum), the relative residual is at
    most 5%, and m_ib is linear in volume with R^2 >= 0.98.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "fatalExit.H"
#include "waitPolicy.H"
#include "lbmFluid.H"
#include "lbmCells.H"
#include "meshGenerators.H"
#include "stokesShapeFactor.H"
#include "OSspecific.H"

#include <algorithm>
#include <chrono>

namespace
{

struct shapeResult
{
    scalar a, K, surface, volume, exactVolume;
    label nodes;
    scalar mass, residual, D, paper;
    label minima;
    bool convex;
    scalar convexLow, convexHigh;
    std::vector<std::pair<scalar, scalar>> scan;   // (m_ib, D)
    std::vector<scalar> vsim, vex;
};

} // namespace


int main(int argc, char *argv[])
{
    // threads that spin briefly, then sleep, while they wait, unless the
    // user chose a policy (waitPolicy.H: executes the program again with
    // GOMP_SPINCOUNT set)
    rbcThreads::setDefaultWaitPolicy(argv);

    argList::addNote
    (
        "Fit the immersed-boundary point mass m_ib to the exact drag decay"
        " of spheroids (Cimrak et al. 2012, Sect. 4.1), from"
        " system/dragCalibrationDict."
    );
    argList::addBoolOption("check", "fail unless the fit meets its bounds");
    argList::noParallel();

    #include "setRootCase.H"

    // every fatal error ends the run with its message and status 1
    // (fatalExit.H)
    rbcFatal::throwing();
    rbcFatal::untrapFloatingPoint();
    try
    {
        #include "createTime.H"
        #include "createMesh.H"

        IOdictionary calib
        (
            IOobject
            (
                "dragCalibrationDict", runTime.system(), mesh,
                IOobject::MUST_READ, IOobject::NO_WRITE
            )
        );
        const word typeName = calib.get<word>("cellType");
        const scalar b = calib.get<scalar>("transverseRadius");
        const scalarList radii = calib.get<scalarList>("axialRadii");
        const point position = calib.get<point>("position");
        const vector rotation = calib.getOrDefault<vector>("rotation", Zero);
        const vector velocity = calib.get<vector>("velocity");
        const label samples = calib.getOrDefault<label>("samples", 300);
        const Pair<scalar> range = calib.get<Pair<scalar>>("massRange");
        const label scanPoints = calib.getOrDefault<label>("scanPoints", 13);
        const scalarList paper =
            calib.getOrDefault<scalarList>("paperMass", scalarList());
        rbcFatal::require
        (
            calib, "massRange", range,
            range.first() > 0 && range.second() > range.first(),
            "(low high) with 0 < low < high (m_ib, the type's mass unit)"
        );
        rbcFatal::require
        (
            calib, "scanPoints", scanPoints, scanPoints >= 3,
            ">= 3 (masses of the logarithmic scan)"
        );
        rbcFatal::onlyEntries
        (
            calib,
            {
                "cellType", "transverseRadius", "axialRadii", "position",
                "rotation", "velocity", "samples", "massRange", "scanPoints",
                "paperMass"
            }
        );
        rbcFatal::require
        (
            calib, "samples", samples, samples >= 2,
            ">= 2 (steps of the velocity decay compared with the Stokes"
            " drag's exponential)"
        );
        rbcFatal::require
        (
            calib, "transverseRadius", b, b > 0, "> 0 (in the type's units)"
        );
        rbcFatal::require
        (
            calib, "axialRadii", radii, !radii.empty() && min(radii) > 0,
            "a list of radii > 0 (in the type's units)"
        );
        rbcFatal::require
        (
            calib, "paperMass", paper,
            paper.empty() || paper.size() == radii.size(),
            "empty or one mass per axial radius"
        );
        rbcFatal::require
        (
            calib, "velocity", velocity, mag(velocity) > 0,
            "nonzero (m/s: the cell's initial velocity, whose decay is fitted)"
        );
        // (-check's linear fit of m_ib against the volume: one shape had
        // given R^2 = 1 and passed)
        if (args.found("check") && radii.size() < 2)
        {
            FatalIOErrorInFunction(calib)
                << "axialRadii " << radii << ": -check fits m_ib linearly"
                << " against the volume, which needs at least 2 radii"
                << exit(FatalIOError);
        }
        // The Stokes factor K is that of a spheroid moving along its axis
        // (the body z axis, rotated as lbmCells::addCell rotates it): a
        // spheroid across the motion had been fitted with the axial K
        {
            const Eigen::Vector3d axis =
                lbmCells::rotationMatrix(rotation)*Eigen::Vector3d::UnitZ();
            const scalar c =
                mag(axis.x()*velocity.x() + axis.y()*velocity.y()
                  + axis.z()*velocity.z())/mag(velocity);
            bool spheres = true;
            for (const scalar a : radii) spheres = spheres && a == b;
            if (!spheres && !(c > std::cos(degToRad(0.5))))
            {
                FatalIOErrorInFunction(calib)
                    << "rotation " << rotation << " turns the spheroids' axis"
                    << " (the body z axis) to " << vector(axis.x(), axis.y(), axis.z())
                    << ", " << radToDeg(std::acos(min(1.0, c))) << " deg from"
                    << " velocity " << velocity << ": the drag law (Stokes"
                    << " factor K) is that of motion along the axis. Allowed:"
                    << " the axis along velocity within 0.5 deg (for motion"
                    << " along x, rotation (0 90 0))" << exit(FatalIOError);
            }
        }

        lbmFluid fluid(mesh, runTime);
        lbmCells cells(fluid, runTime, false);

        const IOdictionary typeDict = readCellTypeDict(runTime, typeName);
        const cellUnits cu = cellUnits::New(typeDict);
        const scalar rho = fluid.rho();
        const scalar mu = rho*fluid.nu();
        const scalar dt = fluid.units().dt();
        const scalar v0 = mag(velocity);
        const vector motion = velocity/v0;
        const scalar toSI = fluid.units().dx()/dt;
        // (a radius typed in m with units micro, 4e-6 for 4, had made a
        // spheroid of 12 points and then failed on its elastic stability)
        const std::string spacing =
            " (" + Foam::name(fluid.units().dx()/cu.length) + " "
          + cu.lengthName() + ": in the cell type's length unit)";
        rbcFatal::require
        (
            calib, "axialRadii", radii, min(radii)*cu.length >= fluid.units().dx(),
            ("at least a lattice spacing each" + spacing).c_str()
        );
        rbcFatal::require
        (
            calib, "transverseRadius", b, b*cu.length >= fluid.units().dx(),
            ("at least a lattice spacing" + spacing).c_str()
        );
        // (a spheroid 60 um long in a box periodic over 40 um had been
        // scanned without a word: its periodic images overlapped)
        {
            const scalar span = cmptMax(boundBox(fluid.lattice().domain()).span());
            rbcFatal::require
            (
                calib, "axialRadii", radii, 2*max(radii)*cu.length < span,
                (
                    "shorter than the domain: 2 a below its largest span, "
                  + Foam::name(span/cu.length) + " " + cu.lengthName()
                ).c_str()
            );
        }

        std::vector<shapeResult> results;
        const auto start = std::chrono::steady_clock::now();
        label evaluations = 0;

        for (const scalar a : radii)
        {
            dictionary d(typeDict);
            dictionary& md = d.subDict("mesh");
            md.set("shape", word("spheroid"));
            md.set("axialRadius", a);
            md.set("transverseRadius", b);
            Info<< "\nSpheroid a = " << a << ", b = " << b << ' '
                << cu.lengthName() << nl;
            cells.clearCells();
            rbc::membrane::CellType& type =
                cells.addType(typeName, d, results.empty());
            // (the type's check is at its own mass: the scan goes down to
            // massRange's low end, and the convexity test to 0.75 of the
            // fitted m_ib; a mass below the stable one had ended in
            // "outside the lattice")
            {
                const scalar kMax = type.maxStiffness();
                const scalar lowest = 0.75*range.first();
                const scalar mLat = fluid.units().massToLattice(lowest*cu.mass, rho);
                if (!(std::sqrt(kMax/mLat) < 2))
                {
                    const scalar stable =
                        kMax/4/fluid.units().massToLattice(cu.mass, rho);
                    FatalIOErrorInFunction(calib)
                        << "massRange " << range << ": at a = " << a << " the"
                        << " point update is unstable below m_ib = " << stable
                        << ' ' << cu.massName() << " (deltaT sqrt(kMax/m_ib)"
                        << " < 2), and the scan and its convexity test reach "
                        << lowest << " (0.75 of the low end). Allowed: a low"
                        << " end above " << stable/0.75 << exit(FatalIOError);
                }
            }

            shapeResult r;
            r.a = a;
            r.K = stokesShapeFactor(a, b);
            const scalar L = cu.length;
            r.exactVolume = rbc::membrane::spheroidVolume(a, b);
            const scalar dx = fluid.units().dx();
            r.nodes = label(type.mesh().nPoints());
            r.surface = type.mesh().surface()*sqr(dx)/cu.area();
            r.volume = type.mesh().volume()*pow3(dx)/cu.volume();
            r.paper = label(results.size()) < paper.size() ? paper[results.size()] : 0;

            const scalar m = rho*r.exactVolume*pow3(L);
            const scalar rate = 6*M_PI*mu*b*L*r.K/m;
            for (label i = 1; i <= samples; ++i)
            {
                r.vex.push_back(v0*std::exp(-rate*i*dt));
            }
            scalar vexNorm = 0;
            for (const scalar v : r.vex) vexNorm += sqr(v);
            vexNorm = std::sqrt(vexNorm);

            auto simulate = [&](const scalar mib)
            {
                type.setMass(fluid.units().massToLattice(mib*cu.mass, rho));
                fluid.reset();
                cells.clearCells();
                rbc::membrane::Cell& c = cells.addCell
                (
                    typeName, position, rotation, velocity, calib.name()
                );
                std::vector<scalar> v;
                for (label i = 1; i <= samples; ++i)
                {
                    cells.step();
                    const auto vm = c.meanVelocity();
                    v.push_back(toSI*(vm[0]*motion.x() + vm[1]*motion.y() + vm[2]*motion.z()));
                }
                return v;
            };
            auto distance = [&](const scalar mib)
            {
                const std::vector<scalar> v = simulate(mib);
                scalar D = 0;
                for (label i = 0; i < samples; ++i) D += sqr(r.vex[i] - v[i]);
                ++evaluations;
                return std::sqrt(D);
            };

            // Logarithmic scan
            const scalar q = std::pow(range.second()/range.first(), 1.0/(scanPoints - 1));
            label best = 0;
            for (label i = 0; i < scanPoints; ++i)
            {
                const scalar mib = range.first()*std::pow(q, scalar(i));
                const scalar D = distance(mib);
                r.scan.push_back({mib, D});
                if (D < r.scan[best].second) best = i;
                Info<< "    m_ib " << mib << ' ' << cu.massName() << "  D "
                    << D/vexNorm << " |v_ex|" << endl;
            }
            r.minima = 0;
            for (label i = 0; i < scanPoints; ++i)
            {
                const bool left = i == 0 || r.scan[i].second < r.scan[i - 1].second;
                const bool right =
                    i == scanPoints - 1 || r.scan[i].second < r.scan[i + 1].second;
                if (left && right) ++r.minima;
            }
            // Golden-section search in log m_ib on the bracket of the minimum
            scalar lo = std::log(r.scan[max(label(0), best - 1)].first);
            scalar hi = std::log(r.scan[min(scanPoints - 1, best + 1)].first);
            const scalar g = (std::sqrt(5.0) - 1)/2;
            scalar x1 = hi - g*(hi - lo), x2 = lo + g*(hi - lo);
            scalar f1 = distance(std::exp(x1)), f2 = distance(std::exp(x2));
            while (hi - lo > 2e-3)
            {
                if (f1 < f2)
                {
                    hi = x2; x2 = x1; f2 = f1;
                    x1 = hi - g*(hi - lo); f1 = distance(std::exp(x1));
                }
                else
                {
                    lo = x1; x1 = x2; f1 = f2;
                    x2 = lo + g*(hi - lo); f2 = distance(std::exp(x2));
                }
            }
            r.mass = std::exp(0.5*(lo + hi));

            // Convex around the minimum: D at m_ib (1 + k/8), k = -2..2, has
            // non-negative second differences. (Far from the minimum D is
            // bounded, D -> |v_ex| as m_ib -> 0, so it cannot be convex there:
            // the scan checks that it has one minimum.)
            r.convexLow = 0.75*r.mass;
            r.convexHigh = 1.25*r.mass;
            scalar Dk[5];
            for (label k = -2; k <= 2; ++k)
            {
                Dk[k + 2] = distance(r.mass*(1 + k/8.0));
            }
            r.convex = best > 0 && best < scanPoints - 1;
            for (label k = 1; k <= 3; ++k)
            {
                if (Dk[k - 1] - 2*Dk[k] + Dk[k + 1] < 0) r.convex = false;
            }
            for (label k = 0; k < 5; ++k)
            {
                r.scan.push_back({r.mass*(1 + (k - 2)/8.0), Dk[k]});
            }
            std::sort(r.scan.begin(), r.scan.end());

            r.vsim = simulate(r.mass);
            r.D = 0;
            for (label i = 0; i < samples; ++i) r.D += sqr(r.vex[i] - r.vsim[i]);
            r.D = std::sqrt(r.D);
            r.residual = r.D/vexNorm;

            const scalar elapsed = std::chrono::duration<scalar>
                (std::chrono::steady_clock::now() - start).count();
            Info<< "    fitted m_ib " << r.mass << ' ' << cu.massName();
            if (!paper.empty()) Info<< " (paper " << r.paper << ")";
            Info<< ", relative L2 residual "
                << 100*r.residual << "%, " << r.minima << " minimum on the scan, "
                << (r.convex ? "convex" : "NOT convex") << " on [" << r.convexLow
                << ", " << r.convexHigh << "]" << nl
                << "    " << evaluations << " runs, " << elapsed << " s, ETA "
                << elapsed/(results.size() + 1)*(radii.size() - results.size() - 1)
                << " s (at the mean cost of the shapes done; larger shapes"
                << " have more nodes)" << endl;
            results.push_back(std::move(r));
        }

        // m_ib against volume: least-squares line and R^2
        scalar sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
        const scalar n = results.size();
        for (const auto& r : results)
        {
            sx += r.exactVolume; sy += r.mass;
            sxx += sqr(r.exactVolume); sxy += r.exactVolume*r.mass;
            syy += sqr(r.mass);
        }
        scalar slope = 0, intercept = n > 0 ? sy/n : 0, R2 = 1;
        if (n >= 2)
        {
            slope = (n*sxy - sx*sy)/(n*sxx - sqr(sx));
            intercept = (sy - slope*sx)/n;
            scalar ssRes = 0, ssTot = 0;
            for (const auto& r : results)
            {
                ssRes += sqr(r.mass - (slope*r.exactVolume + intercept));
                ssTot += sqr(r.mass - sy/n);
            }
            R2 = ssTot > 0 ? 1 - ssRes/ssTot : 1;
        }

        const fileName dir = runTime.globalPath()/"postProcessing"/"dragCalibration";
        mkDir(dir);
        // (the velocity files of radii no longer asked for, from an
        // earlier run, had stayed beside the new ones)
        for (const fileName& f : readDir(dir, fileName::FILE))
        {
            if (f.starts_with("velocity_a") && f.hasExt("dat")) rm(dir/f);
        }
        {
            OFstream t(dir/"table1.dat");
            t   << "# Table 1 analogue (Cimrak et al. 2012, Sect. 4.1), units "
                << cu.name << " (" << cu.lengthName() << ", " << cu.massName()
                << ")" << nl
                << "# m_ib = " << slope << " volume + " << intercept
                << "   R2 = " << R2 << "   (paper: 6.58e-5 volume + 5.61e-3)" << nl
                << "# a b K surface volume exactVolume nodes m_ib residual"
                << " minima convex convexLow convexHigh paper_m_ib" << nl;
            for (const auto& r : results)
            {
                t   << r.a << ' ' << b << ' ' << r.K << ' ' << r.surface << ' '
                    << r.volume << ' ' << r.exactVolume << ' ' << r.nodes << ' '
                    << r.mass << ' ' << r.residual << ' ' << r.minima << ' '
                    << label(r.convex) << ' ' << r.convexLow << ' '
                    << r.convexHigh << ' ' << r.paper << nl;
            }
            OFstream s(dir/"distance.dat");
            s   << "# a m_ib D/|v_ex|" << nl;
            for (const auto& r : results)
            {
                scalar vn = 0;
                for (const scalar v : r.vex) vn += sqr(v);
                for (const auto& p : r.scan)
                {
                    s << r.a << ' ' << p.first << ' ' << p.second/std::sqrt(vn) << nl;
                }
                s << nl << nl;
            }
            for (const auto& r : results)
            {
                OFstream v(dir/("velocity_a" + name(r.a) + ".dat"));
                v   << "# t(s) v_sim(m/s) v_ex(m/s), m_ib = " << r.mass << nl;
                for (label i = 0; i < samples; ++i)
                {
                    v << (i + 1)*dt << ' ' << r.vsim[i] << ' ' << r.vex[i] << nl;
                }
            }
        }

        // (with its units: the log's table had none, and the residual a
        // fraction where the README gives percent)
        const word L = cu.lengthName(), M = cu.massName();
        Info<< nl << "    a (" << L << ")  K  surface (" << L << "2)  volume ("
            << L << "3)  nodes  m_ib (" << M << ")  residual (%)  paper m_ib ("
            << M << ")" << nl;
        for (const auto& r : results)
        {
            Info<< "    " << r.a << "  " << r.K << "  " << r.surface << "  "
                << r.volume << "  " << r.nodes << "  " << r.mass << "  "
                << 100*r.residual << "  " << r.paper << nl;
        }
        if (n >= 2)
        {
            Info<< "m_ib = " << slope << " volume + " << intercept << " ("
                << M << ", volume in " << L << "3), R^2 = " << R2 << nl;
        }
        else
        {
            Info<< "one shape: no line of m_ib against the volume fitted" << nl;
        }
        Info<< "Results in " << dir << endl;

        // Plots (gnuplot, when installed)
        {
            OFstream gp(dir/"plots.gp");
            gp  << "set terminal pngcairo size 900,600" << nl
                << "set output 'velocity.png'" << nl
                << "set xlabel 't (us)'; set ylabel 'v (m/s)'" << nl
                << "set title 'Drag decay: v_{sim} (points) against v_{ex} (lines)'" << nl
                << "plot \\" << nl;
            for (std::size_t k = 0; k < results.size(); ++k)
            {
                const word f = "velocity_a" + name(results[k].a) + ".dat";
                gp  << "  '" << f << "' u ($1*1e6):2 every 10 w p pt 7 ps 0.6 lc "
                    << k + 1 << " t 'a = " << results[k].a << "', '" << f
                    << "' u ($1*1e6):3 w l lc " << k + 1 << " notitle"
                    << (k + 1 < results.size() ? ", \\" : "") << nl;
            }
            gp  << "set output 'massVolume.png'" << nl
                << "set xlabel 'volume (" << cu.lengthName() << "^3)'; set ylabel 'm_{ib} ("
                << cu.massName() << ")'" << nl
                << "set title sprintf('m_{ib} = %.3g vol + %.3g, R^2 = %.4f', "
                << slope << ", " << intercept << ", " << R2 << ")" << nl
                << "set key left" << nl
                << "plot 'table1.dat' u 6:8 w p pt 7 t 'fitted (rbcLbmFoam)', "
                << slope << "*x+" << intercept << " w l t 'linear fit'"
                // (the paper's points only where paperMass gives them: they
                // had been drawn at m_ib = 0)
                << (paper.empty() ? "" : ", 'table1.dat' u 6:14 w p pt 5 t 'paper Table 1'")
                << nl
                << "set output 'distance.png'" << nl
                << "set logscale x; set xlabel 'm_{ib} (" << cu.massName()
                << ")'; set ylabel 'D/|v_{ex}|'" << nl
                << "set title 'Distance function of each spheroid'" << nl
                << "plot \\" << nl;
            // (each curve named by its radius: they had been numbered
            // 2, 3, ... whatever the radii)
            for (std::size_t k = 0; k < results.size(); ++k)
            {
                gp  << "  'distance.dat' index " << k << " u 2:3 w lp t 'a = "
                    << results[k].a << "'" << (k + 1 < results.size() ? ", \\" : "")
                    << nl;
            }
        }
        if (std::system(("cd '" + dir + "' && gnuplot plots.gp 2> /dev/null").c_str()) == 0)
        {
            Info<< "Plots " << dir/"velocity.png" << ", massVolume.png, distance.png"
                << endl;
        }

        if (args.found("check"))
        {
            bool ok = R2 >= 0.98;
            for (const auto& r : results)
            {
                ok = ok && r.minima == 1 && r.convex && r.residual <= 0.05;
            }
            if (!ok)
            {
                FatalErrorInFunction
                    << "calibration outside its bounds: every shape needs one"
                    << " convex minimum and a relative residual <= 0.05, and"
                    << " R^2 >= 0.98 (got " << R2 << ")" << exit(FatalError);
            }
            Info<< "check passed: one convex minimum per shape, residuals <= 5%,"
                << " R^2 = " << R2 << endl;
        }

        Info<< "End\n" << endl;
    }
    catch (const error& e)
    {
        rbcFatal::exit(e);
    }

    return 0;
}
