#pragma once
// Static (divergence) stability of the linear equations of motion, one check for the frequency
// domain (its ω_e -> 0 limit) and the time domain (issue 16).
//
// A linear system M ẍ + ... + C x = F with M symmetric positive definite diverges
// exponentially, without oscillating, when (M)⁻¹ C has a real negative eigenvalue λ: the mode
// e^{√(−λ) t} grows from any disturbance. At forward speed the radiation's speed terms add the
// real stiffness Re Z(U, 0) = −U² Pᵀ A(0) P (forward_speed.h: the Munk moment −U² A22(0) in
// yaw, −U² A33(0) in pitch), and the appendages' lift U² C_lift (roll_damping.h); when these
// outweigh the restoring (hydrostatics, the autopilot's or helm's external_stiffness, the
// boat's lines), the vessel is directionally unstable at that speed: the frequency domain
// still returns a bounded response (it is the steady state of a system that cannot reach it)
// and the time domain refuses the cell.
//
// Only real eigenvalues count (a complex pair of a non-symmetric C is a flutter-type
// oscillation, not a static divergence); "negative" means below −1e-9 of the largest |λ|.
// Units: SI, λ in 1/s² (stiffness per unit mass or inertia).

#include "motion/motion_system.h"

#include <Eigen/Core>

namespace davit {

struct StaticDivergence {
    bool stable = true;
    double eigenvalue = 0.0; ///< the most negative real λ of M⁻¹C (1/s²); 0 when stable
    int body = -1;           ///< body holding most of that mode's kinetic energy (-1: stable)
    int mode = -1;           ///< its mode 0..5 (surge .. yaw) of largest kinetic energy
};

/// Stability of mass `mass` (n x n, positive definite) and stiffness `stiffness` (n x n, n a
/// multiple of 6). Throws InputError when the sizes do not match.
StaticDivergence staticDivergence(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& stiffness);

/// The frequency domain's static limit of `system` at speed U (m/s): mass M + A(0), stiffness
/// C + C_ext + U² C_lift + coupling + Re Z(U, 0) (the same terms assembleMotions puts into the
/// dynamic matrix at ω_e -> 0; A(0) from the database's ω -> 0 limit, coefficients.h).
struct StaticMatrices {
    Eigen::MatrixXd mass, stiffness; ///< 6N x 6N, kg (kg m², ...) and N/m (N m/rad, ...)
};
StaticMatrices staticMatrices(const MotionSystem& system, double speed);

/// staticDivergence(staticMatrices(system, speed)).
StaticDivergence staticDivergence(const MotionSystem& system, double speed);

} // namespace davit
