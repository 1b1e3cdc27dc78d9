// Unit tests of core/hydro/green: Bessel/Struve functions, the deep-water wave term F(h, v),
// the wave Green function and its panel integrals, and the Rankine panel integrals.
// Every reference number's source and tolerance is stated beside it.
#include "hydro/green/bessel.h"
#include "hydro/green/deep_green.h"
#include "hydro/green/quadrature.h"
#include "hydro/green/rankine.h"
#include "hydro/green/wave_term.h"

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

namespace {
constexpr double kPiD = std::numbers::pi;

struct TableRow {
    double h, v, F, Fh, Fv;
};

std::vector<TableRow> readWaveTable()
{
    std::ifstream in(std::string(DAVIT_TEST_DATA) + "/hydro/green_wave_term_deep.csv");
    std::vector<TableRow> rows;
    std::string line;
    bool header = false;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#')
            continue;
        if (!header) {
            header = true; // h,v,F,dF_dh,dF_dv
            continue;
        }
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream ss(line);
        TableRow r;
        ss >> r.h >> r.v >> r.F >> r.Fh >> r.Fv;
        rows.push_back(r);
    }
    return rows;
}

// |a − b| <= max(rel·|b|, abs): the acceptance rule of the issue (1e-6 relative or 1e-8 abs).
bool close(double a, double b, double rel, double abs)
{
    return std::abs(a - b) <= std::max(rel * std::abs(b), abs);
}
double errorMeasure(double a, double b, double abs)
{
    return std::abs(a - b) / std::max(std::abs(b), abs);
}

PanelGeometry geometryOf(const std::vector<Vec3>& c)
{
    return computePanelGeometry(c.data(), static_cast<int>(c.size()));
}

// Brute-force ∫_S f dS over a flat polygon by nested adaptive quadrature in polar coordinates
// about the point o of the polygon's plane (triangle fan (o, p_k, p_k+1), signed).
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
        // Points A + s (B − A), s in [0,1]; polar: direction q(s), radius ρ from 0 to |q(s)|.
        // dS = ρ dρ dθ and dθ/ds = (A × B)·n / |q|².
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
} // namespace

class TestGreen : public QObject {
    Q_OBJECT
private slots:
    // ------------------------------------------------------------------ Bessel and Struve
    void besselKnownValues()
    {
        // Abramowitz & Stegun Tables 9.1 and 12.1 (x = 1, 10 digits); tolerance 1e-10.
        QVERIFY(close(besselJ0(1.0), 0.7651976866, 0, 1e-10));
        QVERIFY(close(besselJ1(1.0), 0.4400505857, 0, 1e-10));
        QVERIFY(close(besselY0(1.0), 0.0882569642, 0, 1e-10));
        QVERIFY(close(besselY1(1.0), -0.7812128213, 0, 1e-10));
        QVERIFY(close(struveH0(1.0), 0.5686566270, 0, 1e-10));
        QVERIFY(close(struveH1(1.0), 0.1984573362, 0, 1e-10));
        QVERIFY(close(reference::struveH0(1.0), 0.5686566270, 0, 1e-10));
        QVERIFY(close(reference::struveH1(1.0), 0.1984573362, 0, 1e-10));
    }
    void besselFastMatchesReference()
    {
        // Fast piecewise-Chebyshev/asymptotic versions against the slow reference on a dense
        // grid of [1e-6, 80] (both sides of the x = 2 and x = 30 switches). Stated accuracy of
        // bessel.h: 1e-12 relative, 1e-14 absolute near zeros; test at 2e-12 / 2e-14.
        double worst = 0.0;
        for (int i = 0; i <= 4000; ++i) {
            const double x = i == 0 ? 1e-6 : 80.0 * std::pow(i / 4000.0, 1.5);
            const double f[6] = {besselJ0(x), besselJ1(x), besselY0(x),
                                 besselY1(x), struveH0(x), struveH1(x)};
            const double r[6] = {reference::besselJ0(x), reference::besselJ1(x),
                                 reference::besselY0(x), reference::besselY1(x),
                                 reference::struveH0(x), reference::struveH1(x)};
            for (int k = 0; k < 6; ++k) {
                const double e = errorMeasure(f[k], r[k], 1e-2);
                worst = std::max(worst, e);
                if (e > 2e-12)
                    qWarning("fn %d x=%.17g fast %.17g ref %.17g", k, x, f[k], r[k]);
            }
        }
        qInfo("Bessel/Struve fast vs reference: max error %.2e", worst);
        // The combined J0, J1, Y0, Y1 call equals the single ones (same tables / expansions).
        for (double x : {1e-4, 0.5, 1.9, 2.1, 17.3, 29.99, 30.01, 55.0, 400.0}) {
            double j0, j1, y0, y1;
            besselJY01(x, j0, j1, y0, y1);
            QVERIFY(close(j0, besselJ0(x), 1e-14, 1e-15));
            QVERIFY(close(j1, besselJ1(x), 1e-14, 1e-15));
            QVERIFY(close(y0, besselY0(x), 1e-14, 1e-15));
            QVERIFY(close(y1, besselY1(x), 1e-14, 1e-15));
        }
        QVERIFY(worst < 2e-12);
    }

