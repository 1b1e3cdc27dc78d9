// core/motion with the project's own panel method (core/hydro solveHydro): hemisphere heave RAO
// against the RAO computed by hand from WAMIT's coefficients, long-wave limits for a hemisphere,
// a box and the S175, and a far-apart pair against the single bodies.
#include "base/feedback.h"
#include "base/units.h"
#include "hydro/bem/solver.h"
#include "mesh/generators.h"
#include "mesh/hydrostatics.h"
#include "mesh/lid.h"
#include "motion/coefficients.h"
#include "motion/motion_system.h"

#include <QtTest>

#include <complex>
#include <fstream>
#include <sstream>

using namespace davit;
using cd = std::complex<double>;

namespace {

constexpr double kRho = 1025.0;
constexpr double kG = 9.80665;

struct Floating {
    PanelMesh bem;
    Hydrostatics h;
};

Floating floating(const PanelMesh& hull)
{
    Floating f;
    f.bem = prepareBodyForBem(hull).mesh;
    f.h = computeHydrostatics(f.bem);
    return f;
}

/// A free-floating body (m = ρ∇, G above B at height zG, gyradii r) as a MotionBody.
MotionBody freeBody(const Floating& f, double zG, double rxx, double ryy, double rzz)
{
    MotionBody b;
    const MassProperties mp = massFromDisplacement(f.h, kRho, zG, rxx, ryy, rzz);
    b.mass = rigidBodyMassMatrix(mp);
    b.stiffness = hydrostaticStiffness(f.h, mp, kRho, kG);
    return b;
}

HydroDatabase solve(const std::vector<HydroBody>& bodies, std::vector<double> omegas,
                    std::vector<double> headings)
{
    HydroOptions o;
    o.omegas = std::move(omegas);
    o.headings = std::move(headings);
    o.rho = kRho;
    o.g = kG;
    o.computeLimits = false;
    NullFeedback fb;
    return solveHydro(bodies, o, fb);
}

/// Long waves along +x (μ = 0) or −x (μ = π): heave -> 1, pitch -> −slope = ±ik.
void checkLongWaves(const char* name, const Floating& f, double zG, double r, double heading,
                    double w1, double w2)
{
    const HydroDatabase db =
        solve({HydroBody{name, f.bem, Eigen::Vector3d::Zero(), 0.0}}, {w2, w1}, {heading});
    // A failed frequency fails this test: its numbers would be meaningless.
    for (const HydroFrequencyResult& fr : db.frequencies)
        if (!fr.ok)
            QFAIL(qPrintable(QString("%1: panel method failed at ω = %2: %3")
                                 .arg(name)
                                 .arg(fr.omega)
                                 .arg(QString::fromStdString(fr.failure))));
    MotionSystem sys;
    sys.hydro = &db;
    sys.bodies = {freeBody(f, zG, r, r, r)};
    double e[2][2];
    for (int i = 0; i < 2; ++i) {
        const double w = i == 0 ? w1 : w2;
        const MotionSolution s = solveMotions(sys, 0.0, 0, w);
        const double k = w * w / kG;
        const cd slopeRao = cd(0.0, k * std::cos(heading)); // −∂η/∂x / A for η = e^{i(ωt−kx cosμ)}
        e[i][0] = std::abs(s.xi(2) - 1.0);
        e[i][1] = std::abs(s.xi(4) / slopeRao - 1.0);
        qInfo("%s ω = %.3f: |ξ3 − 1| = %.5f, |ξ5/(ik cos μ) − 1| = %.5f", name, w, e[i][0],
              e[i][1]);
    }
    // The physical deviation is O((ω/ω_n)²) + O(kL); below it lies the mesh's own error (a few
    // 0.1 % for the small pitch moment of a hemisphere, whose pressure passes through its
    // centre). At the lower ω both must be below 2 %, and the heave error must shrink.
    for (int j = 0; j < 2; ++j)
        QVERIFY(e[1][j] < 0.02);
    QVERIFY(e[1][0] < e[0][0]);
}

} // namespace

