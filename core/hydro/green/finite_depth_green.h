#pragma once
// The finite-depth free-surface Green function and its panel integrals, for the panel method
// (core/hydro/bem), beside the deep-water one of deep_green.h. Time factor e^{iωt}
// (../shared/conventions.md), z up, calm free surface z = 0, sea floor z = −h, field point
// x = (x, y, z) and source ξ = (ξ, η, ζ) with −h <= z, ζ <= 0, K = ω²/g, k0 the real root of
// k tanh kh = K and k_n the evanescent roots (dispersion.h). John (1950), Wehausen & Laitone
// (1960) eq. 13.18–13.19:
//
//   G = 1/r + 1/r₁ + 1/r₂ + W,   r  = |x − ξ|,  r₁ = |x − (ξ, η, −ζ)|  (free-surface image),
//                                r₂ = |x − (ξ, η, −2h − ζ)|            (sea-floor image),
//   G − 1/r − 1/r₂ = 2 ∫₀^∞ (μ + K) e^{−μh} cosh μ(z+h) cosh μ(ζ+h) / (μ sinh μh − K cosh μh)
//                    J0(μR) dμ,  the contour passing the pole μ = k0 so that G radiates:
//   Im W = −2π A0 ĉ(z) ĉ(ζ) J0(k0 R),  A0 = k0² / (h(k0² − K²) + K),  ĉ(z) = cosh k0(z+h)/cosh k0h,
//   G = −2π A0 ĉ(z) ĉ(ζ) [Y0(k0R) + i J0(k0R)] + 4 Σ_n C_n cos k_n(z+h) cos k_n(ζ+h) K0(k_n R),
//       C_n = (k_n² + K²) / (h(k_n² + K²) − K)  (R > 0),
// so that G ~ e^{−ik0R}: an outgoing wave with e^{iωt}, as deepWaveGreen. G satisfies
// −K G + ∂G/∂z = 0 on z = 0 and ∂G/∂z = 0 on z = −h (both verified in the tests); it is
// symmetric, G(x, ξ) = G(ξ, x). W (the "wave part", 1/m) is what this file evaluates: the three
// Rankine terms are frequency-independent and belong to the Rankine panel integrals
// (rankine.h; 1/r₂ is the Rankine integral at the field point mirrored in the floor,
// (x, y, −2h − z)). W is smooth except at the free-surface image point (R → 0 with z + ζ → 0),
// where it has the deep-water logarithmic singularity (wave_term.h); it is regular on the floor.
//
// Zero frequency (K → 0): G has no limit. With k0 ≈ √(K/h),
//   W(K) = W0 − (2/h) [ln(k0 h / 2) + γ] − iπ/h + o(1),
// where W0 (real) is the wave part of the rigid-lid channel function G0 = 1/r + 1/r₁ + 1/r₂ + W0
// = −(2/h) ln(R/h) + (4/h) Σ_n cos(nπ z/h) cos(nπ ζ/h) K0(nπR/h), the regular part this class
// evaluates for K = 0 (tested against the K → 0 limit and the series).
//
// Formulation of the fast path (FiniteDepthGreen::evaluate), with per-(K, h) tables built by
// the constructor; cos·cos = ½[cosh μ(z+ζ+2h) + cosh μ(z−ζ)] splits every term into functions
// of two variables:
//   R <= h:        Re W = 2K F(KR, K(z+ζ)) + C1(R, z+ζ) + C2(R, |z−ζ|): F the deep-water wave
//                  term (wave_term.h, carrying the logarithmic singularity), C1 = PV ∫ of the
//                  finite-depth minus the deep-water integrand (decays like e^{−2μh}), C2 the
//                  |z−ζ| half (decays like e^{−μh}); both smooth, on 2-D Chebyshev patches;
//   h < R <= 12h:  Re W = −2π A0 ĉĉ Y0(k0R) + E(R, z+ζ+2h) + E(R, |z−ζ|) − 1/r − 1/r₁ − 1/r₂,
//                  E(R, s) = 2 Σ_n C_n cos(k_n s) K0(k_n R) on 2-D Chebyshev patches;
//   R > 12h:       the same without E (|E| < 4e-9/h there: k_1 >= π/2h);
//   Im W closed form everywhere. Each patch holds the value and its two derivatives.
// The patches are fitted adaptively (10 × 10 Chebyshev nodes, split until 1e-9/h at check
// points between the nodes) to integrals over a fixed μ rule (PV by rules symmetric about each
// pole) and to the eigenfunction series.
// Accuracy, measured in tests/unit/green/test_finite_depth.cpp against
// finiteDepthGreenReference on 3198 deterministic points, Kh ∈ {0, 1e-6 … 40}, R/h ∈ [0, 40],
// z, ζ over the whole depth: worst 4.6e-9 (value) and 1.4e-9 (gradients) of
// max(|ref|, 0.01 (K + 1/h)^(1 or 2)); docs/validation.md, "Finite-depth Green function".
// Set-up: ~122–128 patches (0.4 MB), ~20–30 ms of one core per (K, h) (docs/benchmarks.md).
//
// Thread safety: a FiniteDepthGreen is immutable after construction; evaluate and the panel
// integrals may be called from any number of threads.

