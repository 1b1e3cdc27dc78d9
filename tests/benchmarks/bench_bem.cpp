// Panel-method cost per frequency (core/hydro/bem): floating hemisphere meshes of about 500,
// 1000, 2000 and 4000 wet panels (no lid, so panels = unknowns), with and without the mirror
// symmetry reduction (y = 0 and x = 0: 4 sub-problems), optimised or reference assembly. Counters,
// seconds per frequency: wave (wave-term assembly + system + right-hand sides), lu, solve
// (back-substitution, forces), rankine (once per run, not per frequency), lu_gflops (factorisation
// rate), and the raw LAPACK zgetrf rate of this machine for comparison (BM_zgetrf), plus Eigen's
// PartialPivLU. freq_cpu_s / freq_wall_s: user+system CPU time of the whole process (all threads,
// getrusage) and wall time of the second frequency alone (between the first and second onFrequency
// callbacks), robust to other load on the machine; wave_cpu_s: CPU time of the second
// frequency's wave assembly alone. Fourth argument 1: DAVIT_LU=double (double-precision LU
// instead of the default mixed precision); lu_corr_max / lu_corr_mean / lu_fallbacks: refinement
// corrections per solve and fallbacks to double (bem::denseLuStatistics).
// BM_zgetrf (double LU), BM_mixedLu (single LU + refinement, 8 right-hand sides), with CPU time.
// BM_solveFrequencyDepth: the same solve with the ω -> 0, ∞ limits (limits_s) in deep water and
// at a finite depth (issue 23), for the ratio of the two.
#include "base/feedback.h"
#include "hydro/bem/dense_lu.h"
#include "hydro/bem/kernels.h"
#include "hydro/bem/solver.h"
#include "mesh/panel_mesh.h"

#include <benchmark/benchmark.h>
#include <Eigen/LU>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <string_view>
#include <vector>

using namespace davit;

