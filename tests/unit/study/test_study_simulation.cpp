// Time-domain simulation of a study cell (issue 21 phase 2, core/study/study_simulation.h) in
// the linear limit: with --linear (linearised roll damping, linear restoring) the time-domain
// RMS of every launch-and-recovery parameter and of both rolls must equal the frequency-domain
// RMS of the same cell and configuration (the study's own statistics, StudyResults) within 3 %
// (issue 21), in each of the three configurations of the frequency domain (interaction, alone
// with the boat on its lines, free-floating boat). Parameter 2's surface below the crane tip is
// the frequency domain's in every configuration (the ship-alone field below P), checked as an
// identity across the configurations.
//
// Study: tests/data/study/simulate/linear.davit (box ship 20 x 4 x 1.5 m with external surge,
// sway and yaw springs; box boat 5 x 2 x 0.5 m on alongside lines; JONSWAP Hs 0.3 m, Tp 5 s;
// wave frequencies 0.3-3.0 rad/s by 0.02 so that the trapezoid of the frequency domain resolves
// the boat's roll peak). μ = 135°, zero speed; and at 4 kn with the ship on an autopilot
// (ship_autopilot.json: a yaw spring above the Munk moment, README.md there).
//
// Statistical uncertainty of an RMS from a record of length T of a Gaussian process with
// one-sided spectrum S_x(ω): sd(σ̂)/σ ≈ sqrt(π / (2 T B_eff)), B_eff = (∫S_x)² / ∫S_x² (rad/s),
// divided by √N for N seeds pooled (test_linear_limit.cpp of core/timedomain derives it; the
// deterministic-amplitude realisation scatters less, so it is an upper bound). S_x is the
// frequency domain's response spectrum of the cell (larResponseSpectrum). The test prints it
// and requires 3 of it below the 3 % tolerance, so that a correct model cannot fail by chance
// and a wrong one can.
#ifndef Q_MOC_RUN
#include "base/error.h"
#include "base/units.h"
#include "ops/lar_statistics.h"
#include "study/pipeline.h"
#include "study/study_simulation.h"
#endif

#include <QTest>

#include <array>
#include <cmath>

using namespace davit;

namespace {

std::string studyPath()
{
    return std::string(DAVIT_TEST_DATA) + "/study/simulate/linear.davit";
}

/// B_eff (rad/s) of the frequency-domain response spectrum of a cell.
double effectiveBandwidth(const StudyResults& r, Configuration c, LarParameter p, int is, int ih)
{
    const std::vector<double> s =
        larResponseSpectrum(r.transfer, studySeaCondition(r.setup.study), c, p, is, ih);
    const std::vector<double>& w = r.transfer.omegas;
    double s1 = 0.0, s2 = 0.0;
    for (std::size_t i = 0; i + 1 < w.size(); ++i) { // trapezoid
        const double h = w[i + 1] - w[i];
        s1 += 0.5 * h * (s[i] + s[i + 1]);
        s2 += 0.5 * h * (s[i] * s[i] + s[i + 1] * s[i + 1]);
    }
    return s1 * s1 / s2;
}

} // namespace

class TestStudySimulation : public QObject {
    Q_OBJECT
private:
    StudyResults m_results;
    StudyResults m_atSpeed;       ///< ship_autopilot.json, 0 and 4 kn
    StudyResults m_boatOnSprings; ///< the boat on external springs (a helm), no lines

