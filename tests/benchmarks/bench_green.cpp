// Benchmarks of the Green-function kernels (core/hydro/green): ns per call of the wave term,
// the wave Green function with gradient, Rankine panel integrals (near/exact and far/multipole)
// and wave panel integrals (far centroid, near Gauss 3×3, singular lid self-panel); the
// finite-depth Green function (value + gradient per region, table set-up per (K, h), panels).
// Points are drawn from fixed pseudo-random sets so that branch prediction sees a realistic mix.
#include "hydro/green/deep_green.h"
#include "hydro/green/finite_depth_green.h"
#include "hydro/green/rankine.h"
#include "hydro/green/wave_term.h"

#include "mesh/panel_mesh.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace davit;
using Vec3 = Eigen::Vector3d;

namespace {
struct HV {
    double h, v;
};
// (h, v) as met in a panel-method assembly: ρ log-uniform in [1e-3, 60], angle uniform.
const std::vector<HV>& sampleHV()
{
    static const std::vector<HV> s = [] {
        std::mt19937_64 rng(1);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        std::vector<HV> out(4096);
        for (auto& p : out) {
            const double rho = std::pow(10.0, -3.0 + 4.78 * u(rng));
            const double al = 0.5 * M_PI * u(rng);
            p = {rho * std::sin(al), -rho * std::cos(al)};
        }
        return out;
    }();
    return s;
}
const std::vector<Vec3>& samplePoints(double spread)
{
    static std::vector<Vec3> s;
    s.resize(4096);
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (auto& p : s)
        p = Vec3(spread * u(rng), spread * u(rng), -0.5 * spread * (1.0 + u(rng)) - 0.01);
    return s;
}
std::vector<Vec3> square(double side, double z)
{
    return {Vec3(0, 0, z), Vec3(side, 0, z), Vec3(side, side, z), Vec3(0, side, z)};
}
// (h, v) of the far region ρ >= 31 as a long hull meets it at high frequency: ρ log-uniform in
// [31, 300], depth over distance a/ρ = cos α with α uniform in [60°, 90°].
const std::vector<HV>& sampleFarHV()
{
    static const std::vector<HV> s = [] {
        std::mt19937_64 rng(3);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        std::vector<HV> out(4096);
        for (auto& p : out) {
            const double rho = 31.0 * std::pow(10.0, u(rng));
            const double al = M_PI / 3 + M_PI / 6 * u(rng);
            p = {rho * std::sin(al), -rho * std::cos(al)};
        }
        return out;
    }();
    return s;
}
} // namespace

static void BM_deepWaveTermFar(benchmark::State& st)
{
    const auto& s = sampleFarHV();
    deepWaveTerm(1.0, -1.0);
    std::size_t i = 0;
    for (auto _ : st) {
        const HV& p = s[i++ & 4095];
        benchmark::DoNotOptimize(deepWaveTermBessel(p.h, p.v));
    }
}
BENCHMARK(BM_deepWaveTermFar);

static void BM_deepWaveTerm(benchmark::State& st)
{
    const auto& s = sampleHV();
    deepWaveTerm(1.0, -1.0); // tables built outside the timing
    std::size_t i = 0;
    for (auto _ : st) {
        const HV& p = s[i++ & 4095];
        benchmark::DoNotOptimize(deepWaveTerm(p.h, p.v));
    }
}
BENCHMARK(BM_deepWaveTerm);

// The same points sorted by ρ: consecutive calls mostly hit the same table patch (the cost
// without cache misses on the tables; panel-method rows are partly coherent like this).
static void BM_deepWaveTermSorted(benchmark::State& st)
{
    std::vector<HV> s = sampleHV();
    std::sort(s.begin(), s.end(), [](const HV& a, const HV& b) {
        return a.h * a.h + a.v * a.v < b.h * b.h + b.v * b.v;
    });
    deepWaveTerm(1.0, -1.0);
    std::size_t i = 0;
    for (auto _ : st) {
        const HV& p = s[i++ & 4095];
        benchmark::DoNotOptimize(deepWaveTerm(p.h, p.v));
    }
}
BENCHMARK(BM_deepWaveTermSorted);

