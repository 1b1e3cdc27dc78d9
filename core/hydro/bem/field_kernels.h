#pragma once
// Panel influence with gradients at field points in the fluid, for potentials and fluid
// velocities away from the collocation points (core/hydro/bem; used by solver.cpp for
// HydroOptions::velocityPoints). Frame: study frame, z up, z = 0 the calm free surface, the
// field point x at or below it. Full deep-water Green function (e^{iωt}, K = ω²/g):
//
//   G = 1/r + 1/r₁ + G_w,  G_w = K W(h, v),  W = 2F(h, v) − 2πi e^{v} J0(h),
//   h = K R, v = K(z + ζ)   (F of green/wave_term.h, Fv = F + 1/ρ, ρ = √(h² + v²))
//
//   source = ∫ G dS,  dipole = ∫ ∂G/∂n_ξ dS  (n = panel normal, out of the body),
//   gradSource = ∇_x source,  gradDipole = ∇_x dipole.
//
// Rankine parts 1/r and the image 1/r₁ (the image of x about z = 0 seen from the panel):
// always the exact flat-panel formulas of green/rankine.h (source, its gradient, the solid
// angle); the dipole gradient exactly as the velocity of the equivalent vortex ring along the
// panel's (projected) edges, ∇Ω(x) = Σ_edges (r₁ × r₂)/|r₁ × r₂|² · (r₀·(r₁/|r₁| − r₂/|r₂|))
// with r₁ = x − a, r₂ = x − b, r₀ = a − b for the edge a → b counter-clockwise about n (Katz
// & Plotkin, "Low-speed aerodynamics", 2nd ed., §10.4: a doublet panel of constant strength
// is a vortex ring). Wave part: tensor Gauss–Legendre rule on the bilinear map of the
// projected panel, the same points for the value, gradient and the second derivatives, so the
// gradients are the exact derivatives of the returned values' quadrature. Second derivatives
// of G_w from W analytically: W_vv = 2F_vv − 2πi e^v J0 with F_vv = Fv − v/ρ³;
// W_hv = 2(Fh − h/ρ³) + 2πi e^v J1; W_hh = −W_h/h − W_vv (Laplace). Points per direction: 3
// when the image of x is farther than 4 panel radii from the centroid, 6 beyond 1.5 radii,
// else 10 (relative error ~1e-6, 1e-5, 1e-3 of the wave part for smooth G_w).
// Limitation: x must not lie ON a panel (solid angle jump), and close to a panel on z = 0 the
// wave part's logarithmic singularity is only resolved to the 10-point rule.
//
// Finite depth h (WaveKernel with tables): G = 1/r + 1/r₁ + 1/r₂ + W (kernels.h); the floor
// image 1/r₂ exactly as the surface image, at the point mirrored in z = −h (gradients mirrored
// in z); W by the same Gauss rule, its value and first derivatives from FiniteDepthGreen and
// the second derivatives that ∇_x ∂W/∂n_ξ needs by central differences of those derivatives
// (one-sided, second order, within a step of z = 0 or z = −h) with the step 1e-3 of the
// smallest of h, 1/k0 and the distance to the free-surface image of x, i.e. ~1e-6 relative
// truncation and ~1e-9/(step h²) of table noise. Above the table limit (Kh > 200) the deep-water
// function is used as in kernels.h.

#include "hydro/bem/kernels.h"

#include <Eigen/Core>

#include <complex>

namespace davit::bem {

struct FieldInfluence {
    std::complex<double> source, dipole;
    Eigen::Vector3cd gradSource = Eigen::Vector3cd::Zero();
    Eigen::Vector3cd gradDipole = Eigen::Vector3cd::Zero();
};

/// Influence of `panel` at x (z <= 0; a round-off excess up to 1e-9 m is clamped) for the
/// deep-water Green function with wavenumber K >= 0 (K = 0: Rankine parts only, G_w = 0).
FieldInfluence fieldInfluence(const Eigen::Vector3d& x, const SolverPanel& panel, double K);
/// The same for the Green function of `kernel` (deep water: exactly the overload above; finite
/// depth: x within −h <= z <= 0, a round-off excess up to 1e-9 (1 + h) m clamped).
FieldInfluence fieldInfluence(const Eigen::Vector3d& x, const SolverPanel& panel,
                              const WaveKernel& kernel);

} // namespace davit::bem
