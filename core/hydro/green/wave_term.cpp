#include "hydro/green/wave_term.h"

#include "base/error.h"
#include "hydro/green/bessel.h"
#include "hydro/green/quadrature.h"

#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

// GCC on x86-64: an AVX2 + FMA clone of the hot path besides the baseline one (ifunc, resolved
// at load time). Elsewhere (other compilers, other architectures) the plain function.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(DAVIT_NO_CPU_CLONES)
#define DAVIT_CLONE_X86_64_V3 [[gnu::target_clones("arch=x86-64-v3", "default")]]
#else
#define DAVIT_CLONE_X86_64_V3
#endif

namespace davit {

namespace {
constexpr double kPiD = std::numbers::pi;
constexpr double kEuler = std::numbers::egamma;
constexpr double kLn2 = std::numbers::ln2;

void checkArguments(double h, double v)
{
    DAVIT_REQUIRE(std::isfinite(h) && h >= 0.0, "wave term: horizontal argument h = KR invalid",
                  std::to_string(h), "finite, >= 0", "check the field and source points");
    DAVIT_REQUIRE(std::isfinite(v) && v <= 0.0, "wave term: vertical argument v = K(z+ζ) invalid",
                  std::to_string(v), "finite, <= 0",
                  "field and source points must lie at or below the free surface z = 0");
}

// Derivation of the reference form. Fv = F + 1/ρ follows from t/(t−1) = 1 + 1/(t−1) and
// ∫ e^{vt} J0(ht) dt = 1/ρ. Integrating this ODE in v from v = 0 gives
//   F(h, v) = e^{v} F0(h) − ∫₀^a e^{w−a} / √(h² + w²) dw,   a = −v,  F0(h) = F(h, 0),
// and F0 = −(π/2)(H0 + Y0) (Newman 1985). For h < 1 the integral is split as
//   e^{−a} asinh(a/h) + e^{−a} ∫₀^a expm1(w)/√(h²+w²) dw,  asinh(a/h) = ln(a + ρ) − ln h,
// so that F = e^{v}[P(h) − ln(a + ρ)] − I with P(h) = F0(h) + ln h analytic up to (1−J0) ln h:
//   P(h) = −(π/2) H0 − (π/2) y0Regular + (1 − J0) ln h + J0 ln 2,  P(0) = ln 2 − γ,
// which exhibits the singularity −ln(ρ + a) + ln 2 − γ at the origin. Likewise
//   Fh = e^{v}[D(h) − h / (ρ(ρ + a))] + e^{−a} ∫₀^a h expm1(w) / (h² + w²)^{3/2} dw,
//   D(h) = F0'(h) + 1/h = −1 + (π/2) H1 + J1 ln(h/2) + (π/2) y1Regular.
// Integrals are taken in s with w = h sinh s (dw/√(h²+w²) = ds), smooth for every h > 0.
template <bool kFastBessel> WaveTerm waveTermIntegral(double h, double v, double tol)
{
    const double a = -v;
    const double rho = std::hypot(h, a);
    WaveTerm r;
    if (rho == 0.0) {
        r.F = std::numeric_limits<double>::infinity();
        r.Fh = 0.0;
        r.Fv = r.F;
        return r;
    }
    const double ev = std::exp(v);
    auto H0 = [](double x) { return kFastBessel ? struveH0(x) : reference::struveH0(x); };
    auto H1 = [](double x) { return kFastBessel ? struveH1(x) : reference::struveH1(x); };
    if (h >= 1.0) {
        const double Y0 = kFastBessel ? besselY0(h) : reference::besselY0(h);
        const double Y1 = kFastBessel ? besselY1(h) : reference::besselY1(h);
        const double f0 = -0.5 * kPiD * (H0(h) + Y0);
        const double f0p = -1.0 + 0.5 * kPiD * (H1(h) + Y1);
        const double sMax = std::asinh(a / h);
        const double i1 = green::integrateAdaptive(
            [h, a](double s) { return std::exp(h * std::sinh(s) - a); }, 0.0, sMax, tol);
        const double i2 = green::integrateAdaptive(
            [h, a](double s) {
                const double c = std::cosh(s);
                return std::exp(h * std::sinh(s) - a) / (h * c * c);
            },
            0.0, sMax, tol);
        r.F = ev * f0 - i1;
        r.Fh = ev * f0p + i2;
    } else {
        const double J0 = reference::besselJ0(h), J1 = reference::besselJ1(h);
        const double y0r = reference::y0Regular(h), y1r = reference::y1Regular(h);
        const double lnh = h > 0.0 ? std::log(h) : 0.0;
        const double P =
            -0.5 * kPiD * (H0(h) + y0r) + (h > 0.0 ? (1.0 - J0) * lnh : 0.0) + J0 * kLn2;
        const double ea = std::exp(-a);
        if (h == 0.0) {
            // e^{−a} expm1(w) / w, written so that it cannot overflow for large a.
            const double i1 = green::integrateAdaptive(
                [a, ea](double w) {
                    const double e = w < 600.0 ? ea * std::expm1(w) : std::exp(w - a) - ea;
                    return w == 0.0 ? ea : e / w;
                },
                0.0, a, tol);
            r.F = ev * (P - std::log(2.0 * a)) - i1;
            r.Fh = 0.0;
        } else {
            const double D = -1.0 + 0.5 * kPiD * (H1(h) + y1r) + J1 * (lnh - kLn2);
            const double sMax = std::asinh(a / h);
            // e^{−a} expm1(h sinh s), without overflow for large a.
            auto em = [h, a, ea](double s) {
                const double x = h * std::sinh(s);
                return x < 600.0 ? ea * std::expm1(x) : std::exp(x - a) - ea;
            };
            const double i1 = green::integrateAdaptive(em, 0.0, sMax, tol, 1e-300);
            const double i2 = green::integrateAdaptive(
                [h, &em](double s) {
                    const double c = std::cosh(s);
                    return em(s) / (h * c * c);
                },
                0.0, sMax, tol, 1e-300);
            r.F = ev * (P - std::log(a + rho)) - i1;
            r.Fh = ev * (D - h / (rho * (rho + a))) + i2;
        }
    }
    r.Fv = r.F + 1.0 / rho;
    return r;
}

// ------------------------------------------------------------------------------ fast tables
// Coordinates: ρ = √(h² + a²), y = a/ρ = cos α ∈ [0, 1] (F depends on h² = ρ²(1 − y²) and on
// v = −ρy, so it is smooth in y up to both ends; no atan2 needed). Patch boundaries in y are
// y_j = sin(j Δα), i.e. uniform in the angle, so that every patch holds at most a phase
// ρΔα <= kPhasePerPatch of the e^{v} J0(h)-like oscillation.
// Inner region ρ < 1, x = s = ln ρ: tabulated Q = F + e^{v} ln ρ (smooth: equal to R − e^{v}
// ln(1 + y) with R = F + e^{v} ln(ρ + a) smooth at the origin, see the derivation above) and
// T = [Fh + e^{v} h / (ρ(ρ + a))] / sin α (Fh is odd in h). Outer region 1 <= ρ < kRhoFar,
// x = ρ: F and Fh / sin α.
constexpr int kN = 10;           // Chebyshev coefficients per direction
constexpr double kRhoMin = 1e-9; // below: Q, T frozen at ρ = kRhoMin (error O(ρ))
constexpr double kRhoFar = 31.0; // from here: asymptotic expansion
constexpr int kInnerS = 26;      // patches in s = ln ρ over [ln kRhoMin, 0]
constexpr int kInnerA = 2;       // angular patches of the inner region
// Bands in ρ over [1, 31]: width 0.5 on [1, 3), 1 on [3, 7), 2 on [7, 31).
constexpr int kOuterBands = 20;
inline double bandStart(int b)
{
    return b < 4 ? 1.0 + 0.5 * b : b < 8 ? b - 1.0 : 7.0 + 2.0 * (b - 8);
}
inline int bandOf(double rho)
{
    const int b = rho < 3.0   ? static_cast<int>((rho - 1.0) * 2.0)
                  : rho < 7.0 ? 4 + static_cast<int>(rho - 3.0)
                              : 8 + static_cast<int>((rho - 7.0) * 0.5);
    return std::min(std::max(b, 0), kOuterBands - 1);
}
constexpr double kPhasePerPatch = 2.0; // max ρ·Δα per outer patch (oscillation resolution)
constexpr int kLut = 256;              // cells of the y → angular patch lookup

// Four functions share each patch, as one 4-vector per coefficient:
//   m = 0: Q' (inner) or F (outer),  m = 1: T' (inner) or Fh / sin α (outer),
//   m = 2: E0 = e^{v} J0(h),        m = 3: E1 = e^{v} J1(h) / sin α,
// so that one pass of 4-wide multiply-adds evaluates all four (and the Green function needs no
// Bessel function or exponential of its own). Inner region: Q' = F + E0 ln ρ and
// T' = Fh / sin α + E0 / (ρ + a) (E0 in place of e^{v}: the difference e^{v}(1 − J0) ln ρ =
// O(ρ² ln ρ), resp. O(ρ), is smooth in (ln ρ, y), and F = Q' − E0 ln ρ needs no exp).
// (A triangular truncation i + j < kN was tried: 4.5e-6 error near v = 0, too coarse.)
constexpr int kFns = 4;
using V4 = double __attribute__((vector_size(32)));
struct alignas(64) Patch {
    double x0 = 0, xScale = 0, y0 = 0, yScale = 0;
    V4 c[kN * kN]; ///< c[i kN + j]: T_i(x) T_j(y) coefficients of the four functions
};

// The angular subdivision of one band: boundaries in y and a lookup table.
struct AngularSplit {
    int count = 0;
    int offset = 0; ///< index of the band's first patch
    std::vector<double> yb;
    std::array<std::uint8_t, kLut + 1> lut{};
    void init(int m, int first)
    {
        count = m;
        offset = first;
        yb.resize(static_cast<std::size_t>(m + 1));
        for (int j = 0; j <= m; ++j)
            yb[static_cast<std::size_t>(j)] = std::sin(j * 0.5 * kPiD / m);
        yb[static_cast<std::size_t>(m)] = 1.0;
        for (int c = 0; c <= kLut; ++c) {
            const double y = static_cast<double>(c) / kLut;
            int j = 0;
            while (j + 1 < m && yb[static_cast<std::size_t>(j + 1)] <= y)
                ++j;
            lut[static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(j);
        }
    }
    int find(double y) const
    {
        int j = lut[static_cast<std::size_t>(y * kLut)];
        while (j + 1 < count && yb[static_cast<std::size_t>(j + 1)] <= y)
            ++j;
        return j;
    }
};

struct WaveTables {
    std::vector<Patch> patches;
    AngularSplit inner;
    std::array<AngularSplit, kOuterBands> bands;
    double sMin = std::log(kRhoMin);
    double ds = -std::log(kRhoMin) / kInnerS;
    double invDs = kInnerS / -std::log(kRhoMin);

