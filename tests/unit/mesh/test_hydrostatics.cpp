// Hydrostatics against closed forms: hemisphere (converging), faceted cylinder and box
// (exact polyhedra: agreement to rounding), a box turned about z and moved off the origin
// (∫xy dA, C45, parallel axes), WAMIT stiffness entries, rigid-body mass matrix.
// qInfo lines print the measured deviations (quoted in docs/validation.md).
#ifndef Q_MOC_RUN // moc cannot parse <numbers>
#include "base/units.h"
#endif
#include "mesh/generators.h"
#include "mesh/hydrostatics.h"

#include <QTest>

#include <cmath>

using namespace davit;

namespace {
bool near(double a, double b, double rel)
{
    return std::abs(a - b) <= rel * std::max(1.0, std::abs(b));
}

/// Corners of the waterplane polygon: vertices at z = 0 exactly on the circle of radius R.
int waterlineCorners(const PanelMesh& m, double R)
{
    int n = 0;
    for (const auto& v : m.vertices())
        n += (v.z() == 0.0 && std::abs(std::hypot(v.x(), v.y()) - R) < 1e-12 * R) ? 1 : 0;
    return n;
}
} // namespace

class TestHydrostatics : public QObject {
    Q_OBJECT
private slots:
    void hemisphereVolumeConverges()
    {
        // V = 2/3 π R³, z_B = -3R/8 (closed forms). Default mesh within 0.5 % (issue 3).
        // Every vertex lies on the sphere or the deck, so the mesh is an inscribed polyhedron of
        // a convex body: its volume is below 2/3 π R³ (signed error < 0). The waterplane is the
        // deck polygon, a regular n-gon of circumradius R: Awp = n/2 R² sin(2π/n) exactly.
        const double R = 5.0, exact = 2.0 / 3.0 * kPi * R * R * R;
        const PanelMesh m = makeHemisphere(R);
        const Hydrostatics h = computeHydrostatics(m);
        const double e0 = (h.volume - exact) / exact;
        qInfo("hemisphere R = 5 m, %d wet panels: V error %.3e, z_B + 3R/8 = %.2e m, closure %.1e",
              m.count(PanelKind::WetHull), e0, h.centreOfBuoyancy.z() + 3 * R / 8, h.closureError);
        QVERIFY2(e0 < 0 && e0 > -0.005, qPrintable(QString::number(h.volume)));
        QVERIFY(std::abs(h.centreOfBuoyancy.z() + 3 * R / 8) < 0.01 * R);
        QVERIFY(h.closureError < 1e-12);
        const int n = waterlineCorners(m, R);
        QVERIFY(n >= 24);
        const double awp = 0.5 * n * R * R * std::sin(2 * kPi / n);
        qInfo("hemisphere waterplane: %d-gon, Awp %.10f m^2 (polygon %.10f, circle %.10f)", n,
              h.waterplaneArea, awp, kPi * R * R);
        QVERIFY(near(h.waterplaneArea, awp, 1e-12));
        QVERIFY(std::abs(h.sx) < 1e-12 * awp * R && std::abs(h.sy) < 1e-12 * awp * R);
        // Refinement: the faceting error is O(h²) = O(1/N) for N panels, so N·error is the same
        // for every mesh up to the next term, relatively O(h²) with h the angular step; at the
        // coarsest mesh (28 corners) (2π/28)² = 5 %: N·error constant within 10 %.
        double prevErr = 0;
        int prevN = 0;
        for (int target : {200, 800, 3200}) {
            const PanelMesh mn = makeHemisphere(R, target);
            const int nw = mn.count(PanelKind::WetHull);
            const double err = (computeHydrostatics(mn).volume - exact) / exact;
            qInfo("hemisphere %d wet panels: V error %.4e, N x error %.3f", nw, err, nw * err);
            QVERIFY(err < 0);
            if (prevN > 0) {
                const double ratio = (err * nw) / (prevErr * prevN);
                qInfo("  N x error relative to the previous mesh: %.4f (1/N: 1)", ratio);
                QVERIFY2(std::abs(ratio - 1) < 0.1, qPrintable(QString::number(ratio)));
            }
            prevErr = err;
            prevN = nw;
        }
        QVERIFY(std::abs(prevErr) < 0.0015);
    }