// Inner region only (ρ < 1: log-polar patches, 63 % of the random mix), random order.
static void BM_deepWaveTermInner(benchmark::State& st)
{
    std::vector<HV> s;
    for (const HV& p : sampleHV())
        if (p.h * p.h + p.v * p.v < 1.0)
            s.push_back(p);
    deepWaveTerm(1.0, -1.0);
    std::size_t i = 0;
    const std::size_t n = s.size();
    for (auto _ : st) {
        const HV& p = s[i++ % n];
        benchmark::DoNotOptimize(deepWaveTerm(p.h, p.v));
    }
}
BENCHMARK(BM_deepWaveTermInner);

static void BM_deepWaveTermReference(benchmark::State& st)
{
    const auto& s = sampleHV();
    std::size_t i = 0;
    for (auto _ : st) {
        const HV& p = s[i++ & 4095];
        benchmark::DoNotOptimize(deepWaveTermReference(p.h, p.v));
    }
}
BENCHMARK(BM_deepWaveTermReference);

static void BM_deepWaveGreen(benchmark::State& st)
{
    const auto pts = samplePoints(10.0);
    const Vec3 xi(0.3, -0.2, -1.0);
    deepWaveTerm(1.0, -1.0);
    std::size_t i = 0;
    for (auto _ : st)
        benchmark::DoNotOptimize(deepWaveGreen(pts[i++ & 4095], xi, 0.7));
}
BENCHMARK(BM_deepWaveGreen);

static void BM_rankinePanelNear(benchmark::State& st)
{
    const auto q = square(1.0, -1.0);
    const PanelGeometry g = computePanelGeometry(q.data(), 4);
    const auto pts = samplePoints(1.5);
    std::size_t i = 0;
    for (auto _ : st)
        benchmark::DoNotOptimize(
            rankinePanelExact(pts[i++ & 4095] + Vec3(0.5, 0.5, 0), q.data(), 4, g));
}
BENCHMARK(BM_rankinePanelNear);

static void BM_rankinePanelFar(benchmark::State& st)
{
    const auto q = square(0.2, -1.0);
    const PanelGeometry g = computePanelGeometry(q.data(), 4);
    const auto pts = samplePoints(20.0);
    std::size_t i = 0;
    for (auto _ : st)
        benchmark::DoNotOptimize(rankinePanel(pts[i++ & 4095] + Vec3(30, 0, 0), q.data(), 4, g));
}
BENCHMARK(BM_rankinePanelFar);

static void BM_deepWavePanelFar(benchmark::State& st)
{
    const auto q = square(0.2, -1.0);
    const PanelGeometry g = computePanelGeometry(q.data(), 4);
    const auto pts = samplePoints(20.0);
    deepWaveTerm(1.0, -1.0);
    std::size_t i = 0;
    for (auto _ : st)
        benchmark::DoNotOptimize(
            deepWavePanel(pts[i++ & 4095] + Vec3(5, 0, 0), q.data(), 4, g, 0.5));
}
BENCHMARK(BM_deepWavePanelFar);

static void BM_deepWavePanelNearGauss3(benchmark::State& st)
{
    const auto q = square(0.5, -1.0);
    const PanelGeometry g = computePanelGeometry(q.data(), 4);
    deepWaveTerm(1.0, -1.0);
    const Vec3 x(0.25, 0.9, -1.1);
    for (auto _ : st)
        benchmark::DoNotOptimize(deepWavePanel(x, q.data(), 4, g, 1.0));
}
BENCHMARK(BM_deepWavePanelNearGauss3);

static void BM_deepWavePanelLidSelf(benchmark::State& st)
{
    const auto q = square(0.4, 0.0);
    const PanelGeometry g = computePanelGeometry(q.data(), 4);
    deepWaveTerm(1.0, -1.0);
    for (auto _ : st)
        benchmark::DoNotOptimize(deepWavePanel(g.centroid, q.data(), 4, g, 1.2));
}
BENCHMARK(BM_deepWavePanelLidSelf);

