// Unit tests of the finite-depth Green function (core/hydro/green/finite_depth_green.h) and the
// finite-depth dispersion relation (dispersion.h). Every reference number's source and
// tolerance is stated beside it.
#include "hydro/green/dispersion.h"
#include "hydro/green/finite_depth_green.h"
#include "hydro/green/quadrature.h"
#include "hydro/green/rankine.h"

#include "base/error.h"
#include "mesh/panel_mesh.h"

#include <Eigen/Geometry>
#include <QtTest>

#include <cmath>
#include <complex>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace davit;
using Vec3 = Eigen::Vector3d;
using cd = std::complex<double>;

namespace {
constexpr double kPiD = std::numbers::pi;

// The rows of tests/data/hydro/hams_panel_integrals.csv (header: HAMS values embedded in
// Capytaine's test_consistency_with_HAMS.py).
struct HamsRow {
    std::string kase;
    int i = 0, j = 0;
    double re = 0, im = 0;
};
std::vector<HamsRow> readHams()
{
    std::ifstream in(std::string(DAVIT_TEST_DATA) + "/hydro/hams_panel_integrals.csv");
    std::vector<HamsRow> rows;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line.rfind("case", 0) == 0)
            continue;
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream ss(line);
        HamsRow r;
        ss >> r.kase;
        if (r.kase == "roots") { // roots,index,value
            ss >> r.i >> r.re;
        } else {
            ss >> r.i >> r.j >> r.re >> r.im;
        }
        rows.push_back(r);
    }
    return rows;
}

// max over value and gradient parts of |fast − ref| / max(|ref part|, floor): the acceptance
// measure of the accuracy map (docs/validation.md): value floor 0.01 (K + 1/h), gradient floor
// 0.01 (K + 1/h)².
struct Errors {
    double value = 0, grad = 0;
};
Errors errorsOf(const FiniteDepthGreenValue& a, const FiniteDepthGreenValue& b, double K, double h)
{
    const double s0 = 0.01 * (K + 1.0 / h), s1 = s0 * (K + 1.0 / h);
    Errors e;
    e.value = std::abs(a.value - b.value) / std::max(std::abs(b.value), s0);
    const double gs = std::max(std::sqrt(b.gradField.squaredNorm() + std::norm(b.dSourceZ)), s1);
    for (int c = 0; c < 3; ++c)
        e.grad = std::max(e.grad, std::abs(a.gradField[c] - b.gradField[c]) / gs);
    e.grad = std::max(e.grad, std::abs(a.dSourceZ - b.dSourceZ) / gs);
    return e;
}

PanelGeometry geometryOf(const std::vector<Vec3>& c)
{
    return computePanelGeometry(c.data(), static_cast<int>(c.size()));
}

// Brute-force ∫_S f dS over a flat polygon by nested adaptive quadrature in polar coordinates
// about the point o of its plane (triangle fan (o, p_k, p_k+1), signed), as in test_green.cpp.
template <class F>
double polarIntegral(const Vec3& o, const std::vector<Vec3>& p, const Vec3& n, const F& f,
                     double tol)
{
    double total = 0.0;
    const int m = static_cast<int>(p.size());
    for (int k = 0; k < m; ++k) {
        const Vec3 A = p[k] - o, B = p[(k + 1) % m] - o;
        const double area2 = A.cross(B).dot(n);
        if (std::abs(area2) < 1e-14)
            continue;
        total += green::integrateAdaptive(
            [&](double s) {
                const Vec3 q = A + s * (B - A);
                const double lq = q.norm();
                const Vec3 dir = q / lq;
                const double inner = green::integrateAdaptive(
                    [&](double r) { return f(o + r * dir) * r; }, 0.0, lq, tol, 1e-14, 400);
                return inner * area2 / (lq * lq);
            },
            0.0, 1.0, tol, 1e-13, 400);
    }
    return total;
}

// G = W + 1/r + 1/r₁ + 1/r₂ with ∇_x (for the boundary conditions).
struct FullG {
    cd value;
    Eigen::Vector3cd grad;
};
FullG fullGreen(const FiniteDepthGreenValue& w, const Vec3& x, const Vec3& xi, double h)
{
    FullG g{w.value, w.gradField};
    for (const Vec3& s :
         {xi, Vec3(xi.x(), xi.y(), -xi.z()), Vec3(xi.x(), xi.y(), -2 * h - xi.z())}) {
        const Vec3 d = x - s;
        const double r = d.norm();
        g.value += 1.0 / r;
        g.grad -= (d / (r * r * r)).cast<cd>();
    }
    return g;
}
} // namespace

