// The panel method at finite water depth (HydroOptions::depth, issue 23), on small meshes of a
// floating hemisphere of radius a = 1 m (24 × 8 panels + lid), a truncated cylinder and a
// bottom-mounted cylinder. Every expected value is an identity, a limit or a closed form:
//  - deep limit: at h = 30 a and kh = 15 … 60 the finite-depth solve equals the deep-water one
//    within 1e-4 of the largest entry (the floor then changes the coefficients by e^{−2kh}
//    < 1e-13 through the waves and by ~(a/2(h − a))³ = 5e-6 through its static image; the
//    tables are accurate to 1e-9); above the table range (Kh > 200) the deep-water function is
//    used and the results agree to 1e-10;
//  - energy (Newman 1976, "The interaction of stationary vessels with regular waves", eq. for
//    B from the Kochin function): B_jj = k/(8πρ g c_g) ∫₀^{2π} |X_j(β)|² dβ with the
//    finite-depth group velocity c_g = (ω/2k)(1 + 2kh/sinh 2kh); for the axisymmetric body
//    B33 = k|X3|²/(4ρ g c_g), B11 = k|X1(0)|²/(8ρ g c_g). Within 1.5 % (the deep-water
//    identity on this mesh holds to 0.7 % at ka <= 1; with the deep-water c_g the finite-depth
//    values would miss by 15 % at kh = 1.5 and a factor 3.4 at kh = 0.15);
//  - Haskind (the solver's own check) within 2 %, A and B symmetric within 1e-3;
//  - far-field energy: ω² B33 = ρ g c_g ∮ |η_3|² R dθ with the radiated elevation of the field
//    points on a circle at R = 20 m (kR >= 10: the Hankel asymptotics hold to 0.1 %, the
//    evanescent modes have decayed to e^{−πR/2h} < 1e-4), within 1.5 %;
//  - long waves (kh = 0.06): |X3| → ρ g A_wp (A_wp = −∫ n_z dS of the mesh) and the heave RAO
//    → 1 within 1 %; surge RAO of the freely floating body (m = ρV) → the horizontal particle
//    excursion coth kh (16.7 here, 1 in deep water) within 2 %;
//  - ω → 0 (solver.h): B33 → ρ ω Q3²/(4h) and A33(ω) + (ρ/2πh)[ln(k0h/2) + γ] Q3² → A33(0)
//    (the regular part the solver stores), surge A11 → A11(0), each within 1 %, and closer at
//    kh = 0.06 than at kh = 0.15;
//  - MacCamy & Fuchs (1954): the horizontal force on a bottom-mounted vertical cylinder
//    |F| = 4ρ g tanh(kh) / (k² |H1'(ka)|) per unit wave amplitude, within 2 % (32 panels
//    round: the polygon's waterplane and wetted width are 0.6 % and 0.2 % small);
//  - lids (as tests/regression/cylinder_lid in deep water): away from the irregular frequency
//    the solutions with and without lids agree within 0.5 %; on a 0.01 rad/s sweep across the
//    first irregular frequency of a truncated cylinder (ω² = g k coth kT, k = j01/a: 4.896
//    rad/s for a = T = 1 m; the interior problem does not see the floor; 4.90–4.92 on this
//    mesh) every lid value of A33 and B33 lies within 1 % of the mean of its neighbours and B33
//    stays positive, while the plain B33 turns negative (impossible: the irregular frequency);
//  - field evaluation: the vertical velocity on the sea floor vanishes (1e-4 of the horizontal
//    velocity there: G satisfies the floor condition to the tables' 1e-9), the elevation of a
//    field point equals −(iω/g) times the potential of a velocity point at the same place on
//    z = 0 within 2e-3 (two quadratures: the elevation takes the solver's one-point rule on far
//    panels, 5e-3 of a panel's wave part at its limit; 9.4e-4 and 4.0e-4 in deep water on this
//    case, 1.0e-3 and 4.1e-4 at finite depth);
//  - mesh checks: a panel below the floor and a keel resting on it are InputErrors naming the
//    panel; a keel clearance smaller than the bottom panels is a warning.
#include "bem_test_meshes.h"

