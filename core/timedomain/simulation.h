#pragma once
// A time-domain simulation of one vessel (6 modes) or the pair (12 modes) in an irregular sea:
// the retardation functions and their state-space memory from a radiation table
// (retardation.h, state_space.h), the sea and its excitation (irregular_sea.h), Cummins'
// equation with nonlinear roll (cummins.h), the time series and their statistics.
//
// The input is plain data, so the caller builds it from whatever model it has:
//   - zero speed (phase 1): radiation = radiationTable(db), excitation = the database's
//     Froude-Krylov + diffraction at (ω, μ);
//   - at speed (the forward-speed model): radiation = A(U, ω_e), B(U, ω_e) on the
//     encounter-frequency grid, excitation = the force RAO F(U, ω, μ).
// Bodies: mass and restoring about each reference point, study axes (motion/vessel_model.h
// vesselMassMatrix, vesselRestoring, which include the external stiffness); viscous roll
// damping as B_1 φ̇ + B_q φ̇|φ̇| + B_c φ̇³ (N m s/rad, N m s²/rad², N m s³/rad³) in place of the
// statistically linearised Ikeda damping of the frequency domain; optional GZ curve replacing
// the linear roll restoring (mesh/stability.h).
//
// The excitation is ramped in by ½(1 − cos(π t / T_ramp)) and the statistics use t >=
// `transientDuration` (default: T_ramp + 3 × the longest undamped natural period of
// (M + A∞, C), at most half the duration). Statistics of a zero-mean record x_k
// (sampled at Δt): RMS = sqrt(mean x²) (about zero: the linear response has zero mean),
// significant = 2 RMS (conventions.md), max |x|, and the number of up-crossings of |x| through
// the limit (exceedances), the zero up-crossing period T_z = duration / up-crossings of 0.
// Errors: InputError for inconsistent input (sizes, no spectrum with a force, duration), and
// whatever the parts throw; progress over the parts; cancellation (CancelledError).

#include "base/feedback.h"
#include "mesh/stability.h"
#include "timedomain/cummins.h"
#include "timedomain/irregular_sea.h"
#include "timedomain/retardation.h"
#include "timedomain/state_space.h"

#include <Eigen/Core>

#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace davit {

struct TimeDomainBody {
    std::string name;
    Eigen::Matrix<double, 6, 6> mass = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 6> stiffness = Eigen::Matrix<double, 6, 6>::Zero(); ///< incl. ext.
    Eigen::Matrix<double, 6, 6> externalDamping = Eigen::Matrix<double, 6, 6>::Zero();
    double linearRollDamping = 0.0;    ///< B_1 beyond potential damping, N m s/rad
    double quadraticRollDamping = 0.0; ///< B_q, N m s²/rad²
    double cubicRollDamping = 0.0;     ///< B_c, N m s³/rad³
    std::shared_ptr<const GzCurve> gz; ///< null: linear restoring
    double displacement = 0.0;         ///< kg (Δ of Δg GZ), required with gz
};

struct TimeDomainInput {
    std::vector<TimeDomainBody> bodies;
    Eigen::MatrixXd couplingStiffness; ///< 6N x 6N, empty = none (motion/alongside.h)
    Eigen::MatrixXd couplingDamping;   ///< 6N x 6N, empty = none
    RadiationTable radiation;
    RetardationOptions retardation;
    StateSpaceOptions stateSpace;
    std::optional<WaveSpectrum> spectrum; ///< empty = calm water
    IrregularSeaOptions sea;
    ForceRao excitation; ///< required with a spectrum
    std::vector<Eigen::Vector2d> elevationPoints{Eigen::Vector2d::Zero()}; ///< ship frame, m
    double duration = 1800.0;                                              ///< s
    double timeStep = 0.05;                                                ///< s
    double rampDuration = 30.0;                                            ///< s (0 = no ramp)
    double transientDuration = -1.0; ///< s; < 0 = automatic (see above)
    Eigen::VectorXd initialPosition; ///< 6N, empty = 0 (free decay: e.g. a roll angle)
    Eigen::VectorXd initialVelocity;
    double g = 9.80665;
    /// Limits per mode for the exceedance counts (6N, same units; +∞ = none), empty = none.
    Eigen::VectorXd limits;

    int nModes() const { return 6 * static_cast<int>(bodies.size()); }
};

struct SeriesStatistics {
    double rms = 0.0;
    double significant = 0.0;
    double maxAbs = 0.0;
    double limit = std::numeric_limits<double>::infinity();
    int exceedances = 0;
    double zeroUpcrossingPeriod = std::numeric_limits<double>::infinity();
};

/// Statistics of samples x[0..n) at step dt against `limit` (see the header comment).
SeriesStatistics seriesStatistics(const double* x, int n, double dt,
                                  double limit = std::numeric_limits<double>::infinity());

/// Wall-clock seconds of the parts of simulate().
struct TimeDomainTimings {
    double memory = 0.0;      ///< retardation functions and state-space fit
    double excitation = 0.0;  ///< wave components and the sampled excitation
    double integration = 0.0; ///< Runge-Kutta
    double total = 0.0;
};

struct TimeDomainResult {
    std::vector<double> time;                     ///< s
    Eigen::MatrixXd position;                     ///< nT x 6N
    Eigen::MatrixXd velocity;                     ///< nT x 6N
    Eigen::MatrixXd acceleration;                 ///< nT x 6N
    Eigen::MatrixXd elevation;                    ///< nT x nPoints (incident wave), m
    double statisticsStart = 0.0;                 ///< s
    std::vector<SeriesStatistics> modeStatistics; ///< of position, per mode
    RetardationFunctions retardation;
    RadiationStateSpace memory;
    double repeatPeriod = std::numeric_limits<double>::infinity();
    std::vector<std::string> warnings;
    TimeDomainTimings timings;
};

TimeDomainResult simulate(const TimeDomainInput& input, Feedback& feedback);

/// Writes time, every mode's position (m or rad), the elevation columns and extra columns to a
/// CSV with a header line of names and units; atomic (temp file + rename). Throws FileError.
void writeTimeSeriesCsv(const std::filesystem::path& path, const TimeDomainResult& result,
                        const std::vector<std::string>& modeNames);

} // namespace davit