class TestFiniteDepth : public QObject {
    Q_OBJECT
private slots:
    // ------------------------------------------------------------------ dispersion
    void propagatingRootIdentityAndLimits()
    {
        const double h = 7.0;
        for (double y = 1e-8; y < 2e3; y *= 1.7) {
            const double K = y / h, k = propagatingWaveNumber(K, h);
            // Identity k tanh kh = K; the Newton correction f/f' bounds the error of k: 1e-14.
            const double t = std::tanh(k * h);
            const double f = k * t - K, df = t + k * h * (1.0 - t * t);
            QVERIFY2(std::abs(f / df) <= 1e-14 * k, qPrintable(QString("Kh %1").arg(y)));
            // Shallow limit x² tanh… : kh = √(Kh)(1 + Kh/6 + O(Kh²)) (series of x tanh x = y).
            if (y < 1e-3)
                QVERIFY(std::abs(k * h / std::sqrt(y) - 1.0 - y / 6.0) <= y * y);
            // Deep limit k = K / tanh(kh) = K (1 + 2e^{−2kh} + …): within 3 e^{−2Kh}.
            if (y > 5.0)
                QVERIFY(std::abs(k / K - 1.0) <= 3.0 * std::exp(-2.0 * y) + 1e-15);
        }
        QCOMPARE(propagatingWaveNumber(0.3, std::numeric_limits<double>::infinity()), 0.3);
        QVERIFY_THROWS_EXCEPTION(InputError, propagatingWaveNumber(0.0, 10.0));
        QVERIFY_THROWS_EXCEPTION(InputError, propagatingWaveNumber(1.0, -1.0));
        QVERIFY_THROWS_EXCEPTION(InputError, propagatingWaveNumber(std::nan(""), 10.0));
    }

    void evanescentRootsIdentityAndBrackets()
    {
        const double h = 10.0;
        for (double y : {0.0, 1e-8, 1e-3, 0.5, 1.0, 4.0, 30.0, 1e3}) {
            const std::vector<double> k = evanescentWaveNumbers(60, y / h, h);
            for (int n = 1; n <= 60; ++n) {
                const double x = k[static_cast<std::size_t>(n - 1)] * h;
                // In ((n − ½)π, nπ] (nπ at K = 0), and x tan x = −y to a Newton correction
                // of 1e-14 x: f = x sin x + y cos x, f' = sin x + x cos x − y sin x.
                QVERIFY(x > (n - 0.5) * kPiD && x <= n * kPiD);
                const double f = x * std::sin(x) + y * std::cos(x);
                const double df = std::sin(x) + x * std::cos(x) - y * std::sin(x);
                QVERIFY2(std::abs(f / df) <= 1e-14 * x,
                         qPrintable(QString("Kh %1 n %2 x %3").arg(y).arg(n).arg(x, 0, 'g', 17)));
            }
        }
        QCOMPARE(evanescentWaveNumber(3, 0.0, 2.0), 3.0 * kPiD / 2.0);
        QVERIFY_THROWS_EXCEPTION(InputError, evanescentWaveNumber(0, 1.0, 1.0));
    }

    void rootsAgainstHams()
    {
        // HAMS roots for k0 = 1 1/m, h = 10 m (K = tanh 10), tests/data/hydro/
        // hams_panel_integrals.csv, printed to 8 digits; Capytaine compares with rtol 1e-3.
        // HAMS's own k0 is 0.99996435, 3.6e-5 from the exact root 1 of k tanh 10k = tanh 10,
        // and its evanescent roots are those of ITS K = 0.99996435 tanh(9.9996435): against
        // our roots for that K they agree to their printed precision (measured <= 2.2e-7;
        // tolerance 5e-7), against the exact K within 4e-6 (measured 3.6e-6 at n = 1).
        std::vector<double> hams;
        for (const HamsRow& r : readHams())
            if (r.kase == "roots")
                hams.push_back(r.re);
        QCOMPARE(static_cast<int>(hams.size()), 20);
        const double h = 10.0, K = std::tanh(10.0);
        QVERIFY(std::abs(propagatingWaveNumber(K, h) - 1.0) < 1e-15);
        QVERIFY(std::abs(propagatingWaveNumber(K, h) - hams[0]) < 1e-4);
        const double Khams = hams[0] * std::tanh(hams[0] * h);
        QVERIFY(std::abs(propagatingWaveNumber(Khams, h) / hams[0] - 1.0) < 1e-15);
        const std::vector<double> kh = evanescentWaveNumbers(19, Khams, h);
        const std::vector<double> k = evanescentWaveNumbers(19, K, h);
        for (std::size_t n = 1; n < 20; ++n) {
            const QString msg = QString("n %1: %2 vs %3")
                                    .arg(n)
                                    .arg(kh[n - 1], 0, 'g', 10)
                                    .arg(hams[n], 0, 'g', 10);
            QVERIFY2(std::abs(kh[n - 1] / hams[n] - 1.0) < 5e-7, qPrintable(msg));
            QVERIFY2(std::abs(k[n - 1] / hams[n] - 1.0) < 4e-6, qPrintable(msg));
        }
    }