#include "base/error.h"
#include "base/feedback.h"
#include "base/units.h"
#include "hydro/bem/solver.h"
#include "hydro/green/dispersion.h"

#include <QtTest>

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

using namespace davit;

namespace {

using cd = std::complex<double>;

constexpr double kEuler = 0.57721566490153286;

HydroBody hemisphere(int lidRings = 4)
{
    HydroBody b;
    b.name = "hemisphere";
    b.mesh = test::hemisphere(1.0, 24, 8, lidRings);
    return b;
}

/// Q_j = ∫ n_j dS over the wet panels (the net flux of mode j's body condition; solver.h).
double netFlux(const PanelMesh& m, int axis)
{
    double q = 0.0;
    for (int i = 0; i < m.nPanels(); ++i)
        if (m.panel(i).kind == PanelKind::WetHull)
            q += m.geometry(i).normal(axis) * m.geometry(i).area;
    return q;
}

double wetVolume(const PanelMesh& m)
{
    double v = 0.0; // V = ∮ z n_z dS over the closed wet surface (the lid has z = 0)
    for (int i = 0; i < m.nPanels(); ++i)
        if (m.panel(i).kind == PanelKind::WetHull)
            v += m.geometry(i).centroid.z() * m.geometry(i).normal.z() * m.geometry(i).area;
    return v;
}

/// ω of wave number k at depth h.
double omegaOf(double k, double h, double g)
{
    return std::sqrt(g * k * (std::isinf(h) ? 1.0 : std::tanh(k * h)));
}

HydroDatabase solve(const std::vector<HydroBody>& bodies, const std::vector<double>& omegas,
                    double depth, std::vector<double> headings = {0.0})
{
    HydroOptions o;
    o.omegas = omegas;
    o.headings = std::move(headings);
    o.depth = depth;
    NullFeedback fb;
    HydroDatabase db = solveHydro(bodies, o, fb);
    for (const auto& f : db.frequencies)
        if (!f.ok)
            qFatal("ω = %g failed: %s", f.omega, f.failure.c_str());
    return db;
}

double relMax(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b)
{
    return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

/// dH1/dx of the Hankel function of the first kind.
double absHankel1Prime(double x)
{
    const double j = std::cyl_bessel_j(0.0, x) - std::cyl_bessel_j(1.0, x) / x;
    const double y = std::cyl_neumann(0.0, x) - std::cyl_neumann(1.0, x) / x;
    return std::hypot(j, y);
}

} // namespace

class TestBemFiniteDepth : public QObject {
    Q_OBJECT
private slots:
    void deepLimit()
    {
        const double h = 30.0, g = HydroOptions{}.g;
        std::vector<double> w;
        for (double k : {0.5, 1.0, 2.0})
            w.push_back(omegaOf(k, h, g));
        const HydroDatabase fd = solve({hemisphere()}, w, h, {0.0, degToRad(30.0)});
        const HydroDatabase dp = solve({hemisphere()}, w, std::numeric_limits<double>::infinity(),
                                       {0.0, degToRad(30.0)});
        QCOMPARE(fd.depth, h);
        double worst = 0.0;
        for (std::size_t i = 0; i < w.size(); ++i) {
            const auto& a = fd.frequencies[i];
            const auto& b = dp.frequencies[i];
            worst = std::max({worst, relMax(a.addedMass.cast<cd>(), b.addedMass.cast<cd>()),
                              relMax(a.damping.cast<cd>(), b.damping.cast<cd>()),
                              relMax(a.froudeKrylov, b.froudeKrylov),
                              relMax(a.diffraction, b.diffraction)});
        }
        worst = std::max({worst,
                          relMax(fd.addedMassInfinity.cast<cd>(), dp.addedMassInfinity.cast<cd>()),
                          std::abs(fd.addedMassZero(0, 0) / dp.addedMassZero(0, 0) - 1.0)});
        qInfo("h = 30 a, kh = 15..60: finite depth vs deep %.2e of the largest entry", worst);
        QVERIFY2(worst < 1e-4, qPrintable(QString::number(worst)));

        // Above the table range the deep-water function serves (kernels.h): Kh = 240 at h = 60.
        const double w4 = omegaOf(4.0, 60.0, g);
        const HydroDatabase fd4 = solve({hemisphere()}, {w4}, 60.0);
        const HydroDatabase dp4 =
            solve({hemisphere()}, {w4}, std::numeric_limits<double>::infinity());
        bool warned = false;
        for (const auto& s : fd4.checks.warnings)
            warned = warned || s.find("Kh > 200") != std::string::npos;
        QVERIFY(warned);
        const double e4 = relMax(fd4.frequencies[0].addedMass.cast<cd>(),
                                 dp4.frequencies[0].addedMass.cast<cd>());
        QVERIFY2(e4 < 1e-10, qPrintable(QString::number(e4)));
    }

