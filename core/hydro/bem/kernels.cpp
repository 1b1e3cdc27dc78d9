#include "hydro/bem/kernels.h"

#include "base/error.h"
#include "hydro/green/deep_green.h"
#include "hydro/green/dispersion.h"
#include "hydro/green/finite_depth_green.h"
#include "hydro/green/rankine.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>

namespace davit::bem {

static_assert(kMaxTabulatedKh == FiniteDepthGreen::kMaxKh);

RankineValues rankineIntegrals(const Eigen::Vector3d& x, const SolverPanel& panel)
{
    const davit::RankineIntegrals r =
        rankinePanel(x, panel.corners.data(), panel.nCorners, panel.geometry);
    return {r.source, r.dipole};
}

StripImages::StripImages(double depth) : images(highFrequencyStripImages(depth)) {}

RankineValues stripImageIntegrals(const Eigen::Vector3d& x, const SolverPanel& panel,
                                  const StripImages& images)
{
    // Images farther than kStripPointFactor panel radii from the centroid take the one-point
    // rule A/d, A n·d/d³ (d = p − c): its error is the quadrupole term, < (radius/d)²/2 of the
    // image's own value, i.e. < 2e-3 of a term that is itself ~ (draft/2h)² of the sum or less;
    // the others the panel integrals of rankineIntegrals (exact near, multipole beyond 5 radii).
    constexpr double kStripPointFactor = 16.0;
    const Eigen::Vector3d& c = panel.geometry.centroid;
    const Eigen::Vector3d& n = panel.geometry.normal;
    const double area = panel.geometry.area;
    const double near2 =
        kStripPointFactor * kStripPointFactor * panel.geometry.radius * panel.geometry.radius;
    RankineValues sum;
    double pointSource = 0.0, pointDipole = 0.0;
    for (const StripImage& im : images.images) {
        const Eigen::Vector3d p(x.x(), x.y(), im.zSign * x.z() + im.zShift);
        const Eigen::Vector3d d = p - c;
        const double d2 = d.squaredNorm();
        if (d2 > near2) {
            const double inv = 1.0 / std::sqrt(d2);
            pointSource += im.weight * inv;
            pointDipole += im.weight * n.dot(d) * inv * inv * inv;
        } else {
            const RankineValues r = rankineIntegrals(p, panel);
            sum.source += im.weight * r.source;
            sum.dipole += im.weight * r.dipole;
        }
    }
    sum.source += area * pointSource;
    sum.dipole += area * pointDipole;
    return sum;
}

namespace {

/// The singular (polar) rule is needed only where the image point x' lies ON the panel: lid
/// panels seen from lid centroids. With the default reach (1.5 radii) it also caught the
/// self term of (near-)vertical waterline panels, whose image point lies above z = 0 outside
/// the panel, and the polar split from that foot point put quadrature points above the free
/// surface (deepWavePanel then throws). Half a radius keeps the rule for x' on the panel and
/// leaves those nearby-but-outside cases to the regular Gauss rule.
WavePanelOptions solverWaveOptions()
{
    WavePanelOptions o;
    o.singularFactor = 0.5;
    return o;
}

const WavePanelOptions kWaveOptions = solverWaveOptions();

std::atomic<bool> g_referenceAssembly{false};

/// The far test of deepWavePanel: image x' of the field point farther than farFactor radii from
/// the centroid, and the panel small against the wavelength (kOsc: K deep, k0 finite depth).
bool farRule(const Eigen::Vector3d& x, const PanelGeometry& g, double kOsc)
{
    const Eigen::Vector3d xImg(x.x(), x.y(), -x.z());
    const double dist = (xImg - g.centroid).norm();
    return dist > kWaveOptions.farFactor * g.radius && kOsc * g.radius <= kWaveOptions.farMaxKr;
}

/// One-point rule as the panel rules' accumulator forms it (weight = area, gradient ∇_x G,
/// dSourceZ = ∂G/∂ζ; in deep water ∂G_w/∂ζ = ∂G_w/∂z).
WaveValues centroidRule(const std::complex<double>& value, const Eigen::Vector3cd& grad,
                        const std::complex<double>& dSourceZ, const PanelGeometry& g)
{
    const Eigen::Vector3d& n = g.normal;
    const double weight = g.area;
    return {weight * value, weight * (-n.x() * grad.x() - n.y() * grad.y() + n.z() * dSourceZ)};
}

bool farBothWays(const SolverPanel& a, const SolverPanel& b, double kOsc)
{
    const Eigen::Vector3d& x = a.geometry.centroid;
    const Eigen::Vector3d xImg(x.x(), x.y(), -x.z());
    const double dist = (xImg - b.geometry.centroid).norm();
    const double r = std::max(a.geometry.radius, b.geometry.radius);
    return dist > kWaveOptions.farFactor * r && kOsc * r <= kWaveOptions.farMaxKr;
}

} // namespace

WaveKernel::WaveKernel(double K, double depth) : m_K(K), m_h(depth), m_kOsc(K)
{
    DAVIT_REQUIRE(std::isfinite(K) && K >= 0.0, "wave kernel: K = ω²/g must be >= 0",
                  std::to_string(K) + " 1/m", ">= 0");
    DAVIT_REQUIRE(!std::isnan(depth) && depth > 0.0, "water depth must be positive",
                  std::to_string(depth) + " m", "> 0 (or infinite: deep water)",
                  "give the depth in metres, or none for deep water");
    if (!finiteDepth())
        return;
    if (K * depth <= kMaxTabulatedKh) {
        m_table = std::make_unique<const FiniteDepthGreen>(K, depth);
        // W varies on the scale of the wave (1/k0) and of the depth (its images beyond the
        // floor's own lie at least h away): the one-point rules see the larger of the two.
        m_kOsc = std::max(m_table->k0(), 1.0 / depth);
    } else {
        m_kOsc = propagatingWaveNumber(K, depth); // = K to round-off (tanh 200 = 1)
    }
}

WaveKernel::~WaveKernel() = default;

void setReferenceAssembly(bool on)
{
    g_referenceAssembly.store(on);
}

bool referenceAssembly()
{
    return g_referenceAssembly.load(std::memory_order_relaxed);
}

bool waveFarBothWays(const SolverPanel& a, const SolverPanel& b, double K)
{
    if (!(K > 0.0))
        return false;
    return farBothWays(a, b, K);
}

bool waveFarBothWays(const SolverPanel& a, const SolverPanel& b, const WaveKernel& kernel)
{
    if (!kernel.finiteDepth())
        return waveFarBothWays(a, b, kernel.K());
    if (!kernel.tabulated())
        return false;
    return farBothWays(a, b, kernel.oscillation());
}

void waveFarPair(const SolverPanel& a, const SolverPanel& b, double K, WaveValues& ab,
                 WaveValues& ba)
{
    const WaveGreenValue w = deepWaveGreen(a.geometry.centroid, b.geometry.centroid, K);
    ab = centroidRule(w.value, w.gradField, w.gradField.z(), b.geometry);
    const Eigen::Vector3cd reversed(-w.gradField.x(), -w.gradField.y(), w.gradField.z());
    ba = centroidRule(w.value, reversed, reversed.z(), a.geometry);
}

void waveFarPair(const SolverPanel& a, const SolverPanel& b, const WaveKernel& kernel,
                 WaveValues& ab, WaveValues& ba)
{
    if (!kernel.finiteDepth()) {
        waveFarPair(a, b, kernel.K(), ab, ba);
        return;
    }
    DAVIT_ASSERT(kernel.tabulated());
    const FiniteDepthGreenValue w =
        kernel.table()->evaluate(a.geometry.centroid, b.geometry.centroid);
    ab = centroidRule(w.value, w.gradField, w.dSourceZ, b.geometry);
    const Eigen::Vector3cd reversed(-w.gradField.x(), -w.gradField.y(), w.dSourceZ);
    ba = centroidRule(w.value, reversed, w.gradField.z(), a.geometry);
}

WaveValues waveIntegrals(const Eigen::Vector3d& x, const SolverPanel& panel, double K)
{
    if (K > 0.0 && !referenceAssembly() && farRule(x, panel.geometry, K)) {
        const WaveGreenValue w = deepWaveGreen(x, panel.geometry.centroid, K);
        return centroidRule(w.value, w.gradField, w.gradField.z(), panel.geometry);
    }
    const WavePanelIntegrals w =
        deepWavePanel(x, panel.corners.data(), panel.nCorners, panel.geometry, K, kWaveOptions);
    return {w.G, w.dGdn};
}

WaveValues waveIntegrals(const Eigen::Vector3d& x, const SolverPanel& panel,
                         const WaveKernel& kernel)
{
    if (!kernel.finiteDepth())
        return waveIntegrals(x, panel, kernel.K());
    if (!kernel.tabulated()) {
        // Above the table limit: the deep-water function, i.e. G_w minus the floor image that
        // the solver's Rankine part holds (kernels.h).
        WaveValues w = waveIntegrals(x, panel, kernel.K());
        const RankineValues r = rankineIntegrals(floorImage(x, kernel.depth()), panel);
        w.g -= r.source;
        w.dgdn -= r.dipole;
        return w;
    }
    const FiniteDepthGreen& g = *kernel.table();
    if (!referenceAssembly() && farRule(x, panel.geometry, kernel.oscillation())) {
        const FiniteDepthGreenValue w = g.evaluate(x, panel.geometry.centroid);
        return centroidRule(w.value, w.gradField, w.dSourceZ, panel.geometry);
    }
    const WavePanelIntegrals w =
        g.panel(x, panel.corners.data(), panel.nCorners, panel.geometry, kWaveOptions);
    return {w.G, w.dGdn};
}

} // namespace davit::bem
