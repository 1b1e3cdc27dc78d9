#include "hydro/bem/field_kernels.h"

#include "hydro/green/bessel.h"
#include "hydro/green/finite_depth_green.h"
#include "hydro/green/quadrature.h"
#include "hydro/green/rankine.h"
#include "hydro/green/wave_term.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace davit::bem {

namespace {

using cd = std::complex<double>;
using Vec3 = Eigen::Vector3d;

/// ∇Ω at x of the flat polygon p[0..n) (counter-clockwise about its normal): vortex ring.
Vec3 solidAngleGradient(const Vec3& x, const std::array<Vec3, 4>& p, int n)
{
    Vec3 g = Vec3::Zero();
    for (int k = 0; k < n; ++k) {
        const Vec3& a = p[static_cast<std::size_t>(k)];
        const Vec3& b = p[static_cast<std::size_t>((k + 1) % n)];
        const Vec3 r1 = x - a, r2 = x - b, r0 = a - b;
        const Vec3 c = r1.cross(r2);
        const double c2 = c.squaredNorm();
        const double l1 = r1.norm(), l2 = r2.norm();
        if (c2 <= 1e-300 || l1 <= 0 || l2 <= 0)
            continue; // x on the edge line: the edge's own contribution is singular or zero
        g += c / c2 * r0.dot(r1 / l1 - r2 / l2);
    }
    return g;
}

/// Point and weight (u, v) of the bilinear map of the flat quad q (triangles collapsed).
void bilinearPoint(const std::array<Vec3, 4>& q, double u, double v, Vec3& xi, double& jac)
{
    const double n0 = 0.25 * (1 - u) * (1 - v), n1 = 0.25 * (1 + u) * (1 - v),
                 n2 = 0.25 * (1 + u) * (1 + v), n3 = 0.25 * (1 - u) * (1 + v);
    xi = n0 * q[0] + n1 * q[1] + n2 * q[2] + n3 * q[3];
    const Vec3 xu = 0.25 * (-(1 - v) * q[0] + (1 - v) * q[1] + (1 + v) * q[2] - (1 + v) * q[3]);
    const Vec3 xv = 0.25 * (-(1 - u) * q[0] - (1 + u) * q[1] + (1 + u) * q[2] + (1 - u) * q[3]);
    jac = xu.cross(xv).norm();
}

int gaussOrder(const Vec3& x, const PanelGeometry& geo)
{
    const Vec3 xImg(x.x(), x.y(), -x.z());
    const double d = (xImg - geo.centroid).norm() / std::max(geo.radius, 1e-300);
    return d > 4.0 ? 3 : (d > 1.5 ? 6 : 10);
}

} // namespace

