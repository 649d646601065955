/*---------------------------------------------------------------------------*\
    rbcLbmFoam

Application
    rbcCalibrate

Description
    Fits the elastic moduli of a cell type to measured stretching data
    (Cimrak et al. 2012, Sect. 4.2): minimises
        cost = sum_f (d_ax - d_ax0)^2 + (d_tr - d_tr0)^2        (um^2)
    over the fitted moduli (default ks and kb, in log scale), the diameters
    from membrane-only equilibria (equilibrium.H) under the loads of
    system/stretchingDict. The area and volume moduli are kept, and raised
    (x3, up to 4 times) if the surface or the volume change at the largest
    force exceeds holdSurface or holdVolume, as the paper fixed them first.

    Methods:
      nelderMead  (default) derivative-free simplex in log10 of the moduli
      grid        the paper's search: a points x points grid over the
                  ranges (orders of magnitude), refined `refinements` times
                  around the best point
    Independent equilibria run in parallel on the cores (OpenMP over the
    forces, and over the grid points).

    system/calibrationDict:
    \verbatim
    cellType        RBC;                // start values and the other moduli
    parameters      (ks kb);            // moduli to fit (force terms' names)
    method          nelderMead;         // or grid
    maxEvaluations  80;                 // per fitting round (nelderMead),
                                        // its first simplex included
    grid            { ks (1e-3 1e-1); kb (1e-5 1e-2); points 7; refinements 2; }
    holdSurface     0.02;               // |dS/S| allowed at the largest force
    holdVolume      0.01;               // |dV/V| allowed at the largest force
    output          RBCcalibrated;      // written to constant/cellTypes/
                                        // (not the cellType: its start values)
    \endverbatim
    Loads (cell placement, axis, patch, forces, measured diameters) come
    from system/stretchingDict (rbcStretch).

    Output: constant/cellTypes/<output> (a ready cell type),
    postProcessing/calibration/report.dat (cost, each point's error,
    surface and volume change), curve.dat and calibration.png.

    -check: fail unless the root-mean-square diameter error is at most
    0.3 um, surface and volume stay within 2% and 1% at the largest force,
    and the axial diameter grows and the transverse shrinks with force.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "fatalExit.H"
#include "waitPolicy.H"
#include "lbmFluid.H"
#include "lbmCells.H"
#include "equilibrium.H"
#include "stretchSetup.H"
#include "OSspecific.H"

#include <chrono>

namespace mb = rbc::membrane;

namespace
{

struct evaluation
{
    std::vector<scalar> k;                  // fitted moduli (type units)
    scalar cost = GREAT;
    std::vector<mb::StretchState> states;   // one per measured force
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
        "Fit the elastic moduli of a cell type to stretching measurements"
        " (Cimrak et al. 2012, Sect. 4.2), from system/calibrationDict and"
        " system/stretchingDict."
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

        auto readSystem = [&](const word& name)
        {
            return IOdictionary
            (
                IOobject
                (
                    name, runTime.system(), mesh,
                    IOobject::MUST_READ, IOobject::NO_WRITE
                )
            );
        };
        const IOdictionary cd = readSystem("calibrationDict");
        const IOdictionary sd = readSystem("stretchingDict");

        const word typeName = cd.get<word>("cellType");
        const wordList params = cd.getOrDefault<wordList>("parameters", wordList({"ks", "kb"}));
        // (an empty list had written a type "fitted" to nothing, and a
        // modulus named twice two values of it, the last one kept)
        if (params.empty())
        {
            FatalIOErrorInFunction(cd)
                << "parameters (): name at least one modulus to fit (the"
                << " force terms' moduli, e.g. (ks kb))" << exit(FatalIOError);
        }
        forAll(params, i)
        {
            for (label j = 0; j < i; ++j)
            {
                if (params[i] == params[j])
                {
                    FatalIOErrorInFunction(cd)
                        << "parameters " << params << ": " << params[i]
                        << " is named twice" << exit(FatalIOError);
                }
            }
        }
        const word method = cd.getOrDefault<word>("method", "nelderMead");
        const label maxEval = cd.getOrDefault<label>("maxEvaluations", 80);
        const scalar holdS = cd.getOrDefault<scalar>("holdSurface", 0.02);
        const scalar holdV = cd.getOrDefault<scalar>("holdVolume", 0.01);
        const scalar residual = sd.getOrDefault<scalar>("residual", 3e-4);
        // (the file rbcStretch reads, checked as it checks it: measured
        // also present, in increasing force and in metres)
        stretchSetup::checkEntries(sd);
        const List<vector> measured = stretchSetup::measured(sd, true);
        if (method != "nelderMead" && method != "grid")
        {
            FatalIOErrorInFunction(cd) << "method " << method
                << " unknown; valid: nelderMead grid" << exit(FatalIOError);
        }
        rbcFatal::onlyEntries
        (
            cd,
            {
                "cellType", "parameters", "method", "maxEvaluations", "grid",
                "holdSurface", "holdVolume", "output"
            }
        );
        rbcFatal::require
        (
            cd, "maxEvaluations", maxEval,
            maxEval >= (method == "grid" ? 1 : params.size() + 1),
            method == "grid"
          ? ">= 1 (stretching runs the fit may make)"
          : std::string
            (
                ">= " + Foam::name(params.size() + 1) + " (the fit's first"
                " simplex: one evaluation more than parameters)"
            ).c_str()
        );
        const word outName = cd.getOrDefault<word>("output", typeName + "Calibrated");
        if (outName == typeName)
        {
            FatalIOErrorInFunction(cd)
                << "output " << outName << " is the cellType fitted: the"
                << " fit would overwrite its start values (the next run"
                << " would start from the fit); name another type"
                << exit(FatalIOError);
        }
        rbcFatal::require
        (
            cd, "holdSurface", holdS, holdS > 0,
            "> 0 (relative surface change allowed while fitting)"
        );
        rbcFatal::require
        (
            cd, "holdVolume", holdV, holdV > 0,
            "> 0 (relative volume change allowed while fitting)"
        );
        rbcFatal::require
        (
            sd, "residual", residual, residual > 0 && residual < 1,
            "in (0, 1) (the residual force over a patch point's force at"
            " which the membrane counts as at rest)"
        );

        lbmFluid fluid(mesh, runTime);
        lbmCells cells(fluid, runTime, false);
        cells.membraneOnly();   // (equilibria of the membrane alone)
        IOdictionary typeDict = readCellTypeDict(runTime, typeName);
        const scalar dx = fluid.units().dx();
        const scalar rho = fluid.rho();
        // Where each fitted modulus lives: forces/<term>/<name>
        wordList terms(params.size());
        forAll(params, i)
        {
            for (const entry& e : typeDict.subDict("forces"))
            {
                if (e.isDict() && e.dict().found(params[i])) terms[i] = e.keyword();
            }
            if (terms[i].empty())
            {
                FatalIOErrorInFunction(cd)
                    << "parameter " << params[i] << " is no modulus of a force term"
                    << " of cell type " << typeName << exit(FatalIOError);
            }
        }

        // Each fitted modulus's unit, in the type's units (the fitted values
        // had been printed without them)
        const cellUnits cu = cellUnits::New(typeDict);
        wordList unitOf(params.size(), word("(ratio)"));
        forAll(params, i)
        {
            for (const mb::ModulusInfo& m : mb::MembraneForce::moduli(terms[i]))
            {
                if (m.name != params[i]) continue;
                using D = mb::ModulusDimension;
                unitOf[i] =
                    m.dimension == D::force ? cu.forceName()
                  : m.dimension == D::pressure ? cu.pressureName()
                  : m.dimension == D::tension ? cu.tensionName()
                  : m.dimension == D::energy ? cu.energyName()
                  : word("(ratio)");
            }
        }

        // Placement and patches, from the type as read
        const mb::CellType& type0 = cells.type(typeName);
        const stretchSetup setup(sd, cells, typeName);
        const mb::Vec3& ax = setup.axis;
        const mb::Vec3& tr = setup.transverse;
        const mb::Points& x0 = setup.x0;
        const mb::StretchPatches& patches = setup.patches;
        const scalar V0 = type0.mesh().volume(x0);
        const scalar S0 = type0.mesh().surface(x0);

        std::vector<double> forcesLat;
        for (const vector& m : measured)
        {
            forcesLat.push_back(fluid.units().forceToLattice(m.x(), rho));
        }

        dictionary work(typeDict);
        auto setModuli = [&](const std::vector<scalar>& k)
        {
            forAll(params, i)
            {
                work.subDict("forces").subDict(terms[i]).set(params[i], k[i]);
            }
        };
        std::vector<mb::Points> warm(measured.size());
        label nEval = 0;
        const auto start = std::chrono::steady_clock::now();

        // Equilibria of a type at the measured forces, in parallel
        auto equilibria = [&](const mb::CellType& t, std::vector<mb::Points>& from)
        {
            std::vector<mb::StretchState> out(measured.size());
            #pragma omp parallel for schedule(dynamic)
            for (label i = 0; i < label(measured.size()); ++i)
            {
                std::vector<mb::Points> s(1, from[i]);
                out[i] = mb::stretchEquilibria
                (
                    t, x0, patches, ax, tr, {forcesLat[i]}, residual, &s
                )[0];
            }
            // (a diverged shape is no start: the next evaluations would
            // begin from it and diverge at once)
            for (std::size_t i = 0; i < out.size(); ++i)
            {
                if (!out[i].relax.diverged) from[i] = out[i].x;
            }
            return out;
        };
        // (a diverged equilibrium costs GREAT: the search moves away from
        // it; a NaN cost had compared as neither better nor worse)
        auto costOf = [&](const std::vector<mb::StretchState>& st)
        {
            scalar c = 0;
            for (std::size_t i = 0; i < st.size(); ++i)
            {
                if (st[i].relax.diverged) return GREAT;
                c += sqr((st[i].axial*dx - measured[i].y())*1e6)
                   + sqr((st[i].transverse*dx - measured[i].z())*1e6);
            }
            return c;
        };
        // Each round of the fit makes at most maxEvaluations (nelderMead)
        struct budgetSpent {};
        label roundStart = 0;
        auto evaluate = [&](const std::vector<scalar>& k)
        {
            if (nEval - roundStart >= maxEval) throw budgetSpent();
            setModuli(k);
            auto t = buildCellType(typeName, work, runTime, fluid.units(), rho, false, false);
            evaluation e;
            e.k = k;
            e.states = equilibria(*t, warm);
            e.cost = costOf(e.states);
            ++nEval;
            Info<< "  evaluation " << nEval << ':';
            forAll(params, i) Info<< ' ' << params[i] << ' ' << k[i] << ' ' << unitOf[i];
            if (e.cost == GREAT)
            {
                Info<< "  diverged (the membrane blew up at a measured force)";
            }
            else
            {
                Info<< "  cost " << e.cost << " um2, rms "
                    << std::sqrt(e.cost/(2*measured.size())) << " um";
            }
            Info<< "  (" << std::chrono::duration<scalar>
                   (std::chrono::steady_clock::now() - start).count() << " s)" << endl;
            return e;
        };

        std::vector<scalar> k0;
        forAll(params, i)
        {
            k0.push_back(typeDict.subDict("forces").subDict(terms[i]).get<scalar>(params[i]));
        }

        evaluation best;
        std::string stopped;
        for (label hold = 0; hold <= 4; ++hold)
        {
            roundStart = nEval;
            Info<< nl << "Fitting (" << method << ") from";
            forAll(params, i) Info<< ' ' << params[i] << ' ' << k0[i];
            Info<< endl;
            if (method == "nelderMead")
            {
                // Simplex in log10 of the moduli
                const label n = params.size();
                std::vector<std::vector<scalar>> X(n + 1, std::vector<scalar>(n));
                for (label j = 0; j < n; ++j) X[0][j] = std::log10(k0[j]);
                for (label i = 1; i <= n; ++i) { X[i] = X[0]; X[i][i - 1] += 0.3; }
                auto toK = [](const std::vector<scalar>& x)
                {
                    std::vector<scalar> k;
                    for (const scalar v : x) k.push_back(std::pow(10.0, v));
                    return k;
                };
                std::vector<evaluation> E;
                for (const auto& x : X) E.push_back(evaluate(toK(x)));
                // (the best point seen: a step the budget cuts short may
                // have found it)
                auto keep = [&](const evaluation& e)
                {
                    if (e.cost < best.cost) best = e;
                    return e;
                };
                best = E[0];
                for (const evaluation& e : E) keep(e);
                stopped = "maxEvaluations " + Foam::name(maxEval) + " spent";
                try
                {
                while (nEval - roundStart < maxEval)
                {
                    std::vector<label> o(n + 1);
                    for (label i = 0; i <= n; ++i) o[i] = i;
                    std::sort(o.begin(), o.end(), [&](label a, label b) { return E[a].cost < E[b].cost; });
                    std::vector<std::vector<scalar>> Xs; std::vector<evaluation> Es;
                    for (const label i : o) { Xs.push_back(X[i]); Es.push_back(E[i]); }
                    X = Xs; E = Es;
                    scalar size = 0;
                    for (label i = 1; i <= n; ++i)
                        for (label j = 0; j < n; ++j) size = max(size, mag(X[i][j] - X[0][j]));
                    if (size < 2e-3)
                    {
                        stopped = "converged (simplex size " + Foam::name(size) + ")";
                        break;
                    }
                    if (E[n].cost - E[0].cost < 1e-6*max(E[0].cost, 1e-3))
                    {
                        stopped = "converged (costs of the simplex within 1e-6)";
                        break;
                    }

                    std::vector<scalar> c(n, 0);
                    for (label i = 0; i < n; ++i) for (label j = 0; j < n; ++j) c[j] += X[i][j]/n;
                    auto along = [&](scalar t)
                    {
                        std::vector<scalar> x(n);
                        for (label j = 0; j < n; ++j) x[j] = c[j] + t*(X[n][j] - c[j]);
                        return x;
                    };
                    const auto xr = along(-1);
                    evaluation er = keep(evaluate(toK(xr)));
                    if (er.cost < E[0].cost)
                    {
                        const auto xe = along(-2);
                        evaluation ee = keep(evaluate(toK(xe)));
                        if (ee.cost < er.cost) { X[n] = xe; E[n] = ee; }
                        else { X[n] = xr; E[n] = er; }
                    }
                    else if (er.cost < E[n - 1].cost)
                    {
                        X[n] = xr; E[n] = er;
                    }
                    else
                    {
                        const bool outside = er.cost < E[n].cost;
                        const auto xc = along(outside ? -0.5 : 0.5);
                        evaluation ec = keep(evaluate(toK(xc)));
                        if (ec.cost < (outside ? er.cost : E[n].cost)) { X[n] = xc; E[n] = ec; }
                        else
                        {
                            for (label i = 1; i <= n; ++i)
                            {
                                for (label j = 0; j < n; ++j) X[i][j] = X[0][j] + 0.5*(X[i][j] - X[0][j]);
                                E[i] = keep(evaluate(toK(X[i])));
                            }
                        }
                    }
                }
                }
                catch (const budgetSpent&) {}
                Info<< "Nelder-Mead: " << stopped.c_str() << ", "
                    << nEval - roundStart << " evaluations" << endl;
            }
            else
            {
                const dictionary& gd = cd.subDict("grid");
                {
                    wordList keys(params);
                    keys.append("points");
                    keys.append("refinements");
                    rbcFatal::onlyEntries(gd, keys);
                }
                const label pts = gd.getOrDefault<label>("points", 7);
                const label refinements = gd.getOrDefault<label>("refinements", 2);
                rbcFatal::require
                (
                    gd, "points", pts, pts >= 2, ">= 2 (per modulus and level)"
                );
                rbcFatal::require
                (
                    gd, "refinements", refinements, refinements >= 0, ">= 0"
                );
                // (the grid makes points^2 (refinements + 1) evaluations:
                // a maxEvaluations given below that had been ignored)
                const label gridEvals = pts*pts*(refinements + 1);
                if (cd.found("maxEvaluations") && gridEvals > maxEval)
                {
                    FatalIOErrorInFunction(cd)
                        << "maxEvaluations " << maxEval << " is fewer than the"
                        << " grid's points^2 (refinements + 1) = " << gridEvals
                        << ": fewer points or refinements, or a larger"
                        << " maxEvaluations" << exit(FatalIOError);
                }
                stopped = "grid of " + Foam::name(gridEvals) + " points done";
                std::vector<scalar> lo, hi;
                for (const word& p : params)
                {
                    const Pair<scalar> r = gd.get<Pair<scalar>>(p);
                    // (a range from 0 or below had given log10 of it, NaN,
                    // and an error blaming the cell type; a reversed one
                    // had been searched from its wrong end without a word)
                    if (!(r.first() > 0) || !(r.second() > r.first()) || !std::isfinite(r.second()))
                    {
                        FatalIOErrorInFunction(gd)
                            << p << ' ' << r << ": the range (low high) of the"
                            << " grid must have 0 < low < high (it is searched"
                            << " in log10)" << exit(FatalIOError);
                    }
                    lo.push_back(std::log10(r.first()));
                    hi.push_back(std::log10(r.second()));
                }
                if (params.size() != 2)
                {
                    FatalIOErrorInFunction(cd) << "the grid method fits two moduli"
                        << exit(FatalIOError);
                }
                best.cost = GREAT;
                for (label level = 0; level <= refinements; ++level)
                {
                    // Types built one by one (OpenFOAM), equilibria in parallel
                    std::vector<std::vector<scalar>> K;
                    std::vector<std::unique_ptr<mb::CellType>> T;
                    for (label a = 0; a < pts; ++a)
                    for (label b = 0; b < pts; ++b)
                    {
                        std::vector<scalar> k =
                        {
                            std::pow(10.0, lo[0] + (hi[0] - lo[0])*a/(pts - 1)),
                            std::pow(10.0, lo[1] + (hi[1] - lo[1])*b/(pts - 1))
                        };
                        setModuli(k);
                        T.push_back(buildCellType(typeName, work, runTime, fluid.units(), rho, false, false));
                        K.push_back(k);
                    }
                    std::vector<scalar> cost(K.size());
                    std::vector<std::vector<mb::StretchState>> S(K.size());
                    #pragma omp parallel for schedule(dynamic)
                    for (label g = 0; g < label(K.size()); ++g)
                    {
                        S[g] = mb::stretchEquilibria
                        (
                            *T[g], x0, patches, ax, tr, forcesLat, residual
                        );
                        cost[g] = costOf(S[g]);
                    }
                    nEval += K.size();
                    label bg = 0;
                    for (std::size_t g = 1; g < K.size(); ++g) if (cost[g] < cost[bg]) bg = g;
                    if (cost[bg] < best.cost)
                    {
                        best.k = K[bg]; best.cost = cost[bg]; best.states = S[bg];
                    }
                    if (best.cost == GREAT)
                    {
                        FatalIOErrorInFunction(sd)
                            << "every equilibrium of the grid's level " << level
                            << " diverged at a measured force: the forces are"
                            << " far beyond what the moduli of the grid hold"
                            << " (forces in N: 67 pN is 67e-12)"
                            << exit(FatalIOError);
                    }
                    Info<< "  grid level " << level << ": best ks " << best.k[0]
                        << " kb " << best.k[1] << " cost " << best.cost << " um2 ("
                        << nEval << " evaluations, " << std::chrono::duration<scalar>
                           (std::chrono::steady_clock::now() - start).count()
                        << " s)" << endl;
                    for (label j = 0; j < 2; ++j)
                    {
                        const scalar h = (hi[j] - lo[j])/(pts - 1);
                        const scalar c = std::log10(best.k[j]);
                        lo[j] = c - h; hi[j] = c + h;
                    }
                }
            }

            if (best.cost == GREAT)
            {
                FatalIOErrorInFunction(sd)
                    << "every equilibrium the fit tried diverged at a measured"
                    << " force: the forces are far beyond what the moduli of "
                    << typeName << " hold (forces in N: 67 pN is 67e-12)"
                    << exit(FatalIOError);
            }
            // Surface and volume held at the largest force?
            const mb::StretchState& top = best.states.back();
            const scalar dS = top.surface/S0 - 1, dV = top.volume/V0 - 1;
            if (mag(dS) <= holdS && mag(dV) <= holdV) break;
            // (the fifth round's moduli had been raised once more, and
            // written unevaluated)
            if (hold == 4)
            {
                WarningInFunction
                    << "surface change " << 100*dS << "%, volume change "
                    << 100*dV << "% at the largest force after 4 raises of"
                    << " kal, kag and kv: holdSurface " << holdS
                    << " and holdVolume " << holdV << " are not met" << endl;
                stopped += ", surface and volume NOT held";
                break;
            }
            Info<< "surface change " << 100*dS << "%, volume change " << 100*dV
                << "% at the largest force: raising kal, kag, kv three times" << endl;
            const std::pair<word, word> areaVolume[] =
                {{"localArea", "kal"}, {"globalArea", "kag"}, {"volume", "kv"}};
            for (const auto& tk : areaVolume)
            {
                const word& t = tk.first;
                const word& key = tk.second;
                if (work.subDict("forces").found(t))
                {
                    dictionary& d = work.subDict("forces").subDict(t);
                    d.set(key, 3*d.get<scalar>(key));
                }
            }
            k0 = best.k;
        }
        setModuli(best.k);

        // Report, curve, dictionary, plot
        const fileName dir = runTime.globalPath()/"postProcessing"/"calibration";
        mkDir(dir);
        const scalar rms = std::sqrt(best.cost/(2*measured.size()));
        scalar dSmax = 0, dVmax = 0;
        // (the equilibria of the fit stop at 200 000 iterations: such a
        // shape is not at rest, and had been used without a word)
        label unconverged = 0;
        for (const auto& st : best.states) unconverged += !st.relax.converged;
        if (unconverged)
        {
            WarningInFunction
                << unconverged << " of the fit's " << label(best.states.size())
                << " equilibria did not reach the residual " << residual
                << " of system/stretchingDict: their diameters are not at"
                << " rest (a larger residual)" << endl;
        }
        {
            OFstream r(dir/"report.dat");
            r   << "# rbcCalibrate (" << method << "), cell type " << typeName
                << ", " << nEval << " evaluations, " << stopped.c_str()
                << (unconverged ? ", equilibria NOT converged: " : "")
                << (unconverged ? Foam::name(unconverged) : word())
                << nl << "# fitted:";
            forAll(params, i) r << ' ' << params[i] << ' ' << best.k[i];
            r   << nl << "# cost " << best.cost << " um2, rms diameter error " << rms
                << " um" << nl
                << "# force(pN) axial(um) axialMeasured axialError transverse(um)"
                << " transverseMeasured transverseError dS(%) dV(%)" << nl;
            forAll(measured, i)
            {
                const auto& s = best.states[i];
                const scalar dS = s.surface/S0 - 1, dV = s.volume/V0 - 1;
                dSmax = max(dSmax, mag(dS)); dVmax = max(dVmax, mag(dV));
                r   << measured[i].x()*1e12 << ' ' << s.axial*dx*1e6 << ' '
                    << measured[i].y()*1e6 << ' ' << s.axial*dx*1e6 - measured[i].y()*1e6
                    << ' ' << s.transverse*dx*1e6 << ' ' << measured[i].z()*1e6 << ' '
                    << s.transverse*dx*1e6 - measured[i].z()*1e6 << ' ' << 100*dS
                    << ' ' << 100*dV << nl;
            }
        }
        auto t = buildCellType(typeName, work, runTime, fluid.units(), rho, false, false);
        std::vector<double> curveF;
        const scalar fMax = measured.last().x();
        for (label i = 0; i <= 10; ++i) curveF.push_back(fluid.units().forceToLattice(fMax*i/10, rho));
        const auto curve = mb::stretchEquilibria(*t, x0, patches, ax, tr, curveF, residual);
        bool monotonic = true;
        {
            OFstream c(dir/"curve.dat");
            c << "# force(pN) axial(um) transverse(um)" << nl;
            for (std::size_t i = 0; i < curve.size(); ++i)
            {
                c   << fMax*i/10*1e12 << ' ' << curve[i].axial*dx*1e6 << ' '
                    << curve[i].transverse*dx*1e6 << nl;
                if (i > 0 && (curve[i].axial <= curve[i - 1].axial
                 || curve[i].transverse >= curve[i - 1].transverse)) monotonic = false;
            }
            OFstream m(dir/"measured.dat");
            for (const vector& v : measured) m << v.x()*1e12 << ' ' << v.y()*1e6 << ' ' << v.z()*1e6 << nl;
            OFstream gp(dir/"calibration.gp");
            gp  << "set terminal pngcairo size 800,600" << nl
                << "set output 'calibration.png'" << nl
                << "set xlabel 'force (pN)'; set ylabel 'diameter (um)'; set key left center" << nl
                << "set title sprintf('" << typeName << " calibrated: rms error %.3f um', " << rms << ")" << nl
                << "plot 'curve.dat' u 1:2 w l lw 2 t 'axial (fit)', 'curve.dat' u 1:3 w l lw 2 t 'transverse (fit)', "
                << "'measured.dat' u 1:2 w p pt 7 ps 1.5 t 'axial (Mills et al.)', "
                << "'measured.dat' u 1:3 w p pt 5 ps 1.5 t 'transverse (Mills et al.)'" << nl;
        }
        std::system(("cd '" + dir + "' && gnuplot calibration.gp 2> /dev/null").c_str());

        {
            // (in the case: constant() is a name relative to it, and -case
            // had written into the working directory)
            const fileName dirTypes = runTime.path()/runTime.constant()/"cellTypes";
            mkDir(dirTypes);
            const fileName f = dirTypes/outName;
            OFstream os(f);
            os  << "/*--- written by rbcCalibrate ---*/" << nl
                << "FoamFile { version 2.0; format ascii; class dictionary; object "
                << outName << "; }" << nl << nl
                << "// Calibrated from " << typeName << " against system/stretchingDict's"
                << " measurements (" << method << ", " << nEval << " evaluations):" << nl
                << "// cost " << best.cost << " um2, rms diameter error " << rms << " um;"
                << " see postProcessing/calibration/report.dat" << nl << nl;
            for (const entry& e : work)
            {
                e.write(os);
            }
            Info<< nl << "Calibrated cell type written to " << f << endl;
        }

        Info<< nl << "Fitted";
        forAll(params, i) Info<< ' ' << params[i] << ' ' << best.k[i] << ' ' << unitOf[i];
        Info<< ": rms diameter error " << rms << " um, largest surface change "
            << 100*dSmax << "%, volume change " << 100*dVmax << "%, "
            << (monotonic ? "" : "NOT ") << "monotonic in force" << nl;
        forAll(measured, i)
        {
            Info<< "    " << measured[i].x()*1e12 << " pN: axial "
                << best.states[i].axial*dx*1e6 << " (" << measured[i].y()*1e6
                << ") um, transverse " << best.states[i].transverse*dx*1e6 << " ("
                << measured[i].z()*1e6 << ") um" << nl;
        }
        Info<< "Results in " << dir << endl;

        if (args.found("check"))
        {
            if (!(rms <= 0.3 && dSmax <= 0.02 && dVmax <= 0.01 && monotonic))
            {
                FatalErrorInFunction
                    << "calibration outside its bounds: rms " << rms << " um (0.3),"
                    << " surface change " << dSmax << " (0.02), volume change "
                    << dVmax << " (0.01), monotonic " << monotonic << exit(FatalError);
            }
            Info<< "check passed" << endl;
        }
        Info<< "End\n" << endl;
    }
    catch (const error& e)
    {
        rbcFatal::exit(e);
    }

    return 0;
}
