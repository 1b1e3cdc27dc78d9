// Unit tests of core/ops/cell_flags (issue 17): the tail estimate against closed forms and an
// independent quadrature, the shares of flagged frequencies (a definition: Σ flagged q_i |H|² /
// Σ q_i |H|²), each flag and its threshold, names and reasons, and flags carried into polar grids,
// differences and the operability map.
#include "base/error.h"
#include "base/units.h"
#include "ops/cell_flags.h"
#include "ops/lar_statistics.h"
#include "ops/lar_transfer.h"
#include "ops/limits.h"

#include <QtTest>

#include <cmath>
#include <functional>

using namespace davit;

namespace {

std::vector<double> linspace(double a, double b, int n)
{
    std::vector<double> x(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
        x[static_cast<std::size_t>(i)] = a + (b - a) * i / (n - 1);
    return x;
}

/// ∫_a^b f by composite Simpson with n (even) intervals: independent of the estimator's
/// log-spaced trapezoid.
double simpson(const std::function<double(double)>& f, double a, double b, int n)
{
    const double h = (b - a) / n;
    double s = f(a) + f(b);
    for (int i = 1; i < n; ++i)
        s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
    return s * h / 3.0;
}

/// One speed, one heading (head seas), the ω grid; ship roll ξ4 = 0.01 rad/m and boat roll
/// ξ4 = 0.02 rad/m in every cell and configuration (|H|² constant over ω).
LarInput constantRoll(std::vector<double> omegas, double speed = 0.0)
{
    LarInput in;
    in.speeds = {speed};
    in.headings = {kPi};
    in.omegas = std::move(omegas);
    in.geometry.craneTip = {0.0, -9.0, 8.0};
    in.geometry.boatReference = {0.0, -10.0, 0.0};
    in.geometry.liftingPoint = {0.0, 0.0, 1.5};
    in.allocate();
    for (LarMotionSet& m : in.motions) {
        for (auto& x : m.ship)
            x[3] = 0.01;
        for (auto& x : m.boat)
            x[3] = 0.02;
    }
    return in;
}

CellFlagInputs quietInputs(std::size_t nSpeeds)
{
    CellFlagInputs f;
    f.shipFroude.assign(nSpeeds, 0.1);
    f.boatFroude.assign(nSpeeds, 0.1);
    return f;
}

const SeaCondition kSea{"test", WaveSpectrum::bretschneider(1.25, 7.5),
                        DirectionalSpreading::longCrested()};

} // namespace

class TestCellFlags : public QObject {
    Q_OBJECT
private slots:
    void tailOfAPowerLaw()
    {
        // |H|² = ω^a on a grid ending at ω_N = 1: the fit of the last three points is exact, so
        // the estimate is ∫_1^6 ω^a S(ω) dω. a = 0 has the closed form of the Bretschneider
        // cumulative F(ω) = (Hs²/16) exp(−1.25 (ω_p/ω)⁴): F(6) − F(1). Others against Simpson
        // in ω with 200 000 intervals. Tolerance 1e-6 relative: the estimator's Simpson rule in
        // ln ω on 400 intervals errs by h⁴ (a − 4)⁴ / 180 < 2e-7 for these exponents.
        const WaveSpectrum S = WaveSpectrum::bretschneider(1.25, 7.5);
        const std::vector<double> w = linspace(0.2, 1.0, 17);
        const double wp = 2 * kPi / 7.5;
        const auto F = [&](double x) {
            return 1.25 * 1.25 / 16.0 * std::exp(-1.25 * std::pow(wp / x, 4));
        };
        for (double a : {0.0, 2.0, 4.0, -2.0, -6.0}) {
            std::vector<double> h2;
            for (double x : w)
                h2.push_back(std::pow(x, a));
            const double got = truncatedTail(w, h2, S);
            const double want =
                a == 0.0 ? F(6.0) - F(1.0)
                         : simpson([&](double x) { return std::pow(x, a) * S.density(x); }, 1.0,
                                   6.0, 200000);
            QVERIFY2(std::abs(got / want - 1.0) < 1e-6,
                     qPrintable(QString("a = %1: %2 vs %3").arg(a).arg(got).arg(want)));
        }
        // A steeper rise is clamped to ω⁴ (the growth of a velocity with |ω_e| ∝ ω²).
        std::vector<double> h6;
        for (double x : w)
            h6.push_back(std::pow(x, 6.0));
        const double want4 =
            simpson([&](double x) { return std::pow(x, 4.0) * S.density(x); }, 1.0, 6.0, 200000);
        QVERIFY(std::abs(truncatedTail(w, h6, S) / want4 - 1.0) < 1e-6);
        // Zero at the top: nothing beyond.
        std::vector<double> h0(w.size(), 1.0);
        h0.back() = 0.0;
        QCOMPARE(truncatedTail(w, h0, S), 0.0);
        QVERIFY_THROWS_EXCEPTION(InputError, truncatedTail(w, {1.0}, S));
    }