    static void fit(Patch& p, double x0, double x1, double y0, double y1, bool innerRegion)
    {
        p.x0 = 0.5 * (x0 + x1);
        p.xScale = 2.0 / (x1 - x0);
        p.y0 = 0.5 * (y0 + y1);
        p.yScale = 2.0 / (y1 - y0);
        std::array<std::array<double, kN * kN>, kFns> vals{};
        for (int i = 0; i < kN; ++i) {
            const double xm = 0.5 * (x0 + x1) + 0.5 * (x1 - x0) * green::chebyshevNode(i, kN);
            const double rho = innerRegion ? std::exp(xm) : xm;
            for (int j = 0; j < kN; ++j) {
                const double y = 0.5 * (y0 + y1) + 0.5 * (y1 - y0) * green::chebyshevNode(j, kN);
                // Fh is odd in h: tabulate Fh / sin α (smooth in y), sin α = h/ρ.
                const double sinA = std::sqrt(std::max(0.0, 1.0 - y * y));
                const double a = rho * y, h = rho * sinA;
                const WaveTerm w = waveTermIntegral<true>(h, -a, 1e-13);
                const double ev = std::exp(-a);
                const double e0 = ev * reference::besselJ0(h);
                const double e1 = ev * reference::besselJ1(h) / sinA;
                const int k = i * kN + j;
                if (innerRegion) {
                    vals[0][k] = w.F + e0 * xm;
                    vals[1][k] = w.Fh / sinA + e0 / (rho + a);
                } else {
                    vals[0][k] = w.F;
                    vals[1][k] = w.Fh / sinA;
                }
                vals[2][k] = e0;
                vals[3][k] = e1;
            }
        }
        // Separable 2-D transform.
        auto transform = [](const std::array<double, kN * kN>& v, std::array<double, kN * kN>& c) {
            std::array<double, kN * kN> tmp{};
            for (int i = 0; i < kN; ++i) {
                std::vector<double> row(v.begin() + i * kN, v.begin() + (i + 1) * kN);
                const auto cr = green::chebyshevCoefficients(row);
                for (int j = 0; j < kN; ++j)
                    tmp[i * kN + j] = cr[j];
            }
            for (int j = 0; j < kN; ++j) {
                std::vector<double> col(kN);
                for (int i = 0; i < kN; ++i)
                    col[i] = tmp[i * kN + j];
                const auto cc = green::chebyshevCoefficients(col);
                for (int i = 0; i < kN; ++i)
                    c[i * kN + j] = cc[i];
            }
        };
        for (int m = 0; m < kFns; ++m) {
            std::array<double, kN * kN> cm{};
            transform(vals[m], cm);
            for (int k = 0; k < kN * kN; ++k)
                p.c[k][m] = cm[static_cast<std::size_t>(k)];
        }
    }