FieldInfluence fieldInfluence(const Eigen::Vector3d& xIn, const SolverPanel& panel, double K)
{
    const Vec3 x(xIn.x(), xIn.y(), std::min(xIn.z(), 0.0));
    const PanelGeometry& geo = panel.geometry;
    const int nc = panel.nCorners;
    FieldInfluence out;

    // Rankine: 1/r at x, the image 1/r₁ as 1/r at the mirrored point (gradient mirrored).
    const Vec3 xm(x.x(), x.y(), -x.z());
    const RankineIntegrals a = rankinePanelExact(x, panel.corners.data(), nc, geo);
    const RankineIntegrals b = rankinePanelExact(xm, panel.corners.data(), nc, geo);
    const Eigen::Vector3d mirror(1.0, 1.0, -1.0);
    std::array<Vec3, 4> flat;
    const Vec3& n = geo.normal;
    for (int k = 0; k < nc; ++k) {
        const Vec3& c = panel.corners[static_cast<std::size_t>(k)];
        flat[static_cast<std::size_t>(k)] = c - n * n.dot(c - geo.centroid);
    }
    out.source = a.source + b.source;
    out.dipole = a.dipole + b.dipole;
    out.gradSource = (a.sourceGradient + b.sourceGradient.cwiseProduct(mirror)).cast<cd>();
    out.gradDipole =
        (solidAngleGradient(x, flat, nc) + solidAngleGradient(xm, flat, nc).cwiseProduct(mirror))
            .cast<cd>();
    if (!(K > 0.0))
        return out;

    // Wave part by Gauss points on the bilinear map of the projected panel.
    const green::GaussRule& rule = green::gaussLegendre(gaussOrder(x, geo));
    const std::array<Vec3, 4> q = {flat[0], flat[1], flat[2], nc == 3 ? flat[2] : flat[3]};
    const Vec3 m(-n.x(), -n.y(), n.z()); // ∂/∂n_ξ G_w = m · ∇_x G_w
    const double twoPi = 2.0 * std::numbers::pi;
    cd sG = 0.0, sD = 0.0;
    Eigen::Vector3cd sGrad = Eigen::Vector3cd::Zero(), sGradD = Eigen::Vector3cd::Zero();
    double wSum = 0.0;
    for (std::size_t iu = 0; iu < rule.x.size(); ++iu)
        for (std::size_t iv = 0; iv < rule.x.size(); ++iv) {
            Vec3 xi;
            double jac;
            bilinearPoint(q, rule.x[iu], rule.x[iv], xi, jac);
            const double w = rule.w[iu] * rule.w[iv] * jac;
            wSum += w;
            const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
            const double R = std::hypot(dx, dy);
            const double h = K * R, vv = std::min(K * (x.z() + std::min(xi.z(), 0.0)), 0.0);
            const WaveTerm f = deepWaveTerm(h, vv);
            const double rho = std::hypot(h, vv);
            const double rho3 = rho * rho * rho;
            const double ev = std::exp(vv);
            const double j0 = besselJ0(h), j1 = besselJ1(h);
            const cd W(2.0 * f.F, -twoPi * ev * j0);
            const cd Wh(2.0 * f.Fh, twoPi * ev * j1);
            const cd Wv(2.0 * f.Fv, -twoPi * ev * j0);
            const cd Wvv(2.0 * (f.Fv - vv / rho3), -twoPi * ev * j0);
            const cd Whv(2.0 * (f.Fh - h / rho3), twoPi * ev * j1);
            double ex = 0.0, ey = 0.0;
            cd WhOverH, Whh;
            if (h > 1e-8) {
                ex = dx / R;
                ey = dy / R;
                WhOverH = Wh / h;
                Whh = -WhOverH - Wvv;
            } else { // on the vertical through ξ: axisymmetric limit W_hh = W_h/h = −W_vv/2
                Whh = -0.5 * Wvv;
                WhOverH = Whh;
            }
            const double K2 = K * K, K3 = K2 * K;
            const Eigen::Vector3cd grad(K2 * Wh * ex, K2 * Wh * ey, K2 * Wv);
            Eigen::Matrix3cd H;
            const double e[2] = {ex, ey};
            for (int i = 0; i < 2; ++i) {
                for (int j = 0; j < 2; ++j)
                    H(i, j) =
                        K3 * (Whh * e[i] * e[j] + WhOverH * ((i == j ? 1.0 : 0.0) - e[i] * e[j]));
                H(i, 2) = H(2, i) = K3 * Whv * e[i];
            }
            H(2, 2) = K3 * Wvv;
            sG += w * K * W;
            sGrad += w * grad;
            sD += w * m.cast<cd>().dot(grad); // dot() conjugates its left side: m is real
            sGradD += w * (H * m.cast<cd>());
        }
    // Weights scaled to the panel area (the bilinear map of a projected quad is exact for
    // parallelograms; this removes the small area difference of general quads).
    const double scale = wSum > 0 ? geo.area / wSum : 0.0;
    out.source += scale * sG;
    out.dipole += scale * sD;
    out.gradSource += scale * sGrad;
    out.gradDipole += scale * sGradD;
    return out;
}

namespace {

/// W, ∇_x W, ∂W/∂ζ at (x, ξ) and the derivatives along x of ∇_x W and of ∂W/∂ζ by differences
/// (field_kernels.h): hess.col(j) = ∂_j ∇_x W, dZeta(j) = ∂_j ∂W/∂ζ.
struct FiniteDepthSecond {
    FiniteDepthGreenValue w;
    Eigen::Matrix3cd hess;
    Eigen::Vector3cd dZeta;
};

FiniteDepthSecond finiteDepthSecond(const FiniteDepthGreen& g, const Vec3& x, const Vec3& xi)
{
    FiniteDepthSecond out;
    out.w = g.evaluate(x, xi);
    const double h = g.depth();
    const Vec3 img(xi.x(), xi.y(), -xi.z());
    double scale = std::min(h, (x - img).norm());
    if (g.k0() > 0.0)
        scale = std::min(scale, 1.0 / g.k0());
    const double d = 1e-3 * std::max(scale, 1e-9 * (1.0 + h));
    for (int j = 0; j < 3; ++j) {
        Vec3 e = Vec3::Zero();
        e(j) = d;
        const bool up = j == 2 && x.z() + d > 0.0, down = j == 2 && x.z() - d < -h;
        if (up || down) { // one-sided, second order, into the water
            const Vec3 s = up ? Vec3(-e) : e;
            const FiniteDepthGreenValue a = g.evaluate(x + s, xi), b = g.evaluate(x + 2.0 * s, xi);
            const double f = (up ? -1.0 : 1.0) / (2.0 * d);
            out.hess.col(j) = f * (-3.0 * out.w.gradField + 4.0 * a.gradField - b.gradField);
            out.dZeta(j) = f * (-3.0 * out.w.dSourceZ + 4.0 * a.dSourceZ - b.dSourceZ);
        } else {
            const FiniteDepthGreenValue a = g.evaluate(x + e, xi), b = g.evaluate(x - e, xi);
            out.hess.col(j) = (a.gradField - b.gradField) / (2.0 * d);
            out.dZeta(j) = (a.dSourceZ - b.dSourceZ) / (2.0 * d);
        }
    }
    return out;
}

} // namespace