    // ------------------------------------------------------------------------- wave term
    void referenceMatchesSharedTable()
    {
        // ../shared/reference/green_wave_term_deep.csv (adaptive quadrature, stated ~1e-10).
        // The reference agrees to 1e-9 relative or 1e-10 absolute at 119 rows; at the row
        // (h, v) = (0.00125, −8.54) it differs by 8.5e-9, and that is the table's error: the
        // identity check below puts the
        // exact value at −e^{v}Ei(−v) − (h²/4)·F_vv/2 (Laplace's equation at h = 0,
        // F_hh = −F_vv/2), which the reference matches to 1e-12 and the table misses by 4e-9.
        const auto rows = readWaveTable();
        QCOMPARE(rows.size(), std::size_t(120));
        double worst = 0.0;
        for (const auto& r : rows) {
            const WaveTerm w = deepWaveTermReference(r.h, r.v);
            const double e = std::max({errorMeasure(w.F, r.F, 1e-1), errorMeasure(w.Fh, r.Fh, 1e-1),
                                       errorMeasure(w.Fv, r.Fv, 1e-1)});
            worst = std::max(worst, e);
            const double ea =
                std::max({std::abs(w.F - r.F), std::abs(w.Fh - r.Fh), std::abs(w.Fv - r.Fv)});
            const bool suspectRow = std::abs(r.h - 0.00124940624878) < 1e-12;
            if (suspectRow) {
                qInfo("h=%g v=%g (table row off, see below): difference %.2e", r.h, r.v, ea);
                QVERIFY(ea < 1e-8);
                continue;
            }
            QVERIFY(close(w.F, r.F, 1e-9, 1e-10));
            QVERIFY(close(w.Fh, r.Fh, 1e-9, 1e-10));
            QVERIFY(close(w.Fv, r.Fv, 1e-9, 1e-10));
        }
        qInfo("reference F vs shared table: max error %.2e", worst);
        {
            const double h = 0.00124940624878, v = -8.54127912855, a = -v;
            const double f0 = -std::exp(v) * std::expint(a);
            const double fv0 = f0 + 1.0 / a;        // F_v = F + 1/ρ at h = 0
            const double fvv = fv0 + 1.0 / (a * a); // ∂_v(1/ρ) = |v|/ρ³ = 1/a²
            const double expect = f0 + 0.5 * h * h * (-0.5 * fvv);
            QVERIFY(std::abs(deepWaveTermReference(h, v).F - expect) < 1e-11);
            QVERIFY(std::abs(-0.136389416999 - expect) > 3e-9); // the table's value
        }
    }
    void fastMatchesSharedTable()
    {
        // The acceptance rule: 1e-6 relative or 1e-8 absolute, F, Fh, Fv at all 120
        // points of the shared table.
        const auto rows = readWaveTable();
        double worst = 0.0;
        for (const auto& r : rows) {
            const WaveTerm w = deepWaveTerm(r.h, r.v);
            worst = std::max({worst, errorMeasure(w.F, r.F, 1e-2), errorMeasure(w.Fh, r.Fh, 1e-2),
                              errorMeasure(w.Fv, r.Fv, 1e-2)});
            QVERIFY2(close(w.F, r.F, 1e-6, 1e-8), qPrintable(QString("F at h=%1 v=%2: %3 vs %4")
                                                                 .arg(r.h)
                                                                 .arg(r.v)
                                                                 .arg(w.F, 0, 'g', 12)
                                                                 .arg(r.F, 0, 'g', 12)));
            QVERIFY2(close(w.Fh, r.Fh, 1e-6, 1e-8), qPrintable(QString("Fh at h=%1 v=%2: %3 vs %4")
                                                                   .arg(r.h)
                                                                   .arg(r.v)
                                                                   .arg(w.Fh, 0, 'g', 12)
                                                                   .arg(r.Fh, 0, 'g', 12)));
            QVERIFY(close(w.Fv, r.Fv, 1e-6, 1e-8));
        }
        qInfo("fast F vs shared table: max error (rel, abs below 1e-2) %.2e", worst);
    }
    void fastMatchesReferenceDensely()
    {
        // Random sample over the whole domain: ρ log-uniform in [1e-7, 1e3] (covers the inner
        // log-polar patches, the outer patches, the ρ = 30 switch and the asymptotics), angle
        // uniform, plus points on v = 0 (free surface) and h = 0 (vertical axis) and v tiny.
        // Same acceptance rule as the shared table: 1e-6 relative or 1e-8 absolute.
        std::mt19937_64 rng(12345);
        std::uniform_real_distribution<double> u01(0.0, 1.0);
        double worstF = 0, worstFh = 0, worstFv = 0;
        int n = 0;
        for (int i = 0; i < 3000; ++i) {
            const double rho = std::pow(10.0, -7.0 + 10.0 * u01(rng));
            double al = 0.5 * kPiD * u01(rng);
            if (i % 10 == 0)
                al = 0.5 * kPiD; // v = 0
            if (i % 10 == 1)
                al = 0.0; // h = 0
            if (i % 10 == 2)
                al = 0.5 * kPiD - 1e-6 * u01(rng); // v → 0⁻
            const double h = rho * std::sin(al), v = -rho * std::cos(al);
            const WaveTerm f = deepWaveTerm(h, v);
            const WaveTerm r = deepWaveTermReference(h, v);
            worstF = std::max(worstF, errorMeasure(f.F, r.F, 1e-2));
            worstFh = std::max(worstFh, errorMeasure(f.Fh, r.Fh, 1e-2));
            worstFv = std::max(worstFv, errorMeasure(f.Fv, r.Fv, 1e-2));
            const bool ok = close(f.F, r.F, 1e-6, 1e-8) && close(f.Fh, r.Fh, 1e-6, 1e-8) &&
                            close(f.Fv, r.Fv, 1e-6, 1e-8);
            if (!ok && n++ < 20)
                qWarning("h=%.10g v=%.10g: F %.12g/%.12g Fh %.12g/%.12g Fv %.12g/%.12g", h, v, f.F,
                         r.F, f.Fh, r.Fh, f.Fv, r.Fv);
        }
        qInfo("fast vs reference, 3000 random points: max error F %.2e Fh %.2e Fv %.2e", worstF,
              worstFh, worstFv);
        QCOMPARE(n, 0);
    }
    // The Bessel parts e^{v} J0(h), e^{v} J1(h) returned with the wave term (tabulated on the
    // same patches for ρ < 31) against e^{v} × the reference Bessel functions (libstdc++ /
    // series, ~1e-14), and the Green function built from them against one built from the
    // reference wave term and reference Bessel functions. Same sample and acceptance rule as
    // fastMatchesReferenceDensely: 1e-6 relative or 1e-8 absolute (G: times its scale 2K).
    void besselPartsMatchReference()
    {
        std::mt19937_64 rng(777);
        std::uniform_real_distribution<double> u01(0.0, 1.0);
        double worst0 = 0, worst1 = 0;
        int bad = 0;
        for (int i = 0; i < 3000; ++i) {
            const double rho = std::pow(10.0, -7.0 + 10.0 * u01(rng));
            double al = 0.5 * kPiD * u01(rng);
            if (i % 10 == 0)
                al = 0.5 * kPiD;
            if (i % 10 == 1)
                al = 0.0;
            const double h = rho * std::sin(al), v = -rho * std::cos(al);
            const WaveTermBessel b = deepWaveTermBessel(h, v);
            const WaveTerm w = deepWaveTerm(h, v);
            QCOMPARE(b.F, w.F); // the same evaluation
            QCOMPARE(b.Fh, w.Fh);
            const double e0 = std::exp(v) * reference::besselJ0(h);
            const double e1 = std::exp(v) * reference::besselJ1(h);
            worst0 = std::max(worst0, errorMeasure(b.eJ0, e0, 1e-2));
            worst1 = std::max(worst1, errorMeasure(b.eJ1, e1, 1e-2));
            if (!(close(b.eJ0, e0, 1e-6, 1e-8) && close(b.eJ1, e1, 1e-6, 1e-8)) && bad++ < 10)
                qWarning("h=%.10g v=%.10g: eJ0 %.12g/%.12g eJ1 %.12g/%.12g", h, v, b.eJ0, e0, b.eJ1,
                         e1);
        }
        qInfo("e^v J0, e^v J1 vs reference, 3000 random points: max error %.2e, %.2e", worst0,
              worst1);
        QCOMPARE(bad, 0);

        const double K = 0.8;
        const Vec3 xi(0.3, -0.2, -1.0);
        double worstG = 0;
        for (int i = 0; i < 500; ++i) {
            const Vec3 x(30.0 * (u01(rng) - 0.5), 30.0 * (u01(rng) - 0.5), -10.0 * u01(rng));
            const auto g = deepWaveGreen(x, xi, K);
            const double dx = x.x() - xi.x(), dy = x.y() - xi.y(), R = std::hypot(dx, dy);
            const double h = K * R, v = K * (x.z() + xi.z());
            const WaveTerm r = deepWaveTermReference(h, v);
            const double ev = std::exp(v), j0 = reference::besselJ0(h);
            const double j1 = reference::besselJ1(h);
            const std::complex<double> val(2 * K * r.F, -2 * kPiD * K * ev * j0);
            const std::complex<double> dR(2 * K * K * r.Fh, 2 * kPiD * K * K * ev * j1);
            const std::complex<double> dz(2 * K * K * r.Fv, -2 * kPiD * K * K * ev * j0);
            const std::complex<double> ref[4] = {val, dR * dx / R, dR * dy / R, dz};
            const std::complex<double> got[4] = {g.value, g.gradField.x(), g.gradField.y(),
                                                 g.gradField.z()};
            for (int k = 0; k < 4; ++k) {
                const double scale = k == 0 ? 2 * K : 2 * K * K;
                const double err = std::abs(got[k] - ref[k]);
                worstG = std::max(worstG, err / std::max(std::abs(ref[k]), 1e-2 * scale));
                QVERIFY2(err <= std::max(1e-6 * std::abs(ref[k]), 1e-8 * scale),
                         qPrintable(QString("component %1 at x = (%2, %3, %4): %5 vs %6")
                                        .arg(k)
                                        .arg(x.x())
                                        .arg(x.y())
                                        .arg(x.z())
                                        .arg(std::abs(got[k]))
                                        .arg(std::abs(ref[k]))));
            }
        }
        qInfo("deepWaveGreen vs reference construction, 500 points: max error %.2e", worstG);
    }
    void waveTermIdentities()
    {
        // (1) F(h, 0) = −(π/2)(H0(h) + Y0(h)) (Newman 1985), independent of the quadrature;
        // tolerance 1e-10 (reference) and 1e-7 relative (fast).
        for (double h : {0.05, 0.7, 2.0, 5.5, 13.0, 29.0, 45.0}) {
            const double exact = -0.5 * kPiD * (reference::struveH0(h) + reference::besselY0(h));
            QVERIFY(close(deepWaveTermReference(h, 0.0).F, exact, 1e-10, 1e-12));
            QVERIFY(close(deepWaveTerm(h, 0.0).F, exact, 1e-7, 1e-9));
        }
        // (2) F(0, v) = −e^{v} Ei(−v) (the integral with J0 = 1): Ei from std::expint.
        for (double v : {-0.01, -0.3, -2.0, -8.0, -25.0}) {
            const double exact = -std::exp(v) * std::expint(-v);
            QVERIFY(close(deepWaveTermReference(0.0, v).F, exact, 1e-10, 1e-13));
            QVERIFY(close(deepWaveTerm(0.0, v).F, exact, 1e-7, 1e-10));
        }
        // (3) Near the origin F + ln(ρ + |v|) → ln 2 − γ, with an O(ρ ln ρ) remainder.
        for (double al : {0.0, 0.7, 1.5707963267948966}) {
            const double rho = 1e-7;
            const double h = rho * std::sin(al), v = -rho * std::cos(al);
            const double lim = std::numbers::ln2 - std::numbers::egamma;
            QVERIFY(close(deepWaveTerm(h, v).F + std::log(rho + std::abs(v)), lim, 0, 1e-5));
            QVERIFY(
                close(deepWaveTermReference(h, v).F + std::log(rho + std::abs(v)), lim, 0, 1e-5));
        }
        // (4) Fh by central differences of the reference F (step 1e-4: error ~1e-8).
        for (auto [h, v] : {std::pair{0.3, -0.2}, {4.0, -0.05}, {12.0, -3.0}, {1.0, 0.0}}) {
            const double d = 1e-4;
            const double fd =
                (deepWaveTermReference(h + d, v).F - deepWaveTermReference(h - d, v).F) / (2 * d);
            QVERIFY(close(deepWaveTermReference(h, v).Fh, fd, 1e-6, 1e-7));
        }
        // (5) Domain errors throw InputError.
        QVERIFY_THROWS_EXCEPTION(InputError, deepWaveTerm(-1.0, -1.0));
        QVERIFY_THROWS_EXCEPTION(InputError, deepWaveTerm(1.0, 0.5));
        QVERIFY_THROWS_EXCEPTION(InputError, deepWaveTerm(std::nan(""), -1.0));
    }

