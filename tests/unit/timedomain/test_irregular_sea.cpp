// Irregular-sea realisation (core/timedomain/irregular_sea.h) and record statistics:
//  - Σ a²/2 equals the spectrum's variance over the band (Simpson per bin: 1e-6 relative), and
//    0.998 Hs²/16 for the default band between the 0.1 % and 99.9 % points (to 1e-4: the
//    quantiles are found on a grid of 24 000 steps up to 12 ωp);
//  - the encounter frequency of every component is ω − kU cos μ (conventions.md), exactly;
//  - a seed gives the same components, another seed others; the short-crested sea carries the
//    spreading weights and directions;
//  - realise() (blocked products, phasor recurrence) equals the direct sum elevation(t) to 1e-9
//    of the RMS over 10 000 samples;
//  - seriesStatistics on a sine: RMS a/√2, max a, exceedance and zero-crossing counts;
//  - at finite depth (issue 23) every component's k solves k tanh kh = ω²/g (1e-12 relative;
//    the dispersion relation itself, independent of the solver inside), its encounter frequency
//    is ω − kU cos μ with that k, the elevation away from the origin carries the phase −k x cos μ
//    (1e-12 of the amplitude sum), and a depth of 10 km gives the deep-water k = ω²/g (1e-12).
#ifndef Q_MOC_RUN // moc cannot parse <numbers>
#include "base/units.h"
#endif
#include "base/error.h"
#include "timedomain/irregular_sea.h"
#include "timedomain/simulation.h"

#include <QTest>

#include <cmath>

using namespace davit;

class TestIrregularSea : public QObject {
    Q_OBJECT
private slots:
    void varianceMatchesSpectrum()
    {
        const WaveSpectrum s = WaveSpectrum::jonswap(2.0, 9.0);
        IrregularSeaOptions o;
        o.omegaMin = 0.2;
        o.omegaMax = 2.5;
        o.nFrequencies = 300;
        const IrregularSea sea(s, o);
        // Reference: fine trapezoid of S over the band (200 000 steps, error ~1e-9).
        double ref = 0.0;
        const int n = 200000;
        const double h = (o.omegaMax - o.omegaMin) / n;
        for (int i = 0; i < n; ++i)
            ref += 0.5 * h * (s.density(o.omegaMin + i * h) + s.density(o.omegaMin + (i + 1) * h));
        QVERIFY2(std::abs(sea.variance() / ref - 1) < 1e-6,
                 qPrintable(QString("%1 vs %2").arg(sea.variance()).arg(ref)));
        IrregularSeaOptions d;
        const IrregularSea full(s, d);
        qInfo("default band %.3f .. %.3f rad/s: variance / (Hs²/16) = %.5f",
              full.options().omegaMin, full.options().omegaMax, full.variance() / s.m0());
        QVERIFY(std::abs(full.variance() / s.m0() - 0.998) < 1e-4);
        QVERIFY(std::isinf(sea.repeatPeriod()));
        o.randomFrequencies = false;
        QCOMPARE(IrregularSea(s, o).repeatPeriod(), 2 * kPi / ((o.omegaMax - o.omegaMin) / 300));
    }

    void encounterFrequencyAndSeeds()
    {
        const WaveSpectrum s = WaveSpectrum::bretschneider(1.25, 7.5);
        IrregularSeaOptions o;
        o.speed = knotsToMs(12.0);
        o.meanHeading = degToRad(30.0);
        o.spreading = DirectionalSpreading::cosine2s(1.0, degToRad(15.0));
        o.seed = 42;
        const IrregularSea a(s, o), b(s, o);
        o.seed = 43;
        const IrregularSea c(s, o);
        QCOMPARE(a.components().size(), o.spreading.offsets.size() * 200);
        int differentPhases = 0;
        double weightSum = 0.0;
        for (std::size_t i = 0; i < a.components().size(); ++i) {
            const WaveComponent& w = a.components()[i];
            QCOMPARE(w.phase, b.components()[i].phase);
            QCOMPARE(w.omega, b.components()[i].omega);
            differentPhases += w.phase != c.components()[i].phase;
            const double k = w.omega * w.omega / 9.80665;
            QVERIFY(std::abs(w.wavenumber - k) < 1e-12 * k);
            QCOMPARE(w.omegaE, w.omega - k * o.speed * std::cos(w.heading));
            const std::size_t j = i / 200;
            QVERIFY(std::abs(w.heading - (o.meanHeading + o.spreading.offsets[j])) < 1e-15);
        }
        for (double w : o.spreading.weights)
            weightSum += w;
        QVERIFY(std::abs(weightSum - 1) < 1e-12);
        QCOMPARE(differentPhases, int(a.components().size()));
        // Following-sea components beyond the critical frequency have ω_e < 0.
        bool negative = false;
        for (const WaveComponent& w : a.components())
            negative = negative || w.omegaE < 0.0;
        QVERIFY(negative);
    }