    void cylinderExactPolygon()
    {
        // Faceted cylinder: cross-section a regular n-gon of circumradius R, so exactly
        // V = n/2 R² sin(2π/n) T, Awp = V/T, I_T = n R⁴/24 sin(2π/n)(2 + cos(2π/n)),
        // z_B = -T/2; C33 = ρ g Awp, C44 = ρ g (I_T + V z_B) - m g z_G (WAMIT), with m = ρV.
        const double R = 5.0, T = 10.0, rho = 1025.0, g = 9.80665;
        const PanelMesh m = makeCylinder(R, T, 5.0);
        const int n = waterlineCorners(m, R);
        QVERIFY(n >= 24);
        const double s = std::sin(2 * kPi / n), c = std::cos(2 * kPi / n);
        const double A = 0.5 * n * R * R * s, I = n * std::pow(R, 4) / 24.0 * s * (2 + c);
        const Hydrostatics h = computeHydrostatics(m);
        QVERIFY(near(h.volume, A * T, 1e-12));
        QVERIFY(near(h.waterplaneArea, A, 1e-12));
        QVERIFY(near(h.syy, I, 1e-12));
        QVERIFY(near(h.sxx, I, 1e-12));
        QVERIFY(std::abs(h.centreOfBuoyancy.z() + T / 2) < 1e-12 * T);
        QVERIFY(std::abs(h.sxy) < 1e-9 * I && std::abs(h.sx) < 1e-9 * A * R);
        const double zG = -1.0;
        const MassProperties mp = massFromDisplacement(h, rho, zG, 3, 3, 3);
        const auto C = hydrostaticStiffness(h, mp, rho, g);
        QVERIFY(near(C(2, 2), rho * g * A, 1e-12));
        QVERIFY(near(C(3, 3), rho * g * (I + A * T * (-T / 2)) - rho * A * T * g * zG, 1e-12));
        QVERIFY(near(C(3, 3), C(4, 4), 1e-12));
        QVERIFY(std::abs(C(2, 3)) < 1e-12 * C(2, 2) * R);      // ∫y dA = 0 by symmetry
        QVERIFY(std::abs(C(3, 5)) < 1e-9 * std::abs(C(3, 3))); // x_G = x_B
        // And the circle limit: V/(πR²T) - 1 = sin(x)/x - 1 with x = 2π/n, which lies in
        // [-x²/6, -x²/6 + x⁴/120] (Taylor series with alternating, decreasing terms): the
        // fine mesh approaches πR²T to O(1/n²), and the coarse one already obeys the bound.
        for (int target : {600, 6000}) {
            const PanelMesh mc = makeCylinder(R, T, 5.0, target);
            const int nc = waterlineCorners(mc, R);
            const double x = 2 * kPi / nc;
            const double err =
                (computeHydrostatics(mc).volume - kPi * R * R * T) / (kPi * R * R * T);
            qInfo("cylinder %d wet panels, %d corners: V / (pi R^2 T) - 1 = %.4e (-x^2/6 = %.4e)",
                  mc.count(PanelKind::WetHull), nc, err, -x * x / 6);
            QVERIFY(err >= -x * x / 6 - 1e-13 && err <= -x * x / 6 + std::pow(x, 4) / 120);
            if (target == 6000)
                QVERIFY(std::abs(err) < 2e-3);
        }
    }

