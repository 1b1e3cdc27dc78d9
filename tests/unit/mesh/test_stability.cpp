// GZ curves from clipping the closed hull at heel angles at constant displacement
// (core/mesh/stability.h):
//  - box barge against the wall-sided formula GZ = sin φ (GM + ½ BM tan² φ) (exact for a
//    wall-sided prism before deck-edge immersion and bilge emergence; e.g. Rawson & Tupper,
//    Basic Ship Theory, 5th ed., §4.3), with zero sinkage (the heeled waterplane of a box
//    passes through the centreline);
//  - the demo frigate (resources/vessels/frigate.json) at small angles: GZ / sin φ -> GM_T of
//    its upright hydrostatics, the deviation O(φ²);
//  - odd symmetry of a mirror-symmetric hull; table interpolation; bad input.
#ifndef Q_MOC_RUN // moc cannot parse <numbers>
#include "base/units.h"
#endif
#include "base/error.h"
#include "mesh/generators.h"
#include "mesh/hydrostatics.h"
#include "mesh/mesh_io.h"
#include "mesh/stability.h"
#include "mesh/waterline.h"
#include "motion/vessel.h"

#include <QTest>

#include <cmath>

using namespace davit;

class TestStability : public QObject {
    Q_OBJECT
private slots:
    void boxBargeMatchesWallSidedFormula()
    {
        // L 40, B 10, T 3, F 2, G on the waterline (z_G = 0): KB = 1.5, BM = B²/12T = 2.778,
        // GM = KB + BM − KG = 1.278 m. Deck edge immerses at tan φ = 2F/B (21.8°), the bilge
        // emerges at tan φ = 2T/B (31.0°): angles up to 20°. The mesh is an exact prism and
        // clipping exact, so the only errors are rounding and the volume tolerance (1e-10):
        // tolerance 1e-7 m on GZ and on the sinkage.
        const double L = 40, B = 10, T = 3, F = 2;
        const PanelMesh box = makeBox(L, B, T, F, 400);
        const Eigen::Vector3d g(0.0, 0.0, 0.0);
        const GzCurve c =
            computeGzCurve(box, g, symmetricHeelAngles(degToRad(20.0), degToRad(2.0)));
        const double bm = B * B / (12.0 * T), gm = 0.5 * T + bm - T;
        QVERIFY(c.warnings.empty());
        QVERIFY(std::abs(c.volume - L * B * T) < 1e-9 * L * B * T);
        QVERIFY(std::abs(c.uprightSlope - gm) < 1e-9);
        double worst = 0.0;
        for (std::size_t k = 0; k < c.heel.size(); ++k) {
            const double phi = c.heel[k];
            const double exact = std::sin(phi) * (gm + 0.5 * bm * std::tan(phi) * std::tan(phi));
            worst = std::max(worst, std::abs(c.gz[k] - exact));
            QVERIFY2(std::abs(c.gz[k] - exact) < 1e-7,
                     qPrintable(QString("φ %1°: GZ %2, wall-sided %3")
                                    .arg(radToDeg(phi))
                                    .arg(c.gz[k], 0, 'g', 12)
                                    .arg(exact, 0, 'g', 12)));
            QVERIFY(std::abs(c.sinkage[k]) < 1e-7);
        }
        qInfo("box barge: max |GZ − wall-sided| over ±20° = %.2e m (GM %.4f m)", worst, gm);
        // A higher G: same formula with GM reduced by z_G (GZ shifts by z_G sin φ).
        const GzCurve c2 = computeGzCurve(box, Eigen::Vector3d(0, 0, 1.0), {0.0, degToRad(10.0)});
        const double phi = degToRad(10.0);
        const double exact2 = std::sin(phi) * (gm - 1.0 + 0.5 * bm * std::tan(phi) * std::tan(phi));
        QVERIFY(std::abs(c2.gz[1] - exact2) < 1e-7);
    }

