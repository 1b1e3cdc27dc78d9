#pragma once
// Time-domain simulation of one cell (speed, relative sea direction) of a study (issue 21,
// phase 2: `davit-cli simulate`) in one of the three configurations of the frequency domain,
// over the same motion systems (study_motions.h makeConfigurationSystems): the pair with
// interaction, the two vessels alone (no hydrodynamic interaction, the boat held by its lines),
// or alone with the boat free-floating (no lines), in an irregular sea realised from the study's
// spectrum and spreading with a seed; the time series of every mode, of the seven
// launch-and-recovery parameters, of each vessel's roll and of the wave elevation; their statistics
// beside the frequency-domain statistics of the same cell and configuration
// (StudyResults::statistics, the existing path).
//
// Model at speed U (study frame moving with the ship, conventions.md; forward_speed.h). The
// frequency domain solves [−ω²M + Z(U, ω) + iω B_model + C(U)] ξ = F(U, ω₀, μ) at ω = ω_e. Its
// radiation impedance is written as
//     Z(U, ω) = −ω² A∞ + iω B∞(U) + C_U + iω K_U(iω),
//     B∞(U) = Im Z_{A∞}(U, 1 rad/s)  (= U (A∞P − PᵀA∞): the ω -> ∞ limit of the speed terms),
//     C_U   = Re Z(U, 0)            (= −U² Pᵀ A(0) P: the static speed term, e.g. the Munk
//                                     moment −U² A22(0) in yaw),
// so that the memory K_U(iω) = (Z − C_U)/(iω) − iω A∞ − B∞ is finite at ω -> 0 and decays like
// 1/ω: it is fitted on the database's frequencies by the state-space fit of state_space.h
// without the K(0) = 0 point (at U = 0, K_U = B + iω(A − A∞), the zero-speed memory, fitted with
// it). Cummins' equation is then
//     (M + A∞) ẍ + ∫ K_U(t − τ) ẋ dτ + (B∞ + B_model) ẋ + (C + C_U) x = F(t) + F_roll.
// B_model: external, alongside-line and viscous damping. The viscous damping (MotionBody::
// viscousDamping) is taken at the natural roll frequency ω_φ and, as in the frequency domain,
// at the roll velocity amplitude of the statistical linearisation for this cell's sea. With
// nonlinear roll (not `linear`) its roll part becomes B₁ φ̇ + B_q φ̇|φ̇|, B_q from the slope of
// the harmonic equivalent B44(v) = B₁ + (8/3π) B_q v between half and 1.5 times the linearised
// amplitude v (zero for the percent-of-critical model, which is linear), and the roll restoring
// becomes the hull's own ρg∇ GZ(φ) (mesh/stability.h: wet and dry hull, ±70° by 2°; only for
// a vessel not yawed in the study frame). Excitation: the frequency domain's force F(U, ω₀, μ)
// (assembleMotions) at the study's wave frequencies, interpolated linearly in ω₀ between them
// after removing the incident phase at each vessel's reference point: at speed the
// encounter-frequency scattering is solved only for the study's wave frequencies (the
// scattering plan), and a force at another ω₀ would fall back to the zero-speed diffraction
// model (measured: the boat's roll 40 % off at 4 kn). The sea's band is the study's wave
// frequencies. η(P), the surface below the crane tip, is the frequency domain's parameter-2
// surface: the ship-alone linear wave field below P (incident + diffracted + radiated by the
// ship's linear motions alone, the boat not in the water; study_motions.h surfaceConfiguration),
// in every configuration, interpolated the same way: exact in the linear limit, an
// approximation with nonlinear roll. (The pair's own field point is the resonant gap surface,
// not η(P).) A model with a mode without restoring (a null vector of C + C_U + couplings: a
// free-floating boat without a helm) is refused with InputError: from rest it drifts, and the
// fitted memory does not hold it (the frequency domain's steady state has no such drift).
// A statically unstable model (an eigenvalue of (M + A∞)⁻¹(C + C_U) below zero, e.g. the Munk
// moment at speed exceeding a yaw restraint) is refused with InputError before integrating.
//
// Statistics (simulation.h seriesStatistics) over t >= TimeDomainResult::statisticsStart:
// RMS about zero, significant = 2 RMS, max |x|, up-crossings of |x| through the study's limit
// (study file `limits`, converted to SI; none when the study gives none).
// Units: SI inside (roll in rad); the files use the edge units of ops/lar_parameters.h.

#include "base/feedback.h"
#include "base/units.h"
#include "ops/lar_parameters.h"
#include "study/pipeline.h"
#include "study/study.h"
#include "timedomain/simulation.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace davit {

struct SimulationRequest {
    double speed = 0.0;       ///< m/s, one of the study's speeds
    double heading = kPi;     ///< rad, μ, one of the study's headings
    double duration = 1800.0; ///< s
    std::uint64_t seed = 1;   ///< of the irregular sea
    double timeStep = 0.05;   ///< s
    Configuration configuration = Configuration::Interaction;
    bool linear = false;    ///< true: linearised roll damping and linear restoring
    int nFrequencies = 400; ///< wave components per direction
};

/// Checks the request against the study before any work: the cell must be one of the study's
/// speeds (1e-6 kn) and headings (1e-6°, modulo 360°), 0 < duration <= 1e6 s, 0 < Δt <=
/// duration / 20 and at most 2e6 steps. Throws InputError naming value, limit and fix. (The
/// Runge–Kutta stability bound on Δt is checked when the model is known: cummins.h.)
void checkSimulationRequest(const Study& study, const SimulationRequest& request);

struct StudySimulation {
    SimulationRequest request;
    int speedIndex = 0, headingIndex = 0; ///< in the study's grids
    TimeDomainResult result;              ///< 12 modes; elevation column 0: incident at origin
    std::vector<std::string> modeNames;   ///< "ship_surge_m", ..., "boat_yaw_rad"
    Eigen::MatrixXd parameters;           ///< nT x 9, SI (roll in rad), order of LarParameter
    Eigen::VectorXd surfaceBelowCraneTip; ///< η(P)(t), m
    std::array<SeriesStatistics, kLarParameterCount> timeDomain; ///< SI
    std::array<double, kLarParameterCount> frequencyDomainRms{}; ///< SI
    /// Per mode, max over the study's wave frequencies of |ξ_TD − ξ_FD| / max |ξ_FD|: ξ_TD the
    /// linear time-domain model's own transfer function (fitted memory, B∞, C_U, linearised
    /// damping) and ξ_FD the frequency domain's (solveMotions) at this cell. The identity behind
    /// the linear limit: small unless the state-space fit misses the database between its
    /// frequencies.
    std::vector<double> transferDeviation;
    std::vector<std::string> warnings;
    double seconds = 0.0; ///< model building and simulation (not the study run)
};

/// Simulates the request's cell of a run's results (runStudy: the panel solutions, motion
/// systems and frequency-domain statistics of the same study). Throws InputError (request,
/// static instability, a mode without restoring, Δt beyond the stability bound), NumericalError
/// (diverging states), CancelledError.
StudySimulation simulateStudyCell(const StudyResults& results, const SimulationRequest& request,
                                  Feedback& feedback);

/// Writes DIR/timeseries.csv and DIR/statistics.json (docs/cli.md "simulate"), each to a
/// temporary file renamed into place; when the second cannot be written the first is removed.
/// Creates DIR. Throws FileError.
void writeSimulationFiles(const StudySimulation& simulation, const Study& study,
                          const std::filesystem::path& dir);

} // namespace davit
