// Helpers shared by the benchmarks: wall-clock seconds, the median of the
// repetitions, and the settings from the environment
#ifndef rbcBench_benchCommon_H
#define rbcBench_benchCommon_H

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace rbcBench
{

using Clock = std::chrono::steady_clock;

inline double seconds(Clock::time_point a, Clock::time_point b)
{
    return std::chrono::duration<double>(b - a).count();
}

inline double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n/2] : 0.5*(v[n/2 - 1] + v[n/2]);
}

//- RBC_BENCH_REPS (default 5)
inline int repetitions()
{
    const char* r = std::getenv("RBC_BENCH_REPS");
    return r ? std::max(1, std::atoi(r)) : 5;
}

//- RBC_BENCH_THREADS, e.g. "1 2" (the default)
inline std::vector<int> threadCounts()
{
    std::vector<int> t{1, 2};
    if (const char* e = std::getenv("RBC_BENCH_THREADS"))
    {
        t.clear();
        std::istringstream is(e);
        for (int x; is >> x; ) t.push_back(x);
    }
    return t;
}

//- The rate of a chain of dependent integer additions, in billions a
//  second: the core's clock as the benchmark saw it (one addition a cycle
//  on x86-64), printed beside timings that have no bandwidth of their own
//  to compare with, so that a slow moment of a shared machine shows
inline double clockReference(const long n = 200000000)
{
    unsigned long x = 0;
    const auto a = Clock::now();
    for (long i = 0; i < n; ++i)
    {
#if defined(__x86_64__)
        __asm__ volatile("add $1, %0" : "+r"(x));
#else
        x = x*3 + 1;
        __asm__ volatile("" : "+r"(x));
#endif
    }
    const double t = seconds(a, Clock::now());
    return x == 0 ? 0.0 : 1e-9*double(n)/t;
}

} // End namespace rbcBench

#endif
