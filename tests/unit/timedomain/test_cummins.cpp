// Cummins' equation (core/timedomain/cummins.h) on the box barge of td_test_models.h:
//  - state-space memory force against the direct convolution with K(t) for a broad-band
//    velocity history (two representations of the same retardation function);
//  - free roll decay from 10° with the panel-method memory: the natural roll period of
//    motion/natural_periods.h (A44 at the natural frequency itself, sway and yaw eliminated)
//    within 1 %, and the damping ratio of the linear frequency-domain model at ω_φ;
//  - quadratic damping alone (constant added mass, no memory): the amplitude decrement per
//    half cycle follows Δφ = (4/3)(B_q/I) φ̄² (energy balance, see the test);
//  - the hull's GZ curve as restoring: the hardening of a wall-sided box (Duffing);
//  - step-size and input errors.
#ifndef Q_MOC_RUN // moc cannot parse <numbers>
#include "base/units.h"
#include "td_test_models.h"
#endif
#include "base/error.h"
#include "mesh/stability.h"
#include "motion/coefficients.h"
#include "timedomain/cummins.h"

#include <QTest>

#include <Eigen/LU>

#include <cmath>
#include <random>

using namespace davit;
using cd = std::complex<double>;

namespace {

/// Extremes of the roll record (local maxima of |φ|), value and time, after index `from`.
std::vector<std::pair<double, double>> extremes(const CumminsResult& r, int mode)
{
    std::vector<std::pair<double, double>> out;
    for (Eigen::Index k = 1; k + 1 < r.position.rows(); ++k) {
        const double a = std::abs(r.position(k - 1, mode)), b = std::abs(r.position(k, mode)),
                     c = std::abs(r.position(k + 1, mode));
        if (b > a && b >= c && std::abs(r.position(k, mode)) > 1e-9) {
            // Parabola through the three samples for the peak value.
            const double den = a - 2 * b + c;
            const double d = den != 0.0 ? 0.5 * (a - c) / den : 0.0;
            out.emplace_back(b - 0.25 * (a - c) * d, r.time[std::size_t(k)] + d * (r.time[1]));
        }
    }
    return out;
}

/// Mean period between zero up-crossings (linear interpolation) over the first `cycles`.
double zeroCrossingPeriod(const CumminsResult& r, int mode, int cycles)
{
    std::vector<double> t;
    for (Eigen::Index k = 1; k < r.position.rows() && int(t.size()) <= cycles; ++k) {
        const double a = r.position(k - 1, mode), b = r.position(k, mode);
        if (a < 0.0 && b >= 0.0)
            t.push_back(r.time[std::size_t(k - 1)] +
                        (r.time[std::size_t(k)] - r.time[std::size_t(k - 1)]) * a / (a - b));
    }
    return t.size() >= 2 ? (t.back() - t.front()) / double(t.size() - 1) : 0.0;
}

/// Effective roll impedance Z_eff = Z44 − Z4s Z_ss⁻¹ Zs4 over s = {sway, yaw} of the
/// frequency-domain model Z = −ω²(M + A(ω)) + iω(B(ω) + B_ext) + C at ω.
cd effectiveRollImpedance(const test::BoxVessel& v, double b44Add, double w)
{
    const RadiationCoefficients rc = interpolateRadiation(test::boxBody().db, w);
    Eigen::MatrixXcd z = (-w * w * (v.mass + rc.addedMass) + v.stiffness).cast<cd>();
    z += cd(0, w) * rc.damping.cast<cd>();
    z(3, 3) += cd(0, w * b44Add);
    const int s[2] = {1, 5};
    Eigen::Matrix2cd zss;
    Eigen::Vector2cd zs4, z4s;
    for (int a = 0; a < 2; ++a) {
        for (int b = 0; b < 2; ++b)
            zss(a, b) = z(s[a], s[b]);
        zs4(a) = z(s[a], 3);
        z4s(a) = z(3, s[a]);
    }
    return z(3, 3) - (z4s.transpose() * (zss.inverse() * zs4))(0);
}

} // namespace

