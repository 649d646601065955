/*---------------------------------------------------------------------------*\
    rbcLbmFoam

Application
    rbcStretch

Description
    The optical-tweezers stretching test of Cimrak et al. 2012, Sect. 4.2
    (Mills et al. 2004): equal and opposite forces on two contact patches
    at the rims of a cell, the axial (along the force) and transverse
    diameters at equilibrium, for a list of forces.

    Two ways to the equilibrium, selected by `mode` or -mode:
      fluid     the cell in fluid at rest (lbmFluid + lbmCells), each
                force ramped from the previous one over rampTime, then held
                until the diameters change by less than tolerance
                (relative) over checkTime; membranes written at each
                equilibrium
      membrane  the membrane alone (FIRE minimiser, equilibrium.H): the
                same final shape in a small fraction of the time
      both      both, and the difference of the diameters (-check: fail
                above 1%, or if no fluid force is among the forces)
    -cellType name stands for the dictionary's cellType (the tutorial's
    finer mesh of the calibrated type).

    system/stretchingDict:
    \verbatim
    cellType    RBC;                     // constant/cellTypes/RBC
    position    (16e-6 10e-6 8e-6);      // centroid (m)
    rotation    (0 0 0);                 // degrees; the cell's plane is x-y
    axis        (1 0 0);                 // force direction
    transverse  (0 1 0);                 // transverse diameter direction
    forces      (67e-12 130e-12 193e-12);   // N, in order
    // sweep    { from 0; to 2e-10; steps 10; }   // instead of forces
    fluidForces (193e-12);               // fluid mode only (default: forces)
    patch       { radius 1e-6; }         // or { fraction 0.02; }
    mode        both;
    rampTime    2e-5;                    // s (fluid)
    checkTime   1e-5;                    // s (fluid)
    tolerance   2e-4;                    // relative diameter change (fluid)
    maxTime     1e-3;                    // s per force (fluid)
    residual    3e-4;                    // residual force / patch point force (membrane; default as rbcCalibrate)
    measured    ((67e-12 12.34e-6 5.05e-6) (130e-12 14.17e-6 4.53e-6)
                 (193e-12 15.3e-6 4.29e-6));   // force, axial, transverse
    \endverbatim

    Output in postProcessing/stretching/: <mode>.dat (force in pN, axial
    and transverse diameter in um, volume and surface change in %, time
    or iterations), stretching.png (both diameters against force with the
    measured points), membranes.pvd (the membrane-only equilibria for
    ParaView, its time the force in pN); for a type given by -cellType
    other than the dictionary's, in postProcessing/stretching/<type>/.
    The fluid mode writes the flow at the end of each force as a time
    directory, with the membrane in the case's membranes.pvd.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "fatalExit.H"
#include "waitPolicy.H"
#include "lbmFluid.H"
#include "lbmCells.H"
#include "membraneVtk.H"
#include "equilibrium.H"
#include "stretchSetup.H"
#include "OSspecific.H"

#include <chrono>

namespace mb = rbc::membrane;

namespace
{

struct row
{
    scalar force, axial, transverse, dV, dS, cost;
    bool converged;
};

void writeTable
(
    const fileName& file,
    const word& mode,
    const std::vector<row>& rows
)
{
    OFstream os(file);
    os  << "# rbcStretch, mode " << mode << nl
        << "# force(pN) axial(um) transverse(um) dV(%) dS(%) "
        << (mode == "fluid" ? "time(us)" : "iterations") << " converged" << nl;
    for (const row& r : rows)
    {
        os  << r.force*1e12 << ' ' << r.axial*1e6 << ' ' << r.transverse*1e6
            << ' ' << 100*r.dV << ' ' << 100*r.dS << ' ' << r.cost << ' '
            << label(r.converged) << nl;
    }
}

} // namespace


int main(int argc, char *argv[])
{
    // threads that spin briefly, then sleep, while they wait, unless the
    // user chose a policy (waitPolicy.H: executes the program again with
    // GOMP_SPINCOUNT set)
    rbcThreads::setDefaultWaitPolicy(argv);

    argList::addNote
    (
        "Optical-tweezers stretching test (Cimrak et al. 2012, Sect. 4.2):"
        " diameters of a cell pulled at two rims, from"
        " system/stretchingDict."
    );
    argList::addOption("mode", "fluid|membrane|both", "override the mode");
    argList::addOption
    (
        "cellType", "name", "override the cellType of system/stretchingDict"
    );
    argList::addBoolOption
    (
        "check", "fail if the modes differ by over 1% (mode both)"
    );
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

        IOdictionary sd
        (
            IOobject
            (
                "stretchingDict", runTime.system(), mesh,
                IOobject::MUST_READ, IOobject::NO_WRITE
            )
        );
        const word mode = args.found("mode")
          ? args.get<word>("mode") : sd.get<word>("mode");
        if (mode != "fluid" && mode != "membrane" && mode != "both")
        {
            if (args.found("mode"))
            {
                FatalErrorInFunction
                    << "-mode " << mode << " unknown; valid: fluid membrane"
                    << " both" << exit(FatalError);
            }
            FatalIOErrorInFunction(sd)
                << "mode " << mode << " unknown; valid: fluid membrane both"
                << exit(FatalIOError);
        }
        // (-check compares the two modes: with one, it had passed without
        // a word)
        if (args.found("check") && mode != "both")
        {
            FatalErrorInFunction
                << "-check compares the fluid run with the membrane-only"
                << " equilibrium: it needs mode both, not " << mode
                << exit(FatalError);
        }
        const word typeName = args.found("cellType")
          ? args.get<word>("cellType") : sd.get<word>("cellType");
        const point position = sd.get<point>("position");
        const vector rotation = sd.getOrDefault<vector>("rotation", Zero);
        stretchSetup::checkEntries(sd);
        const scalarList forces = stretchSetup::forces(sd);
        const List<vector> meas = stretchSetup::measured(sd, false);
        const scalarList fluidForces =
            sd.getOrDefault<scalarList>("fluidForces", forces);
        rbcFatal::require
        (
            sd, "fluidForces", fluidForces,
            !fluidForces.empty() && min(fluidForces) >= 0,
            "a list of pulls >= 0, at least one (N, on each patch)"
        );
        // (no force in both lists had given "difference 0%", and -check
        // passed; checked before the runs)
        label common = 0;
        for (const scalar f : fluidForces)
        {
            for (const scalar g : forces) common += mag(f - g) <= 1e-6*f;
        }
        if (args.found("check") && !common)
        {
            FatalIOErrorInFunction(sd)
                << "-check: no force of fluidForces " << fluidForces
                << " is in forces " << forces << ": nothing to compare"
                << exit(FatalIOError);
        }
        const scalar residual = sd.getOrDefault<scalar>("residual", 3e-4);
        rbcFatal::require
        (
            sd, "residual", residual, residual > 0 && residual < 1,
            "in (0, 1) (the residual force over a patch point's force at"
            " which the membrane counts as at rest)"
        );
        lbmFluid fluid(mesh, runTime);
        lbmCells cells(fluid, runTime, false);
        if (mode == "membrane") cells.membraneOnly();
        const mb::CellType& type = cells.type(typeName);
        const scalar dx = fluid.units().dx();
        const scalar rho = fluid.rho();
        const stretchSetup setup(sd, cells, typeName);
        const mb::Vec3& ax = setup.axis;
        const mb::Vec3& tr = setup.transverse;
        const mb::Points& x0 = setup.x0;
        const mb::StretchPatches& patches = setup.patches;
        const scalar V0 = type.mesh().volume(x0);
        const scalar S0 = type.mesh().surface(x0);
        Info<< "Stretching " << typeName << ": " << x0.size() << " points, patches of "
            << label(patches.minus.size()) << " and " << label(patches.plus.size())
            << " points, rest diameters " << mb::extent(x0, ax)*dx*1e6 << " and "
            << mb::extent(x0, tr)*dx*1e6 << " um" << nl << endl;

        // (a type given by -cellType other than the dictionary's writes
        // to its own folder: the tables and plot of the dictionary's type
        // stay)
        fileName dir = runTime.globalPath()/"postProcessing"/"stretching";
        if (typeName != sd.get<word>("cellType")) dir = dir/typeName;
        mkDir(dir);
        std::vector<row> membraneRows, fluidRows;

        if (mode != "fluid")
        {
            const auto start = std::chrono::steady_clock::now();
            std::vector<double> fl;
            for (const scalar f : forces) fl.push_back(fluid.units().forceToLattice(f, rho));
            const auto states = mb::stretchEquilibria
            (
                type, x0, patches, ax, tr, fl, residual
            );
            for (const auto& s : states)
            {
                if (s.relax.diverged)
                {
                    FatalIOErrorInFunction(sd)
                        << "membrane: the equilibrium under F = "
                        << s.force/fluid.units().forceToLattice(1, rho)
                        << " N diverged (its forces are no longer finite):"
                        << " the pull is far beyond what the moduli of "
                        << typeName << " hold. forces are in N (67 pN is"
                        << " 67e-12)" << exit(FatalIOError);
                }
                membraneRows.push_back
                ({
                    s.force/fluid.units().forceToLattice(1, rho), s.axial*dx,
                    s.transverse*dx, s.volume/V0 - 1, s.surface/S0 - 1,
                    scalar(s.relax.iterations), s.relax.converged
                });
                Info<< "membrane: F = " << membraneRows.back().force*1e12
                    << " pN: axial " << s.axial*dx*1e6 << " um, transverse "
                    << s.transverse*dx*1e6 << " um, dV "
                    << 100*membraneRows.back().dV << "%, dS "
                    << 100*membraneRows.back().dS << "%, "
                    << s.relax.iterations << " iterations"
                    << (s.relax.converged ? "" : " (NOT converged)") << endl;
            }
            Info<< "membrane mode: "
                << std::chrono::duration<scalar>
                   (std::chrono::steady_clock::now() - start).count()
                << " s" << nl << endl;
            writeTable(dir/"membrane.dat", "membrane", membraneRows);
            // Each equilibrium for ParaView, a series whose time is the
            // force in pN (they had been written nowhere)
            {
                membraneVtkWriter vtk(dir, -1);
                fileName last;
                for (const auto& st : states)
                {
                    const scalar pN = 1e12*st.force/fluid.units().forceToLattice(1, rho);
                    std::deque<mb::Cell> one;
                    one.emplace_back(0, type, st.x, mb::Vec3::Zero());
                    last = vtk.write
                    (
                        0, false, word(Foam::name(pN)), one, {std::string(typeName)},
                        fluid.lattice().origin(), dx, cells.velocityToSI(),
                        cells.forceToSI()
                    );
                }
                Info<< "Equilibria for ParaView: " << dir/"membranes.pvd"
                    << " (its time the force in pN)" << nl << endl;
            }
        }

        if (mode != "membrane")
        {
            const auto start = std::chrono::steady_clock::now();
            const scalar dt = fluid.units().dt();
            for (const word k : {"rampTime", "checkTime", "maxTime"})
            {
                const scalar v = sd.get<scalar>(k);
                rbcFatal::require
                (
                    sd, k, v, k == "rampTime" ? v >= 0 : v > 0,
                    k == "rampTime" ? ">= 0 (s)" : "> 0 (s)"
                );
            }
            const label rampSteps = label(sd.get<scalar>("rampTime")/dt + 0.5);
            const label checkSteps = max(1, label(sd.get<scalar>("checkTime")/dt + 0.5));
            // (a force still ramping at maxTime had been reported as that
            // force; a maxTime below deltaT as a run of one step)
            rbcFatal::require
            (
                sd, "maxTime", sd.get<scalar>("maxTime"),
                label(sd.get<scalar>("maxTime")/dt + 0.5) > rampSteps,
                std::string
                (
                    "> rampTime (" + Foam::name(sd.get<scalar>("rampTime"))
                  + " s, over which each force is ramped) and at least"
                    " deltaT (" + Foam::name(dt) + " s)"
                ).c_str()
            );
            const scalar tol = sd.get<scalar>("tolerance");
            rbcFatal::require
            (
                sd, "tolerance", tol, tol > 0,
                "> 0 (the relative change of the diameters over checkTime"
                " at which the cell counts as at rest)"
            );
            const label maxSteps = label(sd.get<scalar>("maxTime")/dt + 0.5);

            fluid.reset();
            mb::Cell& cell = cells.addCell(typeName, position, rotation, Zero, sd.name());
            label step = 0;
            scalar fPrev = 0;
            label forcesLeft = fluidForces.size();
            for (const scalar f : fluidForces)
            {
                --forcesLeft;
                const scalar fl = fluid.units().forceToLattice(f, rho);
                const scalar flPrev = fluid.units().forceToLattice(fPrev, rho);
                scalar dAxPrev = -1, dTrPrev = -1;
                bool converged = false;
                label s = 0, made = 0;
                for (; s < maxSteps; ++s)
                {
                    const scalar w = rampSteps > 0 ? min(1.0, scalar(s + 1)/rampSteps) : 1;
                    cell.pointForce = mb::stretchForces
                    (
                        cell.size(), patches, ax, flPrev + w*(fl - flPrev)
                    );
                    cells.step();
                    ++step;
                    ++made;
                    if (s >= rampSteps && (s - rampSteps) % checkSteps == 0)
                    {
                        const scalar dAx = mb::extent(cell.x, ax);
                        const scalar dTr = mb::extent(cell.x, tr);
                        if
                        (
                            dAxPrev > 0
                         && mag(dAx - dAxPrev) < tol*dAx
                         && mag(dTr - dTrPrev) < tol*dTr
                        )
                        {
                            converged = true;
                            break;
                        }
                        dAxPrev = dAx;
                        dTrPrev = dTr;
                        // (the time had stayed 0 and the ETA counted to
                        // controlDict's endTime, which this mode does not
                        // use: now the steps to maxTime of this force and
                        // of those after it, a bound)
                        runTime.setTime(step*dt, step);
                        fluid.report
                        (
                            false, scalar(maxSteps - s - 1 + forcesLeft*maxSteps),
                            " at most (each force until at rest, or maxTime)"
                        );
                    }
                }
                fluidRows.push_back
                ({
                    f, mb::extent(cell.x, ax)*dx, mb::extent(cell.x, tr)*dx,
                    cell.volume()/V0 - 1, cell.surface()/S0 - 1,
                    made*dt*1e6, converged
                });
                runTime.setTime(step*dt, step);
                // the flow with the membrane, for ParaView (only the
                // membranes had been written: the case's .foam showed
                // nothing)
                fluid.updateFields(true);
                runTime.writeNow();
                cells.write();
                Info<< "fluid: F = " << f*1e12 << " pN: axial "
                    << fluidRows.back().axial*1e6 << " um, transverse "
                    << fluidRows.back().transverse*1e6 << " um, dV "
                    << 100*fluidRows.back().dV << "%, dS "
                    << 100*fluidRows.back().dS << "%, after "
                    << fluidRows.back().cost << " us"
                    << (converged ? "" : " (NOT converged)") << endl;
                fPrev = f;
            }
            Info<< "fluid mode: "
                << std::chrono::duration<scalar>
                   (std::chrono::steady_clock::now() - start).count()
                << " s" << nl << endl;
            writeTable(dir/"fluid.dat", "fluid", fluidRows);
        }

        // Plot with the measured points
        {
            OFstream m(dir/"measured.dat");
            m << "# force(pN) axial(um) transverse(um)" << nl;
            for (const vector& v : meas)
            {
                m << v.x()*1e12 << ' ' << v.y()*1e6 << ' ' << v.z()*1e6 << nl;
            }
            OFstream gp(dir/"stretching.gp");
            gp  << "set terminal pngcairo size 800,600" << nl
                << "set output 'stretching.png'" << nl
                << "set xlabel 'force (pN)'; set ylabel 'diameter (um)'" << nl
                << "set title 'Optical-tweezers stretching of " << typeName << "'" << nl
                << "set key left center" << nl << "plot \\" << nl;
            if (!membraneRows.empty())
            {
                gp  << "  'membrane.dat' u 1:2 w lp lc 1 t 'axial (membrane)', "
                    << "'membrane.dat' u 1:3 w lp lc 2 t 'transverse (membrane)', \\" << nl;
            }
            if (!fluidRows.empty())
            {
                gp  << "  'fluid.dat' u 1:2 w p pt 6 ps 2 lc 1 t 'axial (fluid)', "
                    << "'fluid.dat' u 1:3 w p pt 6 ps 2 lc 2 t 'transverse (fluid)', \\" << nl;
            }
            gp  << "  'measured.dat' u 1:2 w p pt 7 lc 7 t 'Mills et al. (Table 2)', "
                << "'measured.dat' u 1:3 w p pt 7 lc 7 notitle" << nl;
        }
        if (std::system(("cd '" + dir + "' && gnuplot stretching.gp 2> /dev/null").c_str()) == 0)
        {
            Info<< "Plot " << dir/"stretching.png" << endl;
        }

        if (mode == "both")
        {
            scalar worst = 0;
            label compared = 0;
            for (const row& fr : fluidRows)
            {
                for (const row& mr : membraneRows)
                {
                    if (mag(mr.force - fr.force) > 1e-6*fr.force) continue;
                    ++compared;
                    worst = max(worst, mag(fr.axial/mr.axial - 1));
                    worst = max(worst, mag(fr.transverse/mr.transverse - 1));
                    Info<< "F = " << fr.force*1e12 << " pN: fluid/membrane - 1 ="
                        << " axial " << fr.axial/mr.axial - 1 << ", transverse "
                        << fr.transverse/mr.transverse - 1 << endl;
                }
            }
            if (!compared)
            {
                WarningInFunction
                    << "no force of the fluid run is among the membrane-only"
                    << " forces: the modes are not compared" << endl;
            }
            else
            {
                Info<< "fluid against membrane-only equilibrium: largest"
                    << " diameter difference " << 100*worst << "%" << endl;
            }
            if (args.found("check") && !(worst <= 0.01))
            {
                FatalErrorInFunction
                    << "the fluid run and the membrane-only equilibrium differ by "
                    << 100*worst << "% (more than 1%)" << exit(FatalError);
            }
        }
        Info<< "Results in " << dir << nl << "End\n" << endl;
    }
    catch (const error& e)
    {
        rbcFatal::exit(e);
    }

    return 0;
}
