#pragma once
// The study pipeline: study document -> vessels and panelled hulls -> boat placement and the
// crane tip over it (study/setup.h) -> panel-method solutions (pair with interaction, each
// vessel alone; from the cache when possible) -> motions at every speed x heading x frequency
// (roll damping linearised for the sea state) of the three configurations (ops/lar_parameters.h:
// "alone" = no interaction, boat held by its lines; "interaction"; "free_floating" = no
// interaction and no lines) -> launch-and-recovery transfer functions (kept) -> statistics with
// the flags of every cell (ops/cell_flags.h) and polar grids.
//
// Parameter 2 (conventions.md): η(P) is the ship-alone solution's surface elevation at P's
// horizontal position (incident + the ship's diffracted and radiated waves, the ship moving as
// it does alone), in every configuration: the boat hangs from the crane, not in the water. The
// pair's field point is the middle of the gap; its elevation only marks the gap-resonance
// band (MotionFlag::GapResonant: |η_gap| > kGapAmplification per unit wave).
//
// What is recomputed when the study changes (what-if planning):
//   sea state / spreading / statistic / limits -> recomputeStatistics(): motions (roll damping
//     depends on the sea) and statistics only, never a panel solution;
//   speeds / headings / wave frequencies       -> motions and statistics; panel solutions are
//     reused from the cache when their frequency range covers the new encounter frequencies;
//   placement, vessels, hulls, ρ, g, lids       -> new panel solutions (cache key changes).
// Progress and cancellation through Feedback; every stage reports its provenance.
//
// With a cache (PipelineOptions::cachePath) every result is content-addressed (issue 9):
//   panel solutions  store::panelSolutionKey (frequency rows, store/cache.h);
//   motions          per configuration: panel key + mass, stiffness, external and coupling
//                    matrices, the vessel definitions (mass properties, damping model,
//                    appendages), speeds, headings, wave frequencies, ρ, g, and the sea spectrum
//                    when a body has amplitude-dependent (linearised) roll damping;
//   statistics       the three motion keys + P, Q, boat placement, g, the full sea state,
//                    the vessels' linear-roll limits (flags);
//   polar grids      statistics key + statistic + limits.
// So a rerun of the same study loads everything; a limits or statistic change recomputes only
// the grids; a sea change reuses the motions of bodies whose damping does not depend on it.

#include "base/feedback.h"
#include "hydro/bem/solver.h"
#include "hydro/hydro_result.h"
#include "mesh/panel_mesh.h"
#include "motion/forward_speed.h"
#include "motion/motion_system.h"
#include "motion/vessel.h"
#include "motion/vessel_hydro.h"
#include "ops/lar_statistics.h"
#include "ops/lar_transfer.h"
#include "ops/limits.h"
#include "ops/polar_grid.h"
#include "study/setup.h"
#include "study/study.h"

#include <Eigen/Core>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace davit {

struct PipelineOptions {
    std::filesystem::path cachePath; ///< empty: no cache
    /// Use the cache read-only (store::CacheOptions::readOnly): hits are served, nothing is
    /// stored. A cache that cannot be written is used read-only anyway; either way the run's
    /// warnings say so.
    bool cacheReadOnly = false;
    int solverThreads = 0; ///< 0: all cores
};

struct HydroProvenance {
    std::string configuration; ///< "pair", "ship alone", "boat alone"
    std::string key;           ///< content key (store::panelSolutionKey)
    int fromCache = 0;         ///< frequencies reused
    int computed = 0;          ///< frequencies solved now
    double seconds = 0.0;
};

/// Where a result after the panel method came from (issue 9).
struct ResultProvenance {
    /// "motions pair", "motions alone", "motions free_floating", "statistics", "polar grids"
    std::string stage;
    std::string key;                 ///< content key of the result
    std::string source = "computed"; ///< "computed", "from cache", "kept" (previous run, memory)
    double seconds = 0.0;            ///< spent on it in this run (computing or loading)
    double storedSeconds = 0.0;      ///< from cache: what computing it took when it was stored
};