class TestCummins : public QObject {
    Q_OBJECT
private slots:
    void stateSpaceMatchesDirectConvolution()
    {
        // μ(t) = ∫K(t−τ)ẋ(τ)dτ for a velocity made of 40 random sinusoids in 0.1 .. 2.5 rad/s
        // (the band of the box's damping), 150 s at Δt = 0.05 s. Direct: trapezoid with K(t) of
        // the cosine transform (error O(Δt²) and the truncation at T_K); state space: the
        // rational fits (1 % target per pair) integrated exactly. Tolerance: 3 % of the RMS of
        // μ per mode (the fit error plus the truncation of K at 1 % of its peak).
        const RadiationTable table = radiationTable(test::boxBody().db);
        const RetardationFunctions k = computeRetardation(table);
        const RadiationStateSpace ss = fitRadiationStateSpace(table, k.addedMassInfinity);
        qInfo("box: %d pairs fitted, %d complex states, max fit error %.3f %%, max |p| %.2f rad/s",
              int(ss.entries.size()), ss.nComplexStates(), 100 * ss.maxFitError(),
              ss.maxPoleMagnitude());
        for (const auto& e : ss.entries)
            qInfo("  pair (%d,%d): order %d, error %.3f %%", e.row + 1, e.col + 1, e.kernel.order(),
                  100 * e.kernel.fitError);
        QVERIFY(ss.maxFitError() < 0.01);
        const double dt = 0.05;
        const int nT = 3000;
        std::mt19937_64 rng(7);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        Eigen::MatrixXd v = Eigen::MatrixXd::Zero(nT, 6);
        for (int m = 0; m < 6; ++m)
            for (int c = 0; c < 40; ++c) {
                const double w = 0.1 + 2.4 * u(rng), ph = 2 * kPi * u(rng);
                for (int i = 0; i < nT; ++i)
                    v(i, m) += std::sin(w * i * dt + ph) * std::min(1.0, i * dt / 20.0);
            }
        const Eigen::MatrixXd direct = directConvolution([&](double t) { return k.at(t); }, v, dt);
        const Eigen::MatrixXd state = stateSpaceConvolution(ss, v, dt);
        for (int m = 0; m < 6; ++m) {
            const double rms = std::sqrt(direct.col(m).squaredNorm() / nT);
            const double err = std::sqrt((direct.col(m) - state.col(m)).squaredNorm() / nT) / rms;
            qInfo("mode %d: RMS μ %.4g, state-space vs direct %.3f %%", m + 1, rms, 100 * err);
            QVERIFY2(err < 0.03, qPrintable(QString("mode %1: %2").arg(m + 1).arg(err)));
        }
    }

    void freeRollDecayLinear()
    {
        const test::BoxVessel v = test::boxVessel();
        const HydroDatabase& db = test::boxBody().db;
        const NaturalPeriods np = naturalPeriods(db, 0, v.mass, v.stiffness);
        const double wn = 2 * kPi / np.roll;
        // Extra linear roll damping: 3 % of critical at ω_φ (I_eff of natural_periods.h).
        const double b44 = 0.03 * 2.0 * std::sqrt(v.stiffness(3, 3) * np.rollInertia);
        TimeDomainInput in = test::boxInput();
        in.bodies[0].linearRollDamping = b44;
        in.initialPosition = Eigen::VectorXd::Zero(6);
        in.initialPosition(3) = degToRad(10.0);
        in.duration = 12 * np.roll;
        in.timeStep = np.roll / 200.0;
        in.transientDuration = 0.0;
        NullFeedback fb;
        const TimeDomainResult r = simulate(in, fb);
        CumminsResult c;
        c.time = r.time;
        c.position = r.position;
        const double td = zeroCrossingPeriod(c, 3, 8);
        const auto ex = extremes(c, 3);
        // Logarithmic decrement over whole cycles (every second extreme).
        double delta = 0.0;
        int nd = 0;
        for (std::size_t k = 0; k + 2 < ex.size() && k < 12; ++k, ++nd)
            delta += std::log(ex[k].first / ex[k + 2].first);
        delta /= nd;
        const double zetaTd = delta / std::sqrt(4 * kPi * kPi + delta * delta);
        // Linear model's damping ratio at ω_φ: ζ = B_eff / (2 I_eff ω_φ), from the effective
        // roll impedance (sway, yaw eliminated) of the frequency-domain equations.
        const cd z = effectiveRollImpedance(v, b44, wn);
        const double bEff = z.imag() / wn;
        const double zetaFd = bEff / (2.0 * np.rollInertia * wn);
        const double tn = td * std::sqrt(1.0 - zetaTd * zetaTd);
        qInfo("box roll: natural period %.4f s (natural_periods), decay: damped %.4f s, "
              "undamped %.4f s (%.3f %%); ζ time domain %.4f, frequency domain %.4f (%.2f %%); "
              "T_K %.1f s, %d states",
              np.roll, td, tn, 100 * (tn / np.roll - 1), zetaTd, zetaFd,
              100 * (zetaTd / zetaFd - 1), r.retardation.truncationTime, r.memory.nComplexStates());
        // Period: 1 % (issue 21). Damping: the decay is not one exponential when B(ω) varies
        // across the resonance; the linear model's ζ at ω_φ within 5 % of itself.
        QVERIFY(std::abs(tn / np.roll - 1) < 0.01);
        QVERIFY(std::abs(zetaTd / zetaFd - 1) < 0.05);
    }

