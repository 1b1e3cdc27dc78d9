#pragma once
// Quadrature of a wave Green function over one flat panel, shared by the deep-water
// (deep_green.h) and finite-depth (finite_depth_green.h) panel integrals. The kernel is any
// callable k(ξ) returning {value, gradField = ∇_x G, dSourceZ = ∂G/∂ζ} for the field point x
// fixed; G depends on the horizontal offset x − ξ, so ∇_ξ G = (−∂x G, −∂y G, ∂G/∂ζ) and
// ∂G/∂n_ξ = −n_x ∂x G − n_y ∂y G + n_z ∂G/∂ζ. The rules (WavePanelOptions, deep_green.h):
// one point (centroid) far from the free-surface image x' = (x, y, −z) on small panels;
// midOrder² Gauss points far on larger ones; nearOrder² Gauss points near; and a polar rule
// about the foot of x' on the panel plane (graded toward it; the Jacobian absorbs the ln and 1/ρ
// singularities at the image point) when x' lies on or just off the panel.

#include "hydro/green/deep_green.h"
#include "hydro/green/quadrature.h"
#include "mesh/panel_mesh.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

namespace davit::green {

struct PanelAccumulator {
    std::complex<double> G{0.0, 0.0}, dGdn{0.0, 0.0};
    Eigen::Vector3cd grad = Eigen::Vector3cd::Zero();
    template <class V> void add(const V& w, const Eigen::Vector3d& n, double weight)
    {
        G += weight * w.value;
        grad += weight * w.gradField;
        dGdn += weight * (-n.x() * w.gradField.x() - n.y() * w.gradField.y() + n.z() * w.dSourceZ);
    }
};

/// Geometric breakpoints first·ratio^k inside (lo, hi) (0 <= lo < hi), for integrands nearly
/// singular at 0 with length scale ~first; each segment gets an m-point Gauss rule.
inline void gradedRule(double lo, double hi, double first, double ratio, int m,
                       std::vector<double>& x, std::vector<double>& w)
{
    x.clear();
    w.clear();
    const GaussRule& r = gaussLegendre(m);
    double a = lo;
    // Below 1e-3 of the interval the grading buys nothing at the accuracy targeted here.
    double b = std::max(first, 1e-3 * hi);
    while (b <= a)
        b *= ratio;
    while (a < hi) {
        const double e = (b * 1.25 >= hi) ? hi : b;
        const double mid = 0.5 * (a + e), half = 0.5 * (e - a);
        for (int i = 0; i < m; ++i) {
            x.push_back(mid + half * r.x[static_cast<std::size_t>(i)]);
            w.push_back(half * r.w[static_cast<std::size_t>(i)]);
        }
        a = e;
        b = e * ratio;
    }
}

/// The polar rule about the foot of xImg on the panel plane (triangles foot–edge).
template <class Kernel>
void panelSingularRule(const Eigen::Vector3d& xImg, const Eigen::Vector3d* p, int n,
                       const PanelGeometry& g, int order, const Kernel& kernel,
                       PanelAccumulator& acc)
{
    using Vec3 = Eigen::Vector3d;
    const Vec3& nrm = g.normal;
    const double delta = std::abs(nrm.dot(xImg - g.centroid));
    const Vec3 foot = xImg - nrm.dot(xImg - g.centroid) * nrm;
    std::vector<double> tx, tw, ux, uw;
    const double scale = std::max(g.radius, 1e-300);
    for (int k = 0; k < n; ++k) {
        const Vec3& A = p[k];
        const Vec3& B = p[(k + 1) % n];
        const Vec3 e = B - A;
        const double len = e.norm();
        if (len <= 0.0)
            continue;
        const Vec3 eh = e / len;
        const Vec3 F = A + eh * eh.dot(foot - A); // foot of the perpendicular on the edge line
        const double d = (F - foot).norm();
        if (d < 1e-12 * scale)
            continue; // degenerate triangle
        const double sgn = (A - foot).cross(B - foot).dot(nrm) >= 0.0 ? 1.0 : -1.0;
        const double tA = (A - F).dot(eh), tB = (B - F).dot(eh);
        // t-intervals on each side of the foot F, graded toward t = 0 with scale d.
        auto doRange = [&](double lo, double hi, double dir) {
            gradedRule(lo, hi, 0.5 * d, 2.0, order, tx, tw);
            for (std::size_t it = 0; it < tx.size(); ++it) {
                const Vec3 q = F + (dir * tx[it]) * eh;
                const Vec3 qp = q - foot;
                const double lq = qp.norm();
                gradedRule(0.0, 1.0, std::max(delta / lq, 0.01), 4.0, order, ux, uw);
                for (std::size_t iu = 0; iu < ux.size(); ++iu) {
                    const double u = ux[iu];
                    acc.add(kernel(Vec3(foot + u * qp)), nrm, sgn * tw[it] * uw[iu] * u * d);
                }
            }
        };
        if (tA < 0.0 && tB > 0.0) {
            doRange(0.0, -tA, -1.0);
            doRange(0.0, tB, 1.0);
        } else if (tB <= 0.0) {
            doRange(-tB, -tA, -1.0);
        } else {
            doRange(tA, tB, 1.0);
        }
    }
}

/// order² Gauss–Legendre points on the bilinear map of the panel (triangles collapsed).
template <class Kernel>
void panelGaussRule(const Eigen::Vector3d* p, int n, const PanelGeometry& g, int order,
                    const Kernel& kernel, PanelAccumulator& acc)
{
    using Vec3 = Eigen::Vector3d;
    const GaussRule& r = gaussLegendre(order);
    const Vec3 p0 = p[0], p1 = p[1], p2 = p[2], p3 = n == 4 ? p[3] : p[2];
    for (int i = 0; i < order; ++i) {
        const double s = r.x[static_cast<std::size_t>(i)];
        for (int j = 0; j < order; ++j) {
            const double t = r.x[static_cast<std::size_t>(j)];
            const Vec3 xi = 0.25 * ((1 - s) * (1 - t) * p0 + (1 + s) * (1 - t) * p1 +
                                    (1 + s) * (1 + t) * p2 + (1 - s) * (1 + t) * p3);
            const Vec3 ds = 0.25 * (-(1 - t) * p0 + (1 - t) * p1 + (1 + t) * p2 - (1 + t) * p3);
            const Vec3 dt = 0.25 * (-(1 - s) * p0 - (1 + s) * p1 + (1 + s) * p2 + (1 - s) * p3);
            const double jac = ds.cross(dt).norm();
            acc.add(kernel(xi), g.normal,
                    r.w[static_cast<std::size_t>(i)] * r.w[static_cast<std::size_t>(j)] * jac);
        }
    }
}

/// The rule choice of WavePanelOptions for field point x and the flattened corners p;
/// kOsc is the wavenumber of the oscillation (K deep, k0 finite depth).
template <class Kernel>
WavePanelIntegrals integrateWavePanel(const Eigen::Vector3d& x, const Eigen::Vector3d* p, int n,
                                      const PanelGeometry& g, double kOsc,
                                      const WavePanelOptions& opt, const Kernel& kernel)
{
    const Eigen::Vector3d xImg(x.x(), x.y(), -x.z());
    const double dist = (xImg - g.centroid).norm();
    PanelAccumulator acc;
    const bool far = dist > opt.farFactor * g.radius;
    const double offPlane = g.normal.dot(xImg - g.centroid);
    if (far && kOsc * g.radius <= opt.farMaxKr) {
        acc.add(kernel(g.centroid), g.normal, g.area);
    } else if (far && kOsc * g.radius <= opt.midMaxKr) {
        panelGaussRule(p, n, g, opt.midOrder, kernel, acc);
    } else if (dist < opt.singularFactor * g.radius &&
               std::abs(offPlane) < opt.singularHeight * g.radius &&
               (xImg - offPlane * g.normal).z() <= 0.0) {
        // (The polar rule sweeps from the foot of the image point on the panel plane; a foot
        // above z = 0 — steep or flared waterline panels — would put points out of the water,
        // and there the image point is off the panel anyway: the Gauss rule serves.)
        panelSingularRule(xImg, p, n, g, opt.singularOrder, kernel, acc);
    } else {
        panelGaussRule(p, n, g, opt.nearOrder, kernel, acc);
    }
    WavePanelIntegrals out;
    out.G = acc.G;
    out.dGdn = acc.dGdn;
    out.gradField = acc.grad;
    return out;
}

} // namespace davit::green
