#include "hydro/green/deep_green.h"

#include "base/error.h"
#include "hydro/green/bessel.h"
#include "hydro/green/panel_rules.h"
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

/// deepWaveGreen in the kernel form of panel_rules.h: G_w depends on z + ζ, so ∂G_w/∂ζ = ∂G_w/∂z.
struct DeepKernelValue {
    cd value;
    Eigen::Vector3cd gradField;
    cd dSourceZ;
};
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
    return green::integrateWavePanel(x, p, n, g, K, opt, [&](const Vec3& xi) {
        const WaveGreenValue w = deepWaveGreen(x, xi, K);
        return DeepKernelValue{w.value, w.gradField, w.gradField.z()};
    });
}

WavePanelIntegrals deepWavePanel(const Eigen::Vector3d& x, const Eigen::Vector3d* corners, int n,
                                 const PanelGeometry& g, double K)
{
    return deepWavePanel(x, corners, n, g, K, WavePanelOptions{});
}

} // namespace davit