    // --------------------------------------------------------------- wave Green function
    void waveGreenOutgoingAndHarmonic()
    {
        const double K = 0.8;
        // Far field: G_w = −2πiK e^{v}(J0 − iY0) + 2K S, S = −1/ρ − P1(|v|/ρ)/ρ² − ... the
        // non-oscillatory part (Newman 1985): at ρ = KR ≈ 400 |G_w − far + 2K/ρ| < 2K·2/ρ².
        {
            const Vec3 x(500.0, 0.0, -1.0), xi(0.0, 0.0, -2.0);
            const auto g = deepWaveGreen(x, xi, K);
            const double h = K * 500.0, ev = std::exp(K * -3.0);
            const double rho = std::hypot(h, K * 3.0);
            const std::complex<double> far =
                -2.0 * kPiD * std::complex<double>(0, 1) * K * ev *
                std::complex<double>(reference::besselJ0(h), -reference::besselY0(h));
            QVERIFY(std::abs(g.value - far + 2.0 * K / rho) < 4.0 * K / (rho * rho));
            // Outgoing with e^{iωt}: the phase decreases with R, d(arg G)/dR ≈ −K.
            // Outgoing with e^{iωt}: the phase of the wave part decreases with R,
            // d(arg)/dR = −K (+K would be incoming). The non-oscillatory 2K S is removed to
            // O(1/ρ²), leaving a phase-rate error < 0.03 K.
            const double rho2 = std::hypot(K * 500.1, K * 3.0);
            const auto g2 = deepWaveGreen(Vec3(500.1, 0, -1.0), xi, K);
            const double dphase =
                std::arg((g2.value + 2.0 * K / rho2) / (g.value + 2.0 * K / rho)) / 0.1;
            QVERIFY(std::abs(dphase + K) < 0.03 * K);
        }
        // ∇_x G_w against central differences (step 1e-5 m, error ~1e-9), and Laplace's
        // equation ΔG_w = 0 (second differences, step 1e-3: error ~1e-6 relative to K³).
        for (const Vec3& x : {Vec3(1.0, 0.5, -0.3), Vec3(3.0, -2.0, -0.01), Vec3(0.2, 0.1, -2.0),
                              Vec3(12.0, 30.0, -0.5)}) {
            const Vec3 xi(0.1, -0.2, -0.4);
            const auto g = deepWaveGreen(x, xi, K);
            std::complex<double> lap = -6.0 * g.value;
            for (int k = 0; k < 3; ++k) {
                Vec3 e = Vec3::Zero();
                e[k] = 1e-5;
                const auto fd =
                    (deepWaveGreen(x + e, xi, K).value - deepWaveGreen(x - e, xi, K).value) / 2e-5;
                QVERIFY(std::abs(fd - g.gradField[k]) < 1e-6 * K * K);
                e[k] = 1e-3;
                lap += deepWaveGreen(x + e, xi, K).value + deepWaveGreen(x - e, xi, K).value;
            }
            lap /= 1e-6;
            QVERIFY2(std::abs(lap) < 1e-4 * K * K * K,
                     qPrintable(QString("laplacian %1").arg(std::abs(lap))));
        }
        // Free-surface condition of the full G = 1/r + 1/r₁ + G_w at z = 0:
        // ∂G/∂z = K G, i.e. ∂G_w/∂z = K (2/r + G_w) (∂(1/r + 1/r₁)/∂z = 0 there). 1e-9 rel.
        {
            const Vec3 x(1.3, -0.4, 0.0), xi(0.0, 0.2, -0.7);
            const auto g = deepWaveGreen(x, xi, K);
            const double r = (x - xi).norm();
            const auto rhs = K * (2.0 / r + g.value);
            QVERIFY(std::abs(g.gradField.z() - rhs) < 1e-9 * std::abs(rhs));
        }
        // Symmetry G_w(x, ξ) = G_w(ξ, x).
        {
            const Vec3 a(1.0, 2.0, -0.5), b(-0.5, 0.3, -1.5);
            QVERIFY(std::abs(deepWaveGreen(a, b, K).value - deepWaveGreen(b, a, K).value) < 1e-14);
        }
    }

