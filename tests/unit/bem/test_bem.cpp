// Unit tests of core/hydro/bem: symmetry detection, placement checks, dense LU, input errors,
// cancellation, and the multi-body identities of issue 5 on small meshes:
//  - two identical hulls mirrored about a narrow gap (y = 0), head seas: surge, heave, pitch
//    of the two equal, sway, roll, yaw opposite, to 1e-6 of the response scale (exact by the
//    mirror symmetry of the problem; the solve here does NOT use the symmetry reduction);
//  - symmetry-reduced and full solves agree to 1e-8 (exact algebra);
//  - the optimised assembly equals the straightforward one to 1e-10, in deep water and at a
//    finite depth (the far pairs shared between (i, j) and (j, i));
//  - a pair 75 body lengths apart: each body's coefficients equal the single-body run within
//    1 %; the cross terms and the change of excitation by the other body are carried by waves
//    that decay as 1/√R: moving the pair 4x further apart halves them (0.4 .. 0.6);
//  - 12 x 12 A and B symmetric (1e-3), B positive semi-definite, Haskind within 2 % for a
//    pair 0.3 m apart on a finer mesh (the asymmetry is discretisation error, falling as h²:
//    1.2e-3 with 28 x 10 panels per hull, 4e-4 with 48 x 16).
#include "bem_test_meshes.h"

#include "base/error.h"
#include "base/feedback.h"
#include "base/units.h"
#include "hydro/bem/dense_lu.h"
#include "hydro/bem/kernels.h"
#include "hydro/bem/placement.h"
#include "hydro/bem/solver.h"
#include "hydro/bem/symmetry.h"

#include <QtTest>

#include <cmath>
#include <complex>

using namespace davit;

namespace {

HydroBody smallHemisphere(const std::string& name, Eigen::Vector3d pos, bool lid = true,
                          double yaw = 0.0)
{
    HydroBody b;
    b.name = name;
    b.mesh = test::hemisphere(1.0, 16, 6, lid ? 3 : 0);
    b.position = pos;
    b.yaw = yaw;
    return b;
}

/// A hull without any mirror plane of its own: a hemisphere with a bulge on one side.
HydroBody lopsided(const std::string& name, Eigen::Vector3d pos, bool mirrorY, int nAz = 28,
                   int nPolar = 10, int lidRings = 4)
{
    HydroBody b;
    b.name = name;
    PanelMesh m = test::hemisphere(1.0, nAz, nPolar, lidRings);
    std::vector<Eigen::Vector3d> v = m.vertices();
    for (auto& p : v) {
        // Stretch the +x, +y quadrant: no symmetry about x = 0 or y = 0 is left.
        const double s = 1.0 + 0.3 * std::max(0.0, p.x()) * std::max(0.0, p.y());
        p.x() *= s;
        if (mirrorY)
            p.y() = -p.y();
    }
    std::vector<Panel> panels = m.panels();
    if (mirrorY) // mirroring reverses the orientation
        for (auto& pn : panels) {
            if (pn.nVertices() == 4)
                std::swap(pn.vertices[1], pn.vertices[3]);
            else
                std::swap(pn.vertices[1], pn.vertices[2]);
        }
    b.mesh = PanelMesh(v, panels);
    b.position = pos;
    return b;
}

} // namespace

class TestBem : public QObject {
    Q_OBJECT
private slots:
    void denseLuSolvesComplexAndReal()
    {
        const int n = 50;
        Eigen::MatrixXcd a =
            Eigen::MatrixXcd::Random(n, n) + 10.0 * Eigen::MatrixXcd::Identity(n, n);
        Eigen::MatrixXcd x = Eigen::MatrixXcd::Random(n, 3);
        Eigen::MatrixXcd b = a * x;
        bem::DenseLu<std::complex<double>> lu;
        Eigen::MatrixXcd at = a.transpose();
        lu.factorise(std::move(at), true);
        lu.solve(b);
        QVERIFY((b - x).norm() < 1e-10 * x.norm());
        QVERIFY(lu.reciprocalCondition() > 1e-3 && lu.reciprocalCondition() <= 1.0);
        Eigen::MatrixXd ar = Eigen::MatrixXd::Random(n, n) + 10.0 * Eigen::MatrixXd::Identity(n, n);
        Eigen::MatrixXd xr = Eigen::MatrixXd::Random(n, 2), br = ar * xr;
        bem::DenseLu<double> lur;
        Eigen::MatrixXd arc = ar;
        lur.factorise(std::move(arc));
        lur.solve(br);
        QVERIFY((br - xr).norm() < 1e-10 * xr.norm());
        Eigen::MatrixXd sing = Eigen::MatrixXd::Zero(3, 3);
        QVERIFY_THROWS_EXCEPTION(NumericalError, lur.factorise(std::move(sing)));
    }