    void groupVelocityLimitsAndDerivative()
    {
        const double g = 9.80665;
        const double inf = std::numeric_limits<double>::infinity();
        // Deep: g / 2ω exactly; shallow (kh = 1e-4): √(gh) (1 − (kh)²/2 …) within 1e-8.
        QCOMPARE(groupVelocity(1.3, inf, g), g / 2.6);
        const double hs = 1.0, ws = 1e-4 * std::sqrt(g / hs); // k ≈ 1e-4
        QVERIFY(std::abs(groupVelocity(ws, hs, g) / std::sqrt(g * hs) - 1.0) < 1e-8);
        // dω/dk by central differences of ω(k) = √(g k tanh kh), step 1e-5 k: error ~1e-10.
        for (const double h : {3.0, 20.0}) {
            for (const double w : {0.3, 1.0, 2.5}) {
                const double k = propagatingWaveNumber(w * w / g, h), dk = 1e-5 * k;
                auto omega = [&](double kk) { return std::sqrt(g * kk * std::tanh(kk * h)); };
                const double num = (omega(k + dk) - omega(k - dk)) / (2.0 * dk);
                QVERIFY(std::abs(groupVelocity(w, h, g) / num - 1.0) < 1e-8);
            }
        }
    }

    // ------------------------------------------------------------------ references
    void referenceAgreesWithSeries()
    {
        // Two independent forms of W: adaptive quadrature of W&L 13.18 and John's series
        // (80 evanescent modes; converges like e^{−k_80 R} < 1e-30 at R/h >= 0.3). Measured
        // agreement ~1e-15; tolerance 1e-10 relative (the reference's quadrature tolerance).
        const double h = 10.0;
        std::mt19937_64 rng(11);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (double Kh : {0.0, 1e-4, 0.1, 1.0, 3.0, 10.0, 30.0}) {
            const double K = Kh / h;
            for (int i = 0; i < 12; ++i) {
                const double R = h * (0.3 + 30.0 * u(rng) * u(rng));
                const Vec3 x(0.6 * R, 0.8 * R, i == 0 ? 0.0 : -h * u(rng));
                const Vec3 xi(0.0, 0.0, i == 1 ? -h : -h * u(rng));
                const auto a = finiteDepthGreenReference(x, xi, K, h);
                const auto b = finiteDepthGreenSeries(x, xi, K, h, 80);
                const Errors e = errorsOf(a, b, K, h);
                QVERIFY2(e.value < 1e-10 && e.grad < 1e-10,
                         qPrintable(QString("Kh %1 R/h %2: %3 %4")
                                        .arg(Kh)
                                        .arg(R / h)
                                        .arg(e.value)
                                        .arg(e.grad)));
            }
        }
    }

