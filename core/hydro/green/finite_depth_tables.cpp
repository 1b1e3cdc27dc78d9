#include "hydro/green/finite_depth_tables.h"

#include "base/error.h"
#include "hydro/green/quadrature.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

// GCC on x86-64: an AVX2 + FMA clone of the patch evaluation besides the baseline one (as in
// wave_term.cpp).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(DAVIT_NO_CPU_CLONES)
#define DAVIT_FD_CLONE [[gnu::target_clones("arch=x86-64-v3", "default")]]
#else
#define DAVIT_FD_CLONE
#endif

namespace davit::green {

namespace {
constexpr int kN = kFdN;
constexpr int kChecks = 6;
// Check points between the Chebyshev nodes (none coincides with a node of the 10-point rule).
constexpr std::array<double, kChecks> kCheckT = {-0.97, -0.7, -0.33, 0.08, 0.52, 0.88};
constexpr int kPts = kN + kChecks;

DAVIT_FD_CLONE void evalPatch(const FdPatch& p, double xv, double yv, double out[3])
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
    FdV4 r0 = {0.0, 0.0, 0.0, 0.0}, r1 = r0;
#pragma GCC unroll 10
    for (int i = 0; i < kN; ++i) {
        const FdV4* c = p.c + i * kN;
        FdV4 even = c[0], odd = c[1] * ty[1];
#pragma GCC unroll 10
        for (int j = 2; j + 1 < kN; j += 2) {
            even += c[j] * ty[j];
            odd += c[j + 1] * ty[j + 1];
        }
        if (i % 2 == 0)
            r0 += (even + odd) * tx[i];
        else
            r1 += (even + odd) * tx[i];
    }
    const FdV4 r = r0 + r1;
    out[0] = r[0];
    out[1] = r[1];
    out[2] = r[2];
}

// 2-D Chebyshev coefficients of node values v[i][j] (i: x, j: y) into lane `lane` of p.
void transform(const std::array<double, kN * kN>& v, FdPatch& p, int lane)
{
    std::array<double, kN * kN> tmp{};
    std::vector<double> line(kN);
    for (int i = 0; i < kN; ++i) {
        for (int j = 0; j < kN; ++j)
            line[j] = v[i * kN + j];
        const auto c = chebyshevCoefficients(line);
        for (int j = 0; j < kN; ++j)
            tmp[i * kN + j] = c[j];
    }
    for (int j = 0; j < kN; ++j) {
        for (int i = 0; i < kN; ++i)
            line[i] = tmp[i * kN + j];
        const auto c = chebyshevCoefficients(line);
        for (int i = 0; i < kN; ++i)
            p.c[i * kN + j][lane] = c[i];
    }
}

// Node (k < kN) or check (k >= kN) positions on [a, b].
double position(int k, double a, double b)
{
    const double t = k < kN ? chebyshevNode(k, kN) : kCheckT[k - kN];
    return 0.5 * (a + b) + 0.5 * (b - a) * t;
}

struct Rows {
    int M = 0;
    std::vector<double> a, da; // kPts × M
    void compute(const SeparableSum& f, double lo, double hi, bool isR)
    {
        M = f.size();
        a.assign(static_cast<std::size_t>(kPts * M), 0.0);
        da.assign(a.size(), 0.0);
        for (int k = 0; k < kPts; ++k) {
            double* pa = a.data() + static_cast<std::size_t>(k) * M;
            double* pd = da.data() + static_cast<std::size_t>(k) * M;
            if (isR)
                f.rowR(position(k, lo, hi), pa, pd);
            else
                f.colS(position(k, lo, hi), pa, pd);
        }
    }
};

double dot(const double* x, const double* y, int M)
{
    double s = 0.0;
    for (int j = 0; j < M; ++j)
        s += x[j] * y[j];
    return s;
}

// Fits the patch [r0, r1] × [s0, s1] from the rows of its band; true when the check points pass.
bool fitPatch(const Rows& r, const SeparableSum& f, double r0, double r1, double s0, double s1,
              double tol0, double tol1, FdPatch& p)
{
    Rows s;
    s.compute(f, s0, s1, false);
    const int M = r.M;
    p.x0 = 0.5 * (r0 + r1);
    p.xScale = 2.0 / (r1 - r0);
    p.y0 = 0.5 * (s0 + s1);
    p.yScale = 2.0 / (s1 - s0);
    std::array<std::array<double, kN * kN>, 3> v{};
    auto exact = [&](int i, int j, double out[3]) {
        const double* a = r.a.data() + static_cast<std::size_t>(i) * M;
        const double* da = r.da.data() + static_cast<std::size_t>(i) * M;
        const double* b = s.a.data() + static_cast<std::size_t>(j) * M;
        const double* db = s.da.data() + static_cast<std::size_t>(j) * M;
        out[0] = dot(a, b, M);
        out[1] = dot(da, b, M);
        out[2] = dot(a, db, M);
    };
    for (int i = 0; i < kN; ++i)
        for (int j = 0; j < kN; ++j) {
            double e[3];
            exact(i, j, e);
            for (int m = 0; m < 3; ++m)
                v[m][i * kN + j] = e[m];
        }
    for (auto& c : p.c)
        c = FdV4{0.0, 0.0, 0.0, 0.0};
    for (int m = 0; m < 3; ++m)
        transform(v[m], p, m);
    for (int i = kN; i < kPts; ++i)
        for (int j = kN; j < kPts; ++j) {
            double e[3], g[3];
            exact(i, j, e);
            evalPatch(p, position(i, r0, r1), position(j, s0, s1), g);
            if (!(std::abs(g[0] - e[0]) <= tol0 && std::abs(g[1] - e[1]) <= tol1 &&
                  std::abs(g[2] - e[2]) <= tol1))
                return false;
        }
    return true;
}

void fitBand(FdTable& t, const SeparableSum& f, double r0, double r1, int m0, double tol0,
             double tol1, double minWidth)
{
    Rows r;
    r.compute(f, r0, r1, true);
    for (int m = m0; m <= 32; m *= 2) {
        std::vector<FdPatch> ps(static_cast<std::size_t>(m));
        bool ok = true;
        const double ds = (t.sMax - t.sMin) / m;
        for (int j = 0; j < m && ok; ++j)
            ok = fitPatch(r, f, r0, r1, t.sMin + j * ds, t.sMin + (j + 1) * ds, tol0, tol1,
                          ps[static_cast<std::size_t>(j)]);
        if (ok) {
            FdBand b;
            b.r0 = r0;
            b.r1 = r1;
            b.m = m;
            b.offset = static_cast<int>(t.patches.size());
            b.invDs = m / (t.sMax - t.sMin);
            t.bands.push_back(b);
            t.patches.insert(t.patches.end(), ps.begin(), ps.end());
            return;
        }
    }
    if (r1 - r0 < minWidth)
        throw InternalError("finite-depth Green table: no fit to the tolerance",
                            "band R = [" + std::to_string(r0) + ", " + std::to_string(r1) + "] m",
                            "tolerance " + std::to_string(tol0),
                            "report this with K and h (a table limit was reached)");
    const double mid = 0.5 * (r0 + r1);
    fitBand(t, f, r0, mid, m0, tol0, tol1, minWidth);
    fitBand(t, f, mid, r1, m0, tol0, tol1, minWidth);
}
} // namespace