FieldInfluence fieldInfluence(const Eigen::Vector3d& xIn, const SolverPanel& panel,
                              const WaveKernel& kernel)
{
    if (!kernel.tabulated())
        return fieldInfluence(xIn, panel, kernel.K()); // deep water (also above Kh 200)
    const FiniteDepthGreen& g = *kernel.table();
    const double h = kernel.depth();
    const Vec3 x(xIn.x(), xIn.y(), std::clamp(xIn.z(), -h, 0.0));
    const PanelGeometry& geo = panel.geometry;
    const int nc = panel.nCorners;
    FieldInfluence out;

    // Rankine: 1/r, the surface image 1/r₁ and the floor image 1/r₂, each as 1/r at the
    // mirrored point (gradients mirrored in z).
    const Vec3 xm(x.x(), x.y(), -x.z());
    const Vec3 xf = floorImage(x, h);
    const RankineIntegrals a = rankinePanelExact(x, panel.corners.data(), nc, geo);
    const RankineIntegrals b = rankinePanelExact(xm, panel.corners.data(), nc, geo);
    const RankineIntegrals c = rankinePanelExact(xf, panel.corners.data(), nc, geo);
    const Eigen::Vector3d mirror(1.0, 1.0, -1.0);
    std::array<Vec3, 4> flat;
    const Vec3& n = geo.normal;
    for (int k = 0; k < nc; ++k) {
        const Vec3& p = panel.corners[static_cast<std::size_t>(k)];
        flat[static_cast<std::size_t>(k)] = p - n * n.dot(p - geo.centroid);
    }
    out.source = a.source + b.source + c.source;
    out.dipole = a.dipole + b.dipole + c.dipole;
    out.gradSource =
        (a.sourceGradient + (b.sourceGradient + c.sourceGradient).cwiseProduct(mirror)).cast<cd>();
    out.gradDipole =
        (solidAngleGradient(x, flat, nc) +
         (solidAngleGradient(xm, flat, nc) + solidAngleGradient(xf, flat, nc)).cwiseProduct(mirror))
            .cast<cd>();

    // W by Gauss points on the bilinear map of the projected panel (corners kept in the water).
    const green::GaussRule& rule = green::gaussLegendre(gaussOrder(x, geo));
    std::array<Vec3, 4> q = {flat[0], flat[1], flat[2], nc == 3 ? flat[2] : flat[3]};
    for (auto& p : q)
        p.z() = std::clamp(p.z(), -h, 0.0);
    cd sG = 0.0, sD = 0.0;
    Eigen::Vector3cd sGrad = Eigen::Vector3cd::Zero(), sGradD = Eigen::Vector3cd::Zero();
    double wSum = 0.0;
    for (std::size_t iu = 0; iu < rule.x.size(); ++iu)
        for (std::size_t iv = 0; iv < rule.x.size(); ++iv) {
            Vec3 xi;
            double jac;
            bilinearPoint(q, rule.x[iu], rule.x[iv], xi, jac);
            const double w = rule.w[iu] * rule.w[iv] * jac;
            wSum += w;
            const FiniteDepthSecond f = finiteDepthSecond(g, x, xi);
            sG += w * f.w.value;
            sGrad += w * f.w.gradField;
            // ∂W/∂n_ξ = −n_x ∂x W − n_y ∂y W + n_z ∂W/∂ζ (green/panel_rules.h), and its ∇_x.
            sD +=
                w * (-n.x() * f.w.gradField.x() - n.y() * f.w.gradField.y() + n.z() * f.w.dSourceZ);
            sGradD += w * (-n.x() * f.hess.row(0).transpose() - n.y() * f.hess.row(1).transpose() +
                           n.z() * f.dZeta);
        }
    const double scale = wSum > 0 ? geo.area / wSum : 0.0;
    out.source += scale * sG;
    out.dipole += scale * sD;
    out.gradSource += scale * sGrad;
    out.gradDipole += scale * sGradD;
    return out;
}

} // namespace davit::bem
