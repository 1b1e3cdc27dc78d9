#pragma once
// Equations of motion in the frequency domain for N >= 1 bodies of one HydroDatabase, and the
// transfer functions derived from them (conventions.md; e^{iω_e t}; phases relative to the
// incident wave crest at the study origin; per unit wave amplitude):
//
//   [ −ω_e² M + Z(U, ω_e) + iω_e (B_visc(U, |ω_e|) + B_ext) + C + C_ext ] ξ = F(U, ω, μ)
//
// M, C, B_visc, B_ext, C_ext per body (block diagonal) plus optional 6N x 6N coupling matrices
// between bodies (lines, fenders); Z the radiation impedance at speed and F = F_FK(ω) + F_D,
// both of forward_speed.h: A, B at ω_e, Froude–Krylov at the wave frequency ω, diffraction from
// the encounter-frequency scattering of the true incident wave when the database holds it
// (ScatteringSet; a wave outside the database's scattering plan is an error unless
// MotionSystem::allowWaveFrequencyDiffraction; a database without scattering sets takes the
// zero-speed diffraction at ω under the same pressure operator, flagged by
// encounterScattering = false). coefficients.h documents the interpolation.
// N = 1 is a vessel alone, N = 2 the coupled 12-DOF pair.
// Following seas with ω_e < 0: the motion Re{ξ e^{iω_e t}} = Re{ξ̄ e^{i|ω_e| t}}, so the
// system is solved at |ω_e| for F̄ and ξ = conj(ξ'); velocities are iω_e ξ with the signed ω_e.
// Between ω_e = 0 and the lowest computed frequency ω₁ the coefficients are interpolated from
// the ω -> 0 limits (A(0), B = 0, the K = 0 scattering) — `belowGrid`, not extrapolated when
// the database has those limits; above the highest frequency they are held and the result is
// flagged `extrapolated`.
// Modes without hydrostatic restoring (surge, sway, yaw) are held near ω_e = 0 only by the
// restraints of the model: external stiffness/damping of each vessel (autopilot, helm) and the
// coupling (the boat's alongside lines, motion/alongside.h). A solution where a body's own
// external stiffness in sway or yaw outweighs its inertia ω_e² (M + A) there is flagged in
// `restraintGoverned` (bit b for body b): the result follows springs that stand for control.
// The coupling does not count: the lines are the modelled physics of lying alongside.

#include "base/feedback.h"
#include "hydro/hydro_result.h"
#include "motion/vessel.h"

#include <Eigen/Core>

#include <complex>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace davit {

/// One body's structural and external properties, about its reference point, study axes.
struct MotionBody {
    std::string name;
    Matrix6d mass = Matrix6d::Zero();      ///< rigid-body mass matrix
    Matrix6d stiffness = Matrix6d::Zero(); ///< hydrostatic + gravity restoring
    Matrix6d externalStiffness = Matrix6d::Zero();
    Matrix6d externalDamping = Matrix6d::Zero();
    /// Appendage lift stiffness per U² (roll_damping.h appendageLiftStiffness, study axes):
    /// U² liftStiffness joins the stiffness at speed U. Not symmetric; zero at U = 0.
    Matrix6d liftStiffness = Matrix6d::Zero();
    double length = 0.0; ///< m, for the Froude number check (0: no check)
    /// Roll velocity amplitude (rad/s) at which amplitude-dependent damping is linearised:
    /// ω_φ φa for regular waves; sqrt(9π/8) σ_φ̇ after statistical linearisation.
    double rollVelocityAmplitude = 0.0;
    /// Natural roll frequency ω_φ (rad/s; 0 = unknown): the frequency at which
    /// linearizeRollDamping reports the equivalent roll damping.
    double rollFrequency = 0.0;
    /// Additional (viscous, appendage) damping matrix at speed U (m/s), encounter frequency
    /// |ω_e| (rad/s, >= 0: the function must accept 0) and roll velocity amplitude (rad/s),
    /// N s/m ... about the reference point, study axes; evaluated at every frequency of the
    /// equations of motion. May be empty.
    std::function<Matrix6d(double speed, double omegaE, double rollVelocityAmplitude)>
        viscousDamping;
};