    // ------------------------------------------------------------------ panel integrals
    void wavePanelAgainstBruteForce()
    {
        const double K = 1.2;
        // A 0.4 m square lid panel on z = 0, x on z = 0: self (centroid), at a vertex, at an
        // edge midpoint, outside near an edge, and slightly below z = 0; then a submerged
        // tilted quad with x close to it. Reference: nested adaptive polar quadrature (1e-10)
        // of the same kernel about the foot of the image point. Tolerance 1e-6 of the panel's
        // |∫G| (accuracy of the singular rule).
        const std::vector<Vec3> lid = {Vec3(0, 0, 0), Vec3(0.4, 0, 0), Vec3(0.4, 0.4, 0),
                                       Vec3(0, 0.4, 0)};
        const PanelGeometry gl = geometryOf(lid);
        for (const Vec3& x :
             {Vec3(0.2, 0.2, 0.0), Vec3(0.0, 0.0, 0.0), Vec3(0.2, 0.0, 0.0), Vec3(0.2, -0.05, 0.0),
              Vec3(0.13, 0.27, -0.02), Vec3(0.6, 0.3, -0.1)}) {
            const auto num = deepWavePanel(x, lid.data(), 4, gl, K);
            const Vec3 o(x.x(), x.y(), 0.0);
            auto comp = [&](int which) {
                return polarIntegral(
                    o, lid, gl.normal,
                    [&](const Vec3& xi) {
                        const auto g = deepWaveGreen(x, xi, K);
                        switch (which) {
                        case 0: return g.value.real();
                        case 1: return g.value.imag();
                        case 2: return g.gradField.x().real();
                        case 3: return g.gradField.y().real();
                        default: return g.gradField.z().real(); // = ∂G/∂n_ξ for n = +z
                        }
                    },
                    1e-10);
            };
            const double scale = std::abs(num.G);
            const double ref[5] = {comp(0), comp(1), comp(2), comp(3), comp(4)};
            const double got[5] = {num.G.real(), num.G.imag(), num.gradField.x().real(),
                                   num.gradField.y().real(), num.gradField.z().real()};
            for (int k = 0; k < 5; ++k) {
                const double tol = (k < 2 ? 1e-6 : 1e-5 * K) * scale;
                QVERIFY2(std::abs(got[k] - ref[k]) < tol,
                         qPrintable(QString("x=(%1,%2,%3) comp %4: %5 vs %6")
                                        .arg(x.x())
                                        .arg(x.y())
                                        .arg(x.z())
                                        .arg(k)
                                        .arg(got[k], 0, 'g', 12)
                                        .arg(ref[k], 0, 'g', 12)));
            }
            QVERIFY(std::abs(num.dGdn - num.gradField.z()) < 1e-12 * (1 + std::abs(num.dGdn)));
        }
    }

