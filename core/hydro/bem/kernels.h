#pragma once
// The solver's view of the panel influence kernels of core/hydro/green: one call per
// (field point, panel) pair. Only this file and kernels.cpp know the green/ panel API (the
// solver uses the dispersion relation of green/ directly).
//
//   source  = ∫_panel 1/|x-ξ| dS,  dipole = ∫_panel ∂/∂n_ξ (1/|x-ξ|) dS (principal value 0 on
//   the panel itself), n = panel normal (out of the body).
//   wave    = ∫_panel G_w(x, ξ) dS and ∫_panel ∂G_w/∂n_ξ dS with the wave part G_w of the
//   Green function of one frequency (WaveKernel):
//     deep water       G = 1/r + 1/r₁ + G_w,  G_w = 2K F(KR, K(z+ζ)) − 2πiK e^{K(z+ζ)} J0(KR)
//                      (green/deep_green.h; e^{iωt}, K = ω²/g);
//     finite depth h   G = 1/r + 1/r₁ + 1/r₂ + W (green/finite_depth_green.h), r₂ the distance
//                      to the source mirrored in the floor z = −h: the solver adds 1/r₂ to its
//                      frequency-independent Rankine part (rankineIntegrals at the field point
//                      mirrored in the floor, floorImage()), the kernel returns W;
//     finite depth, Kh > FiniteDepthGreen::kMaxKh (200, the table limit): the deep-water
//                      function, G_w − 1/r₂ (the floor image is taken out again). At Kh >= 100
//                      the two agree to 1e-6 for points near the free surface
//                      (docs/validation.md, "Finite-depth Green function", deep limit); for
//                      points near the floor the floor's own image is lost, which matters only
//                      for bodies within a few percent of h of the floor at wavelengths below
//                      h/30 (docs/validation.md, "Finite depth in the solver").

#include "hydro/green/strip_images.h"
#include "mesh/panel_mesh.h"

#include <Eigen/Core>

#include <array>
#include <complex>
#include <limits>
#include <memory>
#include <vector>

namespace davit {
class FiniteDepthGreen; // green/finite_depth_green.h
}

namespace davit::bem {

/// Largest Kh of the finite-depth tables (FiniteDepthGreen::kMaxKh); above it WaveKernel uses
/// the deep-water function (header).
inline constexpr double kMaxTabulatedKh = 200.0;

/// One panel of the assembled problem, placed in the study frame.
struct SolverPanel {
    std::array<Eigen::Vector3d, 4> corners;
    int nCorners = 4;
    PanelGeometry geometry;
    int body = 0;
    bool lid = false;
};

struct RankineValues {
    double source = 0.0;
    double dipole = 0.0;
};

struct WaveValues {
    std::complex<double> g;
    std::complex<double> dgdn;
};

/// The point x mirrored in the sea floor z = −h: (x, y, −2h − z). The Rankine integral of the
/// floor image 1/r₂ of a panel at x is rankineIntegrals(floorImage(x, h), panel).
inline Eigen::Vector3d floorImage(const Eigen::Vector3d& x, double h)
{
    return {x.x(), x.y(), -2.0 * h - x.z()};
}

/// The wave part of the Green function of one frequency (header), built once per frequency and
/// then read by any number of threads. K = ω²/g >= 0 [1/m]; depth h > 0 [m] or +∞ (deep).
/// Finite depth with Kh <= 200 builds the FiniteDepthGreen tables (~20–30 ms of one core); K = 0
/// at finite depth is the regular part W0 of the rigid-lid channel function (the ω -> 0 problem
/// of solver.cpp); K = 0 in deep water is zero. Throws InputError for K < 0, h <= 0, NaN.
class WaveKernel {
public:
    WaveKernel(double K, double depth = std::numeric_limits<double>::infinity());
    ~WaveKernel();
    WaveKernel(const WaveKernel&) = delete;
    WaveKernel& operator=(const WaveKernel&) = delete;

