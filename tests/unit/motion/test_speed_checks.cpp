// Checks of the pair at forward speed (issue 16), own panel method on small boxes:
//  - identities of the pair's radiation impedance Z(U) = (I − cPᵀ) Z⁰ (I + cP) across bodies:
//    Timman–Newman Z(−U) = Z(U)ᵀ, and the radiated power (Z − Zᴴ)/2i = ω_e Qᴴ B⁰ Q, Q = I + cP,
//    non-negative definite (the speed terms cannot make the pair's radiation put energy in);
//  - a wave outside the database's scattering plan is an error at speed (motion_system.h);
//  - the static divergence check (motion/static_stability.h) against the analytic Munk
//    threshold U² A22(0) = k_yaw.
#include "base/error.h"
#include "base/feedback.h"
#include "base/units.h"
#include "hydro/bem/solver.h"
#include "mesh/generators.h"
#include "mesh/hydrostatics.h"
#include "mesh/lid.h"
#include "motion/coefficients.h"
#include "motion/forward_speed.h"
#include "motion/motion_system.h"
#include "motion/rigid_body.h"
#include "motion/static_stability.h"

#include <Eigen/Dense>
#include <QtTest>

#include <complex>
#include <memory>

using namespace davit;
using cd = std::complex<double>;

namespace {

constexpr double kRho = 1025.0;
constexpr double kG = 9.80665;

PanelMesh bemMesh(const PanelMesh& hull)
{
    return prepareBodyForBem(hull).mesh;
}

/// A large box (the ship) and a small one (the boat) 1.5 m off its starboard side.
std::vector<HydroBody> shipAndBoat()
{
    static const PanelMesh ship = bemMesh(makeBox(30.0, 6.0, 2.5, 1.0, 300));
    static const PanelMesh boat = bemMesh(makeBox(8.0, 2.5, 0.8, 0.5, 150));
    return {HydroBody{"ship", ship, Eigen::Vector3d::Zero(), 0.0},
            HydroBody{"boat", boat, Eigen::Vector3d(0.0, -(3.0 + 1.5 + 1.25), 0.0), 0.0}};
}

HydroDatabase solve(const std::vector<HydroBody>& bodies, const std::vector<double>& grid,
                    const std::vector<double>& headings,
                    std::shared_ptr<const ScatteringPlan> plan = nullptr)
{
    HydroOptions o;
    o.omegas = grid;
    o.headings = headings;
    o.rho = kRho;
    o.g = kG;
    o.computeLimits = true;
    if (plan)
        useScatteringPlan(o, plan);
    NullFeedback fb;
    HydroDatabase db = solveHydro(bodies, o, fb);
    for (const HydroFrequencyResult& r : db.frequencies)
        if (!r.ok)
            qFatal("panel method failed at ω = %g: %s", r.omega, r.failure.c_str());
    return db;
}

/// A floating body of `mesh` (G 1 m below the waterline) with weak horizontal springs.
MotionBody body(const PanelMesh& mesh)
{
    MotionBody b;
    const Hydrostatics h = computeHydrostatics(mesh);
    const MassProperties mp = massFromDisplacement(h, kRho, -1.0, 1.5, 8.0, 8.0); // GM > 0
    b.mass = rigidBodyMassMatrix(mp);
    b.stiffness = hydrostaticStiffness(h, mp, kRho, kG);
    b.externalStiffness(0, 0) = b.externalStiffness(1, 1) = 1e-4 * b.mass(0, 0);
    b.externalStiffness(5, 5) = 1e-4 * b.mass(5, 5);
    return b;
}

} // namespace