    void realiseEqualsDirectSum()
    {
        const WaveSpectrum s = WaveSpectrum::bretschneider(1.0, 8.0);
        IrregularSeaOptions o;
        o.speed = 5.0;
        o.nFrequencies = 150;
        const IrregularSea sea(s, o);
        const std::vector<Eigen::Vector2d> pts{{0.0, 0.0}, {30.0, -8.0}};
        NullFeedback fb;
        const int n = 10000;
        const double dt = 0.07;
        const Eigen::MatrixXd y = sea.realise(sea.elevationTransfer(pts), 3.0, dt, n, fb);
        double err = 0.0;
        for (int k = 0; k < n; k += 37)
            for (int p = 0; p < 2; ++p)
                err = std::max(
                    err, std::abs(y(p, k) - sea.elevation(3.0 + k * dt, pts[std::size_t(p)].x(),
                                                          pts[std::size_t(p)].y())));
        qInfo("realise vs direct sum: max difference %.2e m (RMS %.3f m)", err,
              std::sqrt(sea.variance()));
        QVERIFY(err < 1e-9 * std::sqrt(sea.variance()));
    }

    void statisticsOfASine()
    {
        // x = 2 sin(2π t / 10 s + 1e-9), 0.01 s steps over 100 s: RMS √2, max 2; zero
        // up-crossings at t = 10, 20, .., 100 s (t = 0 starts above zero): T_z = 100 s / 10;
        // |x| crosses 1.5 upwards twice a period: 20 exceedances.
        std::vector<double> x;
        for (int k = 0; k <= 10000; ++k)
            x.push_back(2.0 * std::sin(2 * kPi * k * 0.01 / 10.0 + 1e-9));
        const SeriesStatistics st = seriesStatistics(x.data(), int(x.size()), 0.01, 1.5);
        QVERIFY(std::abs(st.rms - std::sqrt(2.0)) < 1e-3);
        QVERIFY(std::abs(st.significant - 2 * st.rms) < 1e-15);
        QVERIFY(std::abs(st.maxAbs - 2.0) < 1e-6);
        QCOMPARE(st.exceedances, 20);
        QVERIFY(std::abs(st.zeroUpcrossingPeriod - 10.0) < 1e-9);
    }

    void finiteDepthDispersion()
    {
        const WaveSpectrum s = WaveSpectrum::jonswap(1.25, 7.5);
        IrregularSeaOptions o;
        o.speed = knotsToMs(10.0);
        o.meanHeading = degToRad(150.0);
        o.omegaMin = 0.2;
        o.omegaMax = 2.0;
        o.nFrequencies = 40;
        o.depth = 20.0;
        const IrregularSea sea(s, o);
        double amplitudes = 0.0;
        for (const WaveComponent& c : sea.components()) {
            const double k0 = c.omega * c.omega / o.g;
            QVERIFY2(std::abs(c.wavenumber * std::tanh(c.wavenumber * o.depth) / k0 - 1) < 1e-12,
                     qPrintable(QString("ω %1: k %2").arg(c.omega).arg(c.wavenumber)));
            QVERIFY(c.wavenumber > k0); // shallower water, shorter waves
            QVERIFY(std::abs(c.omegaE - (c.omega - c.wavenumber * o.speed * std::cos(c.heading))) <
                    1e-12 * c.omega);
            amplitudes += c.amplitude;
        }
        // The elevation at x = 37 m, y = −11 m: Σ a cos(ω_e t − k (x cos μ + y sin μ) + ε).
        const double x = 37.0, y = -11.0, t = 123.4;
        double direct = 0.0;
        for (const WaveComponent& c : sea.components())
            direct += c.amplitude *
                      std::cos(c.omegaE * t -
                               c.wavenumber * (x * std::cos(c.heading) + y * std::sin(c.heading)) +
                               c.phase);
        QVERIFY2(std::abs(sea.elevation(t, x, y) - direct) < 1e-12 * amplitudes,
                 qPrintable(QString("%1 vs %2").arg(sea.elevation(t, x, y)).arg(direct)));
        // Deep limit: kh = 0.004 * 1e4 = 40 at the lowest frequency, tanh = 1 - 2e-35.
        o.depth = 1e4;
        const IrregularSea deep(s, o);
        for (const WaveComponent& c : deep.components())
            QVERIFY(std::abs(c.wavenumber / (c.omega * c.omega / o.g) - 1) < 1e-12);
    }

    void badInput()
    {
        const WaveSpectrum s = WaveSpectrum::bretschneider(1.0, 8.0);
        IrregularSeaOptions o;
        o.nFrequencies = 0;
        QVERIFY_THROWS_EXCEPTION(InputError, IrregularSea(s, o));
        o.nFrequencies = 10;
        o.omegaMin = 2.0;
        o.omegaMax = 1.0;
        QVERIFY_THROWS_EXCEPTION(InputError, IrregularSea(s, o));
    }
};

QTEST_APPLESS_MAIN(TestIrregularSea)
#include "test_irregular_sea.moc"
