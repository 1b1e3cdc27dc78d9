// Floating hemisphere, deep water, ~1000 wet panels (issue 4 done-when):
//  - surge A, B vs Hulme (1982) within 1 % (tests/data/hydro/hulme1982_hemisphere_surge.csv);
//  - heave A, B vs WAMIT (wamit_hemisphere_a5_h50.csv, ka >= 0.3) within 1 %;
//  - Froude-Krylov vs the analytic file within 0.5 %;
//  - Haskind vs direct diffraction within 2 %; A, B symmetric within 1e-3;
//  - limits: A11(0) = A33(∞) = 0.5 ρ(2/3)πa³ exactly (sphere translating in unbounded fluid,
//    double-body images), A11(∞) vs WAMIT's ω -> ∞ value 0.27388 within 1 %;
//  - lids change nothing at regular frequencies (0.5 %), symmetry changes nothing (1e-8).
// Percentages are relative to the reference value, except for B at small ka where the
// reference is tiny: there 1 % of the largest value of that curve in the compared range.
// Two reference caveats (printed, see the report of the solver):
//  - Hulme's A11n = 0.6682 at ka = 0.7 sits 1.5 % above the smooth curve of its own
//    neighbours and above WAMIT's surge (0.6597 at ka = 0.665, 0.6405 at 0.805); every other
//    Hulme point agrees with us within 0.2 %. It is treated as a transcription slip of the
//    copied table (0.6582?) and compared at 2 %; surge is also checked against WAMIT at 1 %.
//  - WAMIT's depth is 50 m: for ka < 0.4 (kh < 4) the group velocity differs from deep water
//    by 2kh/sinh 2kh = 1.1 .. 2.3 %, so heave there is compared at 2 %; ka >= 0.4 at 1 %.
#include "bem_test_meshes.h"
#include "csv_table.h"

#include "base/feedback.h"
#include "base/units.h"
#include "hydro/bem/solver.h"

#include <QtTest>

#include <cmath>
#include <set>

using namespace davit;

namespace {

constexpr double kA = 5.0; // radius, m (the WAMIT case)

HydroBody hemisphereBody(bool lid)
{
    HydroBody b;
    b.name = "hemisphere";
    b.mesh = test::hemisphere(kA, 48, 20, lid ? 10 : 0); // 960 wet panels
    return b;
}

double omegaOfKa(double ka, double g)
{
    return std::sqrt(ka / kA * g);
}

} // namespace

class TestHemisphere : public QObject {
    Q_OBJECT
    HydroDatabase m_db;
    std::vector<double> m_ka;

private slots:
    void initTestCase()
    {
        // ka of the Hulme table (surge) and of the WAMIT rows used for heave.
        m_ka = {0.3, 0.5, 0.7, 0.9, 1.0, 1.2, 1.4, 2.0};
        const auto wamit = test::readCsv(DAVIT_TEST_DATA "/hydro/wamit_hemisphere_a5_h50.csv");
        const int cKa = wamit.column("ka");
        for (const auto& row : wamit.rows)
            if (std::isfinite(row[static_cast<std::size_t>(cKa)]) &&
                row[static_cast<std::size_t>(cKa)] >= 0.3 &&
                row[static_cast<std::size_t>(cKa)] <= 3.5)
                m_ka.push_back(row[static_cast<std::size_t>(cKa)]);
        HydroOptions opt;
        for (double ka : m_ka)
            opt.omegas.push_back(omegaOfKa(ka, opt.g));
        opt.headings = {0.0, degToRad(30.0)};
        NullFeedback fb;
        m_db = solveHydro({hemisphereBody(true)}, opt, fb);
        QCOMPARE(m_db.frequencies.size(),
                 std::set<double>(opt.omegas.begin(), opt.omegas.end()).size());
        for (const auto& f : m_db.frequencies)
            QVERIFY2(f.ok, f.failure.c_str());
        qInfo("symmetry: %s, unknowns %d, Rankine %.2f s, total %.2f s for %d frequencies",
              m_db.symmetry.c_str(), m_db.nUnknowns, m_db.timings.rankine, m_db.timings.total,
              m_db.timings.nFrequencies);
    }

