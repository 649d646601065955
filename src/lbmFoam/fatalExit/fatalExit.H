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

\*---------------------------------------------------------------------------*/
#ifndef rbcFatalExit_H
#define rbcFatalExit_H

#include "error.H"
#include "IOstreams.H"

#include <cstdlib>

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