    void frigateSmallAnglesGiveGmSinPhi()
    {
        // The demo frigate as the study positions it (motion/vessel_hydro.cpp prepareVessel:
        // hull moved by −reference point, then draft/trim/heel), G of the vessel file.
        // GM_T from the upright hydrostatics of the same clipped hull (mesh/hydrostatics.h).
        // GZ/sin φ − GM -> 0 as φ -> 0, up to the mesh: (a) an O(|φ|) term, because the side
        // slope of this hull jumps at the design waterline (flare above, vertical side and bilge
        // below), so the immersed and emerged wedges differ at second order and GZ has a φ|φ|
        // term; (b) a constant -0.06 % of GM that stays as φ -> 0: the quads crossing the heeled
        // waterline are warped, and their clipped pieces are triangulated differently from the
        // whole quads (a first-order volume change in φ, seen as an O(φ) sinkage). Tolerances:
        // 0.1 % of GM at 0.01° (the mesh term, measured 0.066 %), 0.5 % at 1° and 2° (measured
        // 0.29 %, 0.46 %), and the deviation must grow monotonically with φ.
        const Vessel v = readVessel(std::string(DAVIT_RESOURCES) + "/vessels/frigate.json");
        PanelMesh hull = readMesh(v.hullPath());
        hull.transform(Eigen::Matrix3d::Identity(),
                       Eigen::Vector3d(-v.referencePoint.x(), -v.referencePoint.y(), 0.0));
        HullPosition pos;
        pos.draft = v.draft;
        pos.trimRad = v.trim;
        pos.heelRad = v.heel;
        const PanelMesh floating = positionHull(hull, pos);
        const Hydrostatics h = computeHydrostatics(clipAtWaterline(floating));
        const Eigen::Vector3d g = v.bodyToWater() * v.centreOfGravity;
        const double gm = metacentricHeightT(h, g.z());
        const std::vector<double> heels{degToRad(-2.0), degToRad(-1.0), 0.0,
                                        degToRad(1.0),  degToRad(2.0),  degToRad(30.0)};
        double previous = 0.0;
        for (double a : {0.01, 0.1, 0.5, 1.0, 2.0}) {
            const GzCurve s = computeGzCurve(floating, g, {0.0, degToRad(a)});
            const double dev = std::abs(s.gz[1] / std::sin(degToRad(a)) - gm) / gm;
            qInfo("  %.2f°: |GZ/sin φ − GM| / GM = %.4f %%", a, 100 * dev);
            QVERIFY(dev > previous);
            QVERIFY(dev < (a < 0.05 ? 0.001 : 0.005));
            previous = dev;
        }
        const GzCurve c = computeGzCurve(floating, g, heels);
        for (const auto& w : c.warnings)
            qInfo("  warning: %s", w.c_str());
        QVERIFY(c.warnings.empty());
        const double d1 = std::abs(c.gz[3] / std::sin(heels[3]) - gm) / gm;
        const double d2 = std::abs(c.gz[4] / std::sin(heels[4]) - gm) / gm;
        qInfo("frigate: GM_T %.4f m; GZ/sin φ %.4f (1°), %.4f (2°) m: deviation %.3f %%, %.3f %%;"
              " GZ(30°) %.3f m, sinkage(30°) %.3f m",
              gm, c.gz[3] / std::sin(heels[3]), c.gz[4] / std::sin(heels[4]), 100 * d1, 100 * d2,
              c.gz[5], c.sinkage[5]);
        // Mirror-symmetric hull: GZ(−φ) = −GZ(φ), GZ(0) = 0 (rounding of the clip, 1e-9 m).
        QVERIFY(std::abs(c.gz[2]) < 1e-9);
        QVERIFY(std::abs(c.gz[0] + c.gz[4]) < 1e-9 && std::abs(c.gz[1] + c.gz[3]) < 1e-9);
    }

    void interpolationAndErrors()
    {
        // Cubic Hermite with three-point (parabola) slopes reproduces a quadratic exactly away
        // from the end intervals (one-sided slopes there): an inner point to 1e-12.
        GzCurve c;
        for (int k = -4; k <= 4; ++k) {
            const double x = 0.1 * k;
            c.heel.push_back(x);
            c.gz.push_back(-0.5 * x * x + 2 * x);
        }
        const double x = 0.13;
        QVERIFY(std::abs(c.evaluate(x) - (-0.5 * x * x + 2 * x)) < 1e-12);
        QVERIFY_THROWS_EXCEPTION(InputError, c.evaluate(0.5));
        // The derivative of the same interpolant: exact for the quadratic too.
        QVERIFY(std::abs(c.derivative(x) - (-x + 2)) < 1e-12);
        // A given upright slope replaces the three-point one at φ = 0.
        c.uprightSlope = 2.5;
        QVERIFY(std::abs(c.derivative(0.0) - 2.5) < 1e-15);
        const PanelMesh box = makeBox(10, 4, 1, 1, 100);
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 computeGzCurve(box, Eigen::Vector3d::Zero(), {0.2, 0.1}));
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 computeGzCurve(box, Eigen::Vector3d::Zero(), {0.0, 1.6}));
    }
};

QTEST_APPLESS_MAIN(TestStability)
#include "test_stability.moc"