    void boundaryConditionsSymmetryRadiation()
    {
        // Of the reference (and so of the definition): −K G + ∂G/∂z = 0 on z = 0,
        // ∂G/∂z = 0 on z = −h, to 1e-9 of K|G| + |∇G| (quadrature tolerance); its gradients
        // equal central differences (step 1e-4 h, error ~1e-8); the fast path is symmetric
        // in x ↔ ξ to 1e-9 relative (table tolerance).
        const double h = 8.0;
        for (double Kh : {0.05, 1.0, 4.0}) {
            const double K = Kh / h;
            const Vec3 xi(0.2, -0.3, -3.1);
            for (const Vec3& xs : {Vec3(2.5, 1.0, 0.0), Vec3(13.0, -4.0, 0.0)}) {
                const FullG g = fullGreen(finiteDepthGreenReference(xs, xi, K, h), xs, xi, h);
                const double s = K * std::abs(g.value) + g.grad.norm();
                QVERIFY(std::abs(-K * g.value + g.grad.z()) < 1e-9 * s);
            }
            for (const Vec3& xb : {Vec3(2.5, 1.0, -h), Vec3(13.0, -4.0, -h)}) {
                const FullG g = fullGreen(finiteDepthGreenReference(xb, xi, K, h), xb, xi, h);
                QVERIFY(std::abs(g.grad.z()) < 1e-9 * (std::abs(g.value) / h + g.grad.norm()));
            }
            const Vec3 x(1.7, 0.9, -1.2);
            const auto w = finiteDepthGreenReference(x, xi, K, h);
            const double d = 1e-4 * h;
            for (int c = 0; c < 4; ++c) {
                Vec3 xp = x, xm = x, ip = xi, im = xi;
                if (c < 3) {
                    xp[c] += d;
                    xm[c] -= d;
                } else {
                    ip.z() += d;
                    im.z() -= d;
                }
                const cd num = (finiteDepthGreenReference(xp, ip, K, h).value -
                                finiteDepthGreenReference(xm, im, K, h).value) /
                               (2.0 * d);
                const cd ana = c < 3 ? w.gradField[c] : w.dSourceZ;
                QVERIFY2(std::abs(num - ana) < 1e-7 * (std::abs(w.value) / h + w.gradField.norm()),
                         qPrintable(QString("Kh %1 component %2").arg(Kh).arg(c)));
            }
            const FiniteDepthGreen fast(K, h);
            for (const Vec3& y :
                 {Vec3(1.7, 0.9, -1.2), Vec3(30.0, 9.0, -7.9), Vec3(4.0, 0.0, 0.0)}) {
                const auto ab = fast.evaluate(y, xi), ba = fast.evaluate(xi, y);
                QVERIFY(std::abs(ab.value - ba.value) < 1e-9 * std::abs(ab.value) + 1e-11);
                QVERIFY(std::abs(ab.gradField.z() - ba.dSourceZ) <
                        1e-8 * (ab.gradField.norm() + std::abs(ab.dSourceZ)) + 1e-11);
            }
            // Outgoing waves with e^{iωt}: G ~ −2πA0 ĉĉ (Y0 + iJ0) ~ e^{−ik0R}, so
            // ∂G/∂R = −(ik0 + 1/(2R)) G (1 + O((k0R)⁻²)) at R = 80 h (k0 R >= 80·0.22 = 18:
            // the Hankel correction 3/(8 (k0R)²) < 1.2e-3; the evanescent modes < e^{−250}).
            const Vec3 xf(80.0 * h, 0.0, -0.5);
            const FullG gf = fullGreen(finiteDepthGreenReference(xf, xi, K, h), xf, xi, h);
            const double k0 = propagatingWaveNumber(K, h), R = xf.x() - xi.x();
            const cd expect = -(cd(0.0, k0) + 1.0 / (2.0 * R)) * gf.value;
            QVERIFY2(std::abs(gf.grad.x() - expect) < 1.5e-3 * std::abs(expect),
                     qPrintable(QString("Kh %1: %2 vs %3")
                                    .arg(Kh)
                                    .arg(std::abs(gf.grad.x() - expect))
                                    .arg(std::abs(expect))));
        }
    }

