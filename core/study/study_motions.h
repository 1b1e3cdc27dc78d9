#pragma once
// The motions stage of the study pipeline (study/pipeline.h): the motion systems of the three
// configurations (ops/lar_parameters.h) and their solution at every speed x heading x wave
// frequency, with the doubts of each solution (ops/cell_flags.h MotionFlag).
//
// Configurations, each a two-body MotionSystem (ship = body 0, boat = body 1, study axes):
//   pair           the coupled panel solution; the boat's alongside lines (motion/alongside.h)
//                  couple ship and boat;
//   alone          the two single-body solutions without hydrodynamic interaction
//                  (combineWithoutInteraction), the lines kept on the boat only (rows 1-6 of
//                  the coupling zero: the ship moves exactly as it does alone, the 7 t boat's
//                  reaction on a 3700 t ship left out) — "no interaction (boat held by its lines)";
//   free_floating  the same without any coupling: the boat floats free, held only by its own
//                  external restraints (Vessel::externalStiffness, e.g. the helm).
// Field point 0 of the alone and free-floating systems is the ship-alone one (η below P).

#include "base/feedback.h"
#include "hydro/hydro_result.h"
#include "motion/motion_system.h"
#include "ops/cell_flags.h"
#include "ops/lar_statistics.h"
#include "study/setup.h"

#include <Eigen/Core>

#include <array>
#include <complex>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace davit {

struct ConfigurationSystems {
    MotionSystem pair, alone, free;
    std::shared_ptr<HydroDatabase> aloneDatabase; ///< the two alone databases, block diagonal
};

/// The three systems over the panel solutions (kept by the caller: the systems point into
/// them). Vessel-model warnings are appended to `warnings`.
ConfigurationSystems makeConfigurationSystems(const StudySetup& setup, const HydroDatabase& pair,
                                              const HydroDatabase& shipAlone,
                                              const HydroDatabase& boatAlone,
                                              std::vector<std::string>& warnings);

/// The system of a configuration (ops/lar_parameters.h Configuration).
const MotionSystem& systemOf(const ConfigurationSystems& systems, Configuration configuration);

/// The configuration whose solution carries parameter 2's η(P) for `configuration`: its field
/// point 0 is the ship-alone point below P (conventions.md: the boat is not in the water).
/// Alone for Interaction (the pair's field point is the gap surface), else the configuration.
Configuration surfaceConfiguration(Configuration configuration);

/// Linearises the amplitude-dependent roll damping of every body of `system` for the sea at one
/// speed (m/s) and heading index (linearizeRollDamping over the study's wave frequencies, two
/// sweeps for two bodies so that each sees the other's linearised damping): what solveCells
/// does for each (speed, heading) before solving its frequencies.
void linearizeForSea(MotionSystem& system, double speed, int heading, const Study& study,
                     const SeaCondition& sea);

/// Motions of every cell of one system: per speed and heading the amplitude-dependent roll
/// damping of each body is linearised for the sea (long-crested spectrum of the mean
/// direction), then the equations are solved at every wave frequency.
struct CellMotions {
    std::vector<Eigen::VectorXcd> xi;            ///< per cell (is·nh + ih)·nw + iw
    std::vector<std::complex<double>> elevation; ///< η at field point 0 (0 without one)
    /// MotionFlag bits per cell: Extrapolated, BelowGrid, WaveFrequencyDiffraction (at speed,
    /// without the encounter-frequency scattering), RestraintGoverned(Boat) (motionFlags).
    std::vector<std::uint8_t> flags;
    /// The same system at the tail probe frequencies above the grid (ops/cell_flags.h
    /// tailProbeFrequencies, with the roll damping linearised on the grid), per
    /// (is·nh + ih)·nProbes + k, for the truncation estimate only.
    std::vector<double> probeOmegas;
    std::vector<Eigen::VectorXcd> probeXi;
    std::vector<std::complex<double>> probeElevation;
};

/// Throws NumericalError naming the failed cell, or with `singularIsNaN` sets the motions of
/// every ω of a (speed, heading) cell whose equations are singular to NaN (the free-floating
/// boat at ω_e -> 0 without restoring in surge, sway or yaw) and goes on; CancelledError when
/// cancelled.
CellMotions solveCells(const MotionSystem& system, const Study& study, const SeaCondition& sea,
                       Feedback& feedback, double progressFrom, double progressTo,
                       bool singularIsNaN = false);

/// Static stability of every configuration at every speed of the study (motion/
/// static_stability.h: the frequency domain's ω_e -> 0 stiffness with the Munk moments, lift
/// and lines), as the cell flags' input CellFlagInputs::instability (Configuration order, per
/// speed). Whose motions an instability reaches: interaction — both vessels (one coupled
/// system); alone — an unstable ship both (the boat's lines hold it relative to the ship), an
/// unstable boat the boat; free_floating — the unstable vessel only (each 6 x 6 block is
/// checked on its own, so both can be). One warning per configuration and vessel names the
/// mode and the speeds (appended to `warnings`).
std::array<std::vector<SpeedInstability>, kConfigurationCount>
staticInstabilities(const ConfigurationSystems& systems, const std::vector<double>& speeds,
                    std::vector<std::string>& warnings);

/// The MotionFlag bits of one solution at speed U (m/s): Extrapolated, BelowGrid,
/// WaveFrequencyDiffraction, and RestraintGoverned / RestraintGovernedBoat from the solution's
/// per-body restraintGoverned bits (ship = body 0, boat = body 1; motion_system.h).
std::uint8_t motionFlags(const MotionSolution& solution, double speed);

} // namespace davit