    void truncatedGridIsFlagged()
    {
        // Ship roll with |H|² constant: the truncated share is the sea energy beyond the grid,
        // F(6) − F(ω_N) by the closed form of the Bretschneider cumulative, over the whole:
        // share = tail / (m0 + tail) with m0 the grid's trapezoid.
        const std::vector<double> w = linspace(0.2, 1.0, 17);
        const LarTransferFunctions tf = computeLarTransferFunctions(constantRoll(w));
        const LarStatistics st = computeLarStatistics(tf, kSea);
        const auto d = computeCellDoubts(tf, st, kSea, quietInputs(1));
        const CellDoubt& c = d[index(Configuration::Alone)][index(LarParameter::ShipRoll)].at(0, 0);
        const double wp = 2 * kPi / 7.5;
        const auto F = [&](double x) {
            return 1.25 * 1.25 / 16.0 * std::exp(-1.25 * std::pow(wp / x, 4));
        };
        const double m0 = SpectralQuadrature(w, kSea.spectrum).waveVariance();
        const double tail = F(6.0) - F(1.0);
        QVERIFY(std::abs(c.truncatedShare - tail / (m0 + tail)) < 1e-6 * c.truncatedShare);
        QVERIFY(c.truncatedShare > 0.3); // Tp 7.5 s: ω_p = 0.84 rad/s, a third beyond 1 rad/s
        QVERIFY(c.has(CellFlag::TruncatedSpectrum));
        // The same on a grid to 3 rad/s: below the 5 % threshold, not flagged.
        const LarTransferFunctions wide =
            computeLarTransferFunctions(constantRoll(linspace(0.2, 3.0, 57)));
        const auto dw =
            computeCellDoubts(wide, computeLarStatistics(wide, kSea), kSea, quietInputs(1));
        const CellDoubt& cw =
            dw[index(Configuration::Alone)][index(LarParameter::ShipRoll)].at(0, 0);
        QVERIFY(cw.truncatedShare < kShareThreshold);
        QVERIFY(!cw.has(CellFlag::TruncatedSpectrum));
    }

