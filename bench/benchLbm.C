// rbcBenchLbm: speed of the fused D3Q19 stream-collide step against the
// memory bandwidth measured in the same run (a STREAM triad).
//
//   rbcBenchLbm [sizes...]      (default 64 128 256; cubes, periodic)
//   env: RBC_BENCH_REPS (default 5), RBC_BENCH_THREADS ("1 2")
//
// First the validation error of each variant (Poiseuille, below). For
// each thread count: the triad bandwidth (median of the repetitions,
// 24 bytes per element as STREAM counts it; with plain stores, with
// streaming stores as the A-B kernel writes: the roofline; and the
// in-place scale a = s a, 16 bytes per element, as the AA kernel reads
// and writes back its lines, a second and stricter bound),
// then for each size and
// collision model the median MLUPS of the kernel alone and of the whole
// solver step (halo exchange included), in double and single storage,
// with two copies (A-B) and with one (AA pattern, TRT),
// and the fraction of the roofline bandwidth/bytesPerUpdate (304 bytes in
// double, 152 in single), the bandwidth measured again right before and
// right after each kernel; AA also in single storage with single
// arithmetic (Arithmetic::Single); then single against double storage
// (AA, TRT), the three timed in turn. Lines are "key value" pairs for
// bench/run.
#include "Lattice.H"
#include "LbmSolver.H"

#include <omp.h>
#if defined(__AVX512F__) || defined(__AVX__)
#include <immintrin.h>
#endif
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

using namespace rbc::lbm;
#include "benchCommon.H"

using namespace rbcBench;

namespace
{

// The bandwidth arrays are allocated as the lattice's are (2 MiB aligned,
// transparent huge pages), so that both see the same TLB behaviour
double* hugeAlloc(std::size_t n) { return AlignedAllocator<double>().allocate(n); }
void hugeFree(double* p, std::size_t n) { AlignedAllocator<double>().deallocate(p, n); }

// STREAM triad a = b + s c over 3 x 2^25 doubles (768 MB), first touch in
// parallel as the lattice is. Counted as STREAM does, 24 bytes per element.
// Plain stores move 32 (the written line is read first: write-allocate);
// with streaming (non-temporal) stores, as the lattice kernel writes, the
// 24 bytes are all the traffic: that variant is the roofline.
// The in-place update a = s a over 2^26 doubles, the AA pattern's access
// (every line read, then written back; no write-allocate, no separate
// write stream), counted 16 bytes per element
double inPlaceScale(int reps)
{
    const std::size_t n = std::size_t(1) << 26;
    double* a = hugeAlloc(n);
    #pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) a[i] = 1;
    std::vector<double> bw;
    for (int r = 0; r < reps + 1; ++r)
    {
        const double s = (r % 2) ? 2.0 : 0.5;
        const auto t0 = Clock::now();
        #pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) a[i] *= s;
        const double t = seconds(t0, Clock::now());
        if (r > 0) bw.push_back(2.0*8.0*n/t/1e9);
    }
    volatile double sink = a[n/2];
    (void)sink;
    hugeFree(a, n);
    return median(bw);
}

double triad(int reps, bool streaming)
{
    const std::size_t n = std::size_t(1) << 25;
    double* a = hugeAlloc(n);
    double* b = hugeAlloc(n);
    double* c = hugeAlloc(n);
    #pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) { a[i] = 0; b[i] = 1; c[i] = 2; }
    std::vector<double> bw;
    for (int r = 0; r < reps + 1; ++r)
    {
        const auto t0 = Clock::now();
        if (streaming)
        {
#if defined(__AVX512F__)
            #pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < n; i += 8)
            {
                const __m512d v = _mm512_fmadd_pd
                (
                    _mm512_set1_pd(3.0), _mm512_load_pd(c + i), _mm512_load_pd(b + i)
                );
                _mm512_stream_pd(a + i, v);
            }
            _mm_sfence();
#elif defined(__AVX__)
            #pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < n; i += 4)
            {
                const __m256d v = _mm256_add_pd
                (
                    _mm256_load_pd(b + i), _mm256_mul_pd(_mm256_set1_pd(3.0), _mm256_load_pd(c + i))
                );
                _mm256_stream_pd(a + i, v);
            }
            _mm_sfence();
#else
            #pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + 3.0*c[i];
#endif
        }
        else
        {
            #pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + 3.0*c[i];
        }
        const double t = seconds(t0, Clock::now());
        if (r > 0) bw.push_back(3.0*8.0*n/t/1e9);
    }
    volatile double sink = a[n/2];
    (void)sink;
    hugeFree(a, n); hugeFree(b, n); hugeFree(c, n);
    return median(bw);
}

struct Result { double kernel, solver; };

// A periodic cube of n^3 fluid nodes in slow flow, set up and stepped
// twice, with the steps of a repetition (about 0.4 s each)
struct Cube
{
    Lattice lat;
    LbmSolver s;
    int steps = 2;
    double nodes;
    const std::array<double, 3> g{1e-6, 0, 0};

