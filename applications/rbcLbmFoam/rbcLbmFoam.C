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

#include <cstdlib>
#ifdef _OPENMP
#include <omp.h>
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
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
        " (default: one per core); no decomposePar or -parallel."
    );
    argList::noParallel();

    #include "setRootCase.H"

    // From here a fatal error ends the run with its message and exit status
    // 1, also one that OpenFOAM raises with abort (a stack trace and
    // SIGABRT: an entry with the wrong dimensions, a constraint condition
    // on a patch of another type)
    FatalError.throwExceptions();
    FatalIOError.throwExceptions();
    try
    {
        lbmFluid::checkControlDict(args.path());
        #ifdef _OPENMP
        Info<< "Threads : " << omp_get_max_threads()
            << " (OpenMP, OMP_NUM_THREADS)" << nl;
        #endif
        #include "createTime.H"
        #include "createMesh.H"

        lbmFluid fluid(mesh, runTime);
        lbmCells cells(fluid, runTime);

        cells.write();

        Info<< "\nStarting time loop\n" << endl;

        while (runTime.loop())
        {
            cells.spreadForces();
            fluid.evolve();
            cells.advance();

            if (runTime.writeTime())
            {
                fluid.updateFields();
                cells.write();
            }

            runTime.write();

            fluid.report();

            if (cells.stopRequested())
            {
                // the passage is decided: keep this state and end the run
                fluid.updateFields();
                cells.write();
                runTime.writeAndEnd();
                Info<< "Run ended at time " << runTime.timeName()
                    << " (passage decided), state written" << nl << endl;
                break;
            }
        }

        cells.finish();
        fluid.report(true);

        Info<< "Mean speed " << fluid.MLUPS() << " MLUPS over "
            << fluid.lattice().lattice().nFluid() << " fluid nodes" << nl
            << "ExecutionTime = " << runTime.elapsedCpuTime() << " s"
            << "  ClockTime = " << runTime.elapsedClockTime() << " s"
            << nl << endl;

        Info<< "End\n" << endl;
    }
    // (exit, as FatalError's own exit does: the argList's destructor would
    // end the process with status 0)
    catch (const Foam::IOerror& e)
    {
        Perr<< nl << e << nl << "\nFOAM exiting\n" << endl;
        std::exit(1);
    }
    catch (const Foam::error& e)
    {
        Perr<< nl << e << nl << "\nFOAM exiting\n" << endl;
        std::exit(1);
    }

    return 0;
}

// ************************************************************************* //