    void wavePanelFarRules()
    {
        // A far panel (image distance > farFactor radii) integrated by the rule its K·radius
        // selects: centroid (K·r <= 0.25), 2 × 2 Gauss (<= 1), 3 × 3 Gauss (above), against
        // 12 × 12 Gauss points. Claim checked (deep_green.h): every rule used above the
        // centroid limit is at least twice as accurate as the centroid rule at its limit
        // K·r = 0.25 on the same geometry (measured: 7×). At the top of each range, where the
        // oscillation dominates the error, also the a-priori error of the rule on the factors
        // e^{K(z ± iR)} along the two panel directions, a = K·s/2 (s the side): 2-point Gauss
        // 2·0.0037·a⁴ (sin a/a − cos(a/√3)), 3-point 2·a⁶/15750 (sin a/a −
        // (4/9 + 5/9 cos(a√0.6))). Errors relative to |∫G| and |∫∂G/∂n|.
        const double s = 1.0; // 1 m square, tilted 30° about the x axis, centre 1.5 m deep
        const double c30 = std::cos(std::numbers::pi / 6), s30 = std::sin(std::numbers::pi / 6);
        std::vector<Vec3> quad;
        for (const auto& [u, w] : {std::pair{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}})
            quad.emplace_back(u * s, w * s * c30, -1.5 + w * s * s30);
        const PanelGeometry g = geometryOf(quad);
        WavePanelOptions refOpt;
        refOpt.farFactor = 1e9; // never "far": the Gauss branch with 12 points per direction
        refOpt.nearOrder = 12;
        const WavePanelOptions def;
        const Vec3 x(4.5 * g.radius + 0.3, 2.0 * g.radius, -0.5);
        QVERIFY((Vec3(x.x(), x.y(), -x.z()) - g.centroid).norm() > def.farFactor * g.radius);
        auto errors = [&](double kr) {
            const double K = kr / g.radius;
            const auto got = deepWavePanel(x, quad.data(), 4, g, K);
            const auto ref = deepWavePanel(x, quad.data(), 4, g, K, refOpt);
            return std::pair{std::abs(got.G - ref.G) / std::abs(ref.G),
                             std::abs(got.dGdn - ref.dGdn) / std::abs(ref.dGdn)};
        };
        const auto [cG, cN] = errors(def.farMaxKr);
        QVERIFY(cG > 1e-4 && cN > 1e-4); // the centroid rule's error is resolved by the reference
        for (const double kr : {0.26, 0.3, 0.5, 0.8, 1.0, 1.01, 1.2, 1.8}) {
            const auto [eG, eN] = errors(kr);
            const double a = 0.5 * (kr / g.radius) * s;
            double bound = 0.5 * std::min(cG, cN);
            if (kr == def.midMaxKr)
                bound = std::min(bound, 2.0 * 0.0037 * std::pow(a, 4));
            if (kr == 1.8)
                bound = std::min(bound, 2.0 * std::pow(a, 6) / 15750.0);
            QVERIFY2(eG < bound && eN < bound,
                     qPrintable(QString("K·r = %1: error G %2, dG/dn %3, bound %4")
                                    .arg(kr)
                                    .arg(eG, 0, 'g', 3)
                                    .arg(eN, 0, 'g', 3)
                                    .arg(bound, 0, 'g', 3)));
        }
    }

