#pragma once
// Wave part of the deep-water free-surface Green function and its panel integrals, for the panel
// method (core/hydro/bem). Time factor e^{iωt} (../shared/conventions.md), z up, z = 0 the calm
// free surface, field point x and source point ξ at or below it.
//
//   G_w(x, ξ) = 2K F(KR, K(z+ζ)) − 2πiK e^{K(z+ζ)} J0(KR),   K = ω²/g  [1/m]
//
// R = horizontal distance of x and ξ, z, ζ <= 0 their depths, F the wave term of wave_term.h.
// The full Green function is G = 1/r + 1/r₁ + G_w, r₁ = |x − (ξ, η, −ζ)| (image source); it
// satisfies −ω²G/g + ∂G/∂z = 0 on z = 0 and radiates: for KR → ∞
//   G_w ~ −2πiK e^{K(z+ζ)} H0^{(2)}(KR) ~ e^{−iKR},
// which with e^{iωt} is an outgoing wave (the MINUS sign of the imaginary part; verified in
// tests/unit/green). Units: G_w in 1/m, gradients in 1/m², panel integrals times m².
//
// Accuracy: that of deepWaveTermBessel (F, its derivatives and e^{v} J0, e^{v} J1 tabulated
// together: 1e-6 relative or 1e-8 absolute, measured ~1e-7 / 3e-8 in tests/unit/green).

#include "mesh/panel_mesh.h"

#include <Eigen/Core>

#include <complex>

namespace davit {

struct WaveGreenValue {
    std::complex<double> value;
    Eigen::Vector3cd gradField; ///< ∇_x G_w (with respect to the field point)
};

/// G_w(x, ξ) and ∇_x G_w. K >= 0 (K = 0 gives zero). Throws InputError when a point is above
/// z = 0 (beyond a round-off allowance of 1e-9 m, which is clamped to z = 0) or at the singular
/// point x = ξ on z = 0.
WaveGreenValue deepWaveGreen(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, double K);

struct WavePanelIntegrals {
    std::complex<double> G;     ///< ∫_S G_w dS(ξ)
    std::complex<double> dGdn;  ///< ∫_S ∂G_w/∂n_ξ dS(ξ), n = panel normal
    Eigen::Vector3cd gradField; ///< ∫_S ∇_x G_w dS(ξ)
};

/// Quadrature control of deepWavePanel.
struct WavePanelOptions {
    /// Centroid rule when |x' − c| > farFactor·radius and K·radius <= farMaxKr (x' = image of x).
    double farFactor = 4.0;
    double farMaxKr = 0.25;
    /// Far panels (|x' − c| > farFactor·radius) that are too large for the centroid rule but
    /// have K·radius <= midMaxKr take midOrder² Gauss points. Error of the rule on the
    /// oscillating factor e^{−iKR} per direction, a = K·(half side) ≈ K·radius/√2: centroid
    /// a²/6, 2-point Gauss 0.0037 a⁴ (sin a / a − cos(a/√3)): 5.2e-3 at the centroid limit
    /// K·radius = 0.25, 9e-4 at K·radius = 1 for 2 × 2 points, i.e. the intermediate rule is
    /// more accurate everywhere it is used than the centroid rule at its own limit.
    double midMaxKr = 1.0;
    int midOrder = 2;
    /// Gauss–Legendre order per direction on near panels (bilinear map; triangles collapsed),
    /// and on far panels with K·radius > midMaxKr.
    int nearOrder = 3;
    /// Singular rule when |x' − c| < singularFactor·radius and the image x' lies within
    /// singularHeight·radius of the panel plane: the panel is split into triangles from the
    /// foot point of x' (polar/Duffy coordinates, the Jacobian absorbs the ln and 1/r
    /// singularities of F and its gradient), with geometric grading toward the foot point.
    double singularFactor = 1.5;
    double singularHeight = 0.5;
    int singularOrder = 5; ///< Gauss points per graded segment
};

/// Panel integrals of G_w over the flat panel (corners projected on the mean plane of g,
/// counter-clockwise about g.normal). Accurate also when the panel lies on or touches z = 0 and
/// x is on z = 0 (waterplane lid panels, including the self panel): there F has the logarithmic
/// singularity F ≈ −ln(ρ + |v|) + ln 2 − γ at ρ → 0 and ∇F the 1/ρ singularity, both integrated
/// by the singular rule above.
WavePanelIntegrals deepWavePanel(const Eigen::Vector3d& x, const Eigen::Vector3d* corners, int n,
                                 const PanelGeometry& g, double K);
WavePanelIntegrals deepWavePanel(const Eigen::Vector3d& x, const Eigen::Vector3d* corners, int n,
                                 const PanelGeometry& g, double K, const WavePanelOptions& opt);

} // namespace davit