    void sharesOfFlaggedFrequencies()
    {
        // Motion flags on the frequencies above 1 rad/s of the interaction configuration only:
        // the share is Σ_{ω > 1} q_i / Σ q_i (|H|² constant), the flag set above 5 %.
        const std::vector<double> w = linspace(0.2, 3.0, 57);
        LarInput in = constantRoll(w);
        LarMotionSet& inter = in.set(Configuration::Interaction);
        inter.flags.assign(in.nCells(), 0);
        for (int i = 0; i < in.nOmegas(); ++i) {
            if (w[static_cast<std::size_t>(i)] > 1.0 + 1e-9)
                inter.flags[in.cell(0, 0, i)] = MotionFlag::Extrapolated | MotionFlag::GapResonant;
            if (w[static_cast<std::size_t>(i)] >= 2.9) // the boat's restraints only
                inter.flags[in.cell(0, 0, i)] |= MotionFlag::RestraintGovernedBoat;
        }
        const LarTransferFunctions tf = computeLarTransferFunctions(in);
        const LarStatistics st = computeLarStatistics(tf, kSea);
        const auto d = computeCellDoubts(tf, st, kSea, quietInputs(1));
        const SpectralQuadrature q(w, kSea.spectrum);
        double all = 0, above = 0, top = 0;
        for (std::size_t i = 0; i < w.size(); ++i) {
            all += q.weights()[i];
            above += w[i] > 1.0 + 1e-9 ? q.weights()[i] : 0.0;
            top += w[i] >= 2.9 ? q.weights()[i] : 0.0;
        }
        const CellDoubt& c =
            d[index(Configuration::Interaction)][index(LarParameter::BoatRoll)].at(0, 0);
        QVERIFY(std::abs(c.shareAboveGrid - above / all) < 1e-12);
        QVERIFY(std::abs(c.shareGapBand - above / all) < 1e-12);
        QVERIFY(std::abs(c.shareRestraint - top / all) < 1e-12);
        QVERIFY(c.has(CellFlag::OmegaEAboveGrid)); // about a third of m0
        QCOMPARE(c.has(CellFlag::GapResonance), above / all > kGapDominance);
        QVERIFY(!c.has(CellFlag::RestraintGoverned)); // about 0.1 % of m0, below 5 %
        // The boat's restraint bit counts for the boat's parameters only, not the ship's.
        QCOMPARE(d[index(Configuration::Interaction)][index(LarParameter::ShipRoll)]
                     .at(0, 0)
                     .shareRestraint,
                 0.0);
        QVERIFY(std::abs(d[index(Configuration::Interaction)]
                          [index(LarParameter::RelativeLateralDisplacement)]
                              .at(0, 0)
                              .shareRestraint -
                         top / all) < 1e-12);
        // The other configurations carry no motion flags.
        QCOMPARE(d[index(Configuration::Alone)][index(LarParameter::BoatRoll)].at(0, 0).flags,
                 std::uint16_t(0));
        QCOMPARE(d[index(Configuration::Alone)][index(LarParameter::BoatRoll)].flaggedCount(), 0);
    }

