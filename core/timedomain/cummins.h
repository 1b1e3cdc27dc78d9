#pragma once
// Cummins' equation for N bodies x 6 modes (one vessel: 6, the pair: 12 with the cross terms),
// modes and axes as the database (conventions.md: body b's modes 6b..6b+5 about its reference
// point, study axes; SI):
//
//   (M + A∞) ẍ + μ(t) + B_lin ẋ + C x + f_roll(x, ẋ) = F(t, x, ẋ),
//   μ_i(t) = Σ_j ∫₀^t K_ij(t − τ) ẋ_j(τ) dτ   (state-space form of state_space.h),
//
// M the rigid-body mass matrix, B_lin every linear damping not in K (external, coupling lines,
// linear viscous roll), C the total linear restoring (hydrostatic + gravity + external +
// coupling stiffness), F the excitation (and any other force, a callback). For each listed
// roll mode r (6b + 3) the nonlinear roll terms are
//   f_roll,r = B_q φ̇|φ̇| + B_c φ̇³ + Δg [GZ(φ) − GZ'(0) φ]   (the last term only with a GZ
//   curve, mesh/stability.h; Δg = ρ g ∇ in N, GZ in m): the nonlinear part of the hull's
//   righting moment. C_rr keeps the linear restoring, which for a hull in equilibrium is
//   ρg∇ GM_T = Δg GZ'(0) (the same hull's hydrostatics), so the roll restoring becomes
//   Δg GZ(φ) plus whatever external or coupling roll stiffness C_rr also holds.
// The roll moment about the study x axis is the body's roll moment only for placement yaw 0
// (or π with a symmetric hull): the caller says which modes carry a GZ curve.
//
// Integration: classical fourth-order Runge–Kutta with a fixed step Δt on the state (x, ẋ, z),
// z the complex memory states; F is evaluated at t, t + Δt/2 and t + Δt of every step. The
// step must keep every memory pole and every undamped natural frequency ω of (M + A∞, C) inside
// the RK4 stability region: |p| Δt <= 2.5 and ω Δt <= 2.5, else InputError names the largest
// allowed step (accuracy wants ω Δt <~ 0.3: a 1 % period error of RK4 needs ~ 20 steps per
// period). Diverging states (NaN/Inf) throw NumericalError naming the time. Progress per
// percent of the steps; cancellation (CancelledError) checked every 256 steps.

#include "base/feedback.h"
#include "mesh/stability.h"
#include "timedomain/state_space.h"

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <vector>

namespace davit {

struct RollNonlinearity {
    int mode = 3;                      ///< index of the roll mode among the 6N (6b + 3)
    double quadraticDamping = 0;       ///< B_q, N m s²/rad²
    double cubicDamping = 0;           ///< B_c, N m s³/rad³
    std::shared_ptr<const GzCurve> gz; ///< null: linear restoring C_rr φ is kept
    double weight = 0;                 ///< Δg, N (required with a GZ curve)
};

struct CumminsModel {
    Eigen::MatrixXd mass;          ///< M, 6N x 6N
    RadiationStateSpace radiation; ///< A∞ and the memory
    Eigen::MatrixXd damping;       ///< B_lin, 6N x 6N
    Eigen::MatrixXd stiffness;     ///< C, 6N x 6N
    std::vector<RollNonlinearity> roll;

    int nModes() const { return static_cast<int>(mass.rows()); }
    /// Throws InputError when sizes, values or the roll modes are inconsistent.
    void validate() const;
    /// Largest undamped natural frequency of (M + A∞, C) (rad/s; 0 when C has none).
    double highestNaturalFrequency() const;
};

/// F(t, x, ẋ) (6N, N and N m) written into `force` (already sized 6N, zeroed).
using ForceFunction = std::function<void(double t, const Eigen::VectorXd& x,
                                         const Eigen::VectorXd& v, Eigen::VectorXd& force)>;

struct CumminsOptions {
    double timeStep = 0.05;   ///< s
    double duration = 100.0;  ///< s
    Eigen::VectorXd position; ///< x(0), empty = 0
    Eigen::VectorXd velocity; ///< ẋ(0), empty = 0
    int outputEvery = 1;      ///< keep every n-th step
};

struct CumminsResult {
    std::vector<double> time;     ///< s
    Eigen::MatrixXd position;     ///< nOut x 6N (m, rad)
    Eigen::MatrixXd velocity;     ///< nOut x 6N
    Eigen::MatrixXd acceleration; ///< nOut x 6N
    int nSteps = 0;
};

/// Integrates from t = 0 to `duration`. `force` may be empty (free motion).
CumminsResult integrateCummins(const CumminsModel& model, const ForceFunction& force,
                               const CumminsOptions& options, Feedback& feedback);

/// Direct convolution Σ_j ∫₀^t K_ij(t − τ) ẋ_j(τ) dτ at every sample of a velocity history
/// sampled at step Δt (nT x 6N), by the trapezoid rule with K from `kernel(t)` (6N x 6N):
/// the reference the state-space memory is tested against. O(nT² 36N²): short records only.
Eigen::MatrixXd directConvolution(const std::function<Eigen::MatrixXd(double)>& kernel,
                                  const Eigen::MatrixXd& velocity, double timeStep);

/// The state-space memory force for the same history (the integrator's memory, driven by the
/// given velocity, linear in it between samples: exact exponential integration).
Eigen::MatrixXd stateSpaceConvolution(const RadiationStateSpace& ss,
                                      const Eigen::MatrixXd& velocity, double timeStep);

} // namespace davit
