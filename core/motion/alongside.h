#pragma once
// A small craft held ALONGSIDE its mother ship (painter line, fenders, coxswain), and the
// "alone" configuration as two hydrodynamically independent bodies that are still joined by
// those lines.
//
// Why: a free-floating hull has no restoring force in surge, sway and yaw. In following seas at
// the wave speed (ω_e -> 0) the linear response of each hull to the (nearly steady) wave force
// grows like F / (ω_e² M); both hulls drift by different amounts, so the relative lateral
// displacement of crane tip and lifting point becomes unbounded (hundreds of metres in the demo
// at 11-12 kn, μ = 15°/345°). Physically the boat does not drift away from the ship: during
// launch and recovery it is held alongside by its painter and fenders and by the coxswain, i.e.
// it keeps station RELATIVE TO THE SHIP. That is modelled here as a linear spring/damper on the
// relative motion, bounded at ω_e -> 0 by ΔF / k, in both configurations (the "alone"
// configuration means no hydrodynamic interaction, not no lines).
//
// Relative motion (study axes, about the boat's reference point o_b):
//   r = ξ_b − T ξ_s,   T = [ I  −[d]× ; 0  I ],  d = o_b − o_s
// (T ξ_s is the motion of the ship-fixed point at o_b: s = ξ_t + ξ_r × d, conventions.md). The
// boat's alongside stiffness K (6x6 about o_b, its body axes; turned by its placement yaw into
// study axes) stores the energy ½ rᵀ K r, so the 12x12 coupling is Dᵀ K D with D = [−T  I]:
// symmetric, positive semi-definite, and with zero force for a common rigid motion of the pair.
// The same for the damping. Both enter MotionSystem::couplingStiffness / couplingDamping.

#include "hydro/hydro_result.h"
#include "motion/vessel.h"

#include <Eigen/Core>

namespace davit {

/// 12x12 coupling (modes ship 1-6, boat 7-12, about their reference points, study axes) of the
/// alongside matrix `k` of the boat (about its reference point, boat body axes) for reference
/// points o_s, o_b (study frame) and the boat's placement yaw (rad).
Eigen::MatrixXd alongsideCoupling(const Matrix6d& k, const Eigen::Vector3d& shipReference,
                                  const Eigen::Vector3d& boatReference, double boatYaw);

/// The two single-body databases a (body 0) and b (body 1) as one two-body database WITHOUT
/// hydrodynamic interaction: A, B (and their ω -> 0, ∞ limits when both have them) block
/// diagonal, excitation stacked; field points, diffracted and radiated elevation are a's (the
/// columns of b's modes are zero: the elevation of the "alone" configuration is the ship's);
/// the scattering sets keep the waves both hold (potentials stacked, a's field potentials).
/// Requires the same headings and the same frequencies (1e-9 rad/s); a frequency failed in
/// either is failed in the result. Throws InputError otherwise.
HydroDatabase combineWithoutInteraction(const HydroDatabase& a, const HydroDatabase& b);

} // namespace davit