void FdTable::eval(double R, double s, double out[3]) const
{
    R = std::clamp(R, rMin, rMax);
    s = std::clamp(s, sMin, sMax);
    const int cell =
        std::min(static_cast<int>((R - rMin) * lutScale), static_cast<int>(lut.size()) - 1);
    std::size_t b = static_cast<std::size_t>(lut[static_cast<std::size_t>(cell)]);
    while (b + 1 < bands.size() && R >= bands[b + 1].r0)
        ++b;
    const FdBand& band = bands[b];
    const int j = std::min(static_cast<int>((s - sMin) * band.invDs), band.m - 1);
    evalPatch(patches[static_cast<std::size_t>(band.offset + j)], R, s, out);
}

void fitTable(FdTable& t, const SeparableSum& f, double rMin, double rMax, double sMin, double sMax,
              double bandWidth, int m0, double tol0, double tol1)
{
    t.rMin = rMin;
    t.rMax = rMax;
    t.sMin = sMin;
    t.sMax = sMax;
    t.bands.clear();
    t.patches.clear();
    const int nb = std::max(1, static_cast<int>(std::ceil((rMax - rMin) / bandWidth - 1e-9)));
    const double w = (rMax - rMin) / nb;
    for (int b = 0; b < nb; ++b)
        fitBand(t, f, rMin + b * w, rMin + (b + 1) * w, m0, tol0, tol1, 1e-4 * (rMax - rMin));
    constexpr int kLut = 1024;
    t.lut.assign(kLut, 0);
    t.lutScale = kLut / (rMax - rMin);
    std::size_t b = 0;
    for (int c = 0; c < kLut; ++c) {
        const double R = rMin + c / t.lutScale;
        while (b + 1 < t.bands.size() && R >= t.bands[b + 1].r0)
            ++b;
        t.lut[static_cast<std::size_t>(c)] = static_cast<int>(b);
    }
}

} // namespace davit::green
