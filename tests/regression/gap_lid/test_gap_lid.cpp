// Gap damping lid (HydroOptions::gapDamping, issue 5) on two identical boxes 8 x 3 x 2 m side
// by side with a 0.5 m gap, mirrored about y = 0 (the solver then uses both mirror planes).
//
// 1. ε = 0 is the undamped solver: no gap panels, results bit-identical to a run that never
//    mentions the option; ε = 1e-9 (gap unknowns present, coupling 1e-9) agrees with ε = 0
//    within 1e-7 relative (first-order change ε·|coupling| ~ 1e-9, plus LU round-off).
// 2. The gap resonance (piston mode of the water column between the boxes; Molin (2001), J.
//    Fluid Mech. 430, 2D estimate K ≈ 1/(T + b/π (1.5 + ln(B/2b))) = 0.41 1/m, ω ≈ 2.0 rad/s)
//    is found as an interior maximum of the beam-sea wave elevation in the gap over
//    ω = 1.5..2.7 rad/s (found at 2.20: the 3D pair of finite length is stiffer than the 2D
//    estimate); with ε = 0.1 the peak must be lower (dissipation) by at least 10 % (measured:
//    10.9 → 3.0 wave amplitudes), while away from the peak the elevation changes little.
// 3. Reciprocity: the damped operator is still symmetric (the free-surface condition on the
//    lid is the same for both potentials of Green's identity), so the lid adds no asymmetry:
//    A and B asymmetry with ε = 0.1 within 1e-4 of the undamped run, on the box pair (whose
//    own 9e-3 / 1.3e-2 is the sharp-corner discretisation error of this coarse mesh, see the
//    issue-5 note) and on two hemispheres 0.3 m apart (48 x 12 panels: 6.6e-4 / 1.5e-3).
// 4. Energy: pressure-integrated B_ii is the total power put into the water by mode i,
//    ω²/2 B_ii per unit amplitude; the power reaching the far field is measured on a circle of
//    radius R = 200 m (kR >= 74): P = ½ρ g c_g R ∫|η_i(R, θ)|² dθ, c_g = g/(2ω), from the
//    computed radiated elevation (72 points, periodic trapezoid rule). Undamped and off
//    resonance (ω = 1.9) P = ω²/2 B_ii within 2 % (discretisation + the O(1/kR) near field);
//    with ε = 0.1 the far-field power is less than 98 % of the input at ω = 1.9 and at the
//    resonance: the lid dissipates (positive loss). Newman's (1962) relation
//    B_ii = k/(8πρ g c_g) ∫|X_i(θ)|² dθ from the excitation over 36 headings holds within 2 %
//    undamped and is printed for ε > 0, where it no longer equals the far-field power: the
//    incident wave does not satisfy the damped condition, so X_i is the far-field amplitude
//    plus a lid term. The body-form Haskind relation still holds with the lid (scattered and
//    radiation potentials satisfy the same damped condition), as the printed errors show.
#include "base/feedback.h"
#include "base/units.h"
#include "hydro/bem/solver.h"
#include "mesh/mesh_ops.h"
#include "mesh/panel_mesh.h"

#include "../../unit/bem/bem_test_meshes.h"

#include <QtTest>

#include <cmath>
#include <complex>

using namespace davit;
using cd = std::complex<double>;