struct StudyResults {
    StudySetup setup;
    HydroDatabase pair, shipAlone, boatAlone;
    std::vector<HydroProvenance> provenance;
    LarTransferFunctions transfer; ///< stage 1, kept for what-if statistics
    /// Stage 1 at the tail probes above the ω grid (ops/cell_flags.h), for the truncation flag.
    LarTransferFunctions probeTransfer;
    LarStatistics statistics;
    /// 9 parameters x (alone, interaction, free_floating, difference), parameter-major
    std::vector<PolarGrid> grids;
    /// The flags' per-vessel inputs: Froude numbers per speed, linear-roll limits (rad; the heel
    /// at which GZ departs 10 % from GM·φ, linearRollLimit; ∞ when unknown).
    CellFlagInputs flagInputs;
    std::vector<std::string> warnings;
    double secondsHydro = 0.0, secondsMotions = 0.0, secondsStatistics = 0.0;
    int solverCalls = 0; ///< panel-method frequencies solved in this run (0: all from cache)
    /// Motions, statistics and polar grids: source per stage (in that order).
    std::vector<ResultProvenance> resultProvenance;
    int motionSolves = 0;            ///< configurations whose motions were solved now (0..3)
    std::filesystem::path cachePath; ///< cache used by runStudy (recomputeStatistics too)
    bool cacheReadOnly = false;      ///< PipelineOptions::cacheReadOnly of that run

    /// The grid of a parameter and configuration; throws InputError when absent.
    const PolarGrid& grid(const std::string& parameter, const std::string& configuration) const;
};

/// Runs the whole pipeline. Refuses a statically unstable vessel (prepareStudy with
/// StabilityRule::Require) before any work. The warnings say when the cache is used read-only
/// (results computed but not stored) or a damaged cache file was set aside. `vessels`: edited
/// definitions in memory used instead of the study's files (prepareStudy); nothing is written.
StudyResults runStudy(const Study& study, const PipelineOptions& options, Feedback& feedback,
                      const VesselOverrides& vessels = {});

/// The study's sea (spectrum, Hs, Tp, γ and cos^{2s} spreading on its heading grid), statistic
/// ("rms" or significant) and operator limits (the defaults of ops/limits.h overridden by the
/// study's values, in its statistic): what runStudy uses, for callers that redo a stage (the
/// GUI's redraw after a limit edit, a cell's response spectrum).
SeaCondition studySeaCondition(const Study& study);
Statistic studyStatistic(const Study& study);
OperatorLimits studyLimits(const Study& study);

/// What-if: the sea state, spreading, statistic or limits of `study` changed (study/
/// invalidation.h: at most Invalidation::Statistics against `results.setup`, vessels as run,
/// else InputError): recomputes motions (roll damping is sea-dependent) and statistics from
/// the kept panel solutions. No panel solve. Motions whose key is unchanged (e.g. only the
/// limits or the statistic changed) are kept from `results`, other results come from the cache
/// of results.cachePath when stored there.
void recomputeStatistics(StudyResults& results, const Study& study, Feedback& feedback);

/// What-if: only the limits or the statistic of `study` changed (at most Invalidation::Limits,
/// else InputError): the polar grids are redone from the kept statistics, exactly as a run
/// makes them (same function, same content key; "polar grids" provenance updated, no cache
/// access). No motions, no statistics.
void recomputeGrids(StudyResults& results, const Study& study);

/// Ranges of the hydrodynamic database (issue 9; the reference design's defaults for ships of
/// 100-200 m): panel solutions at encounter frequencies 0.05-5.0 rad/s by 0.05 for relative sea
/// directions 0-345° by 15°, so that motions at speeds 0-30 kn by 2 and wave frequencies
/// 0.10-2.0 rad/s by 0.05 follow by interpolation in ω_e without new panel solves.
struct DatabaseRanges {
    double omegaEMin = 0.05, omegaEMax = 5.0, omegaEStep = 0.05; ///< rad/s
    double speedMaxKn = 30.0, speedStepKn = 2.0;
    double headingStepDeg = 15.0;
    double omegaMin = 0.10, omegaMax = 2.0, omegaStep = 0.05; ///< wave frequencies, rad/s
};

struct DatabaseReport {
    std::vector<HydroProvenance> provenance;
    int solverCalls = 0;
    double seconds = 0.0;
    std::vector<double> omegas; ///< panel-method frequencies of the database
    int nHeadings = 0;
};

/// Computes (or completes, resumably: every frequency is committed as it is solved) the
/// panel solutions of the pair and of each vessel alone for the database ranges, in the cache.
/// Requires options.cachePath.
DatabaseReport buildDatabase(const Study& study, const DatabaseRanges& ranges,
                             const PipelineOptions& options, Feedback& feedback);

} // namespace davit
