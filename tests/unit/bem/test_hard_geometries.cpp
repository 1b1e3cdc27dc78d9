// Bodies that are hard for a panel method (issue 23, "hard geometries"), and the identity
// warnings of bem/identity_checks.h:
//  - a spar with a thin heave plate (column radius 1 m, draft 6 m; plate diameter 6 m,
//    thickness 0.06 m: t/D = 0.01, the test body) meshed with plate panels 4 times the
//    thickness, the two faces aligned and the rim closed: Haskind within 3 % ("a few per cent",
//    the issue), the energy identity B_jj = k/(8πρg c_g) ∫|X_j|² dβ within 5 % of the curve's
//    largest B (kIdentityWarningTolerance) for heave and surge, no identity warning, and the
//    thin-part warning naming the body and the ratio; with the bottom face's panels NOT aligned
//    with the top face's (5 against 8 rings) Haskind still within 3 %;
//  - two bodies whose surfaces touch (a float whose inner wall lies on the spar's column): an
//    InputError naming both bodies and how to mesh it; with a 0.3 m clearance the pair solves;
//  - energyCheck on a database built by hand from the identity itself: error ~1e-15, then a
//    damping 10 % off gives 0.1 (of the curve's largest B), a round-off mode is left out, and
//    headings too coarse for the body's radius skip the check;
//  - the identity warnings of a solve: the truncated cylinder without lid across its first
//    irregular frequency (docs/validation.md) warns, the same sweep with lids does not.
#include "bem_test_meshes.h"

#include "base/error.h"
#include "base/feedback.h"
#include "base/units.h"
#include "hydro/bem/identity_checks.h"
#include "hydro/bem/solver.h"

#include <QtTest>

#include <cmath>
#include <complex>
#include <numbers>

using namespace davit;

namespace {

using cd = std::complex<double>;

/// Column radius 1 m, draft 6 m, plate radius 3 m and thickness t under it; nTop and nBottom
/// radial panels on the plate's two faces between r = 1 and 3 (equal: aligned faces).
HydroBody spar(double t, int nTop, int nBottom)
{
    const double rc = 1.0, T = 6.0, R = 3.0;
    std::vector<test::ProfilePoint> p;
    for (int i = 0; i <= 12; ++i)
        p.push_back({rc, -T * i / 12});
    for (int i = 1; i <= nTop; ++i)
        p.push_back({rc + (R - rc) * i / nTop, -T});
    p.push_back({R, -T - t}); // the rim
    for (int i = nBottom - 1; i >= 0; --i)
        p.push_back({rc + (R - rc) * i / nBottom, -T - t});
    for (int i = 3; i >= 0; --i)
        p.push_back({rc * i / 4, -T - t});
    HydroBody b;
    b.name = "spar";
    b.mesh = test::revolvedBody(p, 32, 4, true);
    return b;
}

std::vector<double> headingsEvery(double stepDeg, double toDeg)
{
    std::vector<double> h;
    for (double d = 0.0; d <= toDeg + 1e-9; d += stepDeg)
        h.push_back(degToRad(d));
    return h;
}

bool hasWarning(const HydroDatabase& db, const char* text)
{
    for (const auto& w : db.checks.warnings)
        if (w.find(text) != std::string::npos)
            return true;
    return false;
}

} // namespace

class TestHardGeometries : public QObject {
    Q_OBJECT
private slots:
    void thinHeavePlate()
    {
        HydroOptions o;
        o.omegas = {0.5, 0.7, 1.0, 1.3};
        o.headings = headingsEvery(15.0, 180.0);
        NullFeedback fb;
        const HydroDatabase db = solveHydro({spar(0.06, 8, 8)}, o, fb);
        for (const auto& w : db.checks.warnings)
            qInfo("warning: %s", w.c_str());
        double bMax3 = 0.0, bMax1 = 0.0;
        for (const auto& f : db.frequencies) {
            QVERIFY2(f.ok, f.failure.c_str());
            bMax3 = std::max(bMax3, f.damping(2, 2));
            bMax1 = std::max(bMax1, f.damping(0, 0));
        }
        double worst = 0.0;
        for (const auto& f : db.frequencies) {
            const double k = f.omega * f.omega / o.g, cg = o.g / (2 * f.omega);
            const double e3 = k * std::norm(f.excitation()(2, 0)) / (4 * o.rho * o.g * cg);
            const double e1 = k * std::norm(f.excitation()(0, 0)) / (8 * o.rho * o.g * cg);
            qInfo("ω %.1f: B33 %.2f, energy %.2f; B11 %.2f, energy %.2f", f.omega, f.damping(2, 2),
                  e3, f.damping(0, 0), e1);
            worst = std::max({worst, std::abs(f.damping(2, 2) - e3) / bMax3,
                              std::abs(f.damping(0, 0) - e1) / bMax1});
        }
        qInfo("thin plate t/D = 0.01: Haskind %.2f %%, energy %.2f %% of the largest B",
              100 * db.checks.haskindMaxRelError, 100 * worst);
        QVERIFY(db.checks.haskindMaxRelError < 0.03);
        QVERIFY(worst < bem::kIdentityWarningTolerance);
        QVERIFY(!hasWarning(db, "Haskind check") && !hasWarning(db, "energy check"));
        QVERIFY(hasWarning(db, "thin part of body 'spar'"));
        QVERIFY(hasWarning(db, "0.06 m apart"));

        // The two faces' panels not aligned.
        const HydroDatabase mis = solveHydro({spar(0.06, 8, 5)}, o, fb);
        qInfo("misaligned faces: Haskind %.2f %%", 100 * mis.checks.haskindMaxRelError);
        QVERIFY(mis.checks.haskindMaxRelError < 0.03);
    }