    void symmetryIsDetected()
    {
        auto input = [](const PanelMesh& m) {
            bem::SymmetryInput in;
            for (int i = 0; i < m.nPanels(); ++i) {
                in.centroids.push_back(m.geometry(i).centroid);
                in.normals.push_back(m.geometry(i).normal);
                in.areas.push_back(m.geometry(i).area);
                in.kind.push_back(m.panel(i).kind == PanelKind::Lid ? 1 : 0);
            }
            return in;
        };
        const PanelMesh h = test::hemisphere(1.0, 16, 4, 2);
        const auto s2 = bem::detectMirrorSymmetry(input(h), true, true);
        QCOMPARE(s2.groupSize, 4);
        QCOMPARE(s2.nOrbits * 4, h.nPanels());
        QCOMPARE(s2.description(), std::string("y = 0 and x = 0"));
        for (int p = 0; p < h.nPanels(); ++p) {
            const int r = s2.repOf[static_cast<std::size_t>(p)];
            QCOMPARE(s2.panel(r, s2.elementOf[static_cast<std::size_t>(p)]), p);
        }
        const auto sy = bem::detectMirrorSymmetry(input(h), true, false);
        QCOMPARE(sy.groupSize, 2);
        QCOMPARE(sy.description(), std::string("y = 0"));
        // Odd azimuth count: a panel straddles y = 0 at x < 0 and no vertex ring is symmetric
        // about x = 0: no usable plane.
        const PanelMesh odd = test::hemisphere(1.0, 15, 4, 0);
        QCOMPARE(bem::detectMirrorSymmetry(input(odd), true, true).groupSize, 1);
        QCOMPARE(bem::detectMirrorSymmetry(input(lopsided("a", {0, 0, 0}, false).mesh), true, true)
                     .groupSize,
                 1);
    }