class TestMotionBem : public QObject {
    Q_OBJECT
private slots:
    void hemisphereHeaveRaoMatchesWamitHandFormula()
    {
        // Hand formula from the WAMIT v6.4 columns (tests/data/motion, a = 5 m, h = 50 m):
        // ξ3 = X3 / (ρgπa² − ω²(ρ 2/3 π a³ + A33) + iω B33), m and C33 exact.
        // Ours: our A33, B33, X3 (deep water; kh > 3 for T <= 8 s, tanh kh > 0.995), our
        // mesh's hydrostatics and m = ρ∇. Tolerance 2 % of |ξ3| (issue 6).
        std::ifstream in(std::string(DAVIT_TEST_DATA) + "/motion/wamit_hemisphere_a5_h50.csv");
        QVERIFY(in.good());
        std::map<double, cd> hand;
        const double a = 5.0, m = kRho * 2.0 / 3.0 * kPi * a * a * a;
        const double c33 = kRho * kG * kPi * a * a;
        std::string line;
        while (std::getline(in, line)) {
            if (line.empty() || line[0] == '#' || line[0] == 'T')
                continue;
            std::vector<std::string> c;
            std::stringstream ss(line);
            std::string cell;
            while (std::getline(ss, cell, ','))
                c.push_back(cell);
            if (c[0] == "inf" || c[0] == "0")
                continue;
            const double t = std::stod(c[0]);
            if (t < 3.0 || t > 8.0)
                continue;
            const double w = 2 * kPi / t;
            const double a33 = kRho * std::stod(c[5]), b33 = kRho * w * std::stod(c[6]);
            const cd x3 =
                kRho * kG * std::stod(c[13]) * std::exp(cd(0, degToRad(std::stod(c[14]))));
            hand[w] = x3 / (c33 - w * w * (m + a33) + cd(0.0, w * b33));
        }
        QCOMPARE(hand.size(), std::size_t(11));
        std::vector<double> omegas;
        for (const auto& [w, x] : hand)
            omegas.push_back(w);
        const Floating f = floating(makeHemisphere(a, 600));
        const HydroDatabase db =
            solve({HydroBody{"hemisphere", f.bem, Eigen::Vector3d::Zero(), 0.0}}, omegas, {0.0});
        MotionSystem sys;
        sys.hydro = &db;
        sys.bodies = {freeBody(f, -1.0, 2.0, 2.0, 2.0)};
        double worst = 0.0;
        for (const auto& [w, x] : hand) {
            const MotionSolution s = solveMotions(sys, 0.0, 0, w);
            const double err = std::abs(s.xi(2) - x) / std::abs(x);
            qInfo("T = %.1f s: |ξ3| ours %.4f, WAMIT-hand %.4f, error %.2f %%", 2 * kPi / w,
                  std::abs(s.xi(2)), std::abs(x), 100 * err);
            worst = std::max(worst, err);
        }
        QVERIFY2(worst < 0.02, qPrintable(QString("worst %1 %").arg(100 * worst)));
    }
    void longWaveLimitsHemisphere()
    {
        checkLongWaves("hemisphere", floating(makeHemisphere(5.0, 300)), -2.0, 2.5, 0.0, 0.2, 0.1);
    }
    void longWaveLimitsBox()
    {
        checkLongWaves("box", floating(makeBox(40.0, 10.0, 4.0, 2.0, 400)), 0.0, 10.0, kPi, 0.2,
                       0.1);
    }
    void longWaveLimitsS175()
    {
        // S175 at T = 9.5 m, KG 9.55 m (zG = +0.05 m), r = 0.24 Lpp for pitch.
        checkLongWaves("S175", floating(makeS175(9.5, 500)), 0.05, 42.0, kPi, 0.1, 0.05);
    }
    void farApartPairEqualsSingles()
    {
        // Two hemispheres 10 km apart along y. The interaction is the other body's radiated and
        // scattered wave, whose amplitude decays only like (a/R)^(1/2) (0.02 here) times that
        // body's wave-making: near the heave resonance (ω ≈ 1.6 rad/s) it is still several % at
        // 3 km, so the check uses ω <= 1.2 rad/s, where the wave-making (B33/(ω m) < 0.3) keeps
        // it below 1 %. The single-body references are solved with the body at the same place
        // so that phases agree.
        const Floating f = floating(makeHemisphere(5.0, 200));
        const Eigen::Vector3d p2(0.0, 10000.0, 0.0);
        const std::vector<double> omegas = {0.6, 0.9, 1.2};
        const std::vector<double> headings = {0.0, degToRad(60.0)};
        const HydroDatabase pair = solve(
            {HydroBody{"a", f.bem, Eigen::Vector3d::Zero(), 0.0}, HydroBody{"b", f.bem, p2, 0.0}},
            omegas, headings);
        const HydroDatabase one =
            solve({HydroBody{"a", f.bem, Eigen::Vector3d::Zero(), 0.0}}, omegas, headings);
        const HydroDatabase two = solve({HydroBody{"b", f.bem, p2, 0.0}}, omegas, headings);
        MotionSystem sp, s1, s2;
        sp.hydro = &pair;
        sp.bodies = {freeBody(f, -2.0, 2.5, 2.5, 2.5), freeBody(f, -2.0, 2.5, 2.5, 2.5)};
        s1.hydro = &one;
        s1.bodies = {sp.bodies[0]};
        s2.hydro = &two;
        s2.bodies = {sp.bodies[1]};
        double worst = 0.0;
        for (int h = 0; h < 2; ++h)
            for (double w : omegas) {
                const Eigen::VectorXcd xp = solveMotions(sp, 0.0, h, w).xi;
                const Eigen::VectorXcd x1 = solveMotions(s1, 0.0, h, w).xi;
                const Eigen::VectorXcd x2 = solveMotions(s2, 0.0, h, w).xi;
                // Modes that the heading excites (|ξ| above 1e-3 of the body's largest
                // translation RAO; the others are round-off).
                const double big1 = x1.head(3).cwiseAbs().maxCoeff();
                const double big2 = x2.head(3).cwiseAbs().maxCoeff();
                for (int j = 0; j < 6; ++j) {
                    const double scale = j < 3 ? 1.0 : 1.0 / 5.0; // rad -> m at the radius
                    if (std::abs(x1(j)) > 1e-3 * big1 * scale) {
                        const double e = std::abs(xp(j) - x1(j)) / std::abs(x1(j));
                        if (e > worst)
                            qInfo("a: heading %d ω %.2f mode %d: %.4f vs %.4f", h, w, j + 1,
                                  std::abs(xp(j)), std::abs(x1(j)));
                        worst = std::max(worst, e);
                    }
                    if (std::abs(x2(j)) > 1e-3 * big2 * scale) {
                        const double e = std::abs(xp(6 + j) - x2(j)) / std::abs(x2(j));
                        if (e > worst)
                            qInfo("b: heading %d ω %.2f mode %d: %.4f vs %.4f", h, w, j + 1,
                                  std::abs(xp(6 + j)), std::abs(x2(j)));
                        worst = std::max(worst, e);
                    }
                }
            }
        qInfo("far-apart pair vs singles: worst relative difference %.3f %%", 100 * worst);
        QVERIFY(worst < 0.01);
    }
};

QTEST_APPLESS_MAIN(TestMotionBem)
#include "test_motion_bem.moc"
