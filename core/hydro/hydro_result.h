#pragma once
// Results of the linear radiation/diffraction problem for N bodies (N >= 1), the contract
// between core/hydro (producer), core/motion, core/store and the exporters (consumers).
//
// Conventions (../shared/conventions.md): time factor e^{iωt}; real quantity = Re{X e^{iωt}}.
// Modes: 6 per body, body b's modes are 6b+0..6b+5 = surge, sway, heave, roll, pitch, yaw about
// body b's reference point, along the study axes. Forces on body b are about b's point.
// Added mass A and damping B (SI: kg, kg·m, kg·m²; N·s/m, ...) are defined by the radiation
// force  F_i = -(-ω² A_ij + iω B_ij) ξ_j  for motion ξ_j e^{iωt}.
// Excitation per unit wave amplitude (N/m, N·m/m), phase relative to the incident wave crest at
// the study origin; incident wave η = Re{A e^{i(ωt - k(x cos μ + y sin μ))}}, μ = heading
// (direction the waves travel, from +x counter-clockwise). Froude-Krylov and diffraction are
// stored separately; total = froudeKrylov + diffraction.

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace davit {

struct HydroBodyInfo {
    std::string name;
    Eigen::Vector3d referencePoint = Eigen::Vector3d::Zero(); ///< in the study frame, m
    double yaw = 0.0;                                         ///< placement yaw, rad
    int nWetPanels = 0;
    int nLidPanels = 0;
};

/// An incident regular wave of the encounter-frequency scattering problem (forward speed,
/// core/motion/forward_speed.h): direction μ it travels (rad, conventions.md) and its own wave
/// frequency ω₀ (rad/s; wave number k₀ = ω₀²/g in deep water, k₀ tanh k₀h = ω₀²/g at depth h).
/// Unit amplitude, potential φ_I = (i g/ω₀) e^{k₀ z} e^{−i k₀ (x cos μ + y sin μ)} (study
/// frame; at depth h the factor e^{k₀ z} is cosh k₀(z + h) / cosh k₀h).
struct IncidentWave {
    double direction = 0.0; ///< μ, rad
    double omega = 0.0;     ///< ω₀, rad/s, > 0
    bool operator==(const IncidentWave&) const = default;
};

/// Scattering of incident waves of their own wave number k₀ by the bodies held fixed, solved
/// with the free-surface condition (and Green function) of ANOTHER frequency, the encounter
/// frequency ω_e of the row that holds the set (K = ω_e²/g; K = 0 for the rigid free surface of
/// HydroDatabase::scatteringZero). Body condition ∂φ_D/∂n = −∂φ_I/∂n. Stored at potential
/// level, so that a consumer forms the pressure with its own operator −ρ(iω_e − U ∂/∂x):
///   potential(j, w) = ∫_hulls φ_D n_j dS   (6N x nWaves, m⁴/s per unit wave amplitude; n_j the
///     generalised normal of mode j about its body's reference point, n out of the body);
///   fieldPotential(p, w) = φ_D at field point p (nPoints x nWaves, m²/s; z = 0).
/// With U = 0 and ω_e = ω₀ the force iω₀ρ potential is the zero-speed diffraction force.
struct ScatteringSet {
    std::vector<IncidentWave> waves;
    Eigen::MatrixXcd potential;
    Eigen::MatrixXcd fieldPotential;
    int nWaves() const { return static_cast<int>(waves.size()); }
    /// Column of `wave` (direction and frequency each within 1e-9, so that grids written as
    /// a + i·s and as rounded values match), -1 when absent.
    int find(const IncidentWave& wave) const
    {
        for (int i = 0; i < nWaves(); ++i) {
            const IncidentWave& w = waves[static_cast<std::size_t>(i)];
            if (std::abs(w.direction - wave.direction) <= 1e-9 &&
                std::abs(w.omega - wave.omega) <= 1e-9)
                return i;
        }
        return -1;
    }
};

/// Everything computed at one wave frequency.
struct HydroFrequencyResult {
    double omega = 0.0;            ///< rad/s
    Eigen::MatrixXd addedMass;     ///< 6N x 6N
    Eigen::MatrixXd damping;       ///< 6N x 6N
    Eigen::MatrixXcd froudeKrylov; ///< 6N x nHeadings
    Eigen::MatrixXcd diffraction;  ///< 6N x nHeadings
    /// Free-surface elevation at the field points (HydroDatabase::fieldPoints), m:
    /// radiated per unit motion amplitude of each mode (nPoints x 6N), and scattered
    /// (diffracted, incident NOT included) per unit incident wave amplitude (nPoints x nHeadings).
    Eigen::MatrixXcd radiatedElevation;
    Eigen::MatrixXcd diffractedElevation;
    /// Potential (m²/s) and fluid velocity ∇φ (m/s) at the velocity points
    /// (HydroDatabase::velocityPoints, anywhere in the fluid): radiated per unit motion
    /// amplitude of each mode (potential nVelPoints x 6N, velocity 3·nVelPoints x 6N with rows
    /// 3p + 0, 1, 2 = x, y, z components of point p, study axes), scattered per unit incident
    /// wave amplitude (incident NOT included; nVelPoints x nHeadings, 3·nVelPoints x
    /// nHeadings), and the incident wave itself, φ_I = (i g/ω) e^{Kz} e^{−iK(x cos μ + y sin μ)}
    /// (at depth h: k with k tanh kh = K in place of K, and cosh k(z+h)/cosh kh in place of
    /// e^{Kz}) and ∇φ_I (same shapes as scattered). Total diffraction field = incident + scattered.
    Eigen::MatrixXcd radiatedPotential;
    Eigen::MatrixXcd diffractedPotential;
    Eigen::MatrixXcd incidentPotential;
    Eigen::MatrixXcd radiatedVelocity;
    Eigen::MatrixXcd diffractedVelocity;
    Eigen::MatrixXcd incidentVelocity;
    /// Encounter-frequency scattering of the waves HydroOptions::scatteringWaves asked for at
    /// this frequency (ω is then the encounter frequency of those waves); empty when none.
    ScatteringSet scattering;
    bool ok = true;      ///< false: values are NaN and `failure` says why
    std::string failure; ///< reason when !ok
    /// Smallest reciprocal condition number (LAPACK 1-norm estimate) of the LU-factorised
    /// system(s) at this frequency; NaN when not computed.
    double reciprocalCondition = std::numeric_limits<double>::quiet_NaN();

    Eigen::MatrixXcd excitation() const { return froudeKrylov + diffraction; }
};

/// Identity checks computed with every run (relative errors).
struct HydroChecks {
    double addedMassAsymmetry = 0.0;   ///< max |A - Aᵀ| / max |A| over frequencies
    double dampingAsymmetry = 0.0;     ///< max |B - Bᵀ| / max |B|
    double dampingMinEigenRatio = 0.0; ///< min eigenvalue of B / max |eigenvalue| (>= -tol)
    double haskindMaxRelError = 0.0;   ///< max |F_haskind - F_direct| / max |F_direct|
    std::vector<std::string> warnings;
};

/// Wall-clock seconds spent per phase of solveHydro, summed over all frequencies.
struct HydroTimings {
    double rankine = 0.0;       ///< frequency-independent Rankine influence (once per run)
    double limits = 0.0;        ///< LU and solves of the ω -> 0 and ω -> ∞ problems
    double waveAssembly = 0.0;  ///< wave-term influence + system and right-hand sides
    double factorisation = 0.0; ///< LU factorisations
    double solves = 0.0;        ///< back-substitutions, forces, field points
    double total = 0.0;
    int nFrequencies = 0;
};

struct HydroDatabase {
    std::vector<HydroBodyInfo> bodies;
    std::vector<double> headings; ///< rad, relative sea direction μ
    double rho = 1025.0;
    double g = 9.80665;
    /// Water depth h of the solution (m; the sea floor at z = −h); infinity = deep water.
    double depth = std::numeric_limits<double>::infinity();
    bool lids = true;
    /// Points (study frame, z ignored: on the calm free surface) where elevation is computed.
    std::vector<Eigen::Vector3d> fieldPoints;
    /// Points (study frame, z <= 0) where potential and velocity are computed.
    std::vector<Eigen::Vector3d> velocityPoints;
    std::vector<HydroFrequencyResult> frequencies; ///< ascending omega
    /// ω -> 0 limit (6N x 6N), empty if not computed. At finite depth the regular part of the
    /// rigid-lid channel problem (hydro/bem/solver.h): the true heave, roll and pitch entries
    /// diverge like −ln ω there (A(ω) − A(0) ≈ −(ρ/2πh)[ln(k0h/2) + γ] Q Qᵀ).
    Eigen::MatrixXd addedMassZero;
    Eigen::MatrixXd addedMassInfinity; ///< ω -> ∞ limit (6N x 6N), empty if not computed
    /// Scattering at encounter frequency 0 (K = 0: rigid free surface, ∂φ/∂z = 0 on z = 0) of
    /// the waves HydroOptions::scatteringWavesZero asked for (ScatteringSet); empty when none.
    /// At finite depth the regular part, as addedMassZero.
    ScatteringSet scatteringZero;
    HydroChecks checks;
    /// Mirror planes the solver exploited: "none", "y = 0", "x = 0", "y = 0 and x = 0".
    std::string symmetry = "none";
    int nUnknowns = 0; ///< hull + lid (+ gap-lid) panels of all bodies (unreduced system size)
    /// Gap damping lid actually used: ε of ∂φ/∂z = K(1 − iε)φ on the free-surface strip
    /// between hulls (0 = none) and its number of panels (HydroOptions::gapDamping).
    double gapDamping = 0.0;
    int nGapPanels = 0;
    HydroTimings timings;

    int nBodies() const { return static_cast<int>(bodies.size()); }
    int nModes() const { return 6 * nBodies(); }
};

} // namespace davit