    // ------------------------------------------------------------------ the fast path
    void accuracyMap()
    {
        // The fast path against finiteDepthGreenReference on a deterministic sample of the
        // accepted domain: Kh ∈ {0, 1e-6 … 40}, R/h ∈ [0, 40] (a third in the near region
        // R <= h, log-spaced down to 1e-6 h; a third in h < R <= 12h; a third beyond), z/h and
        // ζ/h uniform in [−1, 0] with 15 % of them on the free surface and 15 % on the floor.
        // Rule (the issue's): |error| <= 1e-6 max(|ref|, floor) for W and for ∇_x W, ∂W/∂ζ,
        // floors 0.01 (K + 1/h) and 0.01 (K + 1/h)² (where the value passes through zero).
        const double h = 15.0;
        std::mt19937_64 rng(2026);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        auto depth = [&](double r) { return r < 0.15 ? 0.0 : r < 0.3 ? -h : -h * u(rng); };
        double worstAll = 0.0;
        int count = 0;
        for (double Kh : {0.0, 1e-6, 1e-4, 1e-2, 0.1, 0.3, 0.6, 1.0, 1.5, 2.0, 3.0, 5.0, 8.0, 12.0,
                          20.0, 40.0}) {
            const double K = Kh / h;
            const FiniteDepthGreen fast(K, h);
            Errors worst;
            QString where;
            for (int i = 0; i < 200; ++i) {
                const int region = i % 3;
                const double R = region == 0   ? h * std::pow(10.0, -6.0 * u(rng) * u(rng))
                                 : region == 1 ? h * (1.0 + 11.0 * u(rng))
                                               : h * (12.0 + 28.0 * u(rng));
                const double z = depth(u(rng)), zeta = depth(u(rng));
                if (z + zeta == 0.0 && R < 1e-3 * h)
                    continue; // the singular point and its immediate log neighbourhood
                const double th = 2.0 * kPiD * u(rng);
                const Vec3 xi(3.0 * u(rng), 3.0 * u(rng), zeta);
                const Vec3 x = xi + Vec3(R * std::cos(th), R * std::sin(th), z - zeta);
                const Errors e =
                    errorsOf(fast.evaluate(x, xi), finiteDepthGreenReference(x, xi, K, h), K, h);
                ++count;
                if (std::max(e.value, e.grad) > std::max(worst.value, worst.grad))
                    where = QString("R/h %1 z/h %2 zeta/h %3").arg(R / h).arg(z / h).arg(zeta / h);
                worst.value = std::max(worst.value, e.value);
                worst.grad = std::max(worst.grad, e.grad);
            }
            qInfo("Kh %-6g patches %4d  worst value %.2e  gradient %.2e  at %s", Kh,
                  fast.nPatches(), worst.value, worst.grad, qPrintable(where));
            worstAll = std::max({worstAll, worst.value, worst.grad});
        }
        qInfo("%d points, worst %.2e", count, worstAll);
        QVERIFY(count > 3000);
        QVERIFY(worstAll <= 1e-6);
    }

    void nearSingularAndEdges()
    {
        // Points at the free-surface image singularity's doorstep (R down to 1e-9 h with
        // z + ζ = 0) and exactly on the floor, against the reference, the same 1e-6 rule;
        // the singular point itself and points outside the water are InputErrors.
        const double h = 12.0;
        for (double Kh : {0.01, 1.0, 6.0}) {
            const double K = Kh / h;
            const FiniteDepthGreen fast(K, h);
            for (double R : {1e-9, 1e-6, 1e-3, 0.1}) {
                for (const auto& zz : {std::pair{0.0, 0.0}, std::pair{-1e-7, 0.0},
                                       std::pair{-h, -h}, std::pair{0.0, -h}}) {
                    const Vec3 x(R * h, 0.0, zz.first), xi(0.0, 0.0, zz.second);
                    const Errors e = errorsOf(fast.evaluate(x, xi),
                                              finiteDepthGreenReference(x, xi, K, h), K, h);
                    QVERIFY2(e.value <= 1e-6 && e.grad <= 1e-6,
                             qPrintable(QString("Kh %1 R/h %2 z %3 zeta %4: %5 %6")
                                            .arg(Kh)
                                            .arg(R)
                                            .arg(zz.first)
                                            .arg(zz.second)
                                            .arg(e.value)
                                            .arg(e.grad)));
                }
            }
            QVERIFY_THROWS_EXCEPTION(InputError, fast.evaluate(Vec3(1, 2, 0), Vec3(1, 2, 0)));
            QVERIFY_THROWS_EXCEPTION(InputError, fast.evaluate(Vec3(1, 2, 0.01), Vec3(0, 0, -1)));
            QVERIFY_THROWS_EXCEPTION(InputError,
                                     fast.evaluate(Vec3(1, 2, -1), Vec3(0, 0, -h - 0.01)));
        }
        QVERIFY_THROWS_EXCEPTION(InputError, FiniteDepthGreen(-1.0, 10.0));
        QVERIFY_THROWS_EXCEPTION(InputError, FiniteDepthGreen(1.0, 0.0));
        QVERIFY_THROWS_EXCEPTION(InputError, FiniteDepthGreen(30.0, 10.0)); // Kh 300 > 200
    }