    void quadraticDampingDecrementLaw()
    {
        // One degree of freedom in effect: the box's 6x6 model with constant added mass A(ω_φ)
        // as "A∞" and no memory, roll damping B_q φ̇|φ̇| only. Energy balance over a half cycle
        // of φ ≈ φ̄ cos ωt (I ω² = C): C φ̄ Δφ = ∫ B_q |φ̇|³ dt = (4/3) B_q ω² φ̄³, so
        //     Δφ = (4/3) (B_q / I) φ̄²   per half cycle, φ̄ the mean of the two extremes
        // (Froude's decrement analysis; e.g. Himeno 1981, "Prediction of ship roll damping -
        // state of the art", Univ. Michigan NAME 239, eq. 2.5). I = I_eff of natural_periods.h
        // (sway and yaw move with the roll). The law is the first term of an expansion in the
        // damping: with Δφ/φ̄ <~ 0.1 here the next term is ~1 % : tolerance 3 % on the fitted
        // coefficient of φ̄², and the linear coefficient must be ~0 (< 5 % of the total Δφ).
        const test::BoxVessel v = test::boxVessel();
        const HydroDatabase& db = test::boxBody().db;
        const NaturalPeriods np = naturalPeriods(db, 0, v.mass, v.stiffness);
        const double wn = 2 * kPi / np.roll;
        const RadiationCoefficients rc = interpolateRadiation(db, wn);
        CumminsModel m;
        m.mass = v.mass;
        m.stiffness = v.stiffness;
        m.damping = Eigen::MatrixXd::Zero(6, 6);
        m.radiation.nModes = 6;
        m.radiation.addedMassInfinity = rc.addedMass;
        const double iEff = effectiveRollInertia(db, 0, v.mass, wn);
        const double bq = 0.3 * iEff; // Δφ/φ̄ = 0.4 φ̄ = 0.07 at 10°
        RollNonlinearity roll;
        roll.quadraticDamping = bq;
        m.roll = {roll};
        CumminsOptions o;
        o.timeStep = np.roll / 200.0;
        o.duration = 20 * np.roll;
        o.position = Eigen::VectorXd::Zero(6);
        o.position(3) = degToRad(10.0);
        NullFeedback fb;
        const CumminsResult r = integrateCummins(m, {}, o, fb);
        const auto ex = extremes(r, 3);
        // Least squares Δφ = a φ̄ + b φ̄² over consecutive extremes.
        Eigen::MatrixXd a(Eigen::Index(ex.size() - 1), 2);
        Eigen::VectorXd d(a.rows());
        for (Eigen::Index k = 0; k < a.rows(); ++k) {
            const double p0 = ex[std::size_t(k)].first, p1 = ex[std::size_t(k + 1)].first;
            const double mean = 0.5 * (p0 + p1);
            a(k, 0) = mean;
            a(k, 1) = mean * mean;
            d(k) = p0 - p1;
        }
        const Eigen::Vector2d c = a.colPivHouseholderQr().solve(d);
        const double expected = 4.0 / 3.0 * bq / iEff;
        qInfo("quadratic decay: %d half cycles from 10° to %.2f°; Δφ = %.4g φ̄ + %.4f φ̄², law "
              "(4/3) B_q/I = %.4f (%.2f %%)",
              int(a.rows()), radToDeg(ex.back().first), c(0), c(1), expected,
              100 * (c(1) / expected - 1));
        QVERIFY(std::abs(c(1) / expected - 1) < 0.03);
        QVERIFY(std::abs(c(0)) * a(0, 0) < 0.05 * d(0));
    }