    void placementChecks()
    {
        const PanelMesh h = test::hemisphere(1.0, 16, 6, 0);
        QVERIFY(bem::insideHull(h, Eigen::Vector3d(0.2, 0.1, -0.3)));
        QVERIFY(bem::insideHull(h, Eigen::Vector3d(0.2, 0.1, 0.0))); // waterplane is inside
        QVERIFY(!bem::insideHull(h, Eigen::Vector3d(1.5, 0.0, -0.3)));
        QVERIFY(!bem::insideHull(h, Eigen::Vector3d(0.0, 0.0, -1.5)));
        auto placed = [&](double y) {
            bem::PlacedHull a{"alpha", h}, b{"beta", h};
            b.wetHull.transform(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, y, 0));
            return std::vector<bem::PlacedHull>{a, b};
        };
        try {
            bem::checkPlacement(placed(1.5));
            QFAIL("overlap not detected");
        } catch (const InputError& e) {
            const std::string w = e.what();
            QVERIFY(w.find("alpha") != std::string::npos && w.find("beta") != std::string::npos);
        }
        const auto warn = bem::checkPlacement(placed(2.1)); // gap 0.1 m, panels ~0.35 m
        QCOMPARE(warn.size(), std::size_t(1));
        QVERIFY(warn[0].find("refine") != std::string::npos);
        QVERIFY(bem::checkPlacement(placed(5.0)).empty());
    }

    void badInputIsRejected()
    {
        NullFeedback fb;
        HydroOptions opt;
        opt.omegas = {-1.0};
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 solveHydro({smallHemisphere("h", {0, 0, 0})}, opt, fb));
        opt.omegas = {1.0};
        QVERIFY_THROWS_EXCEPTION(InputError, solveHydro({}, opt, fb));
        HydroBody empty;
        empty.name = "empty";
        QVERIFY_THROWS_EXCEPTION(InputError, solveHydro({empty}, opt, fb));
        // A lid below the free surface is refused (the formulation needs it at z = 0).
        HydroBody low = smallHemisphere("low", {0, 0, 0});
        std::vector<Eigen::Vector3d> v = low.mesh.vertices();
        std::vector<Panel> p = low.mesh.panels();
        for (auto& pn : p)
            if (pn.kind == PanelKind::Lid)
                for (int k = 0; k < pn.nVertices(); ++k)
                    v[static_cast<std::size_t>(pn.vertices[static_cast<std::size_t>(k)])].z() =
                        -0.05;
        low.mesh = PanelMesh(v, p);
        QVERIFY_THROWS_EXCEPTION(InputError, solveHydro({low}, opt, fb));
        QVERIFY_THROWS_EXCEPTION(InputError, solveHydro({smallHemisphere("a", {0, 0, 0}),
                                                         smallHemisphere("b", {0.5, 0, 0})},
                                                        opt, fb));
    }

    void cancellationStopsTheRun()
    {
        NullFeedback fb;
        fb.cancel();
        HydroOptions opt;
        opt.omegas = {1.0, 2.0};
        QVERIFY_THROWS_EXCEPTION(CancelledError,
                                 solveHydro({smallHemisphere("h", {0, 0, 0})}, opt, fb));
    }

    void mirroredPairRespondsSymmetrically()
    {
        // Two lopsided hulls, mirror images about y = 0, 0.3 m gap; head seas (μ = 180°).
        HydroOptions opt;
        opt.omegas = {1.5, 2.5, 3.5};
        opt.headings = {kPi};
        opt.useSymmetry = false;
        NullFeedback fb;
        const std::vector<HydroBody> pair = {lopsided("port", {0, 1.15, 0}, false),
                                             lopsided("starboard", {0, -1.15, 0}, true)};
        const HydroDatabase db = solveHydro(pair, opt, fb);
        QCOMPARE(db.symmetry, std::string("none"));
        for (const auto& f : db.frequencies) {
            QVERIFY2(f.ok, f.failure.c_str());
            const Eigen::VectorXcd F = f.excitation().col(0);
            const double scaleF = F.cwiseAbs().maxCoeff();
            const double scaleA = f.addedMass.cwiseAbs().maxCoeff();
            const double scaleB = f.damping.cwiseAbs().maxCoeff();
            // Mirror y -> -y: modes 1, 3, 5 (surge, heave, pitch) even, 2, 4, 6 odd.
            const double sgn[6] = {1, -1, 1, -1, 1, -1};
            for (int i = 0; i < 6; ++i) {
                QVERIFY(std::abs(F(i) - sgn[i] * F(6 + i)) < 1e-6 * scaleF);
                for (int j = 0; j < 6; ++j) {
                    const double s = sgn[i] * sgn[j];
                    QVERIFY(std::abs(f.addedMass(i, j) - s * f.addedMass(6 + i, 6 + j)) <
                            1e-6 * scaleA);
                    QVERIFY(std::abs(f.damping(i, j) - s * f.damping(6 + i, 6 + j)) <
                            1e-6 * scaleB);
                    QVERIFY(std::abs(f.addedMass(i, 6 + j) - s * f.addedMass(6 + i, j)) <
                            1e-6 * scaleA);
                }
            }
        }
        qInfo("coarse pair: Haskind %.3g, A asym %.3g, B asym %.3g", db.checks.haskindMaxRelError,
              db.checks.addedMassAsymmetry, db.checks.dampingAsymmetry);

        // The same pair with the symmetry reduction: identical numbers (exact algebra).
        opt.useSymmetry = true;
        const HydroDatabase sym = solveHydro(pair, opt, fb);
        QCOMPARE(sym.symmetry, std::string("y = 0"));
        for (std::size_t k = 0; k < db.frequencies.size(); ++k) {
            const auto& a = db.frequencies[k];
            const auto& b = sym.frequencies[k];
            QVERIFY((a.addedMass - b.addedMass).cwiseAbs().maxCoeff() <
                    1e-8 * a.addedMass.cwiseAbs().maxCoeff());
            QVERIFY((a.damping - b.damping).cwiseAbs().maxCoeff() <
                    1e-8 * a.damping.cwiseAbs().maxCoeff());
            QVERIFY((a.excitation() - b.excitation()).cwiseAbs().maxCoeff() <
                    1e-8 * a.excitation().cwiseAbs().maxCoeff());
        }
    }

    void pairIdentities()
    {
        HydroOptions opt;
        opt.omegas = {2.5};
        opt.headings = {kPi, degToRad(120.0)};
        opt.computeLimits = false;
        NullFeedback fb;
        const HydroDatabase db = solveHydro({lopsided("port", {0, 1.15, 0}, false, 48, 16, 6),
                                             lopsided("starboard", {0, -1.15, 0}, true, 48, 16, 6)},
                                            opt, fb);
        qInfo("fine pair (%d unknowns, symmetry %s): Haskind %.3g, A asym %.3g, B asym %.3g, "
              "B min eig %.3g, %.1f s",
              db.nUnknowns, db.symmetry.c_str(), db.checks.haskindMaxRelError,
              db.checks.addedMassAsymmetry, db.checks.dampingAsymmetry,
              db.checks.dampingMinEigenRatio, db.timings.total);
        QVERIFY(db.frequencies[0].ok);
        QVERIFY(db.checks.addedMassAsymmetry < 1e-3);
        QVERIFY(db.checks.dampingAsymmetry < 1e-3);
        QVERIFY(db.checks.dampingMinEigenRatio > -1e-3);
        QVERIFY(db.checks.haskindMaxRelError < 0.02);
        // The 0.3 m gap is resolved by these panels (about 0.13 m): no narrow-gap warning.
        bool warned = false;
        for (const auto& w : db.checks.warnings)
            warned |= w.find("apart") != std::string::npos;
        QVERIFY(!warned);
    }

    void farApartPairEqualsSingleBodies()
    {
        HydroOptions opt;
        opt.omegas = {2.0, 3.0};
        opt.headings = {0.0, degToRad(60.0)};
        NullFeedback fb;
        // 75 body lengths (diameter 2 m) apart; the second one turned by 30°.
        const HydroBody a = lopsided("a", {0, 0, 0}, false);
        HydroBody b = lopsided("b", {150.0, 0, 0}, false);
        b.yaw = degToRad(30.0);
        const HydroDatabase pair = solveHydro({a, b}, opt, fb);
        const HydroDatabase one = solveHydro({a}, opt, fb);
        const HydroDatabase two = solveHydro({b}, opt, fb);
        for (std::size_t k = 0; k < opt.omegas.size(); ++k) {
            const auto& p = pair.frequencies[k];
            const auto& s1 = one.frequencies[k];
            const auto& s2 = two.frequencies[k];
            for (int i = 0; i < 6; ++i) {
                const double eA1 =
                    std::abs(p.addedMass(i, i) - s1.addedMass(i, i)) / s1.addedMass(i, i);
                const double eA2 =
                    std::abs(p.addedMass(6 + i, 6 + i) - s2.addedMass(i, i)) / s2.addedMass(i, i);
                QVERIFY2(eA1 < 0.01 && eA2 < 0.01,
                         qPrintable(QString("mode %1: %2 %3").arg(i + 1).arg(eA1).arg(eA2)));
                if (i != 5) { // yaw damping of a near-axisymmetric hull is ~0
                    const double eB =
                        std::abs(p.damping(i, i) - s1.damping(i, i)) / s1.damping(i, i);
                    QVERIFY2(eB < 0.01, qPrintable(QString("B mode %1: %2").arg(i + 1).arg(eB)));
                }
            }
        }
        // Interaction decays as 1/√R: at 4x the distance the cross impedance −ω²A + iωB and the
        // change of body b's excitation by body a are halved.
        HydroBody b4 = b;
        b4.position.x() = 600.0;
        const HydroDatabase pair4 = solveHydro({a, b4}, opt, fb);
        const HydroDatabase two4 = solveHydro({b4}, opt, fb);
        for (std::size_t k = 0; k < opt.omegas.size(); ++k) {
            const double w = opt.omegas[k];
            auto cross = [&](const HydroFrequencyResult& f) {
                const std::complex<double> z(-w * w * f.addedMass(2, 8), w * f.damping(2, 8));
                return std::abs(z);
            };
            const double rz = cross(pair4.frequencies[k]) / cross(pair.frequencies[k]);
            const double dF1 = std::abs(pair.frequencies[k].excitation()(8, 0) -
                                        two.frequencies[k].excitation()(2, 0));
            const double dF4 = std::abs(pair4.frequencies[k].excitation()(8, 0) -
                                        two4.frequencies[k].excitation()(2, 0));
            qInfo("ω %.1f: cross heave impedance ratio %.3f, excitation change ratio %.3f (1/√4 = "
                  "0.5)",
                  w, rz, dF4 / dF1);
            QVERIFY(rz > 0.4 && rz < 0.6);
            QVERIFY(dF4 / dF1 > 0.4 && dF4 / dF1 < 0.6);
        }
    }

    void optimisedAssemblyEqualsStraightforward()
    {
        // The optimised wave assembly (centroid rule evaluated directly, far pairs evaluated
        // once for (i, j) and (j, i) without symmetry) does the same arithmetic as the
        // straightforward one (every pair through deepWavePanel): identity, so 1e-10
        // relative (of each matrix's largest entry) is round-off headroom only.
        const HydroBody a = lopsided("a", {0, 0, 0}, false, 20, 6, 3);
        HydroBody b = lopsided("b", {3.5, 1.0, 0}, false, 16, 5, 2);
        b.yaw = degToRad(25.0);
        HydroOptions opt;
        // K·radius below and above the centroid-rule limit of deepWavePanel (0.25).
        opt.omegas = {0.8, 2.0, 5.0};
        opt.headings = {0.0, degToRad(70.0)};
        opt.fieldPoints = {{-3.0, 2.0, 0.0}, {1.7, 0.6, 0.0}};
        // Non-symmetric pair, pair mirrored about y = 0 (2 sub-problems of > 96 unknowns, so
        // several assembly blocks), symmetric single body.
        const std::vector<std::vector<HydroBody>> cases = {
            {a, b},
            {lopsided("m1", {0, 1.6, 0}, false, 20, 6, 3),
             lopsided("m2", {0, -1.6, 0}, true, 20, 6, 3)},
            {smallHemisphere("h", {})}};
        for (const auto& bodies : cases) {
            NullFeedback fb;
            bem::setReferenceAssembly(true);
            const HydroDatabase ref = solveHydro(bodies, opt, fb);
            bem::setReferenceAssembly(false);
            const HydroDatabase fast = solveHydro(bodies, opt, fb);
            QVERIFY(bodies.size() == 1 || ref.nUnknowns > 2 * 96); // several assembly blocks
            QCOMPARE(fast.symmetry, ref.symmetry);
            auto rel = [](const auto& x, const auto& y) {
                const double m = y.cwiseAbs().maxCoeff();
                return m > 0 ? (x - y).cwiseAbs().maxCoeff() / m : 0.0;
            };
            for (std::size_t k = 0; k < opt.omegas.size(); ++k) {
                const auto& f = fast.frequencies[k];
                const auto& r = ref.frequencies[k];
                QVERIFY(r.ok && f.ok);
                const double e = std::max({rel(f.addedMass, r.addedMass), rel(f.damping, r.damping),
                                           rel(f.diffraction, r.diffraction),
                                           rel(f.froudeKrylov, r.froudeKrylov),
                                           rel(f.radiatedElevation, r.radiatedElevation),
                                           rel(f.diffractedElevation, r.diffractedElevation)});
                qInfo("%s, ω %.1f: optimised vs straightforward %.2e", ref.symmetry.c_str(),
                      opt.omegas[k], e);
                QVERIFY2(e < 1e-10, qPrintable(QString::number(e)));
            }
        }
    }

    void optimisedAssemblyEqualsStraightforwardAtFiniteDepth()
    {
        // The same identity with the finite-depth Green function (h = 4 m, Kh = 0.26 … 10):
        // its far pairs shared between (i, j) and (j, i) swap the field gradient's horizontal
        // sign and ∂W/∂z with ∂W/∂ζ (kernels.h); 1e-10 as above.
        const HydroBody a = lopsided("a", {0, 0, 0}, false, 20, 6, 3);
        HydroBody b = lopsided("b", {3.5, 1.0, 0}, false, 16, 5, 2);
        b.yaw = degToRad(25.0);
        HydroOptions opt;
        opt.omegas = {0.8, 2.0, 5.0};
        opt.headings = {0.0, degToRad(70.0)};
        opt.fieldPoints = {{-3.0, 2.0, 0.0}, {1.7, 0.6, 0.0}};
        opt.depth = 4.0;
        NullFeedback fb;
        bem::setReferenceAssembly(true);
        const HydroDatabase ref = solveHydro({a, b}, opt, fb);
        bem::setReferenceAssembly(false);
        const HydroDatabase fast = solveHydro({a, b}, opt, fb);
        QVERIFY(ref.nUnknowns > 2 * 96);
        auto rel = [](const auto& x, const auto& y) {
            const double m = y.cwiseAbs().maxCoeff();
            return m > 0 ? (x - y).cwiseAbs().maxCoeff() / m : 0.0;
        };
        for (std::size_t k = 0; k < opt.omegas.size(); ++k) {
            const auto& f = fast.frequencies[k];
            const auto& r = ref.frequencies[k];
            QVERIFY(r.ok && f.ok);
            const double e = std::max({rel(f.addedMass, r.addedMass), rel(f.damping, r.damping),
                                       rel(f.diffraction, r.diffraction),
                                       rel(f.radiatedElevation, r.radiatedElevation)});
            qInfo("h = 4 m, ω %.1f: optimised vs straightforward %.2e", opt.omegas[k], e);
            QVERIFY2(e < 1e-10, qPrintable(QString::number(e)));
        }
    }
};

QTEST_APPLESS_MAIN(TestBem)
#include "test_bem.moc"