    void zeroFrequencyLimit()
    {
        // W(K) + (2/h)[ln(k0h/2) + γ] + iπ/h → W0 (finite_depth_green.h) as K → 0. The
        // remainder is O(Kh ln Kh)/h (the next terms of Y0, A0 and ĉ); measured coefficient
        // 0.5–2.4 for R/h <= 3: bound 4 Kh |ln Kh| / h, and the gradient's remainder falls
        // with K (ratio of Kh = 1e-6 to 1e-4 below 0.03, K ln K predicts 0.015).
        const double h = 10.0;
        const FiniteDepthGreen zero(0.0, h);
        for (const auto& p : {std::pair{0.5, -0.3}, std::pair{30.0, -10.0}, std::pair{3.0, 0.0}}) {
            const Vec3 x(p.first, 0.0, p.second), xi(0.0, 0.0, -2.0);
            const auto w0 = zero.evaluate(x, xi);
            double gradPrev = 0.0;
            for (double Kh : {1e-4, 1e-6, 1e-8}) {
                const FiniteDepthGreen g(Kh / h, h);
                const cd c(2.0 / h * (std::log(g.k0() * h / 2.0) + std::numbers::egamma), kPiD / h);
                const auto w = g.evaluate(x, xi);
                QVERIFY(std::abs(w.value + c - w0.value) <= 4.0 * Kh * std::abs(std::log(Kh)) / h);
                const double gd = (w.gradField - w0.gradField).norm();
                if (gradPrev > 0.0)
                    QVERIFY(gd < 0.03 * gradPrev);
                gradPrev = gd;
            }
        }
    }

    void deepWaterLimit()
    {
        // As h → ∞ at fixed K = 1 and points within a few wavelengths of the surface,
        // G_fd − G_deep = 1/r₂ + W − G_w → 0: measured like h⁻³ for the value and h⁻² for the
        // gradient (the net effect of the floor image and its reflections); at Kh = 160 the
        // value agrees with deepWaveGreen to < 1e-6 relative (measured 3e-8 – 4e-7) and each
        // doubling of h divides the difference by > 6 (value) and > 3 (gradient).
        const double K = 1.0;
        for (const auto& p : {std::pair{0.5, -0.3}, std::pair{3.0, -1.0}, std::pair{0.1, -0.01},
                              std::pair{8.0, -2.0}}) {
            const Vec3 x(p.first, 0.0, p.second), xi(0.0, 0.0, -0.2);
            double prevV = 0.0, prevG = 0.0;
            const WaveGreenValue d = deepWaveGreen(x, xi, K);
            for (double h : {40.0, 80.0, 160.0}) {
                const FiniteDepthGreen g(K, h);
                const auto w = g.evaluate(x, xi);
                const double r2 = std::hypot(p.first, p.second + xi.z() + 2.0 * h);
                const double dv = std::abs(w.value + 1.0 / r2 - d.value);
                const Vec3 dr(p.first, 0.0, p.second + xi.z() + 2.0 * h);
                const double dg =
                    (w.gradField - (dr / (r2 * r2 * r2)).cast<cd>() - d.gradField).norm();
                // (until the difference reaches the tables' accuracy, 1e-9 of |G_w|)
                if (prevV > 1e-8 * std::abs(d.value)) {
                    QVERIFY2(dv < prevV / 6.0,
                             qPrintable(QString("h %1: %2 %3").arg(h).arg(dv).arg(prevV)));
                    QVERIFY(dg < prevG / 3.0);
                }
                prevV = dv;
                prevG = dg;
            }
            QVERIFY(prevV < 1e-6 * std::abs(d.value));
        }
    }

