#include "hydro/green/deep_green.h"

#include "base/error.h"
#include "hydro/green/bessel.h"
#include "hydro/green/quadrature.h"
#include "hydro/green/wave_term.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace davit {

namespace {
using Vec3 = Eigen::Vector3d;
using cd = std::complex<double>;
constexpr double kPiD = std::numbers::pi;

struct Accumulator {
    cd G{0.0, 0.0}, dGdn{0.0, 0.0};
    Eigen::Vector3cd grad = Eigen::Vector3cd::Zero();
    void add(const WaveGreenValue& w, const Vec3& n, double weight)
    {
        G += weight * w.value;
        grad += weight * w.gradField;
        // ∇_ξ G_w = (−∂x, −∂y, +∂z) of ∇_x G_w (G_w depends on x − ξ horizontally, z + ζ).
        dGdn +=
            weight * (-n.x() * w.gradField.x() - n.y() * w.gradField.y() + n.z() * w.gradField.z());
    }
};

// Geometric breakpoints first·ratio^k inside (lo, hi) (0 <= lo < hi), for integrands nearly
// singular at 0 with length scale ~first; each segment gets an m-point Gauss rule.
void gradedRule(double lo, double hi, double first, double ratio, int m, std::vector<double>& x,
                std::vector<double>& w)
{
    x.clear();
    w.clear();
    const green::GaussRule& r = green::gaussLegendre(m);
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

void singularRule(const Vec3& x, const Vec3& xImg, const Vec3* p, int n, const PanelGeometry& g,
                  double K, const WavePanelOptions& opt, Accumulator& acc)
{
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
        const Vec3 hvec = F - foot;
        const double d = hvec.norm();
        if (d < 1e-12 * scale)
            continue; // degenerate triangle
        const double sgn = (A - foot).cross(B - foot).dot(nrm) >= 0.0 ? 1.0 : -1.0;
        const double tA = (A - F).dot(eh), tB = (B - F).dot(eh);
        // t-intervals on each side of the foot F, graded toward t = 0 with scale d.
        auto doRange = [&](double lo, double hi, double dir) {
            // integrate t in [lo, hi] (0 <= lo < hi) at signed position dir·t
            gradedRule(lo, hi, 0.5 * d, 2.0, opt.singularOrder, tx, tw);
            for (std::size_t it = 0; it < tx.size(); ++it) {
                const Vec3 q = F + (dir * tx[it]) * eh;
                const Vec3 qp = q - foot;
                const double lq = qp.norm();
                gradedRule(0.0, 1.0, std::max(delta / lq, 0.01), 4.0, opt.singularOrder, ux, uw);
                for (std::size_t iu = 0; iu < ux.size(); ++iu) {
                    const double u = ux[iu];
                    const Vec3 xi = foot + u * qp;
                    const WaveGreenValue gv = deepWaveGreen(x, xi, K);
                    acc.add(gv, nrm, sgn * tw[it] * uw[iu] * u * d);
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

void gaussRule(const Vec3& x, const Vec3* p, int n, const PanelGeometry& g, double K, int order,
               Accumulator& acc)
{
    const green::GaussRule& r = green::gaussLegendre(order);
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
            acc.add(deepWaveGreen(x, xi, K), g.normal,
                    r.w[static_cast<std::size_t>(i)] * r.w[static_cast<std::size_t>(j)] * jac);
        }
    }
}
} // namespace

WaveGreenValue deepWaveGreen(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, double K)
{
    WaveGreenValue out;
    out.value = 0.0;
    out.gradField.setZero();
    if (K == 0.0)
        return out;
    DAVIT_REQUIRE(K > 0.0 && std::isfinite(K), "wave Green function: wavenumber invalid",
                  std::to_string(K), "finite, >= 0", "pass K = ω²/g");
    constexpr double kAbove = 1e-9;
    DAVIT_REQUIRE(x.z() <= kAbove && xi.z() <= kAbove,
                  "wave Green function: point above the free surface",
                  "z = " + std::to_string(std::max(x.z(), xi.z())) + " m", "<= 0",
                  "cut the mesh at the waterline (z = 0)");
    const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
    const double R = std::sqrt(dx * dx + dy * dy);
    const double zz = std::min(x.z() + xi.z(), 0.0);
    const double h = K * R, v = K * zz;
    DAVIT_REQUIRE(h > 0.0 || v < 0.0, "wave Green function evaluated at its singular point",
                  "x = ξ on z = 0", "distinct points", "integrate over the panel instead");
    const WaveTermBessel w = deepWaveTermBessel(h, v);
    out.value = cd(2.0 * K * w.F, -2.0 * kPiD * K * w.eJ0);
    const double K2 = K * K;
    // ∂/∂R: 2K² Fh + 2πiK² e^{v} J1;   ∂/∂z: 2K² Fv − 2πiK² e^{v} J0.
    const cd dR(2.0 * K2 * w.Fh, 2.0 * kPiD * K2 * w.eJ1);
    if (R > 0.0) {
        const double iR = 1.0 / R;
        out.gradField.x() = dR * (dx * iR);
        out.gradField.y() = dR * (dy * iR);
    }
    out.gradField.z() = cd(2.0 * K2 * w.Fv, -2.0 * kPiD * K2 * w.eJ0);
    return out;
}

WavePanelIntegrals deepWavePanel(const Eigen::Vector3d& x, const Eigen::Vector3d* corners, int n,
                                 const PanelGeometry& g, double K, const WavePanelOptions& opt)
{
    WavePanelIntegrals out;
    out.G = 0.0;
    out.dGdn = 0.0;
    out.gradField.setZero();
    if (K == 0.0)
        return out;
    Vec3 p[4];
    for (int k = 0; k < n; ++k) {
        p[k] = corners[k] - g.normal.dot(corners[k] - g.centroid) * g.normal;
        // Projecting a warped waterline quad onto its mean plane can lift a waterline corner
        // above z = 0 (seen: +2.7 cm on the RHIB's flared chine panels), and the wave term is
        // defined only for z <= 0: keep the flat panel's corners in the water.
        p[k].z() = std::min(p[k].z(), 0.0);
    }
    const Vec3 xImg(x.x(), x.y(), -x.z());
    const double dist = (xImg - g.centroid).norm();
    Accumulator acc;
    const bool far = dist > opt.farFactor * g.radius;
    if (far && K * g.radius <= opt.farMaxKr) {
        acc.add(deepWaveGreen(x, g.centroid, K), g.normal, g.area);
    } else if (far && K * g.radius <= opt.midMaxKr) {
        gaussRule(x, p, n, g, K, opt.midOrder, acc);
    } else if (dist < opt.singularFactor * g.radius &&
               std::abs(g.normal.dot(xImg - g.centroid)) < opt.singularHeight * g.radius &&
               (xImg - g.normal.dot(xImg - g.centroid) * g.normal).z() <= 0.0) {
        // (The polar rule sweeps from the foot of the image point on the panel plane; a foot
        // above z = 0 — steep or flared waterline panels — would put points out of the water,
        // and there the image point is off the panel anyway: the Gauss rule below serves.)
        singularRule(x, xImg, p, n, g, K, opt, acc);
    } else {
        gaussRule(x, p, n, g, K, opt.nearOrder, acc);
    }
    out.G = acc.G;
    out.dGdn = acc.dGdn;
    out.gradField = acc.grad;
    return out;
}

WavePanelIntegrals deepWavePanel(const Eigen::Vector3d& x, const Eigen::Vector3d* corners, int n,
                                 const PanelGeometry& g, double K)
{
    return deepWavePanel(x, corners, n, g, K, WavePanelOptions{});
}

} // namespace davit