    void froudeAndRollFlagsFollowTheVessels()
    {
        // The boat at Fn 0.65 (the RHIB at 12 kn): without interaction its parameters and the
        // relative ones are flagged, the ship's are not. Roll: the boat's 2σ = 2·0.02·σ_η rad
        // against a limit of half that: large_roll on the boat's parameters only.
        const std::vector<double> w = linspace(0.2, 3.0, 57);
        const LarTransferFunctions tf = computeLarTransferFunctions(constantRoll(w));
        const LarStatistics st = computeLarStatistics(tf, kSea);
        CellFlagInputs f = quietInputs(1);
        f.boatFroude = {0.65};
        const double sigmaEta = std::sqrt(SpectralQuadrature(w, kSea.spectrum).waveVariance());
        f.boatRollLimit = 0.5 * 2.0 * 0.02 * sigmaEta;
        const auto d = computeCellDoubts(tf, st, kSea, f);
        const auto flagsOf = [&](LarParameter p) {
            return d[index(Configuration::Alone)][index(p)].at(0, 0);
        };
        // With interaction the ship's motions are solved with the boat's speed terms: every
        // parameter carries the boat's Froude number (issue 16, the frigate's roll at speed).
        for (LarParameter p : {LarParameter::ShipRoll, LarParameter::CraneTipVerticalAcceleration})
            QVERIFY(d[index(Configuration::Interaction)][index(p)].at(0, 0).has(
                CellFlag::FroudeAboveRange));
        QVERIFY(flagsOf(LarParameter::BoatRoll).has(CellFlag::FroudeAboveRange));
        QVERIFY(flagsOf(LarParameter::BoatVerticalAcceleration).has(CellFlag::FroudeAboveRange));
        QVERIFY(flagsOf(LarParameter::RelativeLateralDisplacement).has(CellFlag::FroudeAboveRange));
        QVERIFY(!flagsOf(LarParameter::ShipRoll).has(CellFlag::FroudeAboveRange));
        QVERIFY(
            !flagsOf(LarParameter::CraneTipVerticalAcceleration).has(CellFlag::FroudeAboveRange));
        QCOMPARE(flagsOf(LarParameter::BoatRoll).froude, 0.65);
        const CellDoubt roll = flagsOf(LarParameter::BoatRoll);
        QVERIFY(roll.has(CellFlag::LargeRoll));
        QVERIFY(std::abs(roll.rollAmplitude - 2.0 * 0.02 * sigmaEta) < 1e-12);
        QVERIFY(flagsOf(LarParameter::RelativeVerticalVelocity).has(CellFlag::LargeRoll));
        QVERIFY(!flagsOf(LarParameter::ShipRoll).has(CellFlag::LargeRoll));
        // Reasons: one per flag, with the numbers.
        const auto reasons = cellDoubtReasons(roll);
        QCOMPARE(int(reasons.size()), 2);
        QVERIFY(reasons[0].find("0.65") != std::string::npos);
        QVERIFY(reasons[1].find("roll 2σ") != std::string::npos);
        QVERIFY_THROWS_EXCEPTION(InputError, computeCellDoubts(tf, st, kSea, CellFlagInputs{}));
    }

    void staticInstabilityFollowsTheVesselsItReaches()
    {
        // Issue 16 (d): a static instability of the configuration at a speed flags every cell of
        // that speed whose parameter depends on a vessel the instability reaches
        // (SpeedInstability::reaches: bit 0 ship, bit 1 boat), whatever the heading; stable
        // configurations and other speeds are not flagged. Here: alone, the ship unstable at
        // the second speed and reaching only the ship (as in free_floating); interaction
        // reaching both; the eigenvalue is carried into the doubt and its reason.
        const std::vector<double> w = linspace(0.2, 3.0, 57);
        LarInput in = constantRoll(w);
        in.speeds = {0.0, 5.0};
        in.allocate();
        for (LarMotionSet& m : in.motions) {
            for (auto& x : m.ship)
                x[3] = 0.01;
            for (auto& x : m.boat)
                x[3] = 0.02;
        }
        const LarTransferFunctions tf = computeLarTransferFunctions(in);
        const LarStatistics st = computeLarStatistics(tf, kSea);
        CellFlagInputs f = quietInputs(2);
        f.instability[index(Configuration::Alone)] = {SpeedInstability{}, {1, -0.002}};
        f.instability[index(Configuration::Interaction)] = {SpeedInstability{}, {3, -0.0035}};
        const auto d = computeCellDoubts(tf, st, kSea, f);
        const auto at = [&](Configuration c, LarParameter p, int s) {
            return d[index(c)][index(p)].at(s, 0);
        };
        const CellFlag u = CellFlag::StaticallyUnstable;
        QVERIFY(at(Configuration::Alone, LarParameter::ShipRoll, 1).has(u));
        QVERIFY(at(Configuration::Alone, LarParameter::CraneTipVerticalAcceleration, 1).has(u));
        QVERIFY(at(Configuration::Alone, LarParameter::RelativeLateralDisplacement, 1).has(u));
        QVERIFY(!at(Configuration::Alone, LarParameter::BoatRoll, 1).has(u));
        QVERIFY(!at(Configuration::Alone, LarParameter::ShipRoll, 0).has(u));
        QVERIFY(at(Configuration::Interaction, LarParameter::BoatRoll, 1).has(u));
        QVERIFY(!at(Configuration::Interaction, LarParameter::BoatRoll, 0).has(u));
        QVERIFY(!at(Configuration::FreeFloating, LarParameter::ShipRoll, 1).has(u));
        const CellDoubt ship = at(Configuration::Alone, LarParameter::ShipRoll, 1);
        QCOMPARE(ship.staticEigenvalue, -0.002);
        const auto reasons = cellDoubtReasons(ship);
        QCOMPARE(int(reasons.size()), 1);
        QVERIFY(reasons[0].find("statically unstable") != std::string::npos);
        QVERIFY(reasons[0].find("-0.002") != std::string::npos);
        // One entry per speed or none.
        f.instability[index(Configuration::Alone)] = {SpeedInstability{}};
        QVERIFY_THROWS_EXCEPTION(InputError, computeCellDoubts(tf, st, kSea, f));
    }

