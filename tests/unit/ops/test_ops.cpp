// Unit tests of core/ops: launch-and-recovery transfer functions for simple rigid-body motions
// (kinematics s = ξ_t + ξ_r × (p − o), conventions.md), statistics grids against closed forms
// (Hs/4, the E1 form of m4 of the Bretschneider spectrum, the cos² spreading average),
// PolarGrid fields and the operability logic.
#include "base/error.h"
#include "base/units.h"
#include "ops/lar_statistics.h"
#include "ops/lar_transfer.h"
#include "ops/limits.h"

#include <QtTest>

#include <cmath>
#include <functional>

using namespace davit;

namespace {

using Filler = std::function<void(LarInput&, Configuration, std::size_t, int s, int h, int w)>;

std::vector<double> linspace(double a, double b, int n)
{
    std::vector<double> x(n);
    for (int i = 0; i < n; ++i)
        x[i] = a + (b - a) * i / (n - 1);
    return x;
}

std::vector<double> fullCircle(double stepDeg)
{
    std::vector<double> h;
    for (double d = 0.0; d < 360.0 - 1e-9; d += stepDeg)
        h.push_back(degToRad(d));
    return h;
}

LarInput makeInput(std::vector<double> speeds, std::vector<double> headings,
                   std::vector<double> omegas, const Filler& fill)
{
    LarInput in;
    in.speeds = std::move(speeds);
    in.headings = std::move(headings);
    in.omegas = std::move(omegas);
    in.geometry.craneTip = {-20.0, -7.0, 12.0}; // P: aft, starboard, high
    in.geometry.boatReference = {-20.0, -12.0, 0.0};
    in.geometry.liftingPoint = {0.5, 0.0, 1.5}; // Q, boat axes
    in.allocate();
    for (int c = 0; c < kConfigurationCount; ++c)
        for (int s = 0; s < in.nSpeeds(); ++s)
            for (int h = 0; h < in.nHeadings(); ++h)
                for (int w = 0; w < in.nOmegas(); ++w)
                    fill(in, static_cast<Configuration>(c), in.cell(s, h, w), s, h, w);
    return in;
}

// m4 of the Bretschneider spectrum on [w1, w2]: (A/4)[E1(B/w2⁴) − E1(B/w1⁴)] (see test_seaway).
double bretschneiderM4(double hs, double tp, double w1, double w2)
{
    const double wp = 2.0 * kPi / tp;
    const double a = 5.0 / 16.0 * hs * hs * std::pow(wp, 4), b = 1.25 * std::pow(wp, 4);
    return a / 4.0 * (-std::expint(-b / std::pow(w2, 4)) + std::expint(-b / std::pow(w1, 4)));
}

bool near(Complex a, Complex b, double tol = 1e-12)
{
    return std::abs(a - b) <= tol;
}

} // namespace

