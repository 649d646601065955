/*---------------------------------------------------------------------------*\
    rbcLbmFoam

Namespace
    rbcThreads

Description
    How the OpenMP threads of rbcLbmFoam and its utilities wait for each
    other: passively (sleeping) unless the user chose otherwise.

    libgomp's default spins for some 300 000 rounds at every barrier before
    it sleeps. On cores shared with anything else (another run, a build, a
    desktop) a spinning thread holds its core while the thread it waits for
    is not scheduled, and every barrier then costs a time slice of the
    operating system: a 21 600-node case on 2 threads ran at 1.1 MLUPS
    beside one busy process, against 14 passively and 20 alone. Passive
    waiting costs nothing measurable on idle cores (the solver's steps are
    longer than a wake-up).

    libgomp reads the policy from the environment when it is loaded, before
    main(), so passiveUnlessSet() sets OMP_WAIT_POLICY=passive and executes
    the program again (/proc/self/exe, the same arguments) when neither
    OMP_WAIT_POLICY nor GOMP_SPINCOUNT is set and more than one thread may
    run. OMP_WAIT_POLICY=active keeps libgomp's spinning (dedicated cores,
    benchmarks: bench/run sets it).

\*---------------------------------------------------------------------------*/

#ifndef rbcThreadsWaitPolicy_H
#define rbcThreadsWaitPolicy_H

#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>

namespace rbcThreads
{

//- Set OMP_WAIT_POLICY=passive and execute the program again, unless the
//  user set a policy (OMP_WAIT_POLICY, GOMP_SPINCOUNT) or one thread runs
//  (OMP_NUM_THREADS=1). Returns (without executing again) if the program
//  cannot be executed again; the run then keeps libgomp's default.
inline void passiveUnlessSet(char* argv[])
{
    if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT"))
    {
        return;
    }
    const char* n = std::getenv("OMP_NUM_THREADS");
    if (n && std::strcmp(n, "1") == 0)
    {
        return;
    }
    if (::setenv("OMP_WAIT_POLICY", "passive", 1) != 0)
    {
        return;
    }
    ::execv("/proc/self/exe", argv);
    // not executed again (no /proc): libgomp's default stays; the variable
    // is taken back so that the log does not claim it
    ::unsetenv("OMP_WAIT_POLICY");
}

//- The policy in force, for the log
inline std::string waitPolicyDescription()
{
    const char* p = std::getenv("OMP_WAIT_POLICY");
    const char* s = std::getenv("GOMP_SPINCOUNT");
    if (s)
    {
        return std::string("threads spin ") + s
            + " rounds before they sleep (GOMP_SPINCOUNT)";
    }
    if (p && std::strcmp(p, "passive") == 0)
    {
        return "threads sleep while they wait (OMP_WAIT_POLICY=passive,"
            " the default here; active spins, for dedicated cores)";
    }
    if (p)
    {
        return std::string("threads wait ") + p + " (OMP_WAIT_POLICY)";
    }
    return "threads spin before they sleep (libgomp's default)";
}

} // namespace rbcThreads

#endif