    void boxExact()
    {
        // Box L x B x T: V = LBT, z_B = -T/2, Awp = LB, I_T = L B³/12, I_L = B L³/12,
        // GM_T = -T/2 + B²/(12 T) - z_G, exact to rounding (a box is its own mesh).
        const double L = 10, B = 5, T = 2, zG = 0.3;
        const Hydrostatics h = computeHydrostatics(makeBox(L, B, T, 2.0));
        QVERIFY(near(h.volume, L * B * T, 1e-13));
        QVERIFY(near(h.waterplaneArea, L * B, 1e-13));
        QVERIFY(std::abs(h.centreOfBuoyancy.z() + T / 2) < 1e-13);
        QVERIFY(near(h.bmT, B * B / (12 * T), 1e-13));
        QVERIFY(near(h.bmL, L * L / (12 * T), 1e-13));
        QVERIFY(std::abs(metacentricHeightT(h, zG) - (-T / 2 + B * B / (12 * T) - zG)) < 1e-13);
        // GM_L = z_B + I_L/V - z_G = -T/2 + L²/(12 T) - z_G.
        QVERIFY(std::abs(metacentricHeightL(h, zG) - (-T / 2 + L * L / (12 * T) - zG)) <
                1e-13 * L * L / (12 * T));
        QVERIFY(h.closureError < 1e-13);
        // Off-centre CoG: C46 = -ρgV x_B + m g x_G (WAMIT) with x_B = 0.
        const double rho = 1025, g = 9.80665;
        MassProperties mp = massFromGyradii(rho * L * B * T, {0.5, 0.0, zG}, 1, 2, 2);
        const auto C = hydrostaticStiffness(h, mp, rho, g);
        QVERIFY(near(C(3, 5), mp.mass * g * 0.5, 1e-12));
        QVERIFY(C(5, 3) == 0.0);
        QVERIFY(near(C(4, 4),
                     rho * g * (L * L * L * B / 12 + L * B * T * (-T / 2)) - mp.mass * g * zG,
                     1e-12));
    }