// ------------------------------------------------------------------ finite depth
// h = 20 m; the argument is 10·Kh (Kh = 0.5, 2, 5: typical of a ship in 20–100 m of water).
namespace {
constexpr double kDepth = 20.0;
// Field points at horizontal distance R in [rLo, rHi]·h (uniform), both points spread over the
// whole depth: the near (R <= h), middle (h < R <= 12h) and far (R > 12h) regions.
std::vector<Vec3> depthPoints(double rLo, double rHi, unsigned seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Vec3> out(4096);
    for (auto& p : out) {
        const double R = kDepth * (rLo + (rHi - rLo) * u(rng)), th = 2.0 * M_PI * u(rng);
        p = Vec3(0.3 + R * std::cos(th), -0.2 + R * std::sin(th), -kDepth * u(rng));
    }
    return out;
}
void finiteDepthRegion(benchmark::State& st, double rLo, double rHi)
{
    const double Kh = 0.1 * static_cast<double>(st.range(0));
    const FiniteDepthGreen g(Kh / kDepth, kDepth);
    const auto pts = depthPoints(rLo, rHi, 4);
    const Vec3 xi(0.3, -0.2, -3.0);
    std::size_t i = 0;
    for (auto _ : st)
        benchmark::DoNotOptimize(g.evaluate(pts[i++ & 4095], xi));
}
} // namespace

static void BM_finiteDepthGreenNear(benchmark::State& st)
{
    finiteDepthRegion(st, 0.0, 1.0);
}
BENCHMARK(BM_finiteDepthGreenNear)->Arg(5)->Arg(20)->Arg(50);

static void BM_finiteDepthGreenMiddle(benchmark::State& st)
{
    finiteDepthRegion(st, 1.0, 12.0);
}
BENCHMARK(BM_finiteDepthGreenMiddle)->Arg(5)->Arg(20)->Arg(50);

static void BM_finiteDepthGreenFar(benchmark::State& st)
{
    finiteDepthRegion(st, 12.0, 40.0);
}
BENCHMARK(BM_finiteDepthGreenFar)->Arg(5)->Arg(20)->Arg(50);

// The points and K of BM_deepWaveGreen (K = 0.7, |x − ξ| < 20 m, depth < 10 m) in 20 m of
// water (Kh = 14): the cost beside the deep-water function on the same work.
static void BM_finiteDepthGreenAsDeep(benchmark::State& st)
{
    const auto pts = samplePoints(10.0);
    const Vec3 xi(0.3, -0.2, -1.0);
    const FiniteDepthGreen g(0.7, kDepth);
    std::size_t i = 0;
    for (auto _ : st)
        benchmark::DoNotOptimize(g.evaluate(pts[i++ & 4095], xi));
}
BENCHMARK(BM_finiteDepthGreenAsDeep);

// Table set-up per (K, h): what each frequency of a finite-depth solve pays once.
static void BM_finiteDepthSetup(benchmark::State& st)
{
    const double Kh = 0.1 * static_cast<double>(st.range(0));
    deepWaveTerm(1.0, -1.0); // the deep-water tables (built once per process) outside
    for (auto _ : st)
        benchmark::DoNotOptimize(FiniteDepthGreen(Kh / kDepth, kDepth));
}
BENCHMARK(BM_finiteDepthSetup)->Arg(5)->Arg(20)->Arg(50)->Arg(200)->Unit(benchmark::kMillisecond);

static void BM_finiteDepthPanelNearGauss3(benchmark::State& st)
{
    const auto q = square(0.5, -1.0);
    const PanelGeometry g = computePanelGeometry(q.data(), 4);
    const FiniteDepthGreen fd(1.0, kDepth);
    const Vec3 x(0.25, 0.9, -1.1);
    for (auto _ : st)
        benchmark::DoNotOptimize(fd.panel(x, q.data(), 4, g));
}
BENCHMARK(BM_finiteDepthPanelNearGauss3);

static void BM_finiteDepthPanelLidSelf(benchmark::State& st)
{
    const auto q = square(0.4, 0.0);
    const PanelGeometry g = computePanelGeometry(q.data(), 4);
    const FiniteDepthGreen fd(1.2, kDepth);
    for (auto _ : st)
        benchmark::DoNotOptimize(fd.panel(g.centroid, q.data(), 4, g));
}
BENCHMARK(BM_finiteDepthPanelLidSelf);

BENCHMARK_MAIN();
