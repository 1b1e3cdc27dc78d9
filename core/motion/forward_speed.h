#pragma once
// Quasi-static forward speed for a zero-speed panel method (issue 16: the reference design's
// encounter-frequency database).
//
// What is modelled. The ship (and the boat beside it) advance at speed U along the study +x
// axis; the study frame moves with them. Linear potential flow about the uniform stream −U x̂:
// the steady wave field, sinkage and trim are ignored (quasi-static: the body sees the
// uniform stream only through the m-terms of its boundary condition and through the pressure
// operator; the free-surface condition is the zero-speed one at the encounter frequency ω_e,
// −ω_e² φ + g ∂φ/∂z = 0, so the zero-speed Green function at K = ω_e²/g is used throughout).
// Time factor e^{iω_e t} in the moving frame; an incident wave of frequency ω₀, wave number
// k₀ = ω₀²/g and direction μ is met at ω_e = ω₀ − k₀ U cos μ (conventions.md).
//
// Pressure p = −ρ (iω_e − U ∂/∂x) φ; forces on the mean wetted surface by Tuck's theorem with
// the m-terms of a uniform stream (m₅ = U n₃, m₆ = −U n₂ per body, about its reference point),
// the line (end, transom) integrals neglected as in Salvesen, Tuck & Faltinsen (1970) "Ship
// motions and sea loads", Trans. SNAME 78 (STF):
//   ∫ n_j (−U ∂φ/∂x) dS = −∫ m_j φ dS  ->  F_j = iω_e ρ ∫ φ n_j dS − ρ U ∫ φ m̂_j dS,
// m̂ = m/U. The SAME operator is applied to the radiation and the diffraction potentials, so
// that in long waves (the hull follows the wave and the relative normal velocity vanishes, the
// radiation and scattering potentials cancel) the hydrodynamic forces cancel at every speed
// and heave -> wave amplitude, pitch -> wave slope hold (docs/validation.md, "Forward speed").
//
// Radiation (Timman–Newman consistent). Body condition of mode j per unit motion amplitude
// ∂φ_j/∂n = iω_e n_j + U m̂_j, so φ = iω_e (ψ + c P ψ) with the zero-speed unit-velocity
// potentials ψ at ω_e and c = U/(iω_e); with
// the radiation impedance Z = −ω_e² A + iω_e B (force F = −Z ξ) and the per-body mode-mixing
// matrix P (P₃₅ = 1, P₂₆ = −1: pitch sees the heave potential, yaw minus the sway potential),
//     Z(U) = (I − c Pᵀ) Z⁰(ω_e) (I + c P)
//          = Z⁰ + U (B + iω_e A) P − U Pᵀ (B + iω_e A) − U² Pᵀ (A − i B/ω_e) P,
// the second form finite as ω_e -> 0 (B/ω_e -> 0 in 3D deep water; coefficients.h makes the
// interpolated B vanish like ω_e² below the first computed frequency). Written out for a ship
// this is STF's table without transom terms: A35 = A35⁰ − U/ω_e² B33⁰, B35 = B35⁰ + U A33⁰,
// A53 = A53⁰ + U/ω_e² B33⁰, B53 = B53⁰ − U A33⁰, A55 = A55⁰ + U²/ω_e² A33⁰, ... and
// Z(−U) = Z(U)ᵀ whenever Z⁰ is symmetric (A_jk(U) = A_kj(−U), B_jk(U) = B_kj(−U)).
//
// Diffraction (the reference design's RadDifPair). The scattering potential φ_D of the wave
// (μ, ω₀) is solved with the Green function of ω_e (K = ω_e²/g) and the body condition of the
// TRUE incident wave, ∂φ_D/∂n = −∂φ_I/∂n with φ_I at its own k₀ (core/hydro ScatteringSet,
// solved by the panel method for every (μ, ω₀) a study needs at each ω_e of its grid, and at
// ω_e = 0 with the rigid free surface K = 0). The scattered waves (the ship's reflected and
// trapped waves, the water in the gap) therefore live at ω_e, as the radiated ones do. With
// P_j = ∫ φ_D n_j dS,
//     F_j^D = iω_e ρ P_j − ρ U P̂_j,   P̂₅ = P₃, P̂₆ = −P₂ per body,
// finite at ω_e = 0 (U = 0, ω_e = ω₀: the zero-speed diffraction force iω₀ρP). Following seas
// with ω_e < 0 are solved at |ω_e| for the conjugate problem: the conjugate of the incident
// wave (μ, ω₀) is minus the wave travelling the opposite way, (μ + π, ω₀), so
// φ_D(ω_e, μ) = −conj(φ_D(|ω_e|, μ + π)) (scatteringAt() does this).
// Froude–Krylov is unchanged by speed: (iω_e − U∂/∂x)φ_I = iω₀ φ_I.
//
// Validity: slender hulls at moderate speed; above Froude number 0.4 (planing, spray, dynamic
// trim) the method is outside its range: speedWarnings() says so.
//
// Units: SI (rad/s, m/s, kg/m³); U > 0 ahead. Several bodies share U; P is block diagonal,
// each body's pitch and yaw about its own reference point.