    void energyHaskindReciprocity()
    {
        const double h = 3.0;
        const HydroOptions def;
        const double g = def.g, rho = def.rho;
        std::vector<double> w;
        const std::vector<double> ks = {0.05, 0.2, 0.5, 1.0};
        for (double k : ks)
            w.push_back(omegaOf(k, h, g));
        const HydroDatabase db = solve({hemisphere()}, w, h);
        QVERIFY(db.checks.haskindMaxRelError < 0.02);
        QVERIFY(db.checks.addedMassAsymmetry < 1e-3);
        QVERIFY(db.checks.dampingAsymmetry < 1e-3);
        double worst = 0.0, worstDeepCg = 1e9;
        for (std::size_t i = 0; i < w.size(); ++i) {
            const auto& f = db.frequencies[i];
            const double k = propagatingWaveNumber(w[i] * w[i] / g, h);
            const double cg = groupVelocity(w[i], h, g);
            const double b33 = k * std::norm(f.excitation()(2, 0)) / (4.0 * rho * g * cg);
            const double b11 = k * std::norm(f.excitation()(0, 0)) / (8.0 * rho * g * cg);
            const double e = std::max(std::abs(f.damping(2, 2) / b33 - 1.0),
                                      std::abs(f.damping(0, 0) / b11 - 1.0));
            worst = std::max(worst, e);
            // The same with the deep-water group velocity g/2ω must NOT hold (the test sees
            // depth): c_g / c_g,deep = tanh kh (1 + 2kh/sinh 2kh) = 0.30 at kh = 0.15, 1.18 at 1.5
            // (and 0.96 at 0.6, where the two happen to cross 1 nearby).
            if (std::abs(k * h - 0.15) < 1e-9 || std::abs(k * h - 1.5) < 1e-9)
                worstDeepCg = std::min(
                    worstDeepCg, std::abs(f.damping(2, 2) / (b33 * cg / (g / (2 * w[i]))) - 1));
            qInfo("kh %.2f: B33/energy %.4f, B11/energy %.4f", k * h, f.damping(2, 2) / b33,
                  f.damping(0, 0) / b11);
        }
        QVERIFY2(worst < 0.015, qPrintable(QString::number(worst)));
        QVERIFY2(worstDeepCg > 0.1, qPrintable(QString::number(worstDeepCg)));
    }

    void farFieldEnergyOfTheRadiatedWave()
    {
        const double h = 3.0, R = 20.0;
        const HydroOptions def;
        HydroOptions o;
        for (double k : {0.5, 1.0})
            o.omegas.push_back(omegaOf(k, h, def.g));
        o.headings = {0.0};
        o.depth = h;
        const int nTheta = 12;
        for (int t = 0; t < nTheta; ++t) {
            const double th = 2 * kPi * (t + 0.5) / nTheta;
            o.fieldPoints.emplace_back(R * std::cos(th), R * std::sin(th), 0.0);
        }
        NullFeedback fb;
        const HydroDatabase db = solveHydro({hemisphere()}, o, fb);
        for (const auto& f : db.frequencies) {
            QVERIFY(f.ok);
            const double cg = groupVelocity(f.omega, h, def.g);
            double flux = 0.0;
            for (int t = 0; t < nTheta; ++t)
                flux += std::norm(f.radiatedElevation(t, 2)) * R * 2 * kPi / nTheta;
            const double ratio =
                def.rho * def.g * cg * flux / (f.omega * f.omega * f.damping(2, 2));
            qInfo("ω %.3f: far-field flux / (ω² B33) = %.4f", f.omega, ratio);
            QVERIFY2(std::abs(ratio - 1.0) < 0.015, qPrintable(QString::number(ratio)));
        }
    }