    void namesRoundTrip()
    {
        for (std::uint16_t bits : {std::uint16_t(0), std::uint16_t(1), std::uint16_t(0x81),
                                   std::uint16_t(0xff), std::uint16_t(0x1ff)})
            QCOMPARE(cellFlagsFromNames(cellFlagNames(bits)), bits);
        QCOMPARE(cellFlagNames(static_cast<std::uint16_t>(CellFlag::TruncatedSpectrum) |
                               static_cast<std::uint16_t>(CellFlag::OmegaEAboveGrid)),
                 std::string("omega_e_above_grid;truncated_spectrum"));
        QVERIFY_THROWS_EXCEPTION(InputError, cellFlagsFromNames("truncated;bogus"));
        QCOMPARE(int(cellFlagInfos().size()), kCellFlagCount);
    }

    void gridsCarryFlags()
    {
        // Flags and reasons reach the polar grids; a difference has the union of both; the
        // operability map carries the governing parameter's flags.
        const LarTransferFunctions tf =
            computeLarTransferFunctions(constantRoll(linspace(0.2, 1.0, 17)));
        LarStatistics st = computeLarStatistics(tf, kSea);
        st.doubts = computeCellDoubts(tf, st, kSea, quietInputs(1));
        const std::vector<PolarGrid> all = allLarPolarGrids(st, Statistic::Significant);
        QCOMPARE(int(all.size()), 4 * kLarParameterCount);
        const PolarGrid& roll = all[4 * index(LarParameter::ShipRoll)];
        QCOMPARE(roll.configuration, std::string("alone"));
        QVERIFY(roll.flagsAt(0, 0) & static_cast<std::uint16_t>(CellFlag::TruncatedSpectrum));
        QVERIFY(roll.noteAt(0, 0).find("beyond the top of the frequency grid") !=
                std::string::npos);
        const PolarGrid& diff = all[4 * index(LarParameter::ShipRoll) + 3];
        QCOMPARE(diff.configuration, std::string("difference"));
        QCOMPARE(diff.flagsAt(0, 0), roll.flagsAt(0, 0));
        QVERIFY(diff.noteAt(0, 0).find("alone: ") != std::string::npos);
        QCOMPARE(all[4 * index(LarParameter::ShipRoll) + 2].configuration,
                 std::string("free_floating"));
        const OperabilityMap m =
            computeOperability(st, OperatorLimits::defaults(), Configuration::Interaction);
        const PolarGrid u = m.utilisationGrid(st.seaState, Statistic::Significant);
        QCOMPARE(u.statistic, std::string("significant"));
        QCOMPARE(int(u.flags.size()), 1);
        const int gov = m.governing(0, 0);
        QVERIFY(gov >= 0);
        QCOMPARE(u.flags[0], st.doubts[index(Configuration::Interaction)][gov].at(0, 0).flags);
        QVERIFY(u.notes[0].rfind(larParameters()[static_cast<std::size_t>(gov)].name, 0) == 0);
    }
};

QTEST_APPLESS_MAIN(TestCellFlags)
#include "test_cell_flags.moc"