    WaveTables()
    {
        int count = 0;
        inner.init(kInnerA, 0);
        count = kInnerS * kInnerA;
        for (int b = 0; b < kOuterBands; ++b) {
            const int m = std::max(
                4, static_cast<int>(std::ceil(bandStart(b + 1) * 0.5 * kPiD / kPhasePerPatch)));
            bands[b].init(m, count);
            count += m;
        }
        patches.resize(static_cast<std::size_t>(count));
        struct Job {
            int index;
            double x0, x1, y0, y1;
            bool inner;
        };
        std::vector<Job> jobs;
        for (int i = 0; i < kInnerS; ++i)
            for (int j = 0; j < kInnerA; ++j)
                jobs.push_back({i * kInnerA + j, sMin + i * ds, sMin + (i + 1) * ds, inner.yb[j],
                                inner.yb[j + 1], true});
        for (int b = 0; b < kOuterBands; ++b)
            for (int j = 0; j < bands[b].count; ++j)
                jobs.push_back({bands[b].offset + j, bandStart(b), bandStart(b + 1), bands[b].yb[j],
                                bands[b].yb[j + 1], false});
        // Fitting costs ~0.3 s of CPU: spread it over the hardware threads.
        std::atomic<std::size_t> next{0};
        auto work = [&] {
            for (std::size_t k = next++; k < jobs.size(); k = next++) {
                const Job& jb = jobs[k];
                fit(patches[static_cast<std::size_t>(jb.index)], jb.x0, jb.x1, jb.y0, jb.y1,
                    jb.inner);
            }
        };
        const unsigned nThreads = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
        std::vector<std::thread> pool;
        for (unsigned t = 1; t < nThreads; ++t)
            pool.emplace_back(work);
        work();
        for (auto& th : pool)
            th.join();
    }
};

const WaveTables& waveTables()
{
    static const WaveTables t;
    return t;
}

// All four functions of a patch at (xv, yv): Σ_j T_j(y) Σ_i c_ij T_i(x), in 4-wide
// vector multiply-adds (AVX2 + FMA in the x86-64-v3 clone, two SSE2 halves otherwise).
inline void evalPatch(const Patch& p, double xv, double yv, double out[kFns])
{
    const double x = (xv - p.x0) * p.xScale, y = (yv - p.y0) * p.yScale;
    double tx[kN], ty[kN];
    tx[0] = 1.0;
    tx[1] = x;
    ty[0] = 1.0;
    ty[1] = y;
    for (int k = 2; k < kN; ++k) {
        tx[k] = 2.0 * x * tx[k - 1] - tx[k - 2];
        ty[k] = 2.0 * y * ty[k - 1] - ty[k - 2];
    }
    // Row sums Σ_j c_ij T_j(y) are independent chains (no accumulator array in memory), each
    // split in even and odd j to halve its latency.
    V4 r0 = {0.0, 0.0, 0.0, 0.0}, r1 = r0;
#pragma GCC unroll 10
    for (int i = 0; i < kN; ++i) {
        const V4* c = p.c + i * kN;
        V4 even = c[0], odd = c[1] * ty[1];
#pragma GCC unroll 10
        for (int j = 2; j + 1 < kN; j += 2) {
            even += c[j] * ty[j];
            odd += c[j + 1] * ty[j + 1];
        }
        if constexpr (kN % 2 == 1)
            even += c[kN - 1] * ty[kN - 1];
        if (i % 2 == 0)
            r0 += (even + odd) * tx[i];
        else
            r1 += (even + odd) * tx[i];
    }
    const V4 r = r0 + r1;
    for (int m = 0; m < kFns; ++m)
        out[m] = r[m];
}

// F, Fh for ρ >= kRhoFar: −π e^{v} Y0(h) (h >= 1; for h < 1, e^{v} < e^{−29}) plus the
// non-oscillatory expansion S = −Σ k! P_k(x) / ρ^{k+1}, x = a/ρ, and its h-derivative
//   S_h = Σ k!/ρ^{k+1} [(k + 1) (h/ρ²) P_k + (a h / ρ³) P_k'].
constexpr std::array<double, 42> kInverse = [] {
    std::array<double, 42> t{};
    for (int k = 1; k < 42; ++k)
        t[static_cast<std::size_t>(k)] = 1.0 / k;
    return t;
}();

void farField(double h, double a, double rho, WaveTermBessel& w)
{
    const double x = a / rho, ir = 1.0 / rho;
    double s = 0.0, sh = 0.0;
    double pkm1 = 0.0, pk = 1.0; // P_{k-1}, P_k
    double dkm1 = 0.0, dk = 0.0; // P'_{k-1}, P'_k
    double fact = ir;            // k! / ρ^{k+1}
    const double c1 = h * ir * ir, c2 = a * h * ir * ir * ir;
    // The series is asymptotic: its terms shrink while k + 1 < ρ; at ρ >= 31 the smallest is
    // below 1e-12 of the first. It is cut where the term's factor k!/ρ^k falls below 1e-10
    // (15 terms at ρ = 31, 9 at ρ = 60), a thousand times below the 1e-7 accuracy of the
    // tabulated region (it ran to 1e-16 before, for no measurable gain and twice the time).
    const int kMax = std::min(40, static_cast<int>(rho));
    for (int k = 0; k < kMax; ++k) {
        s -= fact * pk;
        sh += fact * ((k + 1.0) * c1 * pk + c2 * dk);
        const double pk1 = ((2.0 * k + 1.0) * x * pk - k * pkm1) * kInverse[k + 1];
        const double dk1 = dkm1 + (2.0 * k + 1.0) * pk;
        pkm1 = pk;
        pk = pk1;
        dkm1 = dk;
        dk = dk1;
        fact *= (k + 1.0) * ir;
        if (fact < 1e-10 * ir)
            break;
    }
    w.F = s;
    w.Fh = sh;
    w.eJ0 = 0.0;
    w.eJ1 = 0.0;
    // Beyond a = 45, π e^{v} |Y0| < 1e-19 is below the round-off of S, and e^{v} J0 < 3e-20.
    if (a < 45.0) {
        const double ev = std::exp(-a);
        if (h >= 1.0) {
            double j0, j1, y0, y1;
            besselJY01(h, j0, j1, y0, y1);
            w.F -= kPiD * ev * y0;
            w.Fh += kPiD * ev * y1;
            w.eJ0 = ev * j0;
            w.eJ1 = ev * j1;
        } else {
            w.eJ0 = ev * besselJ0(h);
            w.eJ1 = ev * besselJ1(h);
        }
    }
    w.Fv = w.F + ir;
}

// The fast evaluation for h, a = −v >= 0 (finite). Cloned for x86-64-v3 (AVX2 + FMA, chosen at
// load time when the processor has it) and the baseline.
// (Output by reference: returning the struct from several paths cost a rep movs per call.)
DAVIT_CLONE_X86_64_V3 void fastWaveTerm(double h, double a, WaveTermBessel& w)
{
    const double rho = std::sqrt(h * h + a * a);
    if (rho >= kRhoFar) {
        farField(h, a, rho, w);
        return;
    }
    if (rho == 0.0) {
        w.F = std::numeric_limits<double>::infinity();
        w.Fh = 0.0;
        w.Fv = w.F;
        w.eJ0 = 1.0;
        w.eJ1 = 0.0;
        return;
    }
    const WaveTables& tab = waveTables();
    const double ir = 1.0 / rho;
    const double y = std::min(a * ir, 1.0);
    const double sinA = h * ir;
    double c[kFns];
    if (rho < 1.0) {
        const double lnRho = std::log(rho);
        const double s = std::max(lnRho, tab.sMin);
        const int i = std::min(static_cast<int>((s - tab.sMin) * tab.invDs), kInnerS - 1);
        const int j = y < tab.inner.yb[1] ? 0 : 1;
        evalPatch(tab.patches[static_cast<std::size_t>(i * kInnerA + j)], s, y, c);
        w.F = c[0] - c[2] * lnRho;
        w.Fh = sinA * (c[1] - c[2] / (rho + a));
    } else {
        const AngularSplit& band = tab.bands[static_cast<std::size_t>(bandOf(rho))];
        evalPatch(tab.patches[static_cast<std::size_t>(band.offset + band.find(y))], rho, y, c);
        w.F = c[0];
        w.Fh = sinA * c[1];
    }
    w.eJ0 = c[2];
    w.eJ1 = sinA * c[3];
    w.Fv = w.F + ir;
}
} // namespace

WaveTerm deepWaveTermReference(double h, double v)
{
    checkArguments(h, v);
    return waveTermIntegral<false>(h, v, 1e-13);
}

WaveTerm deepWaveTerm(double h, double v)
{
    if (!(h >= 0.0 && v <= 0.0) || !std::isfinite(h) || !std::isfinite(v))
        checkArguments(h, v);
    WaveTermBessel b;
    fastWaveTerm(h, -v, b);
    WaveTerm w;
    w.F = b.F;
    w.Fh = b.Fh;
    w.Fv = b.Fv;
    return w;
}

WaveTermBessel deepWaveTermBessel(double h, double v)
{
    if (!(h >= 0.0 && v <= 0.0) || !std::isfinite(h) || !std::isfinite(v))
        checkArguments(h, v);
    WaveTermBessel w;
    fastWaveTerm(h, -v, w);
    return w;
}

} // namespace davit