namespace {

constexpr double kL = 8.0, kB = 3.0, kT = 2.0, kGap = 0.5, kH = 0.5;
constexpr double kRho = 1025.0, kGrav = 9.80665;
const Eigen::Vector3d kGapPoint(0.37, 0.06, 0.0); // inside the gap, off every panel edge

/// A regular quad grid p0 + (a/nu) u + (b/nw) w (normal along u × w).
void grid(std::vector<Eigen::Vector3d>& v, std::vector<Panel>& panels, Eigen::Vector3d p0,
          Eigen::Vector3d u, Eigen::Vector3d w, int nu, int nw, PanelKind kind)
{
    const int base = static_cast<int>(v.size());
    for (int b = 0; b <= nw; ++b)
        for (int a = 0; a <= nu; ++a)
            v.push_back(p0 + u * (double(a) / nu) + w * (double(b) / nw));
    for (int b = 0; b < nw; ++b)
        for (int a = 0; a < nu; ++a) {
            Panel p;
            const int i0 = base + b * (nu + 1) + a;
            p.vertices = {i0, i0 + 1, i0 + nu + 2, i0 + nu + 1};
            p.kind = kind;
            panels.push_back(p);
        }
}

HydroBody box(const std::string& name, double y)
{
    const int nx = int(std::lround(kL / kH)), ny = int(std::lround(kB / kH)),
              nz = int(std::lround(kT / kH));
    std::vector<Eigen::Vector3d> v;
    std::vector<Panel> p;
    const Eigen::Vector3d ex(kL, 0, 0), ey(0, kB, 0), ez(0, 0, kT);
    const double x0 = -kL / 2, y0 = -kB / 2;
    grid(v, p, {x0, y0, -kT}, ey, ex, ny, nx, PanelKind::WetHull);  // bottom
    grid(v, p, {-x0, y0, -kT}, ey, ez, ny, nz, PanelKind::WetHull); // bow
    grid(v, p, {x0, y0, -kT}, ez, ey, nz, ny, PanelKind::WetHull);  // stern
    grid(v, p, {x0, -y0, -kT}, ez, ex, nz, nx, PanelKind::WetHull); // port side
    grid(v, p, {x0, y0, -kT}, ex, ez, nx, nz, PanelKind::WetHull);  // starboard side
    grid(v, p, {x0, y0, 0.0}, ex, ey, nx, ny, PanelKind::Lid);      // lid, +z
    HydroBody b;
    b.name = name;
    b.mesh = PanelMesh(std::move(v), std::move(p));
    mergeCoincidentVertices(b.mesh, 1e-9 * kL);
    b.position = Eigen::Vector3d(0.0, y, 0.0);
    return b;
}

std::vector<HydroBody> pair()
{
    const double y = 0.5 * (kB + kGap);
    return {box("starboard", -y), box("port", y)};
}

HydroDatabase solve(const std::vector<double>& omegas, const std::vector<double>& headingsDeg,
                    double eps, const std::vector<Eigen::Vector3d>& points = {kGapPoint})
{
    HydroOptions o;
    o.omegas = omegas;
    for (double h : headingsDeg)
        o.headings.push_back(degToRad(h));
    o.rho = kRho;
    o.g = kGrav;
    o.computeLimits = false;
    o.gapDamping = eps;
    o.fieldPoints = points;
    Feedback fb;
    return solveHydro(pair(), o, fb);
}

/// |incident + diffracted| elevation at the gap point per unit wave amplitude.
double gapElevation(const HydroFrequencyResult& f, double headingDeg, double g)
{
    const double K = f.omega * f.omega / g, mu = degToRad(headingDeg);
    const cd inc =
        std::exp(cd(0, -K * (kGapPoint.x() * std::cos(mu) + kGapPoint.y() * std::sin(mu))));
    return std::abs(inc + f.diffractedElevation(0, 0));
}

double maxRel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b)
{
    return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

} // namespace

class TestGapLid : public QObject {
    Q_OBJECT

    double m_peakOmega = 0.0;

private slots:
    void offIsIdentical()
    {
        HydroOptions o;
        o.omegas = {1.9};
        o.headings = {degToRad(90.0)};
        o.computeLimits = false;
        o.fieldPoints = {kGapPoint};
        Feedback fb;
        const HydroDatabase plain = solveHydro(pair(), o, fb);
        const HydroDatabase zero = solve({1.9}, {90.0}, 0.0);
        QCOMPARE(zero.nGapPanels, 0);
        const auto& a = plain.frequencies[0];
        const auto& b = zero.frequencies[0];
        QVERIFY(a.addedMass == b.addedMass && a.damping == b.damping);
        QVERIFY(a.diffraction == b.diffraction && a.diffractedElevation == b.diffractedElevation);

        const HydroDatabase tiny = solve({1.9}, {90.0}, 1e-9);
        QVERIFY(tiny.nGapPanels > 0);
        const auto& c = tiny.frequencies[0];
        QVERIFY2(c.ok, c.failure.c_str());
        const double eA = maxRel(c.addedMass, a.addedMass), eB = maxRel(c.damping, a.damping);
        const double eF = (c.diffraction - a.diffraction).cwiseAbs().maxCoeff() /
                          a.diffraction.cwiseAbs().maxCoeff();
        const double eEta = std::abs(c.diffractedElevation(0, 0) - a.diffractedElevation(0, 0)) /
                            std::abs(a.diffractedElevation(0, 0));
        qInfo("eps = 1e-9 vs 0: A %.2e, B %.2e, F %.2e, eta %.2e (%d gap panels)", eA, eB, eF, eEta,
              tiny.nGapPanels);
        QVERIFY(eA < 1e-7 && eB < 1e-7 && eF < 1e-7 && eEta < 1e-7);
    }