    double K() const { return m_K; }
    double depth() const { return m_h; }
    bool finiteDepth() const { return m_h < std::numeric_limits<double>::infinity(); }
    /// Finite depth through the tables (false: deep water, or the deep function above Kh 200).
    bool tabulated() const { return m_table != nullptr; }
    const FiniteDepthGreen* table() const { return m_table.get(); }
    /// Wave number that limits the one-point rules [1/m]: K (deep), max(k0, 1/h) (finite depth:
    /// W varies on the scales of the wave and of the depth; FiniteDepthGreen::panel likewise).
    double oscillation() const { return m_kOsc; }

private:
    double m_K = 0.0, m_h = 0.0, m_kOsc = 0.0;
    std::unique_ptr<const FiniteDepthGreen> m_table;
};

RankineValues rankineIntegrals(const Eigen::Vector3d& x, const SolverPanel& panel);
/// Σ_k w_k × rankineIntegrals(p_k, panel) over the high-frequency strip images of depth h
/// (green/strip_images.h, without the n = 0 pair), p_k = (x, y, zSign_k·z + zShift_k): the
/// finite-depth part of the ω -> ∞ Green function G∞ − (1/r − 1/r₁). The images are built once
/// per depth (StripImages) and read by any number of threads.
struct StripImages {
    explicit StripImages(double depth);
    std::vector<StripImage> images;
};
RankineValues stripImageIntegrals(const Eigen::Vector3d& x, const SolverPanel& panel,
                                  const StripImages& images);
/// deepWavePanel with the solver's options; its one-point (centroid) rule for far panels is
/// evaluated here directly (same arithmetic, same result to the last bit).
WaveValues waveIntegrals(const Eigen::Vector3d& x, const SolverPanel& panel, double K);
/// The wave part of `kernel` (header): deep water exactly waveIntegrals(x, panel, K); finite
/// depth FiniteDepthGreen::panel with the same options and the same direct centroid rule.
WaveValues waveIntegrals(const Eigen::Vector3d& x, const SolverPanel& panel,
                         const WaveKernel& kernel);

/// True when the centroid rule applies to the pair both ways: centroid of a seen from panel b
/// and centroid of b seen from panel a (the image distance is the same both ways; the panel
/// radius limits of deepWavePanel are checked for both panels).
bool waveFarBothWays(const SolverPanel& a, const SolverPanel& b, double K);
/// The same for `kernel` (oscillation() in place of K; always false for the deep function
/// above Kh 200 at finite depth, whose floor-image correction is not shared).
bool waveFarBothWays(const SolverPanel& a, const SolverPanel& b, const WaveKernel& kernel);

/// Centroid-rule wave integrals of a far pair (waveFarBothWays(a, b, K)) from ONE evaluation
/// of deepWaveGreen: ab = field point at the centroid of a, panel b; ba = field point at the
/// centroid of b, panel a. G_w depends on the horizontal distance and z + ζ only, so
/// G_w(x_a, c_b) = G_w(x_b, c_a) and ∇_x G_w(x_b, c_a) = (−∂x, −∂y, +∂z) of ∇_x G_w(x_a, c_b).
/// Identical (to the last bit) to waveIntegrals(a.centroid, b) and waveIntegrals(b.centroid, a).
void waveFarPair(const SolverPanel& a, const SolverPanel& b, double K, WaveValues& ab,
                 WaveValues& ba);
/// The same for `kernel`. Finite depth: W is symmetric, W(x_a, c_b) = W(x_b, c_a); the
/// reversed field gradient is (−∂x W, −∂y W, ∂W/∂ζ) and the reversed ∂/∂ζ is ∂W/∂z.
void waveFarPair(const SolverPanel& a, const SolverPanel& b, const WaveKernel& kernel,
                 WaveValues& ab, WaveValues& ba);

/// Test hook (process-wide): true selects the straightforward assembly, every pair through
/// deepWavePanel and no far pair shared between (i, j) and (j, i). Default false.
void setReferenceAssembly(bool on);
bool referenceAssembly();

} // namespace davit::bem
