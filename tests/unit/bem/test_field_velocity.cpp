// Potential and fluid velocity at field points (HydroOptions::velocityPoints, issue 4).
//
// 1. Kernels (bem::fieldInfluence): the gradients of the source and dipole integrals are the
//    derivatives of the values: central differences with step δ = 1e-4 m at points 0.3 to 6 m
//    from a tilted panel below the surface (K = 0.6 1/m). The difference error is
//    δ²/6 |f'''| ~ 1e-8 · (δ/distance)² relative, round-off ~1e-16/δ ~ 1e-12: tolerance 1e-6
//    of the gradient's magnitude. The values agree with the solver's kernels (kernels.h,
//    exact/multipole Rankine and deepWavePanel) within 1e-3 relative (the multipole and
//    quadrature errors stated in green/rankine.h and field_kernels.h).
// 2. Incident wave (analytic, no solve): for φ_I = (ig/ω) e^{Kz} e^{−iKx} and σ_I = ∂φ_I/∂n on
//    a floating hemisphere's hull (φ_I and G both satisfy the free-surface condition, so the
//    waterplane adds nothing), Green's identity over the body's volume gives
//    (1/4π) Σ (D φ_I − S σ_I) = −φ_I(x) and its gradient = −∇φ_I(x) for x inside the body, 0
//    outside. 1280 panels (size h ≈ 0.08 m on the unit hemisphere) of piecewise-constant φ
//    collocated at centroids: error O(h²) ≈ 6e-3, tolerance 1e-2 of |φ_I|, |∇φ_I|
//    (measured 1e-4 .. 1.2e-3).
// 3. Solver: the velocity at a point equals the central difference of the returned potential
//    at points ±δ (δ = 1e-3 m) for radiation and diffraction, within 1e-5 relative (the
//    difference error (δ/L)² with L ~ 1 m distance to the hull, plus quadrature); the incident
//    velocity is the analytic one; at z = 0 the radiated potential agrees with the elevation
//    path (η = −(iω/g) φ per unit motion) within 1e-3 (the two use different Rankine/wave
//    rules: multipole vs exact, deepWavePanel vs the 3/6/10-point rule).
#include "bem_test_meshes.h"

#include "base/feedback.h"
#include "base/units.h"
#include "hydro/bem/field_kernels.h"
#include "hydro/bem/kernels.h"
#include "hydro/bem/solver.h"

#include <QtTest>

#include <cmath>
#include <complex>

using namespace davit;
using cd = std::complex<double>;

namespace {

bem::SolverPanel makePanel(const std::vector<Eigen::Vector3d>& c)
{
    bem::SolverPanel p;
    p.nCorners = static_cast<int>(c.size());
    for (std::size_t k = 0; k < c.size(); ++k)
        p.corners[k] = c[k];
    if (p.nCorners == 3)
        p.corners[3] = p.corners[2];
    p.geometry = computePanelGeometry(p.corners.data(), p.nCorners);
    return p;
}

std::vector<bem::SolverPanel> hullPanels(const PanelMesh& m)
{
    std::vector<bem::SolverPanel> out;
    for (int i = 0; i < m.nPanels(); ++i) {
        const Panel& p = m.panel(i);
        if (p.kind != PanelKind::WetHull)
            continue;
        std::vector<Eigen::Vector3d> c;
        for (int k = 0; k < p.nVertices(); ++k)
            c.push_back(m.vertex(p.vertices[static_cast<std::size_t>(k)]));
        out.push_back(makePanel(c));
    }
    return out;
}

} // namespace