/// The coupled problem. `hydro` is not owned and must outlive the system.
struct MotionSystem {
    const HydroDatabase* hydro = nullptr;
    std::vector<MotionBody> bodies;    ///< one per database body, same order
    Eigen::MatrixXd couplingStiffness; ///< 6N x 6N, empty = none
    Eigen::MatrixXd couplingDamping;   ///< 6N x 6N, empty = none
    bool speedCorrections = true;      ///< STF terms (false: only ω -> ω_e)
    /// At speed, a wave whose encounter-frequency scattering is missing from a database that
    /// holds scattering sets (the wave lies outside the database's scattering plan: another
    /// wave frequency, heading or a higher speed than it was built for) makes assembleMotions
    /// throw InputError naming the wave and what the database holds. true: fall back to the
    /// zero-speed diffraction at ω under the same operator instead, flagged by
    /// encounterScattering = false (the tail probes of the truncation estimate, which lie above
    /// every study's plan). A database without any scattering set (imported, zero-speed only)
    /// always falls back, flagged the same way.
    bool allowWaveFrequencyDiffraction = false;

    int nModes() const { return 6 * static_cast<int>(bodies.size()); }
    /// Throws InputError when bodies and database do not match or matrices have wrong sizes.
    void validate() const;
};

struct MotionSolution {
    double speed = 0.0, heading = 0.0, omega = 0.0, omegaE = 0.0;
    Eigen::VectorXcd xi;              ///< 6N motion transfer functions (m/m, rad/m)
    bool extrapolated = false;        ///< ω or ω_e outside the computed range
    bool belowGrid = false;           ///< |ω_e| between 0 and the lowest computed frequency
    bool encounterScattering = false; ///< diffraction from the ω_e scattering (header)
    /// Bit b (b < 32): body b's sway or yaw held by its external_stiffness more than by its
    /// inertia ω_e² (M_jj + A_jj), A the effective speed-corrected added mass at |ω_e|.
    std::uint32_t restraintGoverned = 0;
};

/// Solves the equations of motion at speed U (m/s), heading index (database), wave frequency
/// ω (rad/s). Throws NumericalError when the system is singular.
MotionSolution solveMotions(const MotionSystem& system, double speed, int heading, double omega);

/// The dynamic matrix and right-hand side actually solved (for inspection and tests); for
/// ω_e < 0 see the header comment (`dynamic` is at |ω_e|, `force` at the signed ω_e).
struct MotionEquations {
    Eigen::MatrixXd mass, stiffness; ///< totals, 6N x 6N
    /// For ω_e ≠ 0 the effective speed-corrected A = −Re Z/ω_e² and B = Im Z/ω_e + damping of
    /// the model; at ω_e = 0 the zero-speed A(0) and the model's damping.
    Eigen::MatrixXd addedMass, damping;
    Eigen::MatrixXcd radiationImpedance; ///< Z(U, |ω_e|), forward_speed.h
    Eigen::MatrixXcd dynamic;            ///< −ω_e² M + Z + iω_e B_model + C at |ω_e|
    Eigen::VectorXcd force;
    double omegaE = 0.0;
    bool extrapolated = false;
    bool belowGrid = false;
    bool encounterScattering = false;
};
/// Throws InputError at speed for a wave outside the database's scattering plan (see
/// MotionSystem::allowWaveFrequencyDiffraction).
MotionEquations assembleMotions(const MotionSystem& system, double speed, int heading,
                                double omega);