#include "hydro/bem/solver.h"
#include "hydro/hydro_result.h"

#include <Eigen/Core>

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace davit {

/// ω_e = ω − k U cos μ (conventions.md), rad/s. May be negative in following seas.
double encounterFrequency(double omega, double k, double speed, double heading);

/// Fn = U / sqrt(g L).
double froudeNumber(double speed, double length, double g);

/// Froude number above which the quasi-static correction is not valid.
inline constexpr double kMaxValidFroudeNumber = 0.4;

/// μ + π reduced to [0, 2π): the direction of the wave whose conjugate scattering serves
/// ω_e < 0 (the same double on the requesting and the consuming side).
double oppositeDirection(double direction);

/// The radiation impedance Z(U) (6N x 6N, F = −Z ξ) of the header from A, B at |ω_e| >= 0
/// (rad/s; at ω_e = 0 the limit −U² Pᵀ A P).
Eigen::MatrixXcd radiationImpedance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                    double omegaE, double speed);

/// The diffraction force at speed from the scattering potential integrals P (6N, at the signed
/// ω_e; header): iω_e ρ P − ρ U P̂.
Eigen::VectorXcd scatteringForce(const Eigen::VectorXcd& potential, double omegaE, double speed,
                                 double rho);

/// Which incident waves each panel-method frequency must scatter so that every cell with a
/// speed in [0, maxSpeed], a heading of `headings` and a wave frequency of `waveOmegas` finds
/// its encounter frequency bracketed by two rows that hold its wave (the K = 0 row at ω_e = 0
/// included; |ω_e| above the grid's top uses the top row). ω_e < 0 asks for the opposite
/// direction (oppositeDirection). `coverage` (rad/s) widens every wave's range by that much
/// on both sides, so that a study whose grid is a coarser subset of `grid` (steps up to
/// `coverage`) finds its bracketing rows too (the database build). The wave number of each
/// wave frequency is that of water depth `depth` (m; +∞ deep water, k = ω²/g; finite: the root
/// of k tanh kh = ω²/g, waveNumber of coefficients.h).
struct ScatteringPlan {
    std::vector<double> grid;                     ///< frequencies (rad/s, > 0), ascending
    std::vector<std::vector<IncidentWave>> waves; ///< per grid frequency
    std::vector<IncidentWave> zero;               ///< at ω_e = 0
    /// The waves of the grid frequency within 1e-9 rad/s of `omega` (empty when none).
    std::vector<IncidentWave> at(double omega) const;
    std::size_t nWaves() const; ///< right-hand sides over the grid and the K = 0 row
};
ScatteringPlan planScattering(const std::vector<double>& grid, const std::vector<double>& headings,
                              const std::vector<double>& waveOmegas, double maxSpeed, double g,
                              double coverage = 0.0,
                              double depth = std::numeric_limits<double>::infinity());

/// Makes `options` solve the plan's scattering (HydroOptions::scatteringWaves, ...Zero); the
/// options keep the plan alive.
void useScatteringPlan(HydroOptions& options, std::shared_ptr<const ScatteringPlan> plan);

/// Speed-corrected A and B (6N x 6N) from zero-speed A⁰, B⁰ at ω_e > 0 (rad/s), speed U (m/s).
void speedCorrectRadiation(const Eigen::MatrixXd& a0, const Eigen::MatrixXd& b0, double omegaE,
                           double speed, Eigen::MatrixXd& a, Eigen::MatrixXd& b);

/// Speed-corrected diffraction force (6N) from a zero-speed one taken at the WAVE frequency ω₀
/// (databases without scattering sets, e.g. imported ones): the same pressure operator on the
/// zero-speed potential, F = (ω_e/ω₀) F⁰ − ρU P̂ with P = F⁰/(iω₀ρ). Long-wave consistent, but
/// the scattered waves keep the wave frequency (wrong for a gap resonance at speed).
Eigen::VectorXcd waveFrequencyDiffraction(const Eigen::VectorXcd& diffraction0, double omega,
                                          double omegaE, double speed, double rho);

/// STF's own diffraction speed term on a zero-speed force, ω_e ≠ 0 (signed): F₅ − c F₃,
/// F₆ + c F₂ (kept for the tests of the STF table).
Eigen::VectorXcd speedCorrectDiffraction(const Eigen::VectorXcd& diffraction0, double omegaE,
                                         double speed);

/// Warning texts for bodies whose Froude number exceeds 0.4 (empty when none).
std::vector<std::string> speedWarnings(const std::vector<std::string>& names,
                                       const std::vector<double>& lengths, double speed, double g);

} // namespace davit