    // ------------------------------------------------------------------ panel integrals
    void panelAgainstHams()
    {
        // HAMS: ∫_panel j (G − 1/r) dS at the centroid of panel i, h = 10 m, k0 = 1 and 2 1/m,
        // two 0.2 m squares at z = −0.5 (tests/data/hydro/hams_panel_integrals.csv; e^{−iωt}
        // there, so our value is the complex conjugate). G − 1/r = 1/r₁ + 1/r₂ + W: the image
        // terms are exact Rankine integrals at the field point mirrored in z = 0 and z = −h;
        // W by the centroid rule, as HAMS/Capytaine integrate FinGreen3D's reduced G (our own
        // rules pick it here too: image 1 m away, k0·radius <= 0.28). Off-diagonal entries:
        // |difference| / |HAMS| measured 1.29e-3 (k0 = 1) and 1.26e-3 (k0 = 2), nearly all of it
        // in the real part (imaginary parts agree to 1e-9 and 4e-5); our point value there is
        // checked to 1e-9
        // against two independent evaluations, so this is HAMS's accuracy: FinGreen3D truncates
        // its series (Pidcock's expansion at R/h = 0.02) at 1e-5 – 1e-6 per term, and Capytaine
        // compares with it at rtol 1e-3. Tolerance 2e-3. Diagonal (self) entries: the
        // imaginary part to 1e-3 only. HAMS's real part of the self entry is 1.13 (k0 = 1) and 1.33
        // (k0 = 2) per m² above ours, which three independent evaluations contradict: the reference
        // integral, its continuity in R (the off-diagonal entries, R = 0.2 m, agree) and the
        // deep-water value (at Kh = 10, G − 1/r₂ differs from the deep-water G by O(1/h³):
        // measured 2.4e-4, checked below to 1e-3, against HAMS's 80 %). FinGreen3D evaluates R = 0
        // by a separate expansion (Linton's, R/h < 5e-4).
        const std::vector<Vec3> v = {Vec3(-0.6, -0.2, -0.5), Vec3(-0.6, -0.4, -0.5),
                                     Vec3(-0.8, -0.4, -0.5), Vec3(-0.8, -0.2, -0.5),
                                     Vec3(-0.6, 0.0, -0.5),  Vec3(-0.8, 0.0, -0.5)};
        const std::vector<std::vector<Vec3>> faces = {{v[0], v[1], v[2], v[3]},
                                                      {v[4], v[0], v[3], v[5]}};
        const double h = 10.0;
        int checked = 0;
        for (const HamsRow& r : readHams()) {
            if (r.kase != "fd_k1" && r.kase != "fd_k2")
                continue;
            const double k0 = r.kase == "fd_k1" ? 1.0 : 2.0, K = k0 * std::tanh(k0 * h);
            const FiniteDepthGreen g(K, h);
            const auto& pj = faces[static_cast<std::size_t>(r.j)];
            const PanelGeometry gj = geometryOf(pj);
            const Vec3 x = geometryOf(faces[static_cast<std::size_t>(r.i)]).centroid;
            const cd w = g.evaluate(x, gj.centroid).value * gj.area;
            const double img1 =
                rankinePanelExact(Vec3(x.x(), x.y(), -x.z()), pj.data(), 4, gj).source;
            const double img2 =
                rankinePanelExact(Vec3(x.x(), x.y(), -2.0 * h - x.z()), pj.data(), 4, gj).source;
            const cd got = w + img1 + img2, want(r.re, -r.im);
            const QString msg = QString("%1 (%2,%3): %4%5i vs %6%7i")
                                    .arg(QString::fromStdString(r.kase))
                                    .arg(r.i)
                                    .arg(r.j)
                                    .arg(got.real(), 0, 'g', 10)
                                    .arg(got.imag(), 0, 'g', 10, QChar('+'))
                                    .arg(want.real(), 0, 'g', 10)
                                    .arg(want.imag(), 0, 'g', 10, QChar('+'));
            qInfo("%s  |difference| / |HAMS| = %.2e", qPrintable(msg),
                  std::abs(got - want) / std::abs(want));
            if (r.i != r.j)
                QVERIFY2(std::abs(got - want) < 2e-3 * std::abs(want), qPrintable(msg));
            else
                QVERIFY2(std::abs(got.imag() - want.imag()) < 1e-3 * std::abs(want.imag()),
                         qPrintable(msg));
            if (r.i == r.j && k0 == 1.0) {
                // The deep-water cross-check of the self value (point value at R = 0).
                const WaveGreenValue d = deepWaveGreen(x, x, K);
                const double r2 = 2.0 * h + 2.0 * x.z();
                const cd fd = g.evaluate(x, x).value + 1.0 / r2;
                QVERIFY2(std::abs(fd - d.value) < 1e-3 * std::abs(d.value),
                         qPrintable(QString("%1 vs deep %2").arg(fd.real()).arg(d.value.real())));
            }
            ++checked;
        }
        QCOMPARE(checked, 8);
    }