    void longWavesAndZeroFrequency()
    {
        const double h = 3.0;
        const HydroOptions def;
        const double g = def.g, rho = def.rho;
        const HydroBody body = hemisphere();
        const double q3 = netFlux(body.mesh, 2), awp = -q3, vol = wetVolume(body.mesh);
        const std::vector<double> kh = {0.06, 0.15}; // ascending ω, as the solver stores them
        std::vector<double> w;
        for (double x : kh)
            w.push_back(omegaOf(x / h, h, g));
        const HydroDatabase db = solve({body}, w, h);
        QCOMPARE(db.addedMassZero.rows(), 6);
        double errB[2], errA[2], errA11[2];
        for (int i = 0; i < 2; ++i) {
            const auto& f = db.frequencies[static_cast<std::size_t>(i)];
            const double om = f.omega, k = kh[static_cast<std::size_t>(i)] / h;
            errB[i] = std::abs(f.damping(2, 2) / (rho * om * q3 * q3 / (4 * h)) - 1.0);
            const double aReg =
                f.addedMass(2, 2) + rho / (2 * kPi * h) * (std::log(k * h / 2) + kEuler) * q3 * q3;
            errA[i] = std::abs(aReg / db.addedMassZero(2, 2) - 1.0);
            errA11[i] = std::abs(f.addedMass(0, 0) / db.addedMassZero(0, 0) - 1.0);
            qInfo("kh %.2f: B33 %.4f of rho w Q^2/4h, regular A33 %.2e, A11 %.2e off A(0)", k * h,
                  f.damping(2, 2) / (rho * om * q3 * q3 / (4 * h)), errA[i], errA11[i]);
        }
        QVERIFY(errB[0] < 0.01 && errA[0] < 0.01 && errA11[0] < 0.01);
        QVERIFY(errB[0] < errB[1] && errA[0] < errA[1]);

        // Long-wave excitation and RAOs of the freely floating body (m = ρV, CoG irrelevant for
        // heave and surge at this order) at kh = 0.06.
        const auto& f = db.frequencies[0];
        const double om = f.omega, k = kh[0] / h, m = rho * vol;
        const cd x3 = f.excitation()(2, 0), x1 = f.excitation()(0, 0);
        QVERIFY2(std::abs(std::abs(x3) / (rho * g * awp) - 1.0) < 0.01,
                 qPrintable(QString::number(std::abs(x3) / (rho * g * awp))));
        const cd rao3 =
            x3 / cd(rho * g * awp - om * om * (m + f.addedMass(2, 2)), om * f.damping(2, 2));
        QVERIFY2(std::abs(std::abs(rao3) - 1.0) < 0.01,
                 qPrintable(QString::number(std::abs(rao3))));
        const cd rao1 = x1 / cd(-om * om * (m + f.addedMass(0, 0)), om * f.damping(0, 0));
        const double excursion = 1.0 / std::tanh(k * h);
        qInfo("kh 0.06: |X3|/(rho g Awp) %.4f, heave RAO %.4f, surge RAO %.3f (coth kh %.3f)",
              std::abs(x3) / (rho * g * awp), std::abs(rao3), std::abs(rao1), excursion);
        QVERIFY2(std::abs(std::abs(rao1) / excursion - 1.0) < 0.02,
                 qPrintable(QString::number(std::abs(rao1) / excursion)));
    }