    void linearLimit(const StudyResults& results, Configuration configuration, int is,
                     double duration)
    {
        SimulationRequest q;
        q.speed = results.setup.study.speeds[std::size_t(is)];
        q.heading = degToRad(135.0);
        q.duration = duration;
        q.timeStep = 0.05;
        q.linear = true;
        q.configuration = configuration;
        const int nSeeds = 8;
        std::array<double, kLarParameterCount> sum2{}, sum4{};
        double record = 0.0;
        for (int seed = 1; seed <= nSeeds; ++seed) {
            q.seed = std::uint64_t(seed);
            NullFeedback fb;
            const StudySimulation s = simulateStudyCell(results, q, fb);
            record = q.duration - s.result.statisticsStart;
            for (int p = 0; p < kLarParameterCount; ++p) {
                sum2[std::size_t(p)] += std::pow(s.timeDomain[std::size_t(p)].rms, 2);
                sum4[std::size_t(p)] += std::pow(s.timeDomain[std::size_t(p)].rms, 4);
            }
            if (seed == 1) {
                qInfo("%.3g kn, %s: memory %d pairs, %d complex states, max fit error %.2f %%, "
                      "statistics from %.0f s",
                      msToKnots(q.speed), toString(configuration),
                      int(s.result.memory.entries.size()), s.result.memory.nComplexStates(),
                      100 * s.result.memory.maxFitError(), s.result.statisticsStart);
                QString dev;
                for (double d : s.transferDeviation)
                    dev += QString(" %1").arg(100 * d, 0, 'f', 2);
                qInfo("  transfer deviation of the model per mode (%%):%s", qPrintable(dev));
            }
        }
        std::string failed;
        for (const LarParameterInfo& info : larParameters()) {
            const std::size_t p = std::size_t(index(info.id));
            const double td = std::sqrt(sum2[p] / nSeeds);
            const double fd = results.statistics.rmsOf(configuration, info.id)(is, 1);
            const double bEff = effectiveBandwidth(results, configuration, info.id, is, 1);
            const double sigma = std::sqrt(kPi / (2.0 * record * bEff)) / std::sqrt(nSeeds);
            // Observed: the scatter of the per-seed σ̂² (sd of the mean, relative, halved for σ).
            const double m2 = sum2[p] / nSeeds, v2 = sum4[p] / nSeeds - m2 * m2;
            const double observed =
                0.5 * std::sqrt(std::max(0.0, v2) * nSeeds / (nSeeds - 1)) / m2 / std::sqrt(nSeeds);
            qInfo("%-40s TD %.5g  FD %.5g %s  %+6.2f %%  (B_eff %.3f rad/s, 1σ bound %.2f %%, "
                  "observed %.2f %%)",
                  info.name, td * info.edgeScale, fd * info.edgeScale, info.unit,
                  100 * (td / fd - 1), bEff, 100 * sigma, 100 * observed);
            if (!(3.0 * sigma < 0.03) || !(std::abs(td / fd - 1) < 0.03))
                failed += std::string(failed.empty() ? "" : ", ") + info.name;
        }
        QVERIFY2(failed.empty(), failed.c_str()); // every parameter printed first
    }

private slots:
    void initTestCase()
    {
        NullFeedback fb;
        m_results = runStudy(readStudy(studyPath()), PipelineOptions{}, fb);
        Study fast = readStudy(studyPath());
        fast.ship = std::string(DAVIT_TEST_DATA) + "/study/simulate/ship_autopilot.json";
        fast.speeds = {0.0, knotsToMs(4.0)};
        m_atSpeed = runStudy(fast, PipelineOptions{}, fb);
        Study springs = readStudy(studyPath());
        springs.boat = std::string(DAVIT_TEST_DATA) + "/study/omega_e_zero/boat_restrained.json";
        springs.speeds = {0.0};
        m_boatOnSprings = runStudy(springs, PipelineOptions{}, fb);
    }

    void linearLimitWithInteraction()
    {
        linearLimit(m_results, Configuration::Interaction, 0, 8000.0);
    }
    void linearLimitAlone() { linearLimit(m_results, Configuration::Alone, 0, 8000.0); }
    /// No lines: the boat floats free, held by its own external springs (boat_restrained.json,
    /// 60 s periods in surge, sway and yaw: a helm).
    void linearLimitFreeFloating()
    {
        linearLimit(m_boatOnSprings, Configuration::FreeFloating, 0, 8000.0);
    }
    /// The boat of linear.davit without its lines has no restoring in surge, sway and yaw: from
    /// rest it would drift (measured before the refusal: boat surge growing to 100 m in
    /// 8000 s); refused, naming the modes.
    void freeFloatingWithoutRestoringIsRefused()
    {
        SimulationRequest q;
        q.heading = degToRad(135.0);
        q.duration = 100.0;
        q.configuration = Configuration::FreeFloating;
        NullFeedback fb;
        try {
            simulateStudyCell(m_results, q, fb);
            QFAIL("a boat without restoring was simulated");
        } catch (const InputError& e) {
            const std::string m = e.what();
            qInfo("  %s", m.c_str());
            QVERIFY(m.find("no restoring in box boat on lines") != std::string::npos);
            QVERIFY(m.find("rank 9 of 12") != std::string::npos);
        }
    }
    /// The forward-speed model (memory K_U without K(0) = 0, B∞(U), C_U; the excitation at
    /// speed): 4 kn, μ = 135° (ω_e = ω + 0.71 k U). Longer records: the ship's roll is narrower
    /// band there (B_eff 0.24 rad/s).
    void linearLimitAtSpeed() { linearLimit(m_atSpeed, Configuration::Interaction, 1, 10000.0); }