#include "hydro/green/deep_green.h"
#include "mesh/panel_mesh.h"

#include <Eigen/Core>

#include <complex>
#include <memory>

namespace davit {

struct FiniteDepthGreenValue {
    std::complex<double> value; ///< W(x, ξ) [1/m]
    Eigen::Vector3cd gradField; ///< ∇_x W [1/m²]
    std::complex<double> dSourceZ; ///< ∂W/∂ζ; ∇_ξ W = (−∂W/∂x, −∂W/∂y, ∂W/∂ζ) [1/m²]
};

class FiniteDepthGreen {
public:
    /// Builds the tables for K = ω²/g >= 0 [1/m] (0: the zero-frequency regular part W0 above)
    /// and depth h > 0 [m]. Throws InputError for K < 0, h <= 0, non-finite input, or
    /// Kh > kMaxKh (deep water: use deepWaveGreen; see the deep limit in docs/validation.md).
    FiniteDepthGreen(double K, double h);
    ~FiniteDepthGreen();
    FiniteDepthGreen(FiniteDepthGreen&&) noexcept;
    FiniteDepthGreen& operator=(FiniteDepthGreen&&) noexcept;

    static constexpr double kMaxKh = 200.0;

    double K() const { return m_K; }
    double depth() const { return m_h; }
    double k0() const { return m_k0; } ///< propagating root (0 for K = 0)
    int nPatches() const;              ///< table size (for the record)

    /// W and its gradients. Throws InputError when a point is above z = 0 or below z = −h
    /// (beyond a round-off allowance of 1e-9 (1 + h) m, which is clamped), or at the singular
    /// point x = ξ on z = 0.
    FiniteDepthGreenValue evaluate(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const;

    /// Panel integrals ∫_S W dS(ξ), ∫_S ∂W/∂n_ξ dS, ∫_S ∇_x W dS over the flat panel (corners
    /// projected on the mean plane of g, counter-clockwise about g.normal), by the rules of
    /// WavePanelOptions (deep_green.h; the singular polar rule about the foot of the free-
    /// surface image of x, for lid panels on z = 0 including the self panel), with the wave
    /// number max(k0, 1/h) in the place of K (W varies on the depth scale too). Panels touching
    /// the floor need nothing special: W is regular there. Corners are clamped into
    /// −h <= z <= 0 after the projection (a warped panel's flat version may poke out by
    /// round-off); a corner farther out is an InputError (see evaluate).
    WavePanelIntegrals panel(const Eigen::Vector3d& x, const Eigen::Vector3d* corners, int n,
                             const PanelGeometry& g) const;
    WavePanelIntegrals panel(const Eigen::Vector3d& x, const Eigen::Vector3d* corners, int n,
                             const PanelGeometry& g, const WavePanelOptions& opt) const;

    struct Tables; ///< implementation (finite_depth_tables.cpp)

private:
    double m_K = 0, m_h = 0, m_k0 = 0;
    std::unique_ptr<const Tables> m_tables;
};

/// Independent high-precision evaluation of W and its gradients: adaptive Gauss–Legendre
/// quadrature of the defining integral above (the finite-depth integrand minus the deep-water
/// one, principal values by subtracting both poles, plus the deep-water reference
/// deepWaveTermReference), ~1e-11 relative; 0.1–5 ms per call. Written separately from the fast
/// path (shares none of its tables or split). K = 0 gives W0. Kh <= 40.
FiniteDepthGreenValue finiteDepthGreenReference(const Eigen::Vector3d& x, const Eigen::Vector3d& xi,
                                                double K, double h);

/// John's eigenfunction series above with nTerms evanescent modes (R > 0), W = G − 1/r − 1/r₁
/// − 1/r₂; a second, independent form (converges like e^{−k_n R}). K = 0 gives W0.
FiniteDepthGreenValue finiteDepthGreenSeries(const Eigen::Vector3d& x, const Eigen::Vector3d& xi,
                                             double K, double h, int nTerms);

} // namespace davit
