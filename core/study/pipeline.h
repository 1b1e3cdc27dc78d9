#pragma once
// The study pipeline: study document -> vessels and panelled hulls -> boat placement ->
// panel-method solutions (pair with interaction, each vessel alone; from the cache when
// possible) -> motions at every speed x heading x frequency (roll damping linearised for the
// sea state) -> launch-and-recovery transfer functions (kept) -> statistics and polar grids.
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
//   statistics       the three motion keys + P, Q, boat placement, g, the full sea state;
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
#include "study/study.h"

#include <Eigen/Core>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace davit {

/// One vessel of the study: its definition and its hull ready for the solver
/// (motion/vessel_hydro.h: wet hull + lid, dry part, hydrostatics, buoyancy restoring).
struct StudyVessel {
    Vessel vessel;
    PreparedVessel prepared;
    /// Wet + lid + dry panels in body axes (floating position), for the 3D view.
    PanelMesh display() const;
};

/// Everything before the panel method: vessels, meshes, placement, grids.
struct StudySetup {
    Study study;
    StudyVessel ship, boat;
    Eigen::Vector3d boatPosition = Eigen::Vector3d::Zero(); ///< boat reference point, study frame
    double boatYaw = 0.0;                                   ///< rad
    Eigen::Vector3d craneTip = Eigen::Vector3d::Zero();     ///< P, ship axes (water axes)
    Eigen::Vector3d liftingPoint = Eigen::Vector3d::Zero(); ///< Q, boat axes (water axes)
    /// Where η(P) is evaluated (study frame, z = 0): below P, or in the gap when the boat's
    /// waterplane covers that point (a warning says so).
    Eigen::Vector3d surfacePointBelowP = Eigen::Vector3d::Zero();
    std::vector<double> hydroOmegas; ///< panel-method frequencies, rad/s
    /// The encounter-frequency scattering every configuration solves (forward_speed.h): the
    /// incident waves (headings x wave frequencies) each panel-method frequency scatters so that
    /// every speed 0..max of the study finds its ω_e bracketed.
    std::shared_ptr<const ScatteringPlan> scattering;
    std::vector<std::string> warnings;

    /// The solver bodies of a configuration: {ship, boat} (pair), {ship} or {boat}.
    std::vector<HydroBody> pairBodies() const;
    std::vector<HydroBody> shipBodies() const;
    std::vector<HydroBody> boatBodies() const;
    /// `pair`: the two-body problem, the only one that takes the study's gap damping lid.
    HydroOptions hydroOptions(bool withFieldPoint, bool pair = false) const;
};

/// What prepareStudy does with a statically unstable vessel (docs/cli.md, "Static stability").
enum class StabilityRule {
    Require, ///< refuse it (InputError naming the study file, the key and GM, KG, KM): a run
    Report,  ///< keep it with its warning: showing the scene, a panel-method-only database
};

/// Loads the vessels and hulls, clips and lids them, places the boat beside the ship
/// (Placement: side, gap at the waterline, longitudinal offset from the crane tip, yaw).
/// The vessels' warnings (equilibrium, stability, mesh) and the placement's are in
/// StudySetup::warnings, each logged once. Throws InputError / FileError naming the problem
/// (missing file, overlap, impossible gap; an unstable vessel under StabilityRule::Require).
StudySetup prepareStudy(const Study& study, StabilityRule stability = StabilityRule::Require);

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
    /// "motions pair", "motions ship alone", "motions boat alone", "statistics", "polar grids"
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
    LarStatistics statistics;
    std::vector<PolarGrid> grids; ///< 9 parameters x (alone, interaction, difference)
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

/// The motion systems of the three solutions of a run (what runStudy solves). "Alone" is the
/// ship and the boat without hydrodynamic interaction but still joined by the boat's alongside
/// lines (motion/alongside.h): `ship` and `boat` are both the two-body system over `alone`
/// (ship = block 0, boat = block 1; the lines' reaction on the ship left out). The systems
/// point into `results` (pair) and into `alone`: keep both alive while they are used. The
/// vessels' model warnings are appended to `warnings`.
struct StudyMotionSystems {
    MotionSystem pair, ship, boat;
    std::shared_ptr<HydroDatabase> alone; ///< the two alone databases, block diagonal
};
StudyMotionSystems studyMotionSystems(const StudyResults& results,
                                      std::vector<std::string>& warnings);

/// Runs the whole pipeline. Refuses a statically unstable vessel (prepareStudy with
/// StabilityRule::Require) before any work. The warnings say when the cache is used read-only
/// (results computed but not stored) or a damaged cache file was set aside.
StudyResults runStudy(const Study& study, const PipelineOptions& options, Feedback& feedback);

/// The study's sea (spectrum, Hs, Tp, γ and cos^{2s} spreading on its heading grid), statistic
/// ("rms" or significant) and operator limits (the defaults of ops/limits.h overridden by the
/// study's values, in its statistic): what runStudy uses, for callers that redo a stage (the
/// GUI's redraw after a limit edit, a cell's response spectrum).
SeaCondition studySeaCondition(const Study& study);
Statistic studyStatistic(const Study& study);
OperatorLimits studyLimits(const Study& study);

/// What-if: the sea state, spreading, statistic or limits of `study` changed (the rest must be
/// the same as in `results.setup.study`, else InputError): recomputes motions (roll damping is
/// sea-dependent) and statistics from the kept panel solutions. No panel solve. Motions whose
/// key is unchanged (e.g. only the limits or the statistic changed) are kept from `results`,
/// other results come from the cache of results.cachePath when stored there.
void recomputeStatistics(StudyResults& results, const Study& study, Feedback& feedback);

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

/// The panel-method frequency grid of a study: from the lowest wave frequency down to ...
/// see pipeline.cpp; exposed for the database builder.
std::vector<double> hydroFrequencyGrid(const Study& study);

} // namespace davit
