/*---------------------------------------------------------------------------*\
    rbcLbmFoam

Namespace
    rbcThreads

Description
    How the OpenMP threads of rbcLbmFoam and its utilities wait for each
    other: a short spin, then sleep, unless the user chose otherwise.

    libgomp's default spins for some 300 000 rounds at every barrier before
    it sleeps. On cores shared with anything else (another run, a build, a
    desktop) a spinning thread holds its core while the thread it waits for
    is not scheduled, and every barrier then costs a time slice of the
    operating system. Sleeping at once (OMP_WAIT_POLICY=passive) costs a
    wake-up at every barrier instead, which small lattices feel. Measured
    on the 2-core VM of BENCHMARKS.md, walled ducts on 2 threads (MLUPS):

      duct  cores   libgomp default  passive  300 rounds (default here)
      32^3  idle    130-137          92-94    129
      32^3  shared   39-44           87-89     73-78
      48^3  idle    170-171         146-147   160-161
      48^3  shared   56-59           95-96     92-93

    ("shared": one busy process beside the run; with more load the default
    fell to 1.1 MLUPS on a 21 600-node case where passive kept 14.)

    libgomp reads the policy from the environment when it is loaded, before
    main(), so setDefaultWaitPolicy() sets GOMP_SPINCOUNT=300 and executes
    the program again (/proc/self/exe, the same arguments) when neither
    OMP_WAIT_POLICY nor GOMP_SPINCOUNT is set and more than one thread may
    run. OMP_WAIT_POLICY=active keeps libgomp's long spin (dedicated cores,
    benchmarks: bench/run sets it), passive sleeps at once.

\*---------------------------------------------------------------------------*/

#ifndef rbcThreadsWaitPolicy_H
#define rbcThreadsWaitPolicy_H

#include <cstdlib>
#include <cstring>
#include <string>
#include <strings.h>
#include <unistd.h>

namespace rbcThreads
{

//- Set GOMP_SPINCOUNT=300 and execute the program again, unless the user
//  set a policy (OMP_WAIT_POLICY, GOMP_SPINCOUNT) or one thread runs
//  (OMP_NUM_THREADS=1). Returns (without executing again) if the program
//  cannot be executed again; the run then keeps libgomp's default.
inline void setDefaultWaitPolicy(char* argv[])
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
    if (::setenv("GOMP_SPINCOUNT", "300", 1) != 0)
    {
        return;
    }
    ::execv("/proc/self/exe", argv);
    // not executed again (no /proc): libgomp's default stays; the variable
    // is taken back so that the log does not claim it
    ::unsetenv("GOMP_SPINCOUNT");
}

//- The policy in force, for the log, with threads the number of threads
inline std::string waitPolicyDescription(const int threads)
{
    // (one thread had been told it spins long, libgomp's default, where
    // -help says 300 rounds: nothing waits then)
    if (threads <= 1)
    {
        return "one thread, so no thread waits for another";
    }
    const char* p = std::getenv("OMP_WAIT_POLICY");
    const char* s = std::getenv("GOMP_SPINCOUNT");
    if (s)
    {
        return std::string("waiting threads spin ") + s + " rounds, then"
            " sleep (GOMP_SPINCOUNT; 300 unless set; OMP_WAIT_POLICY=active"
            " spins long, for dedicated cores)";
    }
    if (p)
    {
        return std::string("waiting threads ")
            + (::strcasecmp(p, "passive") == 0 ? "sleep" : "spin")
            + " (OMP_WAIT_POLICY=" + p + ")";
    }
    return "waiting threads spin long, then sleep (libgomp's default)";
}

} // namespace rbcThreads

#endif