    Cube
    (
        int n, const std::string& model, Storage storage, Scheme scheme,
        Arithmetic arithmetic = Arithmetic::Double
    )
    :
        lat({n, n, n}, {true, true, true}, storage, scheme),
        s(lat, CollisionModel::New(model, {{"tau", 0.8}})),
        nodes(double(n)*n*n)
    {
        lat.setArithmetic(arithmetic);
        lat.setAllFluid();
        lat.finaliseGeometry();
        lat.initialise(1.0, {0.01, 0.0, 0.0});
        s.buildLinks();
        auto t0 = Clock::now();
        s.step();
        const double one = seconds(t0, Clock::now());
        steps = std::max(2, int(0.4/std::max(one, 1e-6)))/2*2;
    }

    //- MLUPS of one repetition of the kernel alone
    double kernel()
    {
        Block& B = lat.blocks()[0];
        const auto t0 = Clock::now();
        for (int t = 0; t < steps; ++t) s.collision().streamCollide(B, g);
        return nodes*steps/seconds(t0, Clock::now())/1e6;
    }

    //- MLUPS of one repetition of the whole solver step
    double solver()
    {
        const auto t0 = Clock::now();
        for (int t = 0; t < steps; ++t) s.step();
        return nodes*steps/seconds(t0, Clock::now())/1e6;
    }

    //- keep the result alive: a finite state after all the steps
    void check()
    {
        if (!s.checkHealth().ok) std::printf("# warning: state not healthy\n");
    }
};

Result lbm
(
    int n, const std::string& model, int reps, Storage storage, Scheme scheme,
    Arithmetic arithmetic
)
{
    Cube c(n, model, storage, scheme, arithmetic);
    std::vector<double> k, w;
    for (int r = 0; r < reps; ++r)
    {
        k.push_back(c.kernel());
        w.push_back(c.solver());
    }
    c.check();
    return {median(k), median(w)};
}


// Single against double storage (AA, TRT), the single one with double
// and with single arithmetic: the three kernels timed in turn, in an
// order rotated at each round, so that all see the same phase of the
// shared machine (its slow phases last minutes and move any kernel's
// median by a third): the ratios to double of each round, their median
// and range
void storageRatio(int n, int rounds, int nt)
{
    Cube d(n, "TRT", Storage::Double, Scheme::AA);
    Cube f(n, "TRT", Storage::Single, Scheme::AA);
    Cube a(n, "TRT", Storage::Single, Scheme::AA, Arithmetic::Single);
    Cube* cubes[3] = {&d, &f, &a};
    // and the cycles each kernel takes per vector of 8 nodes on each core:
    // the clock (dependent adds, about 6 ms) right before and right after
    // each kernel's timing (about 0.4 s), the mean of the two
    std::vector<double> m[3], cy[3], rf, ra;
    for (int r = 0; r < rounds; ++r)
    {
        double v[3];
        for (int k = 0; k < 3; ++k)
        {
            const int c = (k + r) % 3;
            const double g0 = clockReference(20000000);
            v[c] = cubes[c]->kernel();
            const double g1 = clockReference(20000000);
            cy[c].push_back(8*1e3*0.5*(g0 + g1)*nt/v[c]);
        }
        for (int c = 0; c < 3; ++c) m[c].push_back(v[c]);
        rf.push_back(v[1]/v[0]);
        ra.push_back(v[2]/v[0]);
    }
    for (Cube* c : cubes) c->check();
    auto range = [](const std::vector<double>& x)
    {
        return std::make_pair
        (
            *std::min_element(x.begin(), x.end()), *std::max_element(x.begin(), x.end())
        );
    };
    std::printf
    (
        "ratio threads %d n %d doubleMLUPS %.1f singleMLUPS %.1f"
        " singleOverDouble %.3f min %.3f max %.3f"
        " singleArithMLUPS %.1f singleArithOverDouble %.3f minArith %.3f maxArith %.3f"
        " pairs %d doubleCycles8 %.0f singleCycles8 %.0f singleArithCycles8 %.0f\n",
        nt, n, median(m[0]), median(m[1]), median(rf), range(rf).first, range(rf).second,
        median(m[2]), median(ra), range(ra).first, range(ra).second, rounds,
        median(cy[0]), median(cy[1]), median(cy[2])
    );
    std::fflush(stdout);
}


// The validation error of a storage: body-force plane Poiseuille flow
// between halfway bounce-back walls, H = 32, TRT with the magic 3/16
// (exact in double), u_max 0.01, 40000 steps (40 diffusion times
// H^2/(pi^2 nu)): relative L2 error against the parabola
double poiseuilleL2(Storage storage, Scheme scheme, Arithmetic arithmetic)
{
    const int H = 32;
    Lattice lat({1, H, 1}, {true, false, true}, storage, scheme);
    lat.setArithmetic(arithmetic);
    const double tau = 0.8, nu = (tau - 0.5)/3.0;
    LbmSolver s(lat, CollisionModel::New("TRT", {{"tau", tau}, {"magic", 3.0/16.0}}));
    const int wall = s.addBoundary(BoundaryCondition::New("bounceBack", "walls"));
    for (int k = -1; k <= 1; ++k)
    for (int j = -1; j <= H; ++j)
    for (int i = -1; i <= 1; ++i)
    {
        const bool fluid = j >= 0 && j < H;
        lat.setFlag(i, j, k, fluid ? FLUID : SOLID);
        if (!fluid) lat.setBoundaryId(i, j, k, wall);
    }
    lat.finaliseGeometry();
    lat.initialise(1.0, {0, 0, 0});
    s.buildLinks();
    const double g = 8.0*nu*0.01/(H*H);
    s.setBodyForce({g, 0, 0});
    for (int t = 0; t < 40000; ++t) s.step();
    double e = 0, n = 0;
    for (int j = 0; j < H; ++j)
    {
        double rho;
        std::array<double, 3> u;
        s.moments(0, j, 0, rho, u);
        const double y = j + 0.5, ua = g*y*(H - y)/(2.0*nu);
        e += (u[0] - ua)*(u[0] - ua);
        n += ua*ua;
    }
    return std::sqrt(e/n);
}

}

