// Linear limit of the time domain (issue 21, zero speed): with linear damping only, the RMS of
// heave, roll and pitch of the box barge (td_test_models.h) in a long-crested Bretschneider sea
// from the time domain (irregular sea + Cummins, several seeds) against the frequency-domain
// RMS of the same model (core/motion solveMotions at zero speed, moments over ω as
// conventions.md prescribes) within 3 %.
//
// Statistical uncertainty of an RMS from a record of length T of a Gaussian process with
// one-sided spectrum S_x(ω): Var(σ̂²) ≈ (2/T) ∫R(τ)² dτ = (2π/T) ∫S_x² dω (Parseval), so
//     sd(σ̂)/σ ≈ ½ sd(σ̂²)/σ² = sqrt(π / (2 T B_eff)),   B_eff = (∫S_x dω)² / ∫S_x² dω (rad/s),
// and for N independent seeds pooled (σ̂² averaged) divided by √N. The deterministic-amplitude
// realisation varies less than a Gaussian process (only the phases and the in-bin frequencies
// are random), so this is an upper bound. The test prints it and requires 3 of it to be below
// the 3 % tolerance (so that a correct model cannot fail by chance, and a wrong one can).
#ifndef Q_MOC_RUN // moc cannot parse <numbers>
#include "base/units.h"
#include "td_test_models.h"
#endif
#include "motion/coefficients.h"
#include "seaway/moments.h"

#include <QTest>

#include <cmath>

using namespace davit;

class TestLinearLimit : public QObject {
    Q_OBJECT
private slots:
    void boxRmsMatchesFrequencyDomain()
    {
        const HydroDatabase& db = test::boxBody().db;
        const test::BoxVessel v = test::boxVessel();
        const NaturalPeriods np = naturalPeriods(db, 0, v.mass, v.stiffness);
        // 15 % of critical extra linear roll damping (issue: "with linear damping"): a roll peak
        // broad enough (B_eff ~ 0.4 rad/s) for the statistical bound below.
        const double b44 = 0.15 * 2.0 * std::sqrt(v.stiffness(3, 3) * np.rollInertia);
        const double heading = degToRad(120.0); // bow-quartering: heave, roll and pitch
        const int ih = findHeading(db, heading);
        const WaveSpectrum spectrum = WaveSpectrum::bretschneider(0.5, 7.0);
        const auto [w0, w1] = frequencyRange(db);

        // Frequency domain on a fine grid of the same model (A, B, F interpolated as
        // coefficients.h) and on the database grid itself (what a study reports).
        MotionSystem sys;
        sys.hydro = &db;
        MotionBody mb;
        mb.mass = v.mass;
        mb.stiffness = v.stiffness;
        mb.externalDamping(3, 3) = b44;
        sys.bodies = {mb};
        auto fdMoments = [&](const std::vector<double>& grid, std::vector<double>* spectrumOut) {
            std::vector<std::vector<double>> h2(6, std::vector<double>(grid.size()));
            for (std::size_t i = 0; i < grid.size(); ++i) {
                const MotionSolution s = solveMotions(sys, 0.0, ih, grid[i]);
                for (int m = 0; m < 6; ++m)
                    h2[std::size_t(m)][i] = std::norm(s.xi(m));
            }
            const SpectralQuadrature q(grid, spectrum);
            std::vector<double> m0(6);
            for (int m = 0; m < 6; ++m)
                m0[std::size_t(m)] = q.moment(0, h2[std::size_t(m)].data());
            if (spectrumOut) // S_x of heave, roll, pitch for B_eff: rows 3 x grid
                for (int m : {2, 3, 4})
                    for (std::size_t i = 0; i < grid.size(); ++i)
                        spectrumOut->push_back(h2[std::size_t(m)][i] * spectrum.density(grid[i]));
            return m0;
        };
        const std::vector<double> fine = test::uniformOmegas(w0, w1, 2361);
        std::vector<double> sx;
        const std::vector<double> m0Fine = fdMoments(fine, &sx);
        std::vector<double> dbGrid;
        for (const auto& f : db.frequencies)
            dbGrid.push_back(f.omega);
        const std::vector<double> m0Db = fdMoments(dbGrid, nullptr);

        // Time domain: seeds x records.
        TimeDomainInput in = test::boxInput();
        in.bodies[0].linearRollDamping = b44;
        in.spectrum = spectrum;
        in.sea.meanHeading = heading;
        in.sea.omegaMin = w0;
        in.sea.omegaMax = w1;
        in.sea.nFrequencies = 600;
        in.excitation = [&](double omega, double mu) {
            const ExcitationCoefficients e = interpolateExcitation(db, findHeading(db, mu), omega);
            return Eigen::VectorXcd(e.froudeKrylov + e.diffraction);
        };
        in.duration = 6200.0;
        in.timeStep = 0.1;
        in.rampDuration = 30.0;
        in.transientDuration = 200.0;
        const int nSeeds = 8;
        std::vector<double> sum2(6, 0.0);
        for (int seed = 1; seed <= nSeeds; ++seed) {
            in.sea.seed = std::uint64_t(seed);
            NullFeedback fb;
            const TimeDomainResult r = simulate(in, fb);
            for (int m = 0; m < 6; ++m)
                sum2[std::size_t(m)] += std::pow(r.modeStatistics[std::size_t(m)].rms, 2);
            qInfo("seed %d: RMS heave %.4f m, roll %.4f°, pitch %.4f°", seed,
                  r.modeStatistics[2].rms, radToDeg(r.modeStatistics[3].rms),
                  radToDeg(r.modeStatistics[4].rms));
            if (seed == 1)
                qInfo("memory: %d pairs, %d complex states, max fit error %.2f %%, T_K %.1f s",
                      int(r.memory.entries.size()), r.memory.nComplexStates(),
                      100 * r.memory.maxFitError(), r.retardation.truncationTime);
        }
        const double tRecord = in.duration - in.transientDuration;
        const char* names[] = {"heave", "roll", "pitch"};
        for (int j = 0; j < 3; ++j) {
            const int m = 2 + j;
            const double td = std::sqrt(sum2[std::size_t(m)] / nSeeds);
            const double fd = std::sqrt(m0Fine[std::size_t(m)]);
            double s1 = 0.0, s2 = 0.0;
            const double dw = fine[1] - fine[0];
            for (std::size_t i = 0; i < fine.size(); ++i) {
                const double s = sx[std::size_t(j) * fine.size() + i];
                s1 += s * dw;
                s2 += s * s * dw;
            }
            const double bEff = s1 * s1 / s2;
            const double sigma = std::sqrt(kPi / (2.0 * tRecord * bEff)) / std::sqrt(nSeeds);
            qInfo("%s: time domain RMS %.5g, frequency domain %.5g (fine grid; database grid "
                  "%.5g): %+.2f %%; B_eff %.3f rad/s, 1σ statistical %.2f %%",
                  names[j], td, fd, std::sqrt(m0Db[std::size_t(m)]), 100 * (td / fd - 1), bEff,
                  100 * sigma);
            QVERIFY(3.0 * sigma < 0.03);
            QVERIFY2(std::abs(td / fd - 1) < 0.03,
                     qPrintable(QString("%1: %2 vs %3").arg(names[j]).arg(td).arg(fd)));
        }
    }
};

QTEST_APPLESS_MAIN(TestLinearLimit)
#include "test_linear_limit.moc"