namespace {

double processCpuSeconds()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double wallSeconds()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

/// Hemisphere radius 5 m, nAz x nPolar panels (triangles at the pole).
PanelMesh hemisphereMesh(int nAz, int nPolar)
{
    std::vector<Eigen::Vector3d> v;
    std::vector<Panel> p;
    const double a = 5.0, pi = std::numbers::pi;
    for (int i = 0; i < nPolar; ++i)
        for (int k = 0; k < nAz; ++k) {
            const double t = 0.5 * pi * i / nPolar, ph = 2 * pi * k / nAz;
            v.emplace_back(a * std::cos(t) * std::cos(ph), a * std::cos(t) * std::sin(ph),
                           -a * std::sin(t));
        }
    const int pole = static_cast<int>(v.size());
    v.emplace_back(0, 0, -a);
    auto id = [&](int i, int k) { return i == nPolar ? pole : i * nAz + (k % nAz); };
    for (int i = 0; i < nPolar; ++i)
        for (int k = 0; k < nAz; ++k) {
            Panel q;
            // Counter-clockwise seen from the fluid (outside): waterline ring first, then down.
            if (i + 1 == nPolar)
                q.vertices = {id(i, k), id(i + 1, k), id(i, k + 1), -1};
            else
                q.vertices = {id(i, k), id(i + 1, k), id(i + 1, k + 1), id(i, k + 1)};
            p.push_back(q);
        }
    PanelMesh m(std::move(v), std::move(p));
    // Make sure the normals point out of the body (into the fluid).
    if (m.geometry(0).normal.dot(m.geometry(0).centroid) < 0) {
        std::vector<Panel> f = m.panels();
        for (auto& q : f)
            std::swap(q.vertices[1], q.vertices[q.nVertices() - 1]);
        m = PanelMesh(m.vertices(), f);
    }
    return m;
}

/// Records process CPU time when the second frequency starts and when its wave assembly ends
/// (solveHydro reports progress p0 + 0.8 (p1 − p0) after the last assembly block; with two
/// frequencies and the Rankine share 0.1 that is 0.91).
class CpuMarks final : public Feedback {
public:
    double start = 0.0, waveEnd = 0.0;
    void stage(std::string_view text) override
    {
        if (text.find("(2 of") != std::string_view::npos)
            start = processCpuSeconds();
    }
    void progress(double fraction) override
    {
        if (std::abs(fraction - 0.91) < 1e-9)
            waveEnd = processCpuSeconds();
    }
};

/// One run of two frequencies (header); depth +∞ = deep water; limits: also the ω -> 0, ∞
/// problems (their time in limits_s).
void solveBenchmark(benchmark::State& state, int nPanels, bool symmetry, bool reference,
                    bool forceDouble, double depth, bool limits)
{
    bem::setReferenceAssembly(reference);
    if (forceDouble)
        setenv("DAVIT_LU", "double", 1);
    else
        unsetenv("DAVIT_LU");
    bem::resetDenseLuStatistics();
    const int nPolar = static_cast<int>(std::lround(std::sqrt(nPanels / 2.2)));
    int nAz = static_cast<int>(std::lround(double(nPanels) / nPolar / 4.0)) * 4;
    HydroBody body;
    body.name = "hemisphere";
    body.mesh = hemisphereMesh(nAz, nPolar);
    HydroOptions opt;
    opt.omegas = {0.9, 1.4};
    opt.headings = {0.0, std::numbers::pi / 2};
    opt.useLids = false;
    opt.useSymmetry = symmetry;
    opt.computeLimits = limits;
    opt.depth = depth;
    std::vector<double> cpuMarks, wallMarks;
    opt.onFrequency = [&](const HydroFrequencyResult&) {
        cpuMarks.push_back(processCpuSeconds());
        wallMarks.push_back(wallSeconds());
    };
    HydroDatabase db;
    for (auto _ : state) {
        cpuMarks.clear();
        wallMarks.clear();
        CpuMarks fb;
        db = solveHydro({body}, opt, fb);
        state.counters["wave_cpu_s"] = fb.waveEnd - fb.start;
    }
    bem::setReferenceAssembly(false);
    unsetenv("DAVIT_LU");
    const bem::DenseLuStatistics ls = bem::denseLuStatistics();
    state.counters["lu_mixed"] = double(ls.mixedFactorisations);
    state.counters["lu_fallbacks"] = double(ls.fallbacks);
    state.counters["lu_corr_max"] = ls.maxCorrections;
    state.counters["lu_corr_mean"] =
        ls.solves > 0 ? double(ls.corrections) / double(ls.solves) : 0.0;
    const auto& t = db.timings;
    const double nF = t.nFrequencies;
    const int G =
        db.symmetry == "none" ? 1 : (db.symmetry.find("and") != std::string::npos ? 4 : 2);
    const double m = double(db.nUnknowns) / G;
    state.counters["unknowns"] = db.nUnknowns;
    state.counters["subproblems"] = G;
    state.counters["rankine_s"] = t.rankine;
    state.counters["limits_s"] = t.limits;
    state.counters["wave_s"] = t.waveAssembly / nF;
    state.counters["lu_s"] = t.factorisation / nF;
    state.counters["solve_s"] = t.solves / nF;
    state.counters["per_freq_s"] = (t.waveAssembly + t.factorisation + t.solves) / nF;
    if (cpuMarks.size() >= 2) {
        state.counters["freq_cpu_s"] = cpuMarks[1] - cpuMarks[0];
        state.counters["freq_wall_s"] = wallMarks[1] - wallMarks[0];
    }
    state.counters["lu_gflops"] = G * (8.0 / 3.0) * m * m * m / (t.factorisation / nF) * 1e-9;
}

void BM_solveFrequency(benchmark::State& state)
{
    // Third argument 1: the straightforward reference assembly (before the far-pair sharing).
    solveBenchmark(state, static_cast<int>(state.range(0)), state.range(1) != 0,
                   state.range(2) != 0, state.range(3) != 0,
                   std::numeric_limits<double>::infinity(), false);
}

/// The same hemispheres (radius 5 m, draft 5 m, no symmetry, mixed LU) with the ω -> 0, ∞
/// limits, in deep water (second argument 0) or over a floor at that depth in metres (20 m:
/// Kh = 1.65 and 4.0 at ω = 0.9, 1.4 rad/s).
void BM_solveFrequencyDepth(benchmark::State& state)
{
    const double h =
        state.range(1) > 0 ? double(state.range(1)) : std::numeric_limits<double>::infinity();
    solveBenchmark(state, static_cast<int>(state.range(0)), false, false, false, h, true);
}

void BM_zgetrf(benchmark::State& state)
{
    const int n = static_cast<int>(state.range(0));
    const Eigen::MatrixXcd a =
        Eigen::MatrixXcd::Random(n, n) + n * Eigen::MatrixXcd::Identity(n, n);
    double secs = 0, cpu = 0;
    for (auto _ : state) {
        Eigen::MatrixXcd c = a;
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = processCpuSeconds();
        bem::DenseLu<std::complex<double>> lu;
        lu.setPrecision(bem::LuPrecision::Double);
        lu.factorise(std::move(c));
        secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        cpu = processCpuSeconds() - c0;
        benchmark::DoNotOptimize(lu.reciprocalCondition());
    }
    state.counters["gflops"] = (8.0 / 3.0) * double(n) * n * n / secs * 1e-9;
    state.counters["wall_s"] = secs;
    state.counters["cpu_s"] = cpu;
}

/// Single-precision factorisation + refined solve of 8 right-hand sides (what the panel method
/// does per symmetry class: 6 radiation + 2 headings). The matrix is R + c·I with R uniform
/// random (entries in the unit square, spectrum in a disc of radius √(2n/3)) and
/// c = (second argument / 100)·√(2n/3): a reciprocal condition of ~1e-3 at 120, close to the
/// influence matrices' (Random + n·I is far better conditioned than they are).
void BM_mixedLu(benchmark::State& state)
{
    const int n = static_cast<int>(state.range(0));
    const double c = 0.01 * double(state.range(1)) * std::sqrt(2.0 * n / 3.0);
    const Eigen::MatrixXcd a =
        Eigen::MatrixXcd::Random(n, n) + c * Eigen::MatrixXcd::Identity(n, n);
    const Eigen::MatrixXcd x0 = Eigen::MatrixXcd::Random(n, 8);
    const Eigen::MatrixXcd b = a * x0;
    double fwall = 0, fcpu = 0, swall = 0, scpu = 0, err = 0;
    int corr = 0;
    double rcond = 0;
    bool mixed = false;
    for (auto _ : state) {
        Eigen::MatrixXcd c = a;
        auto t0 = std::chrono::steady_clock::now();
        double c0 = processCpuSeconds();
        bem::DenseLu<std::complex<double>> lu;
        lu.factorise(std::move(c));
        fwall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        fcpu = processCpuSeconds() - c0;
        Eigen::MatrixXcd x = b;
        t0 = std::chrono::steady_clock::now();
        c0 = processCpuSeconds();
        lu.solve(x);
        swall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        scpu = processCpuSeconds() - c0;
        corr = lu.lastCorrections();
        rcond = lu.reciprocalCondition();
        mixed = lu.isMixed();
        err = (x - x0).cwiseAbs().maxCoeff() / x0.cwiseAbs().maxCoeff();
    }
    state.counters["factor_wall_s"] = fwall;
    state.counters["factor_cpu_s"] = fcpu;
    state.counters["solve_wall_s"] = swall;
    state.counters["solve_cpu_s"] = scpu;
    state.counters["corrections"] = corr;
    state.counters["mixed"] = mixed ? 1 : 0;
    state.counters["rel_error"] = err;
    state.counters["rcond"] = rcond;
    state.counters["gflops_equiv"] = (8.0 / 3.0) * double(n) * n * n / (fwall + swall) * 1e-9;
}

void BM_eigenPartialPivLu(benchmark::State& state)
{
    const int n = static_cast<int>(state.range(0));
    const Eigen::MatrixXcd a =
        Eigen::MatrixXcd::Random(n, n) + n * Eigen::MatrixXcd::Identity(n, n);
    double secs = 0;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        Eigen::PartialPivLU<Eigen::MatrixXcd> lu(a);
        secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        benchmark::DoNotOptimize(lu.matrixLU().data());
    }
    state.counters["gflops"] = (8.0 / 3.0) * double(n) * n * n / secs * 1e-9;
}

} // namespace

BENCHMARK(BM_solveFrequency)
    ->ArgsProduct({{500, 1000, 2000, 4000}, {0, 1}, {0}, {0, 1}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK(BM_solveFrequencyDepth)
    ->ArgsProduct({{1000, 2000, 4000}, {0, 20}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK(BM_zgetrf)->Arg(1000)->Arg(2000)->Arg(4000)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_mixedLu)
    ->ArgsProduct({{1000, 2000, 4000}, {120}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK(BM_eigenPartialPivLu)->Arg(1000)->Arg(2000)->Iterations(1)->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