    void bottomMountedCylinderMacCamyFuchs()
    {
        const double a = 1.0, h = 2.0;
        std::vector<test::ProfilePoint> prof;
        for (int i = 0; i <= 10; ++i)
            prof.push_back({a, -h * i / 10.0});
        HydroBody pile;
        pile.name = "pile";
        pile.mesh = test::revolvedBody(prof, 32, 6); // walls on the floor, no bottom
        const HydroOptions def;
        std::vector<double> w;
        const std::vector<double> ka = {0.3, 0.6, 1.0, 1.5};
        for (double x : ka)
            w.push_back(omegaOf(x / a, h, def.g));
        const HydroDatabase db = solve({pile}, w, h);
        double worst = 0.0;
        for (std::size_t i = 0; i < w.size(); ++i) {
            const double k = ka[i] / a;
            const double ref =
                4.0 * def.rho * def.g * std::tanh(k * h) / (k * k * absHankel1Prime(k * a));
            const double got = std::abs(db.frequencies[i].excitation()(0, 0));
            qInfo("ka %.1f kh %.1f: |F1| %.5g, MacCamy-Fuchs %.5g (%.2f %%)", ka[i], k * h, got,
                  ref, 100 * (got / ref - 1));
            worst = std::max(worst, std::abs(got / ref - 1.0));
        }
        QVERIFY2(worst < 0.02, qPrintable(QString::number(worst)));
    }

    void lidsStillRemoveIrregularFrequencies()
    {
        const double h = 2.5, g = HydroOptions{}.g;
        const double kIrr = 2.404825557695773; // j01 / a, a = T = 1
        const double wIrr = std::sqrt(g * kIrr / std::tanh(kIrr * 1.0));
        auto cyl = [](bool lid) {
            HydroBody b;
            b.name = "cylinder";
            b.mesh = test::cylinder(1.0, 1.0, 32, 6, 6, lid ? 6 : 0);
            return b;
        };
        HydroOptions o;
        o.omegas = {2.0};
        for (int i = -3; i <= 4; ++i) // 4.84 … 4.98 rad/s
            o.omegas.push_back(4.9 + 0.02 * i);
        o.headings = {0.0};
        o.depth = h;
        NullFeedback fb;
        const HydroDatabase lid = solveHydro({cyl(true)}, o, fb);
        o.useLids = false;
        const HydroDatabase plain = solveHydro({cyl(false)}, o, fb);
        auto coeff = [](const HydroDatabase& d, std::size_t i, bool damping) {
            const auto& f = d.frequencies[i];
            return damping ? f.damping(2, 2) : f.addedMass(2, 2);
        };
        // Largest departure of a value from the mean of its two neighbours on the sweep.
        auto spike = [&](const HydroDatabase& d, bool damping) {
            double worst = 0.0;
            for (std::size_t i = 2; i + 1 < d.frequencies.size(); ++i)
                worst = std::max(
                    worst, std::abs(coeff(d, i, damping) / (0.5 * (coeff(d, i - 1, damping) +
                                                                   coeff(d, i + 1, damping))) -
                                    1.0));
            return worst;
        };
        double plainMinB = 1e300, lidMinB = 1e300;
        for (std::size_t i = 1; i < o.omegas.size(); ++i) {
            plainMinB = std::min(plainMinB, coeff(plain, i, true));
            lidMinB = std::min(lidMinB, coeff(lid, i, true));
        }
        const double away = std::abs(coeff(plain, 0, false) / coeff(lid, 0, false) - 1.0);
        qInfo("ω_irr %.3f: lid A33, B33 %.2f, %.2f %% off their neighbours, min B33 %.1f; plain "
              "%.1f, %.1f %%, min B33 %.1f; at 2 rad/s %.3f %% apart",
              wIrr, 100 * spike(lid, false), 100 * spike(lid, true), lidMinB,
              100 * spike(plain, false), 100 * spike(plain, true), plainMinB, 100 * away);
        QVERIFY(away < 0.005);
        QVERIFY(spike(lid, false) < 0.01 && spike(lid, true) < 0.01 && lidMinB > 0.0);
        QVERIFY(plainMinB < 0.0); // an impossible negative damping: the irregular frequency
    }