    const HydroFrequencyResult& at(double ka)
    {
        const double w = omegaOfKa(ka, m_db.g);
        for (const auto& f : m_db.frequencies)
            if (std::abs(f.omega - w) < 1e-9 * w)
                return f;
        throw std::runtime_error("frequency not solved");
    }

    void surgeAgreesWithHulme()
    {
        const auto t = test::readCsv(DAVIT_TEST_DATA "/hydro/hulme1982_hemisphere_surge.csv");
        const double m0 = m_db.rho * 2.0 / 3.0 * kPi * std::pow(kA, 3);
        double worstA = 0, worstB = 0, bScale = 0.406; // largest B11n of the table (ka 1.4)
        for (const auto& row : t.rows) {
            const double ka = row[0];
            if (std::find(m_ka.begin(), m_ka.end(), ka) == m_ka.end())
                continue;
            const auto& f = at(ka);
            const double a = f.addedMass(0, 0) / m0;
            const double b = f.damping(0, 0) / (m0 * f.omega);
            const double ea = std::abs(a - row[1]) / row[1];
            if (ka == 0.7)
                QVERIFY(ea < 0.02); // see the header: suspected slip in the copied table
            else
                worstA = std::max(worstA, ea);
            qInfo("ka %.2f  A11n %.4f (Hulme %.4f, %+.2f %%)  B11n %.4f (Hulme %.4f)", ka, a,
                  row[1], 100 * (a - row[1]) / row[1], b, row[2]);
            if (std::isfinite(row[2])) {
                const double eb = std::abs(b - row[2]) / std::max(row[2], bScale);
                worstB = std::max(worstB, eb);
            }
        }
        qInfo("surge: worst A %.3f %%, worst B %.3f %% (of max(B, 0.406))", 100 * worstA,
              100 * worstB);
        QVERIFY(worstA < 0.01);
        QVERIFY(worstB < 0.01);
    }

    void heaveAgreesWithWamit()
    {
        const auto t = test::readCsv(DAVIT_TEST_DATA "/hydro/wamit_hemisphere_a5_h50.csv");
        const int cKa = t.column("ka"), cA = t.column("A33n"), cB = t.column("B33n");
        const double m0 = m_db.rho * 2.0 / 3.0 * kPi * std::pow(kA, 3);
        double bMax = 0;
        for (const auto& row : t.rows)
            if (row[static_cast<std::size_t>(cKa)] >= 0.3)
                bMax = std::max(bMax, row[static_cast<std::size_t>(cB)]);
        double worstA = 0, worstB = 0;
        for (const auto& row : t.rows) {
            const double ka = row[static_cast<std::size_t>(cKa)];
            if (!std::isfinite(ka) || ka < 0.3 || ka > 3.5)
                continue;
            const auto& f = at(ka);
            const double a = f.addedMass(2, 2) / m0, b = f.damping(2, 2) / (m0 * f.omega);
            const double ra = row[static_cast<std::size_t>(cA)],
                         rb = row[static_cast<std::size_t>(cB)];
            const double depthAllowance = ka < 0.4 ? 2.0 : 1.0; // see the header
            worstA = std::max(worstA, std::abs(a - ra) / ra / depthAllowance);
            worstB = std::max(worstB, std::abs(b - rb) / std::max(rb, bMax) / depthAllowance);
            // Surge against WAMIT as well (independent of the Hulme table).
            const double a1 = f.addedMass(0, 0) / m0, b1 = f.damping(0, 0) / (m0 * f.omega);
            const double ra1 = row[static_cast<std::size_t>(t.column("A11n"))];
            const double rb1 = row[static_cast<std::size_t>(t.column("B11n"))];
            worstA = std::max(worstA, std::abs(a1 - ra1) / ra1 / depthAllowance);
            worstB = std::max(worstB, std::abs(b1 - rb1) / std::max(rb1, 0.40) / depthAllowance);
            qInfo("ka %.3f  A11n %.4f (WAMIT %.4f, %+.2f %%)  B11n %.4f (WAMIT %.4f)", ka, a1, ra1,
                  100 * (a1 - ra1) / ra1, b1, rb1);
            qInfo("ka %.3f  A33n %.4f (WAMIT %.4f, %+.2f %%)  B33n %.4f (WAMIT %.4f, %+.2f %%)", ka,
                  a, ra, 100 * (a - ra) / ra, b, rb, 100 * (b - rb) / rb);
        }
        qInfo("heave+surge vs WAMIT: worst A %.3f %%, worst B %.3f %% of tolerance units (of "
              "max(B, %.3f))",
              100 * worstA, 100 * worstB, bMax);
        QVERIFY(worstA < 0.01);
        QVERIFY(worstB < 0.01);
    }