class TestSpeedChecks : public QObject {
    Q_OBJECT
private slots:
    void pairImpedanceIdentities()
    {
        // The forward-speed terms of a pair (forward_speed.h) are the m-terms of each body's
        // uniform stream on the coupled zero-speed problem. Identities, for the panel method's
        // A⁰, B⁰ symmetrised (reciprocity holds to discretisation only: measured below):
        //  (1) Timman & Newman (1962, JSR 6): Z(−U) = Z(U)ᵀ, cross-body blocks included (1e-12
        //      of max |Z|, round-off);
        //  (2) power: with c = U/(iω_e) imaginary, (I − cPᵀ) = (I + cP)ᴴ, so
        //      (Z − Zᴴ)/2i = ω_e Qᴴ B⁰ Q (1e-12), non-negative definite when B⁰ is
        //      (Sylvester; smallest eigenvalue >= −1e-9 of the largest, round-off).
        // Panel-method properties (not identities): |A⁰ − A⁰ᵀ|, |B⁰ − B⁰ᵀ| below 1e-3 of max
        // (measured 1.5e-4 / 2.3e-4 on the demo pair), sym B⁰ non-negative to 1e-4 of its
        // largest eigenvalue (radiated power >= 0; demo pair −9e-6).
        const HydroDatabase db = solve(shipAndBoat(), {0.4, 0.8, 1.6}, {kPi});
        const double u = knotsToMs(9.0);
        Eigen::MatrixXd p = Eigen::MatrixXd::Zero(12, 12);
        for (int b = 0; b < 2; ++b) {
            p(6 * b + 2, 6 * b + 4) = 1.0;
            p(6 * b + 1, 6 * b + 5) = -1.0;
        }
        for (const HydroFrequencyResult& f : db.frequencies) {
            const double w = f.omega;
            const double asymA = (f.addedMass - f.addedMass.transpose()).cwiseAbs().maxCoeff() /
                                 f.addedMass.cwiseAbs().maxCoeff();
            const double asymB = (f.damping - f.damping.transpose()).cwiseAbs().maxCoeff() /
                                 f.damping.cwiseAbs().maxCoeff();
            QVERIFY2(asymA < 1e-3 && asymB < 1e-3, qPrintable(QString::number(asymB)));
            const Eigen::MatrixXd a = 0.5 * (f.addedMass + f.addedMass.transpose());
            const Eigen::MatrixXd b = 0.5 * (f.damping + f.damping.transpose());
            Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eb(b);
            const double bMax = eb.eigenvalues().cwiseAbs().maxCoeff();
            QVERIFY2(eb.eigenvalues()(0) >= -1e-4 * bMax,
                     qPrintable(QString::number(eb.eigenvalues()(0) / bMax)));
            const Eigen::MatrixXcd z = radiationImpedance(a, b, w, u);
            const Eigen::MatrixXcd zm = radiationImpedance(a, b, w, -u);
            const double scale = z.cwiseAbs().maxCoeff();
            QVERIFY((zm - z.transpose()).cwiseAbs().maxCoeff() < 1e-12 * scale);
            // The cross-body blocks carry speed terms (else (1) would be trivial there).
            const Eigen::MatrixXcd z0 = radiationImpedance(a, b, w, 0.0);
            QVERIFY((z - z0).block(6, 0, 6, 6).cwiseAbs().maxCoeff() > 1e-3 * scale);
            const Eigen::MatrixXcd q =
                Eigen::MatrixXcd::Identity(12, 12) + cd(0.0, -u / w) * p.cast<cd>();
            const Eigen::MatrixXcd power = (z - z.adjoint()) / cd(0.0, 2.0);
            const Eigen::MatrixXcd expected = w * q.adjoint() * b.cast<cd>() * q;
            QVERIFY((power - expected).cwiseAbs().maxCoeff() < 1e-12 * scale);
            // Non-negative B⁰ (its discretisation noise below zero clipped): Qᴴ B⁰ Q >= 0 at
            // 9 kn (Sylvester's law of inertia, Q invertible).
            const Eigen::VectorXd clipped = eb.eigenvalues().cwiseMax(0.0);
            const Eigen::MatrixXd bPlus =
                eb.eigenvectors() * clipped.asDiagonal() * eb.eigenvectors().transpose();
            const Eigen::MatrixXcd zPlus = radiationImpedance(a, bPlus, w, u);
            Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> ep((zPlus - zPlus.adjoint()) /
                                                               cd(0.0, 2.0));
            QVERIFY(ep.eigenvalues()(0) >= -1e-9 * ep.eigenvalues().cwiseAbs().maxCoeff());
            qInfo("ω = %.1f: |A−Aᵀ| %.1e, |B−Bᵀ| %.1e, min eig B⁰ %.1e, min power eig %.1e", w,
                  asymA, asymB, eb.eigenvalues()(0) / bMax,
                  ep.eigenvalues()(0) / ep.eigenvalues().cwiseAbs().maxCoeff());
        }
    }

    void waveOutsideThePlanIsAnError()
    {
        // Issue 16 (c): at speed, a wave frequency the database's scattering plan does not hold
        // must not silently take the zero-speed diffraction model: assembleMotions throws
        // InputError naming ω, μ and what the plan holds; with allowWaveFrequencyDiffraction
        // the fallback is taken and flagged (encounterScattering = false); at U = 0 every ω
        // of the range is exact (ω_e = ω); a database without scattering sets falls back,
        // flagged, as before.
        const std::vector<HydroBody> bodies = {shipAndBoat()[0]};
        const std::vector<double> grid = {0.5, 0.75, 1.0, 1.25};
        const std::vector<double> waves = {0.5, 0.75};
        const double u = knotsToMs(8.0);
        const HydroDatabase db = solve(
            bodies, grid, {kPi},
            std::make_shared<const ScatteringPlan>(planScattering(grid, {kPi}, waves, u, kG)));
        MotionSystem sys;
        sys.hydro = &db;
        sys.bodies = {body(bodies[0].mesh)};
        QVERIFY(solveMotions(sys, u, 0, 0.75).encounterScattering);
        try {
            assembleMotions(sys, u, 0, 0.6);
            QFAIL("a wave outside the plan was accepted");
        } catch (const InputError& e) {
            const std::string m = e.what();
            QVERIFY2(m.find("outside") != std::string::npos, e.what());
            QVERIFY2(m.find("ω = 0.6 rad/s") != std::string::npos, e.what());
            QVERIFY2(m.find("μ = 180°") != std::string::npos, e.what());
            QVERIFY2(m.find("0.5-0.75 rad/s") != std::string::npos, e.what());
        }
        QVERIFY(!solveMotions(sys, 0.0, 0, 0.6).encounterScattering); // U = 0: exact
        sys.allowWaveFrequencyDiffraction = true;
        QVERIFY(!solveMotions(sys, u, 0, 0.6).encounterScattering);
        HydroDatabase plain = db;
        for (auto& r : plain.frequencies)
            r.scattering = ScatteringSet{};
        plain.scatteringZero = ScatteringSet{};
        sys.hydro = &plain;
        sys.allowWaveFrequencyDiffraction = false;
        QVERIFY(!solveMotions(sys, u, 0, 0.6).encounterScattering);
    }