    void touchingBodiesAreRefused()
    {
        auto floatAround = [](double inner) {
            // Annular float, outer radius 3 m, draft 1 m, inner wall at r = inner; no lid.
            std::vector<test::ProfilePoint> p;
            for (int i = 0; i <= 3; ++i)
                p.push_back({3.0, -1.0 * i / 3});
            for (int i = 1; i <= 4; ++i)
                p.push_back({3.0 - (3.0 - inner) * i / 4, -1.0});
            for (int i = 1; i <= 3; ++i)
                p.push_back({inner, -1.0 + 1.0 * i / 3});
            HydroBody b;
            b.name = "float";
            b.mesh = test::revolvedBody(p, 32, 0, true);
            return b;
        };
        std::vector<test::ProfilePoint> col;
        for (int i = 0; i <= 12; ++i)
            col.push_back({1.0, -4.0 * i / 12}); // z = 0, −1/3, … : the float's inner wall rows
        for (int i = 1; i <= 3; ++i)
            col.push_back({1.0 - i / 3.0, -4.0});
        HydroBody column;
        column.name = "column";
        column.mesh = test::revolvedBody(col, 32, 3, true);
        HydroOptions o;
        o.omegas = {1.0};
        o.headings = {0.0};
        NullFeedback fb;
        try {
            solveHydro({column, floatAround(1.0)}, o, fb);
            QFAIL("touching bodies were accepted");
        } catch (const InputError& e) {
            const std::string m = e.what();
            qInfo("%s", m.c_str());
            QVERIFY(m.find("'column' and 'float' touch") != std::string::npos);
            QVERIFY(m.find("mesh the two as one body") != std::string::npos);
        }
        const HydroDatabase db = solveHydro({column, floatAround(1.3)}, o, fb);
        QVERIFY(db.frequencies[0].ok);
    }

    void energyCheckOnAHandMadeDatabase()
    {
        // One body, 12 headings on the full circle, deep water; X_j(β) chosen, B_jj made to
        // satisfy the identity exactly with the rule's own sum (exact for this |X|², of angular
        // order 2 < 12), yaw left at round-off.
        HydroDatabase db;
        db.bodies.resize(1);
        db.bodies[0].name = "b";
        db.headings = headingsEvery(30.0, 330.0);
        const double rho = db.rho, g = db.g;
        for (double w : {0.6, 0.9}) {
            HydroFrequencyResult f;
            f.omega = w;
            f.addedMass = Eigen::MatrixXd::Identity(6, 6) * 1e4;
            f.damping = Eigen::MatrixXd::Zero(6, 6);
            f.froudeKrylov = Eigen::MatrixXcd::Zero(6, 12);
            f.diffraction = Eigen::MatrixXcd::Zero(6, 12);
            const double k = w * w / g, cg = g / (2 * w);
            for (int j = 0; j < 6; ++j) {
                double integral = 0.0;
                for (int h = 0; h < 12; ++h) {
                    const double b = db.headings[static_cast<std::size_t>(h)];
                    const cd x =
                        j == 5 ? cd(1e-9, 0.0)
                               : (1.0 + j) * 1e4 * (1.0 + 0.5 * std::cos(b)) * std::exp(cd(0.0, b));
                    f.froudeKrylov(j, h) = 0.6 * x;
                    f.diffraction(j, h) = 0.4 * x;
                    integral += std::norm(x) * (2 * std::numbers::pi / 12);
                }
                f.damping(j, j) = k / (8 * std::numbers::pi * rho * g * cg) * integral;
            }
            db.frequencies.push_back(f);
        }
        bem::EnergyCheck e = bem::energyCheck(db, false, 1.0);
        QVERIFY(e.computed);
        QVERIFY2(e.maxRelError < 1e-12, qPrintable(QString::number(e.maxRelError)));
        db.frequencies[1].damping(2, 2) *= 1.1; // the largest B33 of the run
        e = bem::energyCheck(db, false, 1.0);
        QCOMPARE(e.mode, 2);
        QCOMPARE(e.omega, 0.9);
        QVERIFY(std::abs(e.maxRelError - 0.1 / 1.1) < 1e-12);
        // A radius too large for 12 directions (2kR + 8 > 12 at both ω): not computed.
        QVERIFY(!bem::energyCheck(db, false, 100.0).computed);
        QCOMPARE(bem::modeName(db, 2), std::string("heave of body 'b'"));
    }

    void irregularFrequencyIsWarned()
    {
        // The truncated cylinder of test_bem_finite_depth (a = T = 1 m) across its first
        // irregular frequency (4.90–4.92 rad/s on this mesh), deep water, 13 headings on the
        // half circle (the y = 0 symmetry completes it): the plain equation's B33 turns
        // negative there, which the identity checks report; with lids they stay silent.
        auto cyl = [](bool lid) {
            HydroBody b;
            b.name = "cylinder";
            b.mesh = test::cylinder(1.0, 1.0, 32, 6, 6, lid ? 6 : 0);
            return b;
        };
        HydroOptions o;
        o.omegas = {4.86, 4.88, 4.90, 4.92, 4.94};
        o.headings = headingsEvery(15.0, 180.0);
        NullFeedback fb;
        const HydroDatabase lid = solveHydro({cyl(true)}, o, fb);
        o.useLids = false;
        const HydroDatabase plain = solveHydro({cyl(false)}, o, fb);
        for (const auto& w : plain.checks.warnings)
            qInfo("plain: %s", w.c_str());
        QVERIFY(hasWarning(plain, "energy check") || hasWarning(plain, "Haskind check"));
        QVERIFY(!hasWarning(lid, "energy check") && !hasWarning(lid, "Haskind check"));
    }
};

QTEST_APPLESS_MAIN(TestHardGeometries)
#include "test_hard_geometries.moc"
