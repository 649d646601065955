/*---------------------------------------------------------------------------*\
    rbcLbmFoam

Application
    rbcLbmFoam

Group
    grpIncompressibleSolvers

Description
    Lattice-Boltzmann (D3Q19, BGK/TRT, Guo forcing) solver for microfluidic
    flows, on an OpenFOAM case: the blockMesh mesh is the lattice, 0/U and
    0/p give the boundary conditions as for pimpleFoam, controlDict's
    deltaT is the lattice time step, and U and p (kinematic) are written to
    the time directories.

    Dictionaries: constant/transportProperties (nu), constant/lbmProperties
    (collisionModel, magic, rho, bodyForce, checkInterval, reportInterval,
    maxLatticeVelocity), and for immersed cells constant/cellProperties with
    the types in constant/cellTypes/<type>.

    One step: the cells' drag reaction is spread to the lattice, the fluid
    streams and collides, the cells move and take their new forces
    (src/coupling/ImmersedSystem.H). Membranes are written at write times
    as membranes/membranes_<time>.vtp with the series membranes.pvd; cell
    statistics go to
    postProcessing/cells/<startTime>/cellStatistics.dat.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "lbmFluid.H"
#include "lbmCells.H"
#include "fatalExit.H"
#include "waitPolicy.H"

#include <iostream>
#include <string>
#include <vector>
#include <cerrno>
#include <cstring>
#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    // threads that spin briefly, then sleep, while they wait, unless the
    // user chose a policy (waitPolicy.H: executes the program again with
    // GOMP_SPINCOUNT set)
    rbcThreads::setDefaultWaitPolicy(argv);

    argList::addNote
    (
        "Lattice-Boltzmann solver for cell flows in microfluidic devices."
        " Reads the case as pimpleFoam does (mesh, 0/U, 0/p,"
        " transportProperties) plus constant/lbmProperties, and immersed"
        " cells from constant/cellProperties and constant/cellTypes/."
    );
    argList::addNote
    (
        "Shared-memory parallel (OpenMP): the threads are OMP_NUM_THREADS"
        " (default: one per core); no decomposePar or -parallel. Waiting"
        " threads spin 300 rounds, then sleep (GOMP_SPINCOUNT=300), unless"
        " OMP_WAIT_POLICY or GOMP_SPINCOUNT is set."
    );
    argList::noParallel();
    argList::addBoolOption
    (
        "dry-run",
        "Read and check the case (mesh, lattice, boundary conditions, cells,"
        " contact), then stop without a time step"
    );
    argList::addBoolOption
    (
        "postProcess",
        "Run function objects on the written times: pimpleFoam -postProcess"
        " runs them on the same U and p, with the case's laminar model"
    );

    // Two options OpenFOAM's argList would answer with "Invalid option":
    //  -postProcess: pimpleFoam's, with the same arguments. Its fields are
    //   those rbcLbmFoam writes (U, p kinematic), with the laminar model and
    //   the transport of constant/ that function objects such as
    //   wallShearStress look up; the lattice has nothing to add there
    //  -parallel: refused with the reason
    // (both before OpenFOAM's set-up: the message in its form, status 1)
    auto early = [](const std::string& message)
    {
        std::cerr
            << "\n--> FOAM FATAL ERROR: " << message << "\n\nFOAM exiting\n"
            << std::endl;
        return 1;
    };
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg(argv[i]);
        if (arg == "-postProcess")
        {
            // (-dry-run beside it had been answered by pimpleFoam's
            // "Invalid option", with pimpleFoam's usage)
            for (int j = 1; j < argc; ++j)
            {
                if (std::string(argv[j]) == "-dry-run")
                {
                    return early
                    (
                        "-dry-run and -postProcess together: -postProcess"
                        " runs pimpleFoam -postProcess on the written times,"
                        " which has no dry run; give one of the two"
                    );
                }
            }
            std::cout
                << "rbcLbmFoam -postProcess: the function objects run by"
                << " pimpleFoam -postProcess on the written U and p"
                << std::endl;
            std::vector<char*> args(argv, argv + argc + 1);
            static char name[] = "pimpleFoam";
            args[0] = name;
            ::execvp(name, args.data());
            return early
            (
                "rbcLbmFoam -postProcess runs pimpleFoam -postProcess, which"
                " could not be started: " + std::string(std::strerror(errno))
              + " (OpenFOAM's applications on the PATH: source etc/bashrc)"
            );
        }
        if (arg == "-parallel")
        {
            return early
            (
                "rbcLbmFoam runs on the threads of one machine (OpenMP:"
                " OMP_NUM_THREADS, default one per core), not on MPI ranks:"
                " run it without -parallel and without decomposePar"
            );
        }
    }

    #include "setRootCase.H"

    // From here every fatal error ends the run with its message and
    // status 1 (fatalExit.H)
    rbcFatal::throwing();
    rbcFatal::untrapFloatingPoint();
    try
    {
        lbmFluid::checkControlDict(args.path());
        #ifdef _OPENMP
        Info<< "Threads : " << omp_get_max_threads()
            << " (OpenMP, OMP_NUM_THREADS); "
            << rbcThreads::waitPolicyDescription(omp_get_max_threads()).c_str() << nl;
        #endif
        #include "createTime.H"
        // -dry-run here reads the case's own mesh: OpenFOAM's createMesh.H
        // would put a one-column mesh in its place, which is no lattice
        const bool dryRun = args.found("dry-run");
        if (dryRun) args.unsetOption("dry-run");
        #include "createMesh.H"

        lbmFluid fluid(mesh, runTime, dryRun);
        lbmCells cells(fluid, runTime);

        if (dryRun)
        {
            Info<< "\nDry run: the case is read and checked; no time step"
                << " made, no time and no file written\n" << nl << "End\n"
                << endl;
            return 0;
        }

        cells.write();

        // (Time::run steps while time < endTime - deltaT/2)
        if (!(runTime.endTime().value() - runTime.value() > 0.5*runTime.deltaTValue()))
        {
            WarningInFunction
                << "endTime " << runTime.endTime().value() << " s is at most"
                << " half a deltaT (" << runTime.deltaTValue() << " s)"
                << " after the start time " << runTime.value() << " s: no"
                << " step is made (system/controlDict)" << endl;
        }

        // Function objects that act between writes read U and p every
        // step: form them from the lattice every step for them. Asked
        // again every step: controlDict may be edited while the run goes
        // (runTimeModifiable), and the function objects with it
        bool actBetweenWrites = false;
        label fieldsBetweenWrites = 0;
        auto checkFunctionObjects = [&]()
        {
            const bool every = fluid.functionObjectsBetweenWrites();
            if (every && !actBetweenWrites)
            {
                Info<< "Function objects act between write times: U and p"
                    << " are formed from the lattice at the steps where they"
                    << " execute or write (a pass over the lattice each;"
                    << " their executeControl and writeControl writeTime, or"
                    << " -noFunctionObjects, spare it)" << nl;
            }
            else if (!every && actBetweenWrites)
            {
                Info<< "Function objects no longer act between write times:"
                    << " U and p are formed at write times only" << nl;
            }
            actBetweenWrites = every;
        };
        checkFunctionObjects();

        Info<< "\nStarting time loop\n" << endl;

        while (runTime.loop())
        {
            checkFunctionObjects();
            cells.spreadForces();
            fluid.evolve();
            cells.advance();

            if (runTime.writeTime())
            {
                fluid.updateFields();
                cells.write();
            }
            else if (actBetweenWrites && fluid.functionObjectsActNow())
            {
                fluid.updateFields();
                ++fieldsBetweenWrites;
            }

            runTime.write();

            fluid.report();

            if (cells.stopRequested())
            {
                // the passage is decided: keep this state and end the run
                // (writeAndEnd writes without a write time)
                fluid.updateFields(true);
                cells.write();
                runTime.writeAndEnd();
                Info<< "Run ended at time " << runTime.timeName()
                    << " (passage decided), state written" << nl << endl;
                break;
            }
        }

        cells.finish();
        fluid.report(true);
        if (fieldsBetweenWrites)
        {
            Info<< "U and p formed for function objects at "
                << fieldsBetweenWrites << " steps between write times" << nl;
        }

        if (fluid.maxLatticeVelocitySeen() > 0)
        {
            Info<< "Largest lattice velocity " << fluid.maxLatticeVelocitySeen()
                << " at the divergence checks (maxLatticeVelocity "
                << fluid.maxLatticeVelocity() << ")" << nl;
        }
        Info<< "Mean speed " << fluid.MLUPS() << " MLUPS over "
            << fluid.lattice().lattice().nFluid() << " fluid nodes" << nl
            << "ExecutionTime = " << runTime.elapsedCpuTime() << " s"
            << "  ClockTime = " << runTime.elapsedClockTime() << " s"
            << nl << endl;

        Info<< "End\n" << endl;
    }
    catch (const error& e)
    {
        rbcFatal::exit(e);
    }

    return 0;
}

// ************************************************************************* //