class TestOps : public QObject {
    Q_OBJECT
private slots:
    void heaveInPhaseGivesNoRelativeMotion()
    {
        // Both vessels heave 1 m/m in phase: P and Q move together (relative motions 0), each
        // point accelerates −ωe² · 1, and with η(P) = heave the surface follows the tip.
        const LarInput in =
            makeInput({0.0, 5.0}, {0.0, kPi}, linspace(0.3, 2.0, 5),
                      [](LarInput& x, Configuration c, std::size_t i, int, int, int) {
                          x.set(c).ship[i][2] = Complex(0.6, -0.3);
                          x.set(c).boat[i][2] = Complex(0.6, -0.3);
                          x.set(c).surfaceElevationAtP[i] = Complex(0.6, -0.3);
                      });
        const LarTransferFunctions tf = computeLarTransferFunctions(in);
        for (Configuration c : {Configuration::Alone, Configuration::Interaction})
            for (int s = 0; s < 2; ++s)
                for (int h = 0; h < 2; ++h)
                    for (int w = 0; w < 5; ++w) {
                        const double we = tf.omegaE[tf.cell(s, h, w)];
                        const double om = in.omegas[w];
                        QVERIFY(std::abs(we - (om - om * om / in.g * in.speeds[s] *
                                                        std::cos(in.headings[h]))) < 1e-14);
                        const Complex z(0.6, -0.3);
                        QVERIFY(near(tf.at(c, LarParameter::RelativeVerticalDisplacement, s, h, w),
                                     0.0));
                        QVERIFY(
                            near(tf.at(c, LarParameter::RelativeVerticalVelocity, s, h, w), 0.0));
                        QVERIFY(near(tf.at(c, LarParameter::RelativeLateralDisplacement, s, h, w),
                                     0.0));
                        QVERIFY(near(
                            tf.at(c, LarParameter::CraneTipVerticalVelocityRelSurface, s, h, w),
                            0.0));
                        QVERIFY(near(tf.at(c, LarParameter::CraneTipVerticalAcceleration, s, h, w),
                                     -we * we * z));
                        QVERIFY(near(tf.at(c, LarParameter::BoatVerticalAcceleration, s, h, w),
                                     -we * we * z));
                        QVERIFY(near(tf.at(c, LarParameter::ShipRoll, s, h, w), 0.0));
                    }
    }
    void rotationsMovePointsByLeverArms()
    {
        // Ship roll ξ4 = r: s(P) = ξ_r × rP, so s_y(P) = −z_P r and s_z(P) = y_P r (positive roll
        // lowers the starboard side, y_P < 0); pitch ξ5 = p: s_z(P) = −x_P p; yaw ξ6 = q:
        // s_y(P) = x_P q. The boat does not move here.
        const Complex r(0.02, 0.01), p(-0.004, 0.003), q(0.001, -0.002);
        const LarInput in =
            makeInput({0.0}, {kPi / 2}, {0.5, 0.8},
                      [&](LarInput& x, Configuration c, std::size_t i, int, int, int) {
                          x.set(c).ship[i][3] = r;
                          x.set(c).ship[i][4] = p;
                          x.set(c).ship[i][5] = q;
                      });
        const LarTransferFunctions tf = computeLarTransferFunctions(in);
        const Eigen::Vector3d P = in.geometry.craneTip;
        for (int w = 0; w < 2; ++w) {
            const Configuration c = Configuration::Interaction;
            const Complex sy = -P.z() * r + P.x() * q;
            const Complex sz = P.y() * r - P.x() * p;
            const double we = tf.omegaE[tf.cell(0, 0, w)];
            QVERIFY(near(tf.at(c, LarParameter::RelativeLateralDisplacement, 0, 0, w), sy));
            QVERIFY(near(tf.at(c, LarParameter::RelativeVerticalDisplacement, 0, 0, w), sz));
            QVERIFY(near(tf.at(c, LarParameter::RelativeLateralVelocity, 0, 0, w),
                         Complex(0.0, we) * sy));
            QVERIFY(
                near(tf.at(c, LarParameter::CraneTipVerticalAcceleration, 0, 0, w), -we * we * sz));
            QVERIFY(near(tf.at(c, LarParameter::ShipRoll, 0, 0, w), r));
            QVERIFY(near(tf.at(c, LarParameter::BoatRoll, 0, 0, w), 0.0));
        }
        // Pure roll only: lateral displacement of P = −z_P·roll exactly.
        const LarInput in2 = makeInput({0.0}, {0.0}, {0.5, 0.8},
                                       [&](LarInput& x, Configuration c, std::size_t i, int, int,
                                           int) { x.set(c).ship[i][3] = r; });
        const LarTransferFunctions tf2 = computeLarTransferFunctions(in2);
        QVERIFY(
            near(tf2.at(Configuration::Alone, LarParameter::RelativeLateralDisplacement, 0, 0, 1),
                 -12.0 * r));
    }
    void boatMotionsAtTheLiftingPoint()
    {
        // Boat roll ξ4 = r and sway 0.1: s(Q) = (0, 0.1 − z_Q r, y_Q r) with the arm Q − o_boat;
        // relative displacement = −s(Q). With the boat yawed 90°, its own x axis is the study
        // y axis: boat roll = ξ4 cos ψ + ξ5 sin ψ = ξ5, and the arm (0.5, 0, 1.5) turns into
        // (0, 0.5, 1.5).
        const Complex r(0.03, -0.01), sway(0.1, 0.0), p(0.02, 0.005);
        LarInput in = makeInput({0.0}, {0.0}, {0.5, 0.8},
                                [&](LarInput& x, Configuration c, std::size_t i, int, int, int) {
                                    x.set(c).boat[i][1] = sway;
                                    x.set(c).boat[i][3] = r;
                                    x.set(c).boat[i][4] = p;
                                });
        LarTransferFunctions tf = computeLarTransferFunctions(in);
        const Configuration c = Configuration::Alone;
        // arm (0.5, 0, 1.5): s_y = sway − 1.5 r, s_z = 0 r − 0.5 p
        QVERIFY(
            near(tf.at(c, LarParameter::RelativeLateralDisplacement, 0, 0, 0), -(sway - 1.5 * r)));
        QVERIFY(near(tf.at(c, LarParameter::RelativeVerticalDisplacement, 0, 0, 0), 0.5 * p));
        QVERIFY(near(tf.at(c, LarParameter::BoatRoll, 0, 0, 0), r));
        in.geometry.boatYaw = kPi / 2;
        tf = computeLarTransferFunctions(in);
        QVERIFY(near(tf.at(c, LarParameter::BoatRoll, 0, 0, 0), p, 1e-15));
        // arm (0, 0.5, 1.5): s_y = sway − 1.5 r, s_z = 0.5 r − 0·p
        QVERIFY(near(tf.at(c, LarParameter::RelativeVerticalDisplacement, 0, 0, 0), -0.5 * r));
        QVERIFY(
            near(tf.at(c, LarParameter::RelativeLateralDisplacement, 0, 0, 0), -(sway - 1.5 * r)));
        QVERIFY(near(incidentElevation(0.1, 10.0, 0.0, 0.0), std::exp(Complex(0.0, -1.0))));
    }
    void statisticsMatchClosedForms()
    {
        // Ship heave = 1 (a crane tip that follows the wave), boat still, η(P) = 0, U = 0:
        //   relative vertical displacement |H| = 1: RMS² = ∫ S dω (→ Hs²/16), significant = Hs/2;
        //   crane tip acceleration |H| = ω²: RMS² = m4 of the spectrum on the grid (E1 form).
        // Trapezoid on 2001 points over 0.1..8 rad/s: relative error < 1e-5 in m0 and m4.
        const double hs = 1.25, tp = 7.5, w1 = 0.1, w2 = 8.0;
        const LarInput in = makeInput({0.0}, fullCircle(90.0), linspace(w1, w2, 2001),
                                      [](LarInput& x, Configuration c, std::size_t i, int, int,
                                         int) { x.set(c).ship[i][2] = 1.0; });
        const LarTransferFunctions tf = computeLarTransferFunctions(in);
        SeaCondition sea{"test", WaveSpectrum::bretschneider(hs, tp),
                         DirectionalSpreading::longCrested()};
        const LarStatistics st = computeLarStatistics(tf, sea);
        const double m0 = std::pow(
            st.rmsOf(Configuration::Alone, LarParameter::RelativeVerticalDisplacement)(0, 2), 2);
        const double wp = 2 * kPi / tp;
        const double m0Exact =
            hs * hs / 16.0 *
            (std::exp(-1.25 * std::pow(wp / w2, 4)) - std::exp(-1.25 * std::pow(wp / w1, 4)));
        QVERIFY(std::abs(m0 / m0Exact - 1.0) < 1e-5);
        QVERIFY(std::abs(st.waveEnergyCoverage - m0Exact / (hs * hs / 16.0)) < 1e-5);
        const double m4 = std::pow(
            st.rmsOf(Configuration::Interaction, LarParameter::CraneTipVerticalAcceleration)(0, 1),
            2);
        QVERIFY2(std::abs(m4 / bretschneiderM4(hs, tp, w1, w2) - 1.0) < 1e-5,
                 qPrintable(QString::number(m4 / bretschneiderM4(hs, tp, w1, w2) - 1.0)));
        // Significant = 2 RMS = Hs/2 (the grid sees all but 1e-6 of the energy here).
        const PolarGrid g = larPolarGrid(st, LarParameter::RelativeVerticalDisplacement,
                                         Configuration::Alone, Statistic::Significant);
        QVERIFY(std::abs(g.values(0, 0) / (hs / 2.0) - 1.0) < 1e-4);
        // Tz of the displacement: 2π√(m0/m2) of the wave spectrum on [w1, w2], with the
        // truncated closed form m2 = (A/4) √(π/B) [erfc(√t2) − erfc(√t1)], t = B/ω⁴.
        const double a = 5.0 / 16.0 * hs * hs * std::pow(wp, 4), b = 1.25 * std::pow(wp, 4);
        const double m2Exact =
            a / 4.0 * std::sqrt(kPi / b) *
            (std::erfc(std::sqrt(b) / (w2 * w2)) - std::erfc(std::sqrt(b) / (w1 * w1)));
        const double tzExact = 2.0 * kPi * std::sqrt(m0Exact / m2Exact);
        QVERIFY(
            std::abs(st.tz[0][index(LarParameter::RelativeVerticalDisplacement)](0, 0) / tzExact -
                     1.0) < 1e-5);
    }
    void followingSeasAndSpeed()
    {
        // U = 8 m/s, μ = 0: ωe changes sign at ω = g/U = 1.23 rad/s. The velocity iωe·1 needs
        // no special handling: its m0 equals the seaway moment m2 with |ωe|² on the same grid.
        const std::vector<double> w = linspace(0.2, 3.0, 300);
        const LarInput in = makeInput({8.0}, {0.0, kPi}, w,
                                      [](LarInput& x, Configuration c, std::size_t i, int, int,
                                         int) { x.set(c).ship[i][2] = 1.0; });
        const LarTransferFunctions tf = computeLarTransferFunctions(in);
        const SeaCondition sea{"", WaveSpectrum::jonswap(2.0, 8.0),
                               DirectionalSpreading::longCrested()};
        const LarStatistics st = computeLarStatistics(tf, sea);
        const SpectralQuadrature q(w, sea.spectrum);
        const std::vector<double> one(w.size(), 1.0);
        for (int h = 0; h < 2; ++h) {
            const double* we = tf.omegaE.data() + tf.cell(0, h, 0);
            const double v = st.rmsOf(Configuration::Alone,
                                      LarParameter::CraneTipVerticalVelocityRelSurface)(0, h);
            QVERIFY(std::abs(v * v / q.moment(2, one.data(), we) - 1.0) < 1e-12);
        }
        QVERIFY(tf.omegaE[tf.cell(0, 0, 0)] > 0.0 && tf.omegaE[tf.cell(0, 0, 299)] < 0.0);
        // Following seas are slower in encounter: smaller velocity than head seas.
        QVERIFY(st.rmsOf(Configuration::Alone, LarParameter::RelativeVerticalVelocity)(0, 0) <
                st.rmsOf(Configuration::Alone, LarParameter::RelativeVerticalVelocity)(0, 1));
    }
    void shortCrestedAveragesOverDirections()
    {
        // Ship heave H = cos μ: with cos² spreading (s = 1, 15° steps) the mean square at mean
        // direction μ̄ is ∫ (2/π)cos²θ cos²(μ̄ + θ) dθ · m0 = (1/2 + cos 2μ̄ / 4) m0, and the
        // 15° sum is exact for this trigonometric polynomial.
        const std::vector<double> heads = fullCircle(15.0);
        const LarInput in = makeInput({0.0}, heads, linspace(0.2, 3.0, 60),
                                      [&](LarInput& x, Configuration c, std::size_t i, int, int h,
                                          int) { x.set(c).ship[i][2] = std::cos(heads[h]); });
        const LarTransferFunctions tf = computeLarTransferFunctions(in);
        const SeaCondition sea{"SS4", WaveSpectrum::jonswap(1.88, 8.8),
                               DirectionalSpreading::cosine2s(1.0, degToRad(15.0))};
        const LarStatistics st = computeLarStatistics(tf, sea);
        const SpectralQuadrature q(in.omegas, sea.spectrum);
        for (int h = 0; h < int(heads.size()); ++h) {
            const double v = st.rmsOf(Configuration::Interaction,
                                      LarParameter::RelativeVerticalDisplacement)(0, h);
            const double expect = (0.5 + 0.25 * std::cos(2.0 * heads[h])) * q.waveVariance();
            QVERIFY(std::abs(v * v - expect) < 1e-12 * q.waveVariance());
        }
        // A response spectrum integrates (same quadrature) to the cell's m0.
        const std::vector<double> sr = larResponseSpectrum(
            tf, sea, Configuration::Interaction, LarParameter::RelativeVerticalDisplacement, 0, 3);
        const std::vector<double> qw = quadratureWeights(in.omegas);
        double m0 = 0.0;
        for (std::size_t i = 0; i < sr.size(); ++i)
            m0 += qw[i] * sr[i];
        QVERIFY(std::abs(std::sqrt(m0) -
                         st.rmsOf(Configuration::Interaction,
                                  LarParameter::RelativeVerticalDisplacement)(0, 3)) < 1e-12);
        // The study-file form gives the same sea; unequal headings cannot carry spreading.
        const SeaCondition same = makeSeaCondition("SS4", "jonswap", 1.88, 8.8, 3.3, 1.0, heads);
        QCOMPARE(same.spreading.weights, sea.spreading.weights);
        QCOMPARE(same.describe(), sea.describe());
        QVERIFY_THROWS_EXCEPTION(
            InputError, makeSeaCondition("", "jonswap", 1.0, 8.0, 3.3, 1.0, {0.0, 0.1, 0.3}));
        QVERIFY_THROWS_EXCEPTION(InputError, makeSeaCondition("", "pm", 1.0, 8.0, 3.3, 0.0, heads));
        QVERIFY(makeSeaCondition("", "bretschneider", 1.0, 8.0, 3.3, 0.0, {0.0, 0.1, 0.3})
                    .spreading.isLongCrested());
        // A heading grid without the spread directions is refused.
        const LarInput coarse =
            makeInput({0.0}, fullCircle(90.0), linspace(0.2, 3.0, 10),
                      [](LarInput&, Configuration, std::size_t, int, int, int) {});
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 computeLarStatistics(computeLarTransferFunctions(coarse), sea));
    }
    void polarGridsCarryTheirLabels()
    {
        // Ship roll 0.01 rad/m in "alone", 0.02 in "interaction": roll shows in degrees, the
        // difference grid is interaction − alone, significant = 2 RMS.
        const LarInput in =
            makeInput({0.0, 2.0}, fullCircle(120.0), linspace(0.2, 3.0, 40),
                      [](LarInput& x, Configuration c, std::size_t i, int, int, int) {
                          x.set(c).ship[i][3] = c == Configuration::Alone ? 0.01 : 0.02;
                      });
        const SeaCondition sea{"upper SS3", WaveSpectrum::jonswap(1.25, 7.5),
                               DirectionalSpreading::longCrested()};
        const LarStatistics st = computeLarStatistics(computeLarTransferFunctions(in), sea);
        const OperatorLimits lim = OperatorLimits::defaults();
        const std::vector<PolarGrid> all = allLarPolarGrids(st, Statistic::Significant, &lim);
        QCOMPARE(int(all.size()), 36);
        const PolarGrid& a = all[4 * index(LarParameter::ShipRoll)];
        const PolarGrid& b = all[4 * index(LarParameter::ShipRoll) + 1];
        const PolarGrid& f = all[4 * index(LarParameter::ShipRoll) + 2];
        const PolarGrid& d = all[4 * index(LarParameter::ShipRoll) + 3];
        QCOMPARE(a.parameter, std::string("ship_roll"));
        QCOMPARE(a.unit, std::string("deg"));
        QCOMPARE(a.statistic, std::string("significant"));
        QCOMPARE(a.configuration, std::string("alone"));
        QCOMPARE(b.configuration, std::string("interaction"));
        QCOMPARE(f.configuration, std::string("free_floating"));
        QCOMPARE(d.configuration, std::string("difference"));
        QCOMPARE(a.seaState, std::string("upper SS3, JONSWAP Hs 1.25 m, Tp 7.5 s, γ 3.3, "
                                         "long-crested"));
        QCOMPARE(int(a.values.rows()), 2);
        QCOMPARE(int(a.values.cols()), 3);
        const double rmsWave =
            std::sqrt(SpectralQuadrature(in.omegas, sea.spectrum).waveVariance());
        QVERIFY(std::abs(a.values(1, 2) - 2.0 * radToDeg(0.01) * rmsWave) < 1e-12);
        QVERIFY(std::abs(d.values(0, 1) - 2.0 * radToDeg(0.01) * rmsWave) < 1e-12);
        QVERIFY(std::abs(a.limit - 8.0) < 1e-12); // 4° RMS = 8° significant
        QCOMPARE(d.limit, 0.0);
        QCOMPARE(all[0].parameter, std::string("crane_tip_vertical_acceleration"));
        QCOMPARE(all[0].unit, std::string("m/s²"));
        QVERIFY(std::abs(all[0].limit - 0.4 * 9.80665) < 1e-12);
    }
    void operabilityMapLogic()
    {
        // Hand-made statistics: crane tip acceleration ramps with speed, ship roll with heading.
        LarStatistics st;
        st.speeds = {0.0, 1.0, 2.0};
        st.headings = {0.0, kPi / 2, kPi, 3 * kPi / 2};
        for (auto& cfg : st.rms)
            for (auto& m : cfg)
                m = Eigen::MatrixXd::Zero(3, 4);
        auto& acc = st.rms[index(Configuration::Interaction)]
                          [index(LarParameter::CraneTipVerticalAcceleration)];
        auto& roll = st.rms[index(Configuration::Interaction)][index(LarParameter::ShipRoll)];
        for (int s = 0; s < 3; ++s)
            for (int h = 0; h < 4; ++h) {
                acc(s, h) = 1.0 * s;                       // m/s², limit 1.96: speed 2 fails
                roll(s, h) = degToRad(h == 1 ? 5.0 : 1.0); // from starboard fails (4° RMS)
            }
        OperatorLimits lim = OperatorLimits::defaults();
        OperabilityMap m = computeOperability(st, lim, Configuration::Interaction);
        // Failing cells: row 2 (4) + column 1 of rows 0,1 (2) -> 6 of 12.
        QCOMPARE(m.operable.sum(), 6);
        QCOMPARE(m.operableFraction, 0.5);
        QCOMPARE(m.operable(0, 0), 1);
        QCOMPARE(m.operable(2, 0), 0);
        QCOMPARE(m.operable(0, 1), 0);
        QCOMPARE(m.governing(0, 1), index(LarParameter::ShipRoll));
        QCOMPARE(m.governing(2, 0), index(LarParameter::CraneTipVerticalAcceleration));
        QVERIFY(std::abs(m.utilisation(2, 1) - 5.0 / 4.0) < 1e-12); // roll 5/4 > acc 2/1.96
        QVERIFY(std::abs(m.utilisation(1, 0) - 1.0 / (0.2 * 9.80665)) < 1e-12);
        // The alone configuration is all zeros: operable everywhere.
        QCOMPARE(computeOperability(st, lim, Configuration::Alone).operableFraction, 1.0);
        // Disable roll: only the speed row fails. A significant limit of 4 m/s² is 2 m/s² RMS:
        // speed 2 (2 m/s²) is exactly at the limit and holds.
        lim.disable(LarParameter::ShipRoll);
        QCOMPARE(computeOperability(st, lim, Configuration::Interaction).operable.sum(), 8);
        lim.setEdge("crane_tip_vertical_acceleration", 4.0, Statistic::Significant);
        QCOMPARE(computeOperability(st, lim, Configuration::Interaction).operable.sum(), 12);
        // Roll limit from the edge in degrees.
        lim.setEdge("ship_roll", 10.0, Statistic::Significant); // 5° RMS: 5° holds
        QCOMPARE(computeOperability(st, lim, Configuration::Interaction).operable.sum(), 12);
        // NaN (a failed frequency) is not operable.
        acc(0, 0) = std::numeric_limits<double>::quiet_NaN();
        m = computeOperability(st, lim, Configuration::Interaction);
        QCOMPARE(m.operable(0, 0), 0);
        QVERIFY(std::isnan(m.utilisation(0, 0)));
        // No limits: everything operable, utilisation 0, governing −1.
        m = computeOperability(st, OperatorLimits::none(), Configuration::Interaction);
        QCOMPARE(m.operableFraction, 1.0);
        QCOMPARE(m.governing(1, 1), -1);
        const PolarGrid u = m.utilisationGrid("x", Statistic::Rms);
        QCOMPARE(u.limit, 1.0);
        QVERIFY_THROWS_EXCEPTION(InputError, lim.setEdge("no_such_parameter", 1.0, Statistic::Rms));
        QVERIFY_THROWS_EXCEPTION(InputError, lim.set(LarParameter::BoatRoll, -1.0, Statistic::Rms));
    }
    void badInputIsRefused()
    {
        LarInput in = makeInput({0.0}, {0.0}, {0.5, 0.8},
                                [](LarInput&, Configuration, std::size_t, int, int, int) {});
        in.motions[0].ship.pop_back();
        QVERIFY_THROWS_EXCEPTION(InputError, computeLarTransferFunctions(in));
        in.allocate();
        in.omegas = {0.8, 0.5};
        QVERIFY_THROWS_EXCEPTION(InputError, computeLarTransferFunctions(in));
        in.omegas = {0.5, 0.8};
        in.speeds = {-1.0};
        QVERIFY_THROWS_EXCEPTION(InputError, computeLarTransferFunctions(in));
        QCOMPARE(larParameterFromName("boat_roll"), LarParameter::BoatRoll);
    }
};

QTEST_APPLESS_MAIN(TestOps)
#include "test_ops.moc"