class TestFieldVelocity : public QObject {
    Q_OBJECT

private slots:
    void kernelGradients()
    {
        const bem::SolverPanel p = makePanel(
            {{-0.4, -0.3, -1.2}, {0.5, -0.35, -1.0}, {0.45, 0.4, -0.8}, {-0.35, 0.3, -1.0}});
        const double K = 0.6, d = 1e-4;
        for (const Eigen::Vector3d& x :
             {Eigen::Vector3d(0.2, 0.1, -0.5), Eigen::Vector3d(1.0, -0.6, -1.3),
              Eigen::Vector3d(3.0, 2.0, -0.2), Eigen::Vector3d(-4.0, 1.5, 0.0),
              Eigen::Vector3d(0.1, 0.05, -2.0)}) {
            const bem::FieldInfluence f = bem::fieldInfluence(x, p, K);
            Eigen::Vector3cd fdS, fdD;
            for (int k = 0; k < 3; ++k) {
                Eigen::Vector3d e = Eigen::Vector3d::Zero();
                e(k) = d;
                const Eigen::Vector3d xp = x + e, xm = x - e;
                // On z = 0 the upward point is outside the fluid: one-sided 3-point rule.
                if (k == 2 && x.z() > -d) {
                    const auto f1 = bem::fieldInfluence(x - e, p, K);
                    const auto f2 = bem::fieldInfluence(x - 2 * e, p, K);
                    fdS(k) = (3.0 * f.source - 4.0 * f1.source + f2.source) / (2 * d);
                    fdD(k) = (3.0 * f.dipole - 4.0 * f1.dipole + f2.dipole) / (2 * d);
                    continue;
                }
                const auto fp = bem::fieldInfluence(xp, p, K);
                const auto fm = bem::fieldInfluence(xm, p, K);
                fdS(k) = (fp.source - fm.source) / (2 * d);
                fdD(k) = (fp.dipole - fm.dipole) / (2 * d);
            }
            const double eS = (fdS - f.gradSource).norm() / f.gradSource.norm();
            const double eD = (fdD - f.gradDipole).norm() / f.gradDipole.norm();
            // The solver's kernels: Rankine at x and at the image point, wave by deepWavePanel.
            const Eigen::Vector3d xi(x.x(), x.y(), -x.z());
            const auto ra = bem::rankineIntegrals(x, p), rb = bem::rankineIntegrals(xi, p);
            const auto w = bem::waveIntegrals(x, p, K);
            const cd s = ra.source + rb.source + w.g, dd = ra.dipole + rb.dipole + w.dgdn;
            const double vS = std::abs(s - f.source) / std::abs(s);
            const double vD =
                std::abs(dd - f.dipole) / std::max(std::abs(dd), 1e-3 * p.geometry.area);
            qInfo("x (%.1f %.1f %.1f): grad S %.2e, grad D %.2e; vs solver kernels S %.2e D %.2e",
                  x.x(), x.y(), x.z(), eS, eD, vS, vD);
            QVERIFY(eS < 1e-6 && eD < 1e-6);
            QVERIFY(vS < 1e-3 && vD < 1e-3);
        }
    }

    void incidentIdentity()
    {
        const PanelMesh m = test::hemisphere(1.0, 64, 20, 0);
        const auto panels = hullPanels(m);
        const double g = 9.80665, omega = 3.0, K = omega * omega / g;
        const cd I(0, 1);
        auto phiI = [&](const Eigen::Vector3d& x) {
            return I * (g / omega) * std::exp(K * x.z()) * std::exp(-I * K * x.x());
        };
        auto gradI = [&](const Eigen::Vector3d& x) {
            const cd p = phiI(x);
            return Eigen::Vector3cd(-I * K * p, 0.0, K * p);
        };
        for (const Eigen::Vector3d& x :
             {Eigen::Vector3d(0.2, 0.1, -0.4), Eigen::Vector3d(-0.3, 0.2, -0.5),
              Eigen::Vector3d(2.0, 0.5, -0.5), Eigen::Vector3d(0.5, -1.8, -0.3)}) {
            const bool inside = x.norm() < 1.0;
            cd phi = 0.0;
            Eigen::Vector3cd grad = Eigen::Vector3cd::Zero();
            for (const auto& p : panels) {
                const bem::FieldInfluence f = bem::fieldInfluence(x, p, K);
                const Eigen::Vector3d& c = p.geometry.centroid;
                const cd sigma =
                    p.geometry.normal.cast<cd>().dot(gradI(c)); // dot() conjugates its left side
                phi += f.dipole * phiI(c) - f.source * sigma;
                grad += f.gradDipole * phiI(c) - f.gradSource * sigma;
            }
            phi /= 4 * kPi;
            grad /= 4 * kPi;
            const cd wantPhi = inside ? -phiI(x) : 0.0;
            const Eigen::Vector3cd wantGrad =
                inside ? Eigen::Vector3cd(-gradI(x)) : Eigen::Vector3cd::Zero();
            const double ePhi = std::abs(phi - wantPhi) / std::abs(phiI(x));
            const double eGrad = (grad - wantGrad).norm() / gradI(x).norm();
            qInfo("%s x (%.1f %.1f %.1f): phi %.2e, grad %.2e", inside ? "inside" : "outside",
                  x.x(), x.y(), x.z(), ePhi, eGrad);
            QVERIFY(ePhi < 1e-2 && eGrad < 1e-2);
        }
    }

