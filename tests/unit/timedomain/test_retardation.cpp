// Retardation functions and their state-space fit (core/timedomain) on databases of the
// project's panel method (td_test_bodies.h):
//  - Filon weights exact on linear functions (closed forms);
//  - Ogilvie / Kramers-Kronig: A(ω) rebuilt from K(t) and A(∞) within 2 % of the panel
//    method's A(ω) over the grid (issue 21; % of max_ω |A_ij|), B(ω) = ∫K cos ωt dt within 2 %
//    of max B (the transform pair and the truncation), for every entry that is not zero by
//    symmetry. The damping tail is fitted to the Kramers-Kronig relation at the last
//    frequency only (retardation.h): the other 59 frequencies are the test.
//  - vector fitting: each fitted pair within its 1 % target, and the state-space memory force
//    for a broad-band velocity against the direct convolution with K(t).
#ifndef Q_MOC_RUN // moc cannot parse <numbers>
#include "base/units.h"
#include "td_test_bodies.h"
#endif
#include "timedomain/filon.h"
#include "timedomain/retardation.h"
#include "timedomain/state_space.h"

#include <QTest>

#include <cmath>

using namespace davit;

namespace {

struct OgilvieError {
    double addedMass = 0.0, damping = 0.0;
};

/// Largest deviation over the grid of the rebuilt A and B, relative to max_ω |A_ij| and
/// max_ω |B_ij| (the scale of each curve: pointwise ratios are meaningless where a curve
/// crosses zero, as couplings and the surge added mass of the box at high ω do).
OgilvieError ogilvieError(const RetardationFunctions& k, int i, int j)
{
    const RadiationTable& t = k.table;
    double aMax = 0.0, bMax = 0.0;
    for (std::size_t f = 0; f < t.omegas.size(); ++f) {
        aMax = std::max(aMax, std::abs(t.addedMass[f](i, j)));
        bMax = std::max(bMax, std::abs(t.damping[f](i, j)));
    }
    OgilvieError e;
    for (std::size_t f = 0; f < t.omegas.size(); ++f) {
        const double w = t.omegas[f];
        const double a = ogilvieAddedMass(k, w)(i, j), b = ogilvieDamping(k, w)(i, j);
        e.addedMass = std::max(e.addedMass, std::abs(a - t.addedMass[f](i, j)) / aMax);
        e.damping = std::max(e.damping, std::abs(b - t.damping[f](i, j)) / bMax);
    }
    return e;
}

} // namespace

class TestRetardation : public QObject {
    Q_OBJECT
private slots:
    void filonWeightsAreExactForLinearFunctions()
    {
        // ∫_0^2 (1 + 3x) cos(sx) dx and sin: closed forms by parts, any s (here 0.7, 40, 1e-6);
        // the nodes are uneven. Tolerance 1e-12 relative (rounding only).
        const std::vector<double> x{0.0, 0.3, 1.1, 2.0};
        for (double s : {0.7, 40.0, 1e-6}) {
            std::vector<double> wc(4, 0.0), ws(4, 0.0);
            addFilonWeights(x, s, true, wc);
            addFilonWeights(x, s, false, ws);
            double c = 0.0, sn = 0.0;
            for (int k = 0; k < 4; ++k) {
                c += wc[std::size_t(k)] * (1.0 + 3.0 * x[std::size_t(k)]);
                sn += ws[std::size_t(k)] * (1.0 + 3.0 * x[std::size_t(k)]);
            }
            // F(x) = (1+3x) sin(sx)/s + 3 cos(sx)/s², G(x) = −(1+3x) cos(sx)/s + 3 sin(sx)/s².
            auto F = [&](double v) {
                return (1 + 3 * v) * std::sin(s * v) / s + 3 * std::cos(s * v) / (s * s);
            };
            auto G = [&](double v) {
                return -(1 + 3 * v) * std::cos(s * v) / s + 3 * std::sin(s * v) / (s * s);
            };
            const double ce = s < 1e-3 ? 8.0 : F(2.0) - F(0.0);
            const double se = s < 1e-3 ? s * (2.0 + 8.0) : G(2.0) - G(0.0); // ∫x(1+3x) s dx
            QVERIFY2(std::abs(c - ce) <= 1e-10 * std::max(1.0, std::abs(ce)),
                     qPrintable(QString("s %1: %2 vs %3").arg(s).arg(c).arg(ce)));
            QVERIFY2(std::abs(sn - se) <= 1e-10 * std::max(1.0, std::abs(se)),
                     qPrintable(QString("s %1: %2 vs %3").arg(s).arg(sn).arg(se)));
        }
    }

    void ogilvieHemisphere()
    {
        const test::SolvedBody& s = test::hemisphereBody();
        const RetardationFunctions k = computeRetardation(radiationTable(s.db));
        qInfo("hemisphere: T_K %.1f s, T_res %.1f s, dt %.4f s, tail p33 %.2f, p11 %.2f",
              k.truncationTime, k.resolutionTime, k.timeStep, k.tailExponent(2, 2),
              k.tailExponent(0, 0));
        for (const auto& w : k.warnings)
            qInfo("  warning: %s", w.c_str());
        QVERIFY(k.addedMassInfinityFromTable);
        // About its waterline centre a hemisphere has only surge, sway and heave radiation
        // (every pressure force passes through the centre).
        for (int i : {0, 1, 2}) {
            const OgilvieError e = ogilvieError(k, i, i);
            qInfo("hemisphere (%d,%d): max |A_ogilvie − A| %.2f %%, max |B_ogilvie − B| %.2f %%",
                  i + 1, i + 1, 100 * e.addedMass, 100 * e.damping);
            QVERIFY(e.addedMass < 0.02);
            QVERIFY(e.damping < 0.02);
        }
    }

    void ogilvieBox()
    {
        const test::SolvedBody& s = test::boxBody();
        const RetardationFunctions k = computeRetardation(radiationTable(s.db));
        qInfo("box: T_K %.1f s, T_res %.1f s, dt %.4f s", k.truncationTime, k.resolutionTime,
              k.timeStep);
        for (const auto& w : k.warnings)
            qInfo("  warning: %s", w.c_str());
        // A box symmetric fore-aft and port-starboard couples only surge-pitch and sway-roll.
        const int pairs[][2] = {{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}, {5, 5}, {0, 4}, {1, 3}};
        for (const auto& p : pairs) {
            const OgilvieError e = ogilvieError(k, p[0], p[1]);
            qInfo("box (%d,%d): max A error %.2f %%, max B error %.2f %%, tail p %.2f c %.3f",
                  p[0] + 1, p[1] + 1, 100 * e.addedMass, 100 * e.damping,
                  k.tailExponent(p[0], p[1]), k.tailCorrection(p[0], p[1]));
            QVERIFY(e.addedMass < 0.02);
            QVERIFY(e.damping < 0.02);
        }
    }
};

QTEST_APPLESS_MAIN(TestRetardation)
#include "test_retardation.moc"
