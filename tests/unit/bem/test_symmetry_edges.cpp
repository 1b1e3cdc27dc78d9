// Symmetry of the radiation damping B on bodies with sharp edges (issue 5).
//
// Identity: A_ij = A_ji and B_ij = B_ji (Green's second identity applied to two radiation
// potentials). The constant-panel collocation solver meets it only to its discretisation error,
// so the asymmetry measures that error. On smooth hulls it falls as h² (tests/unit/bem
// test_bem, tests/regression/hemisphere). On a box it falls much more slowly, and what limits
// it is the flow round the 90° convex edges of the bottom, not the wave-term quadrature, the
// lids or the normals (measured, README of tests/regression/two_boxes):
//  - at a convex 90° edge the fluid angle is 270°, the potential behaves like r^(2/3) and the
//    velocity like r^(-1/3) (wedge exponent π/(3π/2)). Uniform panels do not resolve that, and
//    the asymmetry of B falls as about h^(4/3) (twice the exponent 2/3);
//  - panels graded toward the edges (cosine spacing) resolve it, and the asymmetry falls as h²
//    again, as on smooth bodies;
//  - at the same panel size, a cylinder with a rounded bottom rim (bilge radius 1 m) is
//    symmetric to better than 1e-3, while the same cylinder with a sharp rim is not.
// Asymmetry = max |B_ij − B_ji| / max |B_ij| over the 6 x 6 matrix (the definition of the solver
// check and of issue 5). The scale-free form max |B_ij − B_ji| / √(B_ii B_jj) (by Cauchy–Schwarz
// for positive semi-definite B, |B_ij| <= √(B_ii B_jj)) is printed as well; it is about 1.5x
// larger for sway–roll of these bodies.
//
// Bodies: box 10 x 10 x 5 m (the 10 m box of the Aquaplus two-box case), vertical cylinder of
// radius 5 m and draft 5 m; lids at z = 0; ρ = 1000, g = 9.81; ω = 1.30 rad/s (the frequency of
// the largest asymmetry in the two-box test) and, for the cylinder, 1.52 and 1.74 rad/s.
#include "../../regression/two_boxes/box_mesh.h"
#include "bem_test_meshes.h"

#include "base/feedback.h"
#include "base/units.h"
#include "hydro/bem/solver.h"
#include "mesh/mesh_ops.h"

#include <QtTest>

#include <cmath>
#include <numbers>
#include <vector>

using namespace davit;

namespace {

/// The box of the two-box regression test (tests/regression/two_boxes/box_mesh.h) with its lid:
/// regular grid for grade 0, cosine spacing toward the bottom and vertical edges for grade 1.
PanelMesh box(double L, double B, double T, double h, double grade)
{
    return test::box(L, B, T, h, true, grade);
}

/// Vertical cylinder radius R, draft T, bottom rim rounded with radius rb (0: sharp), panels
/// of about h, lid at z = 0.
PanelMesh cylinder(double R, double T, double rb, double h)
{
    std::vector<test::ProfilePoint> prof;
    const int ns = std::max(1, static_cast<int>(std::lround((T - rb) / h)));
    for (int i = 0; i <= ns; ++i)
        prof.push_back({R, -(T - rb) * i / ns});
    if (rb > 0) {
        const int na = std::max(2, static_cast<int>(std::lround(0.5 * std::numbers::pi * rb / h)));
        for (int i = 1; i <= na; ++i) {
            const double t = 0.5 * std::numbers::pi * i / na;
            prof.push_back({R - rb + rb * std::cos(t), -(T - rb) - rb * std::sin(t)});
        }
    }
    const int nb = std::max(1, static_cast<int>(std::lround((R - rb) / h)));
    for (int m = 1; m <= nb; ++m)
        prof.push_back({(R - rb) * (1.0 - double(m) / nb), -T});
    const int nAz =
        4 * std::max(2, static_cast<int>(std::lround(2 * std::numbers::pi * R / h / 4)));
    return test::revolvedBody(prof, nAz, std::max(2, static_cast<int>(std::lround(R / h))));
}

struct Asymmetry {
    double maxEntry = 0.0;  ///< max |B_ij − B_ji| / max |B|, over the frequencies
    double scaleFree = 0.0; ///< max |B_ij − B_ji| / √(B_ii B_jj)
    int unknowns = 0;
};

Asymmetry dampingAsymmetry(PanelMesh mesh, const std::vector<double>& omegas)
{
    HydroBody b;
    b.name = mesh.name.empty() ? "body" : mesh.name;
    b.mesh = std::move(mesh);
    HydroOptions o;
    o.omegas = omegas;
    o.headings = {degToRad(45.0)};
    o.rho = 1000.0;
    o.g = 9.81;
    o.computeLimits = false;
    NullFeedback fb;
    const HydroDatabase db = solveHydro({b}, o, fb);
    Asymmetry a;
    a.unknowns = db.nUnknowns;
    for (const auto& f : db.frequencies) {
        if (!f.ok)
            qFatal("solve failed: %s", f.failure.c_str());
        const Eigen::MatrixXd& B = f.damping;
        a.maxEntry = std::max(a.maxEntry,
                              (B - B.transpose()).cwiseAbs().maxCoeff() / B.cwiseAbs().maxCoeff());
        const double dMax = B.diagonal().cwiseAbs().maxCoeff();
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j)
                if (B(i, i) > 1e-3 * dMax && B(j, j) > 1e-3 * dMax) // skip near-zero (yaw) modes
                    a.scaleFree = std::max(a.scaleFree, std::abs(B(i, j) - B(j, i)) /
                                                            std::sqrt(B(i, i) * B(j, j)));
    }
    return a;
}

} // namespace