    void froudeKrylovAgreesWithAnalytic()
    {
        const auto t = test::readCsv(DAVIT_TEST_DATA "/hydro/froude_krylov_hemisphere_deep.csv");
        const double f0 = m_db.rho * m_db.g * kPi * kA * kA;
        double worst = 0;
        int compared = 0;
        for (const auto& row : t.rows) {
            const double ka = row[0];
            if (std::find(m_ka.begin(), m_ka.end(), ka) == m_ka.end())
                continue;
            const auto& f = at(ka);
            // Heading 0: heave FK real (in phase with the crest at the origin), surge leads 90°.
            const std::complex<double> f3 = f.froudeKrylov(2, 0) / f0,
                                       f1 = f.froudeKrylov(0, 0) / f0;
            const double e3 = std::abs(f3 - row[1]) / std::abs(row[1]);
            const double e1 = std::abs(f1 - std::complex<double>(0, row[2])) / row[2];
            worst = std::max({worst, e1, e3});
            ++compared;
            qInfo("ka %.2f  F3n %.5f%+.5fi (%.5f)  F1n %.5f%+.5fi (i %.5f)", ka, f3.real(),
                  f3.imag(), row[1], f1.real(), f1.imag(), row[2]);
        }
        QVERIFY(compared >= 5);
        qInfo("Froude-Krylov worst %.3f %%", 100 * worst);
        QVERIFY(worst < 0.005);
    }

    void identities()
    {
        qInfo("Haskind %.3g, A asym %.3g, B asym %.3g, B min eig ratio %.3g",
              m_db.checks.haskindMaxRelError, m_db.checks.addedMassAsymmetry,
              m_db.checks.dampingAsymmetry, m_db.checks.dampingMinEigenRatio);
        QVERIFY(m_db.checks.haskindMaxRelError < 0.02);
        QVERIFY(m_db.checks.addedMassAsymmetry < 1e-3);
        QVERIFY(m_db.checks.dampingAsymmetry < 1e-3);
        QVERIFY(m_db.checks.dampingMinEigenRatio > -1e-3);
        // Damping positive in every mode that radiates (the sign check of the whole chain).
        for (const auto& f : m_db.frequencies)
            for (int i : {0, 1, 2, 4})
                QVERIFY(f.damping(i, i) > 0);
    }

    void limits()
    {
        const double m0 = m_db.rho * 2.0 / 3.0 * kPi * std::pow(kA, 3);
        QCOMPARE(m_db.addedMassZero.rows(), 6);
        const double a110 = m_db.addedMassZero(0, 0) / m0;
        const double a33i = m_db.addedMassInfinity(2, 2) / m0;
        const double a11i = m_db.addedMassInfinity(0, 0) / m0;
        qInfo("A11(0) %.4f (0.5), A33(inf) %.4f (0.5), A11(inf) %.4f (WAMIT 0.27388)", a110, a33i,
              a11i);
        QVERIFY(std::abs(a110 - 0.5) < 0.005);
        QVERIFY(std::abs(a33i - 0.5) < 0.005);
        QVERIFY(std::abs(a11i - 0.27388) < 0.01 * 0.27388);
    }