int main(int argc, char* argv[])
{
    std::vector<int> sizes;
    for (int i = 1; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
    if (sizes.empty()) sizes = {64, 128, 256};
    const int reps = repetitions();
    const std::vector<int> threads = threadCounts();
    // the variants: storage double, single, single with single arithmetic
    // (AA only)
    const Storage storages[3] = {Storage::Double, Storage::Single, Storage::Single};
    const Arithmetic arithmetics[3] = {Arithmetic::Double, Arithmetic::Double, Arithmetic::Single};
    const char* storageName[3] = {"double", "single", "single"};
    const char* arithmeticName[3] = {"double", "double", "single"};
    // read + write per update
    const double bytesOf[3] =
        {2.0*19*sizeof(double), 2.0*19*sizeof(float), 2.0*19*sizeof(float)};

    std::printf("# rbcBenchLbm: reps %d, bytes per update %.0f (double), %.0f (single)\n",
                reps, bytesOf[0], bytesOf[1]);
    // what the variants cost in accuracy, next to their speed
    const Scheme schemes[2] = {Scheme::AB, Scheme::AA};
    const char* schemeName[2] = {"AB", "AA"};
    for (int c = 0; c < 2; ++c)
    for (int p = 0; p < 3; ++p)
    {
        if (c == 0 && p == 2) continue;
        std::printf("validation scheme %s precision %s arithmetic %s poiseuilleL2 %.3e\n",
                    schemeName[c], storageName[p], arithmeticName[p],
                    poiseuilleL2(storages[p], schemes[c], arithmetics[p]));
    }
    std::fflush(stdout);
    for (const int nt : threads)
    {
        omp_set_num_threads(nt);
        const double plain = triad(reps, false);
        const double streamed = triad(reps, true);
        const double inPlace = inPlaceScale(reps);
        std::printf
        (
            "triad threads %d GBs %.2f streamingGBs %.2f inPlaceGBs %.2f"
            " rooflineMLUPS %.1f inPlaceRooflineMLUPS %.1f\n",
            nt, plain, streamed, inPlace, streamed*1e3/bytesOf[0],
            inPlace*1e3/bytesOf[0]
        );
        std::fflush(stdout);
        // A-B in both storages with both models; AA (TRT) in both, and
        // in single with single arithmetic
        for (int c = 0; c < 2; ++c)
        for (int p = 0; p < 3; ++p)
        for (const int n : sizes)
        for (const char* model : {"BGK", "TRT"})
        {
            if (c == 1 && std::string(model) == "BGK") continue;
            if (c == 0 && p == 2) continue;
            // the bandwidths right before and right after each kernel,
            // averaged: the machine is shared, and its slow phases last
            // minutes (a bandwidth from the start of the run, averaged in
            // before, put a kernel of a slow phase at 73% of a roofline
            // it reached at 100% of its own moment's)
            const int r2 = std::max(1, reps/2);
            const double before = triad(r2, true);
            const double beforeIn = inPlaceScale(r2);
            const Result r = lbm(n, model, reps, storages[p], schemes[c], arithmetics[p]);
            const double roof =
                0.5*(before + triad(r2, true))*1e3/bytesOf[p];
            const double roofIn =
                0.5*(beforeIn + inPlaceScale(r2))*1e3/bytesOf[p];
            std::printf
            (
                "lbm threads %d n %d model %s scheme %s precision %s arithmetic %s"
                " kernelMLUPS %.1f solverMLUPS %.1f rooflineMLUPS %.1f"
                " kernelFraction %.3f solverFraction %.3f"
                " inPlaceRooflineMLUPS %.1f kernelFractionInPlace %.3f\n",
                nt, n, model, schemeName[c], storageName[p], arithmeticName[p], r.kernel,
                r.solver, roof, r.kernel/roof, r.solver/roof, roofIn,
                r.kernel/roofIn
            );
            std::fflush(stdout);
        }
        for (const int n : sizes) storageRatio(n, 2*reps, nt);
    }
    return 0;
}