    void solverVelocity()
    {
        HydroBody b;
        b.name = "hemisphere";
        b.mesh = test::hemisphere(1.0, 32, 10, 4);
        HydroOptions o;
        o.omegas = {2.5};
        o.headings = {degToRad(180.0), degToRad(60.0)};
        o.computeLimits = false;
        const double d = 1e-3;
        const Eigen::Vector3d x0(1.6, 0.7, -0.6), xs(2.3, -0.4, 0.0);
        o.velocityPoints.push_back(x0);
        for (int k = 0; k < 3; ++k)
            for (double s : {1.0, -1.0}) {
                Eigen::Vector3d e = Eigen::Vector3d::Zero();
                e(k) = s * d;
                o.velocityPoints.push_back(x0 + e);
            }
        o.velocityPoints.push_back(xs);
        o.fieldPoints = {xs};
        Feedback fb;
        const HydroDatabase db = solveHydro({b}, o, fb);
        const auto& f = db.frequencies[0];
        QVERIFY2(f.ok, f.failure.c_str());
        const int nM = 6, nHd = 2;
        auto check = [&](const Eigen::MatrixXcd& pot, const Eigen::MatrixXcd& vel, int col,
                         const char* what) {
            Eigen::Vector3cd fd;
            for (int k = 0; k < 3; ++k)
                fd(k) = (pot(1 + 2 * k, col) - pot(2 + 2 * k, col)) / (2 * d);
            const Eigen::Vector3cd v = vel.block(0, col, 3, 1);
            const double e = (fd - v).norm() / v.norm();
            qInfo("%s %d: |v| %.4g, FD error %.2e", what, col + 1, v.norm(), e);
            QVERIFY(e < 1e-5);
        };
        for (int j = 0; j < nM; ++j)
            if (j != 5) // yaw of a body of revolution radiates nothing
                check(f.radiatedPotential, f.radiatedVelocity, j, "radiation mode");
        for (int h = 0; h < nHd; ++h)
            check(f.diffractedPotential, f.diffractedVelocity, h, "scattered heading");
        // Incident: analytic.
        const double K = 2.5 * 2.5 / db.g;
        for (int h = 0; h < nHd; ++h) {
            const double mu = o.headings[std::size_t(h)];
            const cd p = cd(0, db.g / 2.5) * std::exp(K * x0.z()) *
                         std::exp(cd(0, -K * (x0.x() * std::cos(mu) + x0.y() * std::sin(mu))));
            QVERIFY(std::abs(f.incidentPotential(0, h) - p) < 1e-12 * std::abs(p));
            QVERIFY(std::abs(f.incidentVelocity(2, h) - K * p) < 1e-12 * K * std::abs(p));
        }
        // z = 0: the elevation path vs the velocity-point potential.
        const int last = int(o.velocityPoints.size()) - 1;
        for (int j = 0; j < 5; ++j) {
            const cd eta = cd(0, -2.5 / db.g) * f.radiatedPotential(last, j);
            const double e = std::abs(eta - f.radiatedElevation(0, j)) /
                             f.radiatedElevation.row(0).cwiseAbs().maxCoeff();
            qInfo("elevation mode %d: %.2e", j + 1, e);
            QVERIFY(e < 1e-3);
        }
    }
};

QTEST_APPLESS_MAIN(TestFieldVelocity)
#include "test_field_velocity.moc"
