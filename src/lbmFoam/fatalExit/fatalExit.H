/*---------------------------------------------------------------------------*\
    rbcLbmFoam: OpenFOAM adapter

Description
    Every fatal error of an application as an exit with its message and
    status 1, also those OpenFOAM raises by aborting (a stack trace and
    SIGABRT: an entry with the wrong dimensions, a constraint condition on
    a patch of another type). In main, after setRootCase:

        rbcFatal::throwing();
        try
        {
            ...
        }
        catch (const error& e)
        {
            rbcFatal::exit(e);
        }

    exit() ends the process as FatalError's own exit does (std::exit):
    a status returned from main is lost, the argList's destructor ends the
    process with 0.

    untrapFloatingPoint(), in the applications that run the lattice or
    membranes, right after setRootCase: those detect a diverging run
    themselves (non-finite or out-of-range density and velocity, every
    checkInterval steps and before every write) and end it with a message
    that names the step, the node and the last written time, which is
    kept. OpenFOAM's floating-point trapping (trapFpe, on in its
    etc/controlDict) would end such a run with SIGFPE and no message at
    the first overflow, before that check. It is turned off on every
    thread, unless FOAM_SIGFPE is set in the environment (then OpenFOAM's
    choice stands, for debugging).

\*---------------------------------------------------------------------------*/
#ifndef rbcFatalExit_H
#define rbcFatalExit_H

#include "error.H"
#include "IOstreams.H"

#include "sigFpe.H"

#include <cfenv>
#include <cstdlib>
#include <string>

namespace Foam
{
namespace rbcFatal
{

//- FatalError and FatalIOError throw from now on
inline void throwing()
{
    FatalError.throwExceptions();
    FatalIOError.throwExceptions();
}

//- The words of a list for a message: "a, b, c" (an OpenFOAM list
//  writes its size first and, when long, one word per line)
template<class List>
inline std::string joined(const List& words)
{
    std::string s;
    for (const auto& w : words)
    {
        if (!s.empty()) s += ", ";
        s += w;
    }
    return s;
}

//- No floating-point traps (see above), unless FOAM_SIGFPE is set
inline void untrapFloatingPoint()
{
    if (std::getenv("FOAM_SIGFPE")) return;
    const bool was = sigFpe::active();
    sigFpe::unset();
    // every thread: OpenMP's are copies of the thread that made them
    #pragma omp parallel
    {
        fedisableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);
    }
    if (was)
    {
        Info<< "trapFpe: Floating point exception trapping off: the run"
            << " checks itself for divergence (FOAM_SIGFPE set in the"
            << " environment keeps the trapping)" << endl;
    }
}

//- The message as FatalError's exit writes it, then exit with status 1
[[noreturn]] inline void exit(const error& e)
{
    if (const IOerror* io = dynamic_cast<const IOerror*>(&e))
    {
        Perr<< nl << *io << nl;
    }
    else
    {
        Perr<< nl << e << nl;
    }
    Perr<< "\nFOAM exiting\n" << endl;
    std::exit(1);
}

} // End namespace rbcFatal
} // End namespace Foam

#endif
