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
#include "dictionary.H"
#include "wordList.H"

#include <algorithm>
#include <cctype>
#include <cfenv>
#include <cstdlib>
#include <string>
#include <vector>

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

//- Edit distance of two words, ignoring case (for "did you mean")
inline std::size_t editDistance(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> d(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        std::size_t diag = d[0];
        d[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t up = d[j];
            const bool same =
                std::tolower(a[i - 1]) == std::tolower(b[j - 1]);
            d[j] = std::min({d[j] + 1, d[j - 1] + 1, diag + (same ? 0 : 1)});
            diag = up;
        }
    }
    return d[b.size()];
}

//- A fatal error on the first entry of dict not in known (nor FoamFile),
//  naming the nearest known key: a misspelled optional key would
//  otherwise be ignored and its default taken without a word
inline void onlyEntries(const dictionary& dict, const wordList& known)
{
    for (const word& key : dict.toc())
    {
        if (key == "FoamFile" || known.found(key)) continue;
        word nearest;
        std::size_t best = 3;   // at most 2 edits away
        for (const word& k : known)
        {
            const std::size_t e = editDistance(key, k);
            if (e < best) { best = e; nearest = k; }
        }
        FatalIOErrorInFunction(dict)
            << "unknown entry '" << key << "'"
            << (nearest.empty() ? word() : word(" (did you mean '" + nearest + "'?)"))
            << ". The entries here are: " << joined(known).c_str()
            << exit(FatalIOError);
    }
}

//- A fatal error naming dict's entry key, its value and the allowed range
//  (range: "> 0", "in (0, 0.5]" ...) unless ok
template<class T>
inline void require
(
    const dictionary& dict,
    const word& key,
    const T& value,
    const bool ok,
    const char* range
)
{
    if (!ok)
    {
        FatalIOErrorInFunction(dict)
            << key << ' ' << value << " must be " << range
            << exit(FatalIOError);
    }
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