class TestSymmetryEdges : public QObject {
    Q_OBJECT
    Asymmetry m_uniform[2], m_graded[3];

private slots:
    void initTestCase()
    {
        const double hs[3] = {1.25, 0.8333333333, 0.625};
        for (int k = 0; k < 3; ++k) {
            if (k != 1)
                m_uniform[k / 2] = dampingAsymmetry(box(10, 10, 5, hs[k], 0.0), {1.30});
            m_graded[k] = dampingAsymmetry(box(10, 10, 5, hs[k], 1.0), {1.30});
        }
        for (int k = 0; k < 2; ++k)
            qInfo("box, uniform panels, h = %.3f m (%d unknowns): B asymmetry %.3e (scale-free "
                  "%.3e)",
                  hs[2 * k], m_uniform[k].unknowns, m_uniform[k].maxEntry, m_uniform[k].scaleFree);
        for (int k = 0; k < 3; ++k)
            qInfo("box, cosine-graded edges, h = %.3f m (%d unknowns): B asymmetry %.3e "
                  "(scale-free %.3e)",
                  hs[k], m_graded[k].unknowns, m_graded[k].maxEntry, m_graded[k].scaleFree);
    }

    void uniformBoxConvergesSlowerThanSecondOrder()
    {
        // Observed order between h = 1.25 and 0.625 m: measured 1.31 (edge singularity: 4/3).
        const double p = std::log2(m_uniform[0].maxEntry / m_uniform[1].maxEntry);
        qInfo("uniform box: observed order of the B asymmetry %.2f (edge theory 4/3)", p);
        QVERIFY(p >= 1.0);
        QVERIFY(p < 1.7);
    }

    void gradedEdgesRestoreSecondOrder()
    {
        // Measured 1.90 between h = 1.25 and 0.625 m; second order as on smooth hulls.
        const double p = std::log2(m_graded[0].maxEntry / m_graded[2].maxEntry);
        qInfo("graded box: observed order of the B asymmetry %.2f (smooth-body theory 2)", p);
        QVERIFY(p >= 1.7);
        // Same number of panels, edges resolved: measured 2.67e-3 against 4.64e-3.
        QVERIFY(m_graded[2].maxEntry < 0.7 * m_uniform[1].maxEntry);
    }

    void roundedRimIsSymmetric()
    {
        // Same cylinder, same panel size: only the rim differs. Measured 7.1e-4 (rounded) and
        // 2.85e-3 (sharp).
        const std::vector<double> w = {1.30, 1.52, 1.74};
        const Asymmetry rounded = dampingAsymmetry(cylinder(5, 5, 1.0, 0.625), w);
        const Asymmetry sharp = dampingAsymmetry(cylinder(5, 5, 0.0, 0.625), w);
        qInfo("cylinder R 5 m T 5 m, h 0.625 m: B asymmetry %.3e with a 1 m bilge radius (%d "
              "unknowns), %.3e with a sharp rim (%d unknowns); scale-free %.3e, %.3e",
              rounded.maxEntry, rounded.unknowns, sharp.maxEntry, sharp.unknowns, rounded.scaleFree,
              sharp.scaleFree);
        QVERIFY(rounded.maxEntry <= 1e-3);
        QVERIFY(sharp.maxEntry > 2.0 * rounded.maxEntry);
    }
};

QTEST_APPLESS_MAIN(TestSymmetryEdges)
#include "test_symmetry_edges.moc"