    void finiteDepthAgreesWithWamitAtItsDepth()
    {
        // WAMIT's own depth, h = 50 m = 10 a, over the long-wave rows where depth matters
        // (T = 7 … 40 s: ka = 0.41 … 0.036, kh = 4.1 … 0.36; there the deep-water solve needs
        // the 2 % allowance above and misses heave B by up to 12 % at T = 40 s): surge and
        // heave A, B and |X3| within 1 % (B of max(B, the curve's largest B in the window)),
        // the surge ω -> 0 limit (a true limit at finite depth; WAMIT's heave "ω = 0" value is a
        // regularisation of the −ln ω divergence with WAMIT's own constant, not compared) and
        // the ω -> ∞ limits within 1 %. B33n tends to 3πa/8h = 0.1178 as kh -> 0
        // (B33 -> ρω(πa²)²/4h, hydro/bem/solver.h), which WAMIT's last rows approach (0.1242 at
        // kh = 0.36).
        const auto t = test::readCsv(DAVIT_TEST_DATA "/hydro/wamit_hemisphere_a5_h50.csv");
        const int cT = t.column("T_s"), cK = t.column("k_per_m");
        const double h = 50.0;
        HydroOptions opt;
        opt.depth = h;
        opt.headings = {0.0};
        std::vector<const std::vector<double>*> rows;
        for (const auto& row : t.rows) {
            const double T = row[static_cast<std::size_t>(cT)];
            for (double want : {7.0, 8.0, 9.0, 10.0, 12.0, 14.0, 17.0, 20.0, 25.0, 30.0, 40.0})
                if (std::abs(T - want) < 1e-9) {
                    rows.push_back(&row);
                    opt.omegas.push_back(2 * kPi / T);
                }
        }
        QCOMPARE(rows.size(), std::size_t(11));
        NullFeedback fb;
        const HydroDatabase db = solveHydro({hemisphereBody(true)}, opt, fb);
        const double m0 = db.rho * 2.0 / 3.0 * kPi * std::pow(kA, 3);
        const double f0 = db.rho * db.g * kPi * kA * kA;
        double bMax1 = 0, bMax3 = 0;
        for (const auto* row : rows) {
            bMax1 = std::max(bMax1, (*row)[static_cast<std::size_t>(t.column("B11n"))]);
            bMax3 = std::max(bMax3, (*row)[static_cast<std::size_t>(t.column("B33n"))]);
        }
        double worst = 0;
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const auto& row = *rows[rows.size() - 1 - i]; // ascending ω = descending T
            const auto& f = db.frequencies[i];
            QVERIFY2(f.ok, f.failure.c_str());
            // The wave number of the file is that of the dispersion relation at 50 m.
            const double k = row[static_cast<std::size_t>(cK)];
            QVERIFY(std::abs(k * std::tanh(k * h) / (f.omega * f.omega / db.g) - 1.0) < 1e-5);
            auto col = [&](const char* c) { return row[static_cast<std::size_t>(t.column(c))]; };
            const double a1 = f.addedMass(0, 0) / m0, b1 = f.damping(0, 0) / (m0 * f.omega);
            const double a3 = f.addedMass(2, 2) / m0, b3 = f.damping(2, 2) / (m0 * f.omega);
            const double x3 = std::abs(f.excitation()(2, 0)) / f0;
            const double e = std::max({std::abs(a1 / col("A11n") - 1.0),
                                       std::abs(b1 - col("B11n")) / std::max(col("B11n"), bMax1),
                                       std::abs(a3 / col("A33n") - 1.0),
                                       std::abs(b3 - col("B33n")) / std::max(col("B33n"), bMax3),
                                       std::abs(x3 / col("X3n") - 1.0)});
            worst = std::max(worst, e);
            qInfo("h 50 m, T %4.1f s (ka %.3f, kh %.2f): A11n %.4f (%.4f) B11n %.5f (%.5f) A33n "
                  "%.4f (%.4f) B33n %.4f (%.4f) X3n %.4f (%.4f)",
                  2 * kPi / f.omega, k * kA, k * h, a1, col("A11n"), b1, col("B11n"), a3,
                  col("A33n"), b3, col("B33n"), x3, col("X3n"));
        }
        const double a110 = db.addedMassZero(0, 0) / m0, a11i = db.addedMassInfinity(0, 0) / m0,
                     a33i = db.addedMassInfinity(2, 2) / m0;
        qInfo("h 50 m: A11(0) %.5f (WAMIT 0.50011), A11(inf) %.5f (0.27388), A33(inf) %.5f "
              "(0.50005); worst of the rows %.3f %%",
              a110, a11i, a33i, 100 * worst);
        QVERIFY2(worst < 0.01, qPrintable(QString::number(worst)));
        QVERIFY(std::abs(a110 / 0.50011 - 1.0) < 0.01);
        QVERIFY(std::abs(a11i / 0.27388 - 1.0) < 0.01);
        QVERIFY(std::abs(a33i / 0.50005 - 1.0) < 0.01);
    }

    void lidsAndSymmetryChangeNothingAtRegularFrequencies()
    {
        HydroOptions opt;
        opt.omegas = {omegaOfKa(0.5, opt.g), omegaOfKa(1.0, opt.g), omegaOfKa(2.0, opt.g)};
        opt.headings = {0.0, degToRad(30.0)};
        opt.computeLimits = false;
        NullFeedback fb;
        opt.useSymmetry = false;
        const HydroDatabase full = solveHydro({hemisphereBody(true)}, opt, fb);
        QCOMPARE(full.symmetry, std::string("none"));
        opt.useLids = false;
        opt.useSymmetry = true;
        const HydroDatabase noLid = solveHydro({hemisphereBody(false)}, opt, fb);
        for (std::size_t f = 0; f < opt.omegas.size(); ++f) {
            const auto& a = full.frequencies[f];
            const auto& ref = at(opt.omegas[f] * opt.omegas[f] / opt.g * kA);
            // Symmetry reduction is exact algebra: 1e-8 of the matrix scale.
            QVERIFY((a.addedMass - ref.addedMass).cwiseAbs().maxCoeff() <
                    1e-8 * ref.addedMass.cwiseAbs().maxCoeff());
            QVERIFY((a.damping - ref.damping).cwiseAbs().maxCoeff() <
                    1e-8 * ref.damping.cwiseAbs().maxCoeff());
            QVERIFY((a.diffraction - ref.diffraction.leftCols(2)).cwiseAbs().maxCoeff() <
                    1e-8 * ref.diffraction.cwiseAbs().maxCoeff());
            const auto& b = noLid.frequencies[f];
            for (int i : {0, 2, 4}) {
                const double ea =
                    std::abs(b.addedMass(i, i) - a.addedMass(i, i)) / std::abs(a.addedMass(i, i));
                const double eb =
                    std::abs(b.damping(i, i) - a.damping(i, i)) / std::abs(a.damping(i, i));
                qInfo("ω %.3f mode %d: lid vs no lid A %.3f %%, B %.3f %%", a.omega, i + 1,
                      100 * ea, 100 * eb);
                QVERIFY(ea < 0.005);
                QVERIFY(eb < 0.005);
            }
        }
    }

    void radiatedWaveCarriesTheDampingEnergy()
    {
        // Energy: a heaving axisymmetric body radiates η ~ a e^{-ikR}/√R; the power flux gives
        // B33 = π ρ g² |a|² / ω³ (deep water, c_g = g / 2ω). Outgoing: phase falls by k dR.
        HydroOptions opt;
        const double ka = 1.0, w = omegaOfKa(ka, opt.g), k = ka / kA;
        opt.omegas = {w};
        opt.computeLimits = false;
        for (double kr : {40.0, 40.05})
            opt.fieldPoints.emplace_back(kr / k * std::cos(0.3), kr / k * std::sin(0.3), 0.0);
        NullFeedback fb;
        const HydroDatabase db = solveHydro({hemisphereBody(true)}, opt, fb);
        const auto& f = db.frequencies[0];
        const std::complex<double> e0 = f.radiatedElevation(0, 2), e1 = f.radiatedElevation(1, 2);
        const double R0 = 40.0 / k;
        const double amp2 = std::norm(e0) * R0;
        const double bFar = kPi * db.rho * db.g * db.g * amp2 / std::pow(w, 3);
        const double dphase = std::arg(e1 / e0);
        qInfo("B33 body %.5g, far field %.5g; phase step %.5f (expected %.5f)", f.damping(2, 2),
              bFar, dphase, -0.05);
        // Far-field corrections are O(1/(kR)) = 2.5 %: compare within 3 %.
        QVERIFY(std::abs(bFar - f.damping(2, 2)) < 0.03 * f.damping(2, 2));
        QVERIFY(std::abs(dphase + 0.05) < 0.005);
    }
};

QTEST_APPLESS_MAIN(TestHemisphere)
#include "test_hemisphere.moc"