    void rotatedOffsetBox()
    {
        // The box turned by θ about z and moved to (x0, y0): its waterplane is an L x B
        // rectangle with centroid (x0, y0) and principal moments I_1 = B L³/12 (about its
        // transverse axis), I_2 = L B³/12, so (rotation of the inertia tensor, parallel axes):
        //   ∫x dA = A x0, ∫y dA = A y0, ∫x² dA = A x0² + c² I_1 + s² I_2,
        //   ∫y² dA = A y0² + s² I_1 + c² I_2, ∫xy dA = A x0 y0 + c s (I_1 - I_2),
        // c = cos θ, s = sin θ, A = LB; BM_L = (c² I_1 + s² I_2)/V, BM_T = (s² I_1 + c² I_2)/V
        // (about the centroid of WP); centre of buoyancy (x0, y0, -T/2). Stiffness (WAMIT):
        // C34 = ρg A y0, C35 = -ρg A x0, C45 = -ρg ∫xy dA, C44 = ρg(∫y² dA + V z_B) - m g z_G;
        // free floating (m = ρV, x_G = x_B, y_G = y_B): C46 = C56 = 0. Exact to rounding.
        const double L = 10, B = 5, T = 2, th = 0.4, x0 = 3.0, y0 = -1.5, zG = 0.3;
        const double rho = 1025, g = 9.80665;
        PanelMesh m = makeBox(L, B, T, 2.0);
        m.transform(Eigen::AngleAxisd(th, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                    Eigen::Vector3d(x0, y0, 0));
        const Hydrostatics h = computeHydrostatics(m);
        const double A = L * B, V = L * B * T, c = std::cos(th), s = std::sin(th);
        const double i1 = B * L * L * L / 12, i2 = L * B * B * B / 12;
        const double sxx = A * x0 * x0 + c * c * i1 + s * s * i2;
        const double syy = A * y0 * y0 + s * s * i1 + c * c * i2;
        const double sxy = A * x0 * y0 + c * s * (i1 - i2);
        qInfo("box turned 0.4 rad, at (3, -1.5): int xy dA = %.12f m^4 (closed form %.12f)", h.sxy,
              sxy);
        const double scale = sxx; // the largest second moment: rounding is relative to it
        QVERIFY(near(h.volume, V, 1e-13));
        QVERIFY(near(h.waterplaneArea, A, 1e-13));
        QVERIFY(std::abs(h.sx - A * x0) < 1e-13 * A * L && std::abs(h.sy - A * y0) < 1e-13 * A * L);
        QVERIFY(std::abs(h.sxx - sxx) < 1e-13 * scale);
        QVERIFY(std::abs(h.syy - syy) < 1e-13 * scale);
        QVERIFY(std::abs(h.sxy - sxy) < 1e-13 * scale);
        QVERIFY((h.waterplaneCentroid - Eigen::Vector2d(x0, y0)).norm() < 1e-13 * L);
        QVERIFY((h.centreOfBuoyancy - Eigen::Vector3d(x0, y0, -T / 2)).norm() < 1e-13 * L);
        QVERIFY(std::abs(h.bmL - (c * c * i1 + s * s * i2) / V) < 1e-13 * scale / V);
        QVERIFY(std::abs(h.bmT - (s * s * i1 + c * c * i2) / V) < 1e-13 * scale / V);
        QVERIFY(std::abs(metacentricHeightL(h, zG) -
                         (-T / 2 + (c * c * i1 + s * s * i2) / V - zG)) < 1e-13 * scale / V);
        QVERIFY(std::abs(metacentricHeightT(h, zG) -
                         (-T / 2 + (s * s * i1 + c * c * i2) / V - zG)) < 1e-13 * scale / V);
        const MassProperties mp = massFromDisplacement(h, rho, zG, 2, 3, 3);
        const auto C = hydrostaticStiffness(h, mp, rho, g);
        const double cs = rho * g * scale; // size of the rotational entries
        QVERIFY(std::abs(C(2, 3) - rho * g * A * y0) < 1e-13 * cs);
        QVERIFY(std::abs(C(2, 4) + rho * g * A * x0) < 1e-13 * cs);
        QVERIFY(std::abs(C(3, 4) + rho * g * sxy) < 1e-13 * cs);
        QVERIFY(C(3, 4) == C(4, 3));
        QVERIFY(std::abs(C(3, 3) - (rho * g * (syy + V * (-T / 2)) - rho * V * g * zG)) <
                1e-13 * cs);
        QVERIFY(std::abs(C(4, 4) - (rho * g * (sxx + V * (-T / 2)) - rho * V * g * zG)) <
                1e-13 * cs);
        QVERIFY(std::abs(C(3, 5)) < 1e-13 * cs && std::abs(C(4, 5)) < 1e-13 * cs);
        // The rotation term is not small here, so a wrong ∫xy would show: c s (I_1 - I_2) =
        // 112 m⁴ against A x0 y0 = -225 m⁴.
        QVERIFY(std::abs(h.sxy - A * x0 * y0) > 0.1 * std::abs(A * x0 * y0));
    }

    void massMatrix()
    {
        // M about the origin for CoG r: M15 = m z_G, M24 = -m z_G, M16 = -m y_G, M26 = m x_G,
        // M44 = Ixx_G + m (y_G² + z_G²), M46 = -m x_G z_G (parallel-axis theorem); symmetric.
        const Eigen::Vector3d r(1.0, 0.5, -2.0);
        const MassProperties mp = massFromGyradii(1000.0, r, 2.0, 3.0, 4.0);
        const auto M = rigidBodyMassMatrix(mp);
        QVERIFY((M - M.transpose()).norm() < 1e-12);
        QCOMPARE(M(0, 4), 1000.0 * r.z());
        QCOMPARE(M(1, 3), -1000.0 * r.z());
        QCOMPARE(M(0, 5), -1000.0 * r.y());
        QCOMPARE(M(1, 5), 1000.0 * r.x());
        QVERIFY(std::abs(M(3, 3) - 1000.0 * (4.0 + r.y() * r.y() + r.z() * r.z())) < 1e-9);
        QVERIFY(std::abs(M(3, 5) - (-1000.0 * r.x() * r.z())) < 1e-9);
    }
};

QTEST_APPLESS_MAIN(TestHydrostatics)
#include "test_hydrostatics.moc"