    void gzRestoringHardensLikeTheWallSidedDuffing()
    {
        // The box's own GZ curve (mesh/stability.h, wall-sided to 26.6°) as roll restoring,
        // constant added mass A(ω_φ), no memory, no damping: roll from 10° (and, as the linear
        // check, from 0.5°). Δg GZ = Δg sin φ (GM + ½ BM tan² φ) = C44 φ (1 + ε φ² + O(φ⁴)),
        // ε = (½BM − GM/6)/GM, so the free oscillation is Duffing's, with the frequency
        // ω = ω₀ (1 + (3/8) ε a² + O(a⁴)) at amplitude a (Lindstedt-Poincaré; e.g. Nayfeh &
        // Mook, Nonlinear Oscillations, §4.1). At 10° the shift is 1.2 %, the O(a⁴) terms
        // ~3e-4 of the period: tolerance 10 % of the predicted shift. At 0.5° the period is
        // the linear one, T₀ = 2π sqrt(I_eff/C44), within 1e-4.
        const test::BoxVessel v = test::boxVessel();
        const test::SolvedBody& s = test::boxBody();
        const NaturalPeriods np = naturalPeriods(s.db, 0, v.mass, v.stiffness);
        const double wn = 2 * kPi / np.roll;
        CumminsModel m;
        m.mass = v.mass;
        m.stiffness = v.stiffness;
        m.damping = Eigen::MatrixXd::Zero(6, 6);
        m.radiation.nModes = 6;
        m.radiation.addedMassInfinity = interpolateRadiation(s.db, wn).addedMass;
        RollNonlinearity roll;
        roll.gz = std::make_shared<GzCurve>(computeGzCurve(
            s.hull, Eigen::Vector3d::Zero(), symmetricHeelAngles(degToRad(20.0), degToRad(1.0))));
        roll.weight = v.displacement * test::kG;
        m.roll = {roll};
        const double iEff = effectiveRollInertia(s.db, 0, v.mass, wn);
        const double t0 = 2 * kPi * std::sqrt(iEff / v.stiffness(3, 3));
        const double gm = v.stiffness(3, 3) / roll.weight, bm = 8.0 * 8.0 / (12.0 * 2.5);
        const double eps = (0.5 * bm - gm / 6.0) / gm;
        NullFeedback fb;
        CumminsOptions o;
        o.timeStep = t0 / 400.0;
        o.duration = 6 * t0;
        double measured[2] = {0, 0};
        const double amp[2] = {degToRad(10.0), degToRad(0.5)};
        for (int c = 0; c < 2; ++c) {
            o.position = Eigen::VectorXd::Zero(6);
            o.position(3) = amp[c];
            measured[c] = zeroCrossingPeriod(integrateCummins(m, {}, o, fb), 3, 5);
        }
        const double predicted = t0 / (1.0 + 3.0 / 8.0 * eps * amp[0] * amp[0]);
        qInfo("GZ restoring: T0 %.4f s (GM %.4f m, ε %.3f); at 10° %.4f s, Duffing %.4f s "
              "(shift %.3f %% vs %.3f %%); at 0.5° %.4f s",
              t0, gm, eps, measured[0], predicted, 100 * (1 - measured[0] / t0),
              100 * (1 - predicted / t0), measured[1]);
        QVERIFY(std::abs((t0 - measured[0]) / (t0 - predicted) - 1) < 0.10);
        QVERIFY(std::abs(measured[1] / t0 - 1) < 1e-4);
    }

    void rejectsBadInput()
    {
        const test::BoxVessel v = test::boxVessel();
        CumminsModel m;
        m.mass = v.mass;
        m.stiffness = v.stiffness;
        m.damping = Eigen::MatrixXd::Zero(6, 6);
        m.radiation.nModes = 6;
        m.radiation.addedMassInfinity = Eigen::MatrixXd::Zero(6, 6);
        CumminsOptions o;
        NullFeedback fb;
        o.timeStep = 10.0; // far beyond the heave period's stability limit
        o.duration = 100.0;
        QVERIFY_THROWS_EXCEPTION(InputError, integrateCummins(m, {}, o, fb));
        o.timeStep = 0.05;
        RollNonlinearity bad;
        bad.mode = 2; // heave, not a roll
        m.roll = {bad};
        QVERIFY_THROWS_EXCEPTION(InputError, integrateCummins(m, {}, o, fb));
        m.roll.clear();
        // Cancellation stops the run with CancelledError.
        fb.cancel();
        QVERIFY_THROWS_EXCEPTION(CancelledError, integrateCummins(m, {}, o, fb));
    }
};

QTEST_APPLESS_MAIN(TestCummins)
#include "test_cummins.moc"