    void fieldEvaluationAtDepth()
    {
        const double h = 3.0;
        const HydroOptions def;
        HydroOptions o;
        o.omegas = {omegaOf(0.7, h, def.g)};
        o.headings = {0.0};
        o.depth = h;
        o.fieldPoints = {{2.5, 1.0, 0.0}};
        o.velocityPoints = {{2.5, 1.0, 0.0}, {1.5, -0.5, -h}, {-2.0, 2.0, -h}};
        NullFeedback fb;
        const HydroDatabase db = solveHydro({hemisphere()}, o, fb);
        const auto& f = db.frequencies[0];
        QVERIFY(f.ok);
        const cd I(0.0, 1.0);
        // Elevation of a field point against the potential of a velocity point at the same place:
        // η = −(iω/g) φ (diffraction per unit wave amplitude; radiation per unit motion: ×iω).
        const cd etaD = -I * f.omega / def.g * f.diffractedPotential(0, 0);
        const double eD =
            std::abs(etaD - f.diffractedElevation(0, 0)) / std::abs(f.diffractedElevation(0, 0));
        const cd etaR = -I * f.omega / def.g * f.radiatedPotential(0, 2);
        const double eR =
            std::abs(etaR - f.radiatedElevation(0, 2)) / std::abs(f.radiatedElevation(0, 2));
        qInfo("field point vs velocity point: diffraction %.2e, heave %.2e", eD, eR);
        QVERIFY(eD < 2e-3 && eR < 2e-3);
        // On the floor: w = 0 for the incident, scattered and radiated fields.
        for (int p = 1; p <= 2; ++p) {
            const auto wz = [&](const Eigen::MatrixXcd& v, int col) {
                return std::abs(v(3 * p + 2, col)) / std::abs(v.block(3 * p, col, 2, 1).norm());
            };
            const double e = std::max({wz(f.incidentVelocity, 0), wz(f.diffractedVelocity, 0),
                                       wz(f.radiatedVelocity, 0), wz(f.radiatedVelocity, 2)});
            qInfo("floor point %d: |w| / |u| = %.2e", p, e);
            QVERIFY2(e < 1e-4, qPrintable(QString::number(e)));
        }
    }

    void seaFloorChecks()
    {
        NullFeedback fb;
        HydroOptions o;
        o.omegas = {1.0};
        o.headings = {0.0};
        o.depth = 0.9; // the hemisphere's keel is at −1 m
        try {
            solveHydro({hemisphere()}, o, fb);
            QFAIL("a hull below the sea floor was accepted");
        } catch (const InputError& e) {
            const std::string m = e.what();
            qInfo("%s", m.c_str());
            QVERIFY(m.find("below the sea floor") != std::string::npos);
            QVERIFY(m.find("panel") != std::string::npos &&
                    m.find("'hemisphere'") != std::string::npos);
            QVERIFY(m.find("depth") != std::string::npos);
        }
        HydroBody box;
        box.name = "cylinder";
        box.mesh = test::cylinder(1.0, 1.0, 16, 3, 3, 3);
        o.depth = 1.0; // the flat bottom rests on the floor
        try {
            solveHydro({box}, o, fb);
            QFAIL("a keel resting on the sea floor was accepted");
        } catch (const InputError& e) {
            const std::string m = e.what();
            qInfo("%s", m.c_str());
            QVERIFY(m.find("touches the sea floor") != std::string::npos);
            QVERIFY(m.find("'cylinder'") != std::string::npos);
        }
        o.depth = 1.05; // 5 cm under bottom panels of ~0.33 m
        const HydroDatabase db = solveHydro({box}, o, fb);
        bool warned = false;
        for (const auto& s : db.checks.warnings)
            warned = warned || s.find("keel clearance") != std::string::npos;
        QVERIFY(warned);
        o.depth = -3.0;
        QVERIFY_THROWS_EXCEPTION(InputError, solveHydro({box}, o, fb));
        o.depth = std::numeric_limits<double>::quiet_NaN();
        QVERIFY_THROWS_EXCEPTION(InputError, solveHydro({box}, o, fb));
    }
};

QTEST_APPLESS_MAIN(TestBemFiniteDepth)
#include "test_bem_finite_depth.moc"