    // --------------------------------------------------------------------------- Rankine
    void rankineHams()
    {
        // HAMS values embedded in Capytaine's consistency test (hams_panel_integrals.csv):
        // ∫_{panel j} 1/r dS at the centroid of panel i, two 0.2 m squares in z = −0.5.
        // Published tolerance rtol 1e-3; the exact formula agrees to 1e-12.
        const Vec3 v0(-0.6, -0.2, -0.5), v1(-0.6, -0.4, -0.5), v2(-0.8, -0.4, -0.5),
            v3(-0.8, -0.2, -0.5), v4(-0.6, 0.0, -0.5), v5(-0.8, 0.0, -0.5);
        const std::vector<Vec3> f0 = {v0, v1, v2, v3}, f1 = {v4, v0, v3, v5};
        const PanelGeometry g0 = geometryOf(f0), g1 = geometryOf(f1);
        QVERIFY(std::abs(rankinePanel(g0.centroid, f0.data(), 4, g0).source - 0.70509886961563439) <
                1e-12);
        QVERIFY(std::abs(rankinePanel(g0.centroid, f1.data(), 4, g1).source - 0.20760994718095135) <
                1e-12);
        QVERIFY(std::abs(rankinePanel(g1.centroid, f0.data(), 4, g0).source - 0.20760994718095122) <
                1e-12);
        QVERIFY(std::abs(rankinePanel(g1.centroid, f1.data(), 4, g1).source - 0.70509886961563462) <
                1e-12);
    }
    void rankineAgainstQuadrature()
    {
        // A non-planar-free general quad and a triangle; points near (on the plane, above the
        // interior, near a vertex, beside an edge) and far. Reference: nested adaptive polar
        // quadrature about the foot point (1e-12). Exact formulas: 1e-10 relative.
        const std::vector<std::vector<Vec3>> panels = {
            {Vec3(0, 0, 0), Vec3(1.0, 0.1, 0.2), Vec3(1.1, 0.9, 0.3), Vec3(-0.1, 0.8, 0.1)},
            {Vec3(0.2, 0.1, -1.0), Vec3(0.1, 0.9, -1.2), Vec3(-0.5, 0.3, -1.1)}};
        for (const auto& pan : panels) {
            const PanelGeometry g = geometryOf(pan);
            std::vector<Vec3> p;
            for (const auto& c : pan)
                p.push_back(c - g.normal.dot(c - g.centroid) * g.normal);
            const Vec3 c = g.centroid, n = g.normal;
            const Vec3 t1 = (p[1] - p[0]).normalized(), t2 = n.cross(t1);
            for (const Vec3& x : {Vec3(c + 0.3 * n), Vec3(c + 0.1 * t1 - 0.2 * t2),
                                  Vec3(p[0] + 0.05 * n + 0.01 * t1), Vec3(c + 1.5 * t2 - 0.4 * n),
                                  Vec3(c + 3.0 * t1 + 2.0 * n), Vec3(c + 0.02 * n + 0.2 * t1)}) {
                const Vec3 o = x - n.dot(x - c) * n;
                const auto ex = rankinePanelExact(x, pan.data(), static_cast<int>(pan.size()), g);
                const double src = polarIntegral(
                    o, p, n, [&](const Vec3& xi) { return 1.0 / (x - xi).norm(); }, 1e-12);
                // On the panel's plane the dipole is the principal value 0 (no quadrature).
                const bool inPlane = std::abs(n.dot(x - c)) < 1e-14;
                const double dip =
                    inPlane ? 0.0
                            : polarIntegral(
                                  o, p, n,
                                  [&](const Vec3& xi) {
                                      return n.dot(x - xi) / std::pow((x - xi).norm(), 3);
                                  },
                                  1e-12);
                QVERIFY2(std::abs(ex.source - src) < 1e-10 * std::abs(src),
                         qPrintable(QString("source %1 vs %2")
                                        .arg(ex.source, 0, 'g', 15)
                                        .arg(src, 0, 'g', 15)));
                QVERIFY2(std::abs(ex.dipole - dip) < 1e-10 * (std::abs(dip) + 1e-3),
                         qPrintable(QString("dipole %1 vs %2")
                                        .arg(ex.dipole, 0, 'g', 15)
                                        .arg(dip, 0, 'g', 15)));
                // Gradient: Richardson-extrapolated central differences (steps 1e-4, 5e-5; error
                // ~1e-11) of the exact source, which was checked against quadrature above. (Polar
                // quadrature of the 1/r² kernel is less accurate than this near the panel, and in
                // the plane the tangential gradient is a principal value.)
                for (int k = 0; k < 3; ++k) {
                    const int m = static_cast<int>(pan.size());
                    auto fd = [&](double step) {
                        Vec3 e = Vec3::Zero();
                        e[k] = step;
                        return (rankinePanelExact(x + e, pan.data(), m, g).source -
                                rankinePanelExact(x - e, pan.data(), m, g).source) /
                               (2 * step);
                    };
                    const double gk = (4.0 * fd(5e-5) - fd(1e-4)) / 3.0;
                    QVERIFY2(std::abs(ex.sourceGradient[k] - gk) < 1e-9 * ex.sourceGradient.norm(),
                             qPrintable(QString("grad %1: %2 vs %3")
                                            .arg(k)
                                            .arg(ex.sourceGradient[k], 0, 'g', 15)
                                            .arg(gk, 0, 'g', 15)));
                }
                // And the normal component is −dipole (∂/∂z ∫1/r = −∫ z/r³), exactly.
                QVERIFY(std::abs(n.dot(ex.sourceGradient) + ex.dipole) < 1e-12);
            }
        }
    }
    void rankineMultipoleAccuracy()
    {
        // Multipole (far) against exact at distances 5..50 panel radii: the quadrupole
        // expansion's error falls like (radius/d)³; stated bound 0.3 (radius/d)³ relative.
        const std::vector<Vec3> pan = {Vec3(0, 0, 0), Vec3(1.0, 0.1, 0.0), Vec3(1.2, 0.9, 0.0),
                                       Vec3(-0.1, 0.7, 0.0)};
        const PanelGeometry g = geometryOf(pan);
        std::mt19937_64 rng(7);
        std::normal_distribution<double> nd;
        double worst = 0.0;
        for (int i = 0; i < 400; ++i) {
            const Vec3 dir = Vec3(nd(rng), nd(rng), nd(rng)).normalized();
            const double d = g.radius * (5.0 + 45.0 * (i % 20) / 19.0);
            const Vec3 x = g.centroid + d * dir;
            const auto ex = rankinePanelExact(x, pan.data(), 4, g);
            const auto mp = rankinePanel(x, pan.data(), 4, g, 1.0);
            const double bound = std::pow(g.radius / d, 3);
            const double es = std::abs(mp.source - ex.source) / std::abs(ex.source);
            const double eg =
                (mp.sourceGradient - ex.sourceGradient).norm() / ex.sourceGradient.norm();
            const double ed = std::abs(mp.dipole - ex.dipole) / (ex.sourceGradient.norm());
            worst = std::max({worst, es / bound, eg / bound, ed / bound});
        }
        qInfo("Rankine multipole: max error / (radius/d)^3 = %.3f", worst);
        QVERIFY(worst < 0.3);
    }
    void rankineSolidAngleClosedSurface()
    {
        // Σ dipole over a closed surface with outward normals = −4π inside, 0 outside, −2π at
        // a point on a face (principal value of the self panel is 0). Cube of side 1 made of
        // 6×3×3 panels; identity exact, tolerance 1e-12.
        std::vector<std::vector<Vec3>> panels;
        const int m = 3;
        for (int axis = 0; axis < 3; ++axis)
            for (int side = 0; side < 2; ++side)
                for (int i = 0; i < m; ++i)
                    for (int j = 0; j < m; ++j) {
                        std::vector<Vec3> q(4);
                        const double s0 = double(i) / m, s1 = double(i + 1) / m;
                        const double t0 = double(j) / m, t1 = double(j + 1) / m;
                        const double uv[4][2] = {{s0, t0}, {s1, t0}, {s1, t1}, {s0, t1}};
                        for (int k = 0; k < 4; ++k) {
                            Vec3 pnt;
                            pnt[axis] = side;
                            pnt[(axis + 1) % 3] = uv[k][0];
                            pnt[(axis + 2) % 3] = uv[k][1];
                            q[k] = pnt;
                        }
                        // Counter-clockwise about the outward normal (+axis for side 1).
                        if (side == 0)
                            std::swap(q[1], q[3]);
                        panels.push_back(q);
                    }
        auto total = [&](const Vec3& x, double nearFactor) {
            double s = 0.0;
            for (const auto& q : panels) {
                const PanelGeometry g = geometryOf(q);
                s += rankinePanel(x, q.data(), 4, g, nearFactor).dipole;
            }
            return s;
        };
        // Orientation check: every outward normal points away from the cube centre.
        for (const auto& q : panels) {
            const PanelGeometry g = geometryOf(q);
            QVERIFY(g.normal.dot(g.centroid - Vec3(0.5, 0.5, 0.5)) > 0);
        }
        // Exact formulas everywhere (nearFactor 0): the identity holds to round-off.
        QVERIFY(std::abs(total(Vec3(0.3, 0.6, 0.45), 0) + 4 * kPiD) < 1e-12);
        QVERIFY(std::abs(total(Vec3(0.99, 0.01, 0.5), 0) + 4 * kPiD) < 1e-12);
        QVERIFY(std::abs(total(Vec3(1.7, 0.2, -0.3), 0)) < 1e-12);
        QVERIFY(std::abs(total(Vec3(40.0, 10.0, 3.0), 0)) < 1e-12);
        QVERIFY(std::abs(total(Vec3(0.5, 0.5, 1.0), 0) + 2 * kPiD) < 1e-12); // centre of a panel
        QVERIFY(std::abs(total(Vec3(1.0, 0.2, 0.9), 0) + 2 * kPiD) < 1e-12); // off-centre
        // Default near factor: panels beyond 5 radii use the quadrupole expansion, whose error
        // (< 0.3 (radius/d)³ of each term, rankineMultipoleAccuracy) leaves < 1e-4 here.
        QVERIFY(std::abs(total(Vec3(0.99, 0.01, 0.5), kRankineNearFactor) + 4 * kPiD) < 1e-4);
        QVERIFY(std::abs(total(Vec3(1.7, 0.2, -0.3), kRankineNearFactor)) < 1e-4);
    }
};

QTEST_APPLESS_MAIN(TestGreen)
#include "test_green.moc"