/// RAOs for every speed x heading x frequency.
struct RaoTable {
    std::vector<double> speeds;            ///< m/s
    std::vector<double> headings;          ///< rad (database values)
    std::vector<double> omegas;            ///< wave frequencies, rad/s
    std::vector<MotionSolution> solutions; ///< index (is * nh + ih) * nw + iw
    std::vector<std::string> warnings;
    int nExtrapolated = 0;

    const MotionSolution& at(std::size_t is, std::size_t ih, std::size_t iw) const
    {
        return solutions[(is * headings.size() + ih) * omegas.size() + iw];
    }
};

/// Headings must be database headings (findHeading). Reports progress per speed and heading
/// and honours cancellation.
RaoTable computeRaos(const MotionSystem& system, const std::vector<double>& speeds,
                     const std::vector<double>& headings, const std::vector<double>& omegas,
                     Feedback& feedback);

/// Displacement transfer function of point p (study frame) on body `body` whose reference point
/// is o (study frame): s = ξ_t + ξ_r × (p − o). Velocity = iω_e s, acceleration = −ω_e² s.
Eigen::Vector3cd pointDisplacement(const Eigen::VectorXcd& xi, int body,
                                   const Eigen::Vector3d& point, const Eigen::Vector3d& origin);
inline Eigen::Vector3cd pointVelocity(const Eigen::Vector3cd& s, double omegaE)
{
    return std::complex<double>(0.0, omegaE) * s;
}
inline Eigen::Vector3cd pointAcceleration(const Eigen::Vector3cd& s, double omegaE)
{
    return -omegaE * omegaE * s;
}

/// Free-surface elevation at field point `fieldPoint` of the database (per unit wave amplitude),
/// in the moving frame: incident e^{−ik₀(x cos μ + y sin μ)} + scattered (−(iω_e/g) φ_D of the
/// encounter-frequency scattering; the zero-speed diffracted elevation at ω when the database
/// has no scattering set) + radiated at |ω_e| by ξ with the m-term potentials of
/// forward_speed.h. The convective part U ∂φ/∂x of the elevation is neglected, consistently with
/// the zero-speed free-surface condition at ω_e.
struct ElevationParts {
    std::complex<double> incident, diffracted, radiated;
    std::complex<double> total() const { return incident + diffracted + radiated; }
};
ElevationParts freeSurfaceElevation(const MotionSystem& system, const MotionSolution& solution,
                                    int fieldPoint);

/// Statistical linearisation of amplitude-dependent roll damping of body `body` in a
/// long-crested sea S(ω) (m² s/rad, over the wave frequency ω) from heading index `heading`
/// at speed U: iterates σ_φ̇² = ∫ |ω_e ξ₄(ω)|² S(ω) dω (trapezoid over `omegas`) and the
/// equivalent roll velocity amplitude sqrt(9π/8) σ_φ̇ (which makes a quadratic damping B_q φ̇|φ̇|
/// linearise to sqrt(8/π) B_q σ_φ̇, Roberts & Spanos 1990) until σ changes by less than
/// `tolerance` (relative). Leaves the converged amplitude in system.bodies[body]. The viscous
/// damping is evaluated at each |ω_e| inside every iteration (MotionBody::viscousDamping);
/// equivalentRollDamping is its (4,4) at the natural roll frequency (MotionBody::rollFrequency,
/// or the highest-roll-response frequency of the last sweep when that is 0).
struct RollLinearisation {
    double rollVelocityRms = 0.0;       ///< σ_φ̇, rad/s
    double rollRms = 0.0;               ///< σ_φ, rad
    double rollVelocityAmplitude = 0.0; ///< sqrt(9π/8) σ_φ̇
    double equivalentRollDamping = 0.0; ///< (4,4) of the viscous damping at convergence, at ω_φ
    int iterations = 0;
    bool converged = false;
};
RollLinearisation linearizeRollDamping(MotionSystem& system, int body, double speed, int heading,
                                       const std::vector<double>& omegas,
                                       const std::function<double(double)>& spectrum,
                                       double tolerance = 1e-4, int maxIterations = 100);

} // namespace davit