    void staticDivergenceAtTheMunkThreshold()
    {
        // Issue 16 (d). Matrices: diag(M) with C66 < 0 is unstable in yaw with λ = C66/M66
        // (exact, 1e-12); a circulatory stiffness with complex eigenvalues only is not static
        // divergence (stable). System: a box with a yaw spring k and sway spring; at ω_e -> 0
        // the speed terms add −U² A22(0) to C66 (forward_speed.h; A26(0) = 0 by the box's fore-aft
        // symmetry), so the yaw mode diverges above U* = sqrt(k / A22(0)): stable at 0.99 U*,
        // unstable in yaw at 1.01 U* (the pitch threshold, below, is far above).
        Eigen::MatrixXd m = Eigen::MatrixXd::Identity(6, 6) * 2.0,
                        c = Eigen::MatrixXd::Identity(6, 6);
        c(5, 5) = -0.3;
        const StaticDivergence d = staticDivergence(m, c);
        QVERIFY(!d.stable && d.body == 0 && d.mode == 5);
        QVERIFY(std::abs(d.eigenvalue + 0.15) < 1e-12);
        c(5, 5) = 1.0;
        c(1, 5) = 2.0; // sway-yaw block [[1, 2], [-2, 1]]: eigenvalues 1 ± 2i
        c(5, 1) = -2.0;
        QVERIFY(staticDivergence(m, c).stable);
        QVERIFY_THROWS_EXCEPTION(InputError, staticDivergence(m, Eigen::MatrixXd::Zero(5, 5)));

        const std::vector<HydroBody> bodies = {shipAndBoat()[0]};
        const HydroDatabase db = solve(bodies, {0.5, 1.0}, {kPi});
        MotionSystem sys;
        sys.hydro = &db;
        sys.bodies = {body(bodies[0].mesh)};
        const double k = 2e6; // N m/rad
        sys.bodies[0].externalStiffness(5, 5) = k;
        sys.bodies[0].externalStiffness(1, 1) = 1e4;
        const double a22 = interpolateRadiation(db, 0.0).addedMass(1, 1);
        const double uStar = std::sqrt(k / a22);
        QVERIFY(staticDivergence(sys, 0.0).stable);
        QVERIFY(staticDivergence(sys, 0.99 * uStar).stable);
        const StaticDivergence above = staticDivergence(sys, 1.01 * uStar);
        QVERIFY(!above.stable && above.body == 0 && above.mode == 5);
        qInfo("U* = %.3f m/s (A22(0) = %.4g kg), λ at 1.01 U* = %.3g 1/s²", uStar, a22,
              above.eigenvalue);
        // Pitch (the RHIB's mechanism at 9-10 kn, docs/validation.md): −U² A33(0) joins C55;
        // with the heave-pitch coupling the 2 x 2 static block diverges at
        // U*² = (C55 − C35 C53 / C33) / A33(0) (yaw held by a stiff spring here).
        MotionSystem pitch = sys;
        pitch.bodies[0].externalStiffness(5, 5) = 1e13;
        const Eigen::MatrixXd c0 = staticMatrices(pitch, 0.0).stiffness;
        const double a33 = interpolateRadiation(db, 0.0).addedMass(2, 2);
        const double uPitch = std::sqrt((c0(4, 4) - c0(2, 4) * c0(4, 2) / c0(2, 2)) / a33);
        QVERIFY(staticDivergence(pitch, 0.99 * uPitch).stable);
        const StaticDivergence pitched = staticDivergence(pitch, 1.01 * uPitch);
        QVERIFY(!pitched.stable && pitched.body == 0 && pitched.mode == 4);
        qInfo("pitch: U* = %.3f m/s (A33(0) = %.4g kg)", uPitch, a33);
        const StaticMatrices sm = staticMatrices(sys, 1.01 * uStar);
        QVERIFY(std::abs(sm.stiffness(5, 5) - (k - std::pow(1.01 * uStar, 2) * a22)) < 1e-9 * k);
    }
};

QTEST_APPLESS_MAIN(TestSpeedChecks)
#include "test_speed_checks.moc"