    void sameSeedSameRecordOtherSeedOther()
    {
        SimulationRequest q;
        q.heading = degToRad(90.0);
        q.duration = 100.0;
        q.timeStep = 0.1;
        q.seed = 7;
        NullFeedback fb;
        const StudySimulation a = simulateStudyCell(m_results, q, fb);
        const StudySimulation b = simulateStudyCell(m_results, q, fb);
        q.seed = 8;
        const StudySimulation c = simulateStudyCell(m_results, q, fb);
        // Identity: the same inputs give the same doubles (one thread, no randomness but the
        // seeded generator).
        QVERIFY(a.parameters == b.parameters);
        QVERIFY(a.result.position == b.result.position);
        QVERIFY((a.parameters - c.parameters).cwiseAbs().maxCoeff() > 0.0);
    }

    /// η(P) is the ship-alone surface below the tip in every configuration (study_motions.h
    /// surfaceConfiguration, as the frequency domain's parameter 2), not the pair's gap surface.
    void surfaceBelowTipIsTheShipAloneOneInEveryConfiguration()
    {
        SimulationRequest q;
        q.heading = degToRad(135.0);
        q.duration = 100.0;
        q.timeStep = 0.1;
        q.seed = 3;
        q.linear = true;
        NullFeedback fb;
        std::array<Eigen::VectorXd, kConfigurationCount> eta;
        for (Configuration c : kConfigurations) {
            q.configuration = c;
            eta[std::size_t(index(c))] =
                simulateStudyCell(m_boatOnSprings, q, fb).surfaceBelowCraneTip;
        }
        const Eigen::VectorXd& alone = eta[std::size_t(index(Configuration::Alone))];
        // Identity: interaction takes the alone system's field (the same doubles).
        QVERIFY(eta[std::size_t(index(Configuration::Interaction))] == alone);
        // Free-floating: the ship moves as alone (its rows carry no coupling in either system;
        // without lines the two systems are the same) and the boat radiates nothing at the
        // ship-alone field point: at most rounding (1e-9 of the largest value).
        const double dev =
            (eta[std::size_t(index(Configuration::FreeFloating))] - alone).cwiseAbs().maxCoeff();
        qInfo("free-floating vs alone η(P): %.3g m of %.3g m", dev, alone.cwiseAbs().maxCoeff());
        QVERIFY(dev <= 1e-9 * alone.cwiseAbs().maxCoeff());
        QVERIFY(alone.cwiseAbs().maxCoeff() > 0.0);
    }

    void requestOutsideTheStudyIsRefused()
    {
        const Study& st = m_results.setup.study;
        auto refused = [&](SimulationRequest q, const char* needle) {
            try {
                checkSimulationRequest(st, q);
            } catch (const InputError& e) {
                const std::string m = e.what();
                qInfo("  %s", m.c_str());
                return m.find(needle) != std::string::npos;
            }
            return false;
        };
        SimulationRequest q;
        q.heading = degToRad(135.0);
        QVERIFY(!refused(q, ""));
        SimulationRequest bad = q;
        bad.speed = knotsToMs(3.0);
        QVERIFY(refused(bad, "0, 2 kn"));
        bad = q;
        bad.heading = degToRad(100.0);
        QVERIFY(refused(bad, "90, 135, 180"));
        bad = q;
        bad.heading = degToRad(135.0 - 360.0); // same direction: accepted
        QVERIFY(!refused(bad, ""));
        bad = q;
        bad.duration = 0.0;
        QVERIFY(refused(bad, "0 < T"));
        bad = q;
        bad.timeStep = 200.0;
        QVERIFY(refused(bad, "dt <= 90 s"));
        bad = q;
        bad.timeStep = 1e-4;
        QVERIFY(refused(bad, "2e6"));
    }

    void staticallyUnstableSpeedIsRefused()
    {
        // At 2 kn the Munk moment −U² A22(0) of the box ship (A22(0) ~ 1e5 kg, U² = 1.06 m²/s²)
        // exceeds its yaw spring (33721 N m/rad): the time domain would diverge; refused.
        SimulationRequest q;
        q.speed = knotsToMs(2.0);
        q.heading = degToRad(180.0);
        q.duration = 100.0;
        NullFeedback fb;
        try {
            simulateStudyCell(m_results, q, fb);
            QFAIL("a statically unstable model was simulated");
        } catch (const InputError& e) {
            qInfo("  %s", e.what());
            QVERIFY(std::string(e.what()).find("statically unstable") != std::string::npos);
            QVERIFY(std::string(e.what()).find("in box ship yaw") != std::string::npos);
        }
    }
};

QTEST_APPLESS_MAIN(TestStudySimulation)
#include "test_study_simulation.moc"