    void panelAgainstBruteForce()
    {
        // The panel rules against nested adaptive polar quadrature (1e-10) of the same kernel
        // about the foot of the free-surface image of x: a lid panel on z = 0 (x at the
        // centroid = self panel, at a vertex, outside near an edge, below it), a vertical
        // panel touching the floor (x on it, and near it), a floor panel at z = −h (x at its
        // centroid) and a submerged tilted quad seen from nearby. Tolerance 1e-6 of |∫W| for
        // the integral, 1e-5 (K + 1/h)|∫W| for the gradient (as the deep-water test).
        const double h = 6.0;
        for (double Kh : {0.3, 2.0, 7.0}) {
            const double K = Kh / h;
            const FiniteDepthGreen g(K, h);
            struct Case {
                std::vector<Vec3> panel;
                Vec3 x;
            };
            const std::vector<Vec3> lid = {Vec3(0, 0, 0), Vec3(0.4, 0, 0), Vec3(0.4, 0.4, 0),
                                           Vec3(0, 0.4, 0)};
            const std::vector<Vec3> wall = {Vec3(0, 0, -h), Vec3(0, 0.5, -h),
                                            Vec3(0, 0.5, -h + 0.5), Vec3(0, 0, -h + 0.5)};
            const std::vector<Vec3> floor = {Vec3(0, 0, -h), Vec3(0, 0.4, -h), Vec3(0.4, 0.4, -h),
                                             Vec3(0.4, 0, -h)};
            const std::vector<Vec3> tilted = {Vec3(0, 0, -1), Vec3(0.5, 0, -1.2),
                                              Vec3(0.5, 0.5, -1.1), Vec3(0, 0.5, -0.9)};
            const std::vector<Case> cases = {
                {lid, Vec3(0.2, 0.2, 0.0)},         {lid, Vec3(0.0, 0.0, 0.0)},
                {lid, Vec3(0.2, -0.05, 0.0)},       {lid, Vec3(0.13, 0.27, -0.02)},
                {wall, Vec3(0.0, 0.25, -h + 0.25)}, {wall, Vec3(0.1, 0.3, -h)},
                {floor, Vec3(0.2, 0.2, -h)},        {tilted, Vec3(0.3, 0.9, -1.3)}};
            for (const Case& c : cases) {
                const PanelGeometry gc = geometryOf(c.panel);
                // The far (centroid, 2 × 2) rules have their own documented error (up to 5e-3,
                // deep_green.h): this test checks the Gauss and singular rules.
                WavePanelOptions opt;
                opt.farFactor = 1e9;
                const auto num = g.panel(c.x, c.panel.data(), 4, gc, opt);
                // Lid panels: polar about the foot of the image point (the log singularity);
                // elsewhere W is smooth on the panel and the centroid serves.
                const bool onLid = c.panel[0].z() == 0.0;
                const Vec3 o = onLid ? Vec3(c.x.x(), c.x.y(), 0.0) : gc.centroid;
                auto comp = [&](int which) {
                    return polarIntegral(
                        o, c.panel, gc.normal,
                        [&](const Vec3& xi) {
                            const auto w = g.evaluate(c.x, xi);
                            const Vec3& n = gc.normal;
                            switch (which) {
                            case 0: return w.value.real();
                            case 1: return w.value.imag();
                            case 2: return w.gradField.x().real();
                            case 3: return w.gradField.z().real();
                            default:
                                return (-n.x() * w.gradField.x() - n.y() * w.gradField.y() +
                                        n.z() * w.dSourceZ)
                                    .real();
                            }
                        },
                        1e-10);
                };
                const double scale = std::abs(num.G);
                const double got[5] = {num.G.real(), num.G.imag(), num.gradField.x().real(),
                                       num.gradField.z().real(), num.dGdn.real()};
                for (int k = 0; k < 5; ++k) {
                    const double ref = comp(k);
                    const double tol = (k < 2 ? 1e-6 : 1e-5 * (K + 1.0 / h)) * scale;
                    QVERIFY2(std::abs(got[k] - ref) < tol,
                             qPrintable(QString("Kh %1 x=(%2,%3,%4) comp %5: %6 vs %7")
                                            .arg(Kh)
                                            .arg(c.x.x())
                                            .arg(c.x.y())
                                            .arg(c.x.z())
                                            .arg(k)
                                            .arg(got[k], 0, 'g', 12)
                                            .arg(ref, 0, 'g', 12)));
                }
            }
        }
    }
};

QTEST_GUILESS_MAIN(TestFiniteDepth)
#include "test_finite_depth.moc"