    void resonanceDamped()
    {
        std::vector<double> omegas;
        for (double w = 1.5; w < 2.7 + 1e-9; w += 0.05)
            omegas.push_back(w);
        const HydroDatabase d0 = solve(omegas, {90.0}, 0.0);
        const HydroDatabase d1 = solve(omegas, {90.0}, 0.1);
        QVERIFY(d1.nGapPanels > 0);
        double peak0 = 0.0, peak1 = 0.0;
        int kPeak = -1;
        for (std::size_t k = 0; k < omegas.size(); ++k) {
            QVERIFY(d0.frequencies[k].ok && d1.frequencies[k].ok);
            const double e0 = gapElevation(d0.frequencies[k], 90.0, kGrav);
            const double e1 = gapElevation(d1.frequencies[k], 90.0, kGrav);
            qInfo("omega %.2f  |eta_gap| eps=0 %.4f  eps=0.1 %.4f  A33 %.4g %.4g  B33 %.4g %.4g",
                  omegas[k], e0, e1, d0.frequencies[k].addedMass(2, 2),
                  d1.frequencies[k].addedMass(2, 2), d0.frequencies[k].damping(2, 2),
                  d1.frequencies[k].damping(2, 2));
            if (e0 > peak0) {
                peak0 = e0;
                kPeak = int(k);
            }
            peak1 = std::max(peak1, e1);
        }
        QVERIFY2(kPeak > 0 && kPeak + 1 < int(omegas.size()), "no interior resonance peak");
        QVERIFY(peak0 > 2.0); // a resonance: well above the incident amplitude
        m_peakOmega = omegas[std::size_t(kPeak)];
        qInfo("gap resonance at %.2f rad/s: peak %.3f undamped, %.3f with eps = 0.1", m_peakOmega,
              peak0, peak1);
        qInfo("asymmetry eps=0: A %.2e B %.2e; eps=0.1: A %.2e B %.2e",
              d0.checks.addedMassAsymmetry, d0.checks.dampingAsymmetry,
              d1.checks.addedMassAsymmetry, d1.checks.dampingAsymmetry);
        QVERIFY(peak1 < 0.9 * peak0);
        // The lid adds no asymmetry to the box pair's own (sharp-corner discretisation error).
        QVERIFY(d1.checks.addedMassAsymmetry < d0.checks.addedMassAsymmetry + 1e-4);
        QVERIFY(d1.checks.dampingAsymmetry < d0.checks.dampingAsymmetry + 1e-4);
    }

    void energyBalance()
    {
        QVERIFY(m_peakOmega > 0);
        std::vector<double> headings;
        for (int k = 0; k < 36; ++k)
            headings.push_back(10.0 * k);
        constexpr int nCircle = 72;
        constexpr double R = 200.0;
        std::vector<Eigen::Vector3d> circle;
        for (int k = 0; k < nCircle; ++k)
            circle.emplace_back(R * std::cos(2 * kPi * k / nCircle),
                                R * std::sin(2 * kPi * k / nCircle), 0.0);
        for (double w : {1.9, m_peakOmega})
            for (double eps : {0.0, 0.1}) {
                const double k = w * w / kGrav, cg = kGrav / (2 * w);
                const HydroDatabase db = solve({w}, headings, eps, circle);
                const auto& f = db.frequencies[0];
                QVERIFY2(f.ok, f.failure.c_str());
                const Eigen::MatrixXcd X = f.excitation();
                for (int i : {1, 2, 3}) { // sway, heave, roll of the starboard box
                    double sumX = 0.0, sumEta = 0.0;
                    for (int h = 0; h < 36; ++h)
                        sumX += std::norm(X(i, h));
                    for (int p = 0; p < nCircle; ++p)
                        sumEta += std::norm(f.radiatedElevation(p, i));
                    const double bX = k / (8 * kPi * kRho * kGrav * cg) * sumX * (2 * kPi / 36);
                    const double bFar =
                        kRho * kGrav * cg * R * sumEta * (2 * kPi / nCircle) / (w * w);
                    const double b = f.damping(i, i);
                    qInfo("omega %.2f eps %.2f mode %d: B %.6g far field %.4f, from X %.4f "
                          "(Haskind %.3g)",
                          w, eps, i + 1, b, bFar / b, bX / b, db.checks.haskindMaxRelError);
                    if (eps == 0.0 && w == 1.9) {
                        QVERIFY(std::abs(bFar / b - 1) < 0.02);
                        QVERIFY(std::abs(bX / b - 1) < 0.02);
                    }
                    if (eps > 0.0)
                        QVERIFY(bFar / b < 0.98);
                }
            }
    }

    void reciprocity()
    {
        double asym[2][2] = {};
        for (int pass = 0; pass < 2; ++pass) {
            HydroOptions o;
            o.omegas = {2.5, 3.1};
            o.headings = {degToRad(90.0)};
            o.computeLimits = false;
            o.gapDamping = pass ? 0.1 : 0.0;
            std::vector<HydroBody> b(2);
            for (int s = 0; s < 2; ++s) {
                b[std::size_t(s)].name = s ? "port" : "starboard";
                b[std::size_t(s)].mesh = test::hemisphere(1.0, 48, 12, 5);
                b[std::size_t(s)].position = Eigen::Vector3d(0, s ? 1.15 : -1.15, 0);
            }
            Feedback fb;
            const HydroDatabase db = solveHydro(b, o, fb);
            asym[pass][0] = db.checks.addedMassAsymmetry;
            asym[pass][1] = db.checks.dampingAsymmetry;
            qInfo("hemispheres eps %.2f: gap panels %d, A asym %.2e, B asym %.2e, Haskind %.3g",
                  o.gapDamping, db.nGapPanels, asym[pass][0], asym[pass][1],
                  db.checks.haskindMaxRelError);
        }
        QVERIFY(asym[1][0] < asym[0][0] + 1e-4);
        QVERIFY(asym[1][1] < asym[0][1] + 1e-4);
    }
};

QTEST_APPLESS_MAIN(TestGapLid)
#include "test_gap_lid.moc"
