#pragma once
// Everything of a study before the panel method: the vessels and their hulls ready for the
// solver, the boat placed alongside the ship, the crane tip over the boat, the field points of
// the free surface, the panel-method frequency grid and the encounter-frequency scattering plan.
//
// Frames (conventions.md): the study frame is the ship's body frame (x forward, y to port, z
// up, origin at the ship's reference point on the calm waterline). The boat's reference point
// is at boatPosition, its x axis turned by boatYaw. P (crane tip) is in ship axes = study frame;
// Q (lifting point) in boat axes.
//
// Placement (bem::placeAlongside, the one rule): boat reference x = the crane's x + the
// study's longitudinal offset; y from the gap at the waterline on the chosen side.
// Crane (placeCrane): P = (Q_x, Q_y, tip height) horizontally over Q; with a pedestal and an
// outreach range the tip is kept within reach (the nearest reachable point on the line from
// the slewing axis towards Q) and a warning says how far it is from over the boat; a pinned tip
// is used as given with a warning when it is not over the boat (0.05 m); a side the crane does
// not serve is a warning (the tip still placed as if it did).
// Free surface (conventions.md, parameter 2): η(P) is the ship's incident + diffracted +
// radiated wave at P's horizontal position with the boat NOT in the water, so the ship-alone
// solution carries the field point surfacePointBelowP = (P_x, P_y, 0) (an InputError when that
// lies inside the ship's own waterplane). The pair carries one field point in the middle of the
// gap at Q's station (gapSurfacePoint): the resonant gap surface, an extra output and the basis
// of the gap-resonance flag (ops/cell_flags.h).
// Errors: InputError / FileError naming the file, key or value (missing file or point, overlap,
// boat not alongside, P over the ship's deck).

#include "hydro/bem/solver.h"
#include "mesh/panel_mesh.h"
#include "motion/forward_speed.h"
#include "motion/vessel.h"
#include "motion/vessel_hydro.h"
#include "ops/cell_flags.h"
#include "study/study.h"

#include <Eigen/Core>

#include <array>
#include <limits>
#include <memory>
#include <optional>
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

/// Reads and prepares a vessel (prepareVessel); its warnings are logged.
StudyVessel loadStudyVessel(const std::filesystem::path& file, double rho, double g);
/// The same for a definition in memory (an edited vessel; its hull file is read).
StudyVessel prepareStudyVessel(Vessel vessel, double rho, double g);

/// Where the crane put its tip and why.
struct CranePlacement {
    Eigen::Vector3d tip = Eigen::Vector3d::Zero();          ///< P, ship axes, m
    Eigen::Vector3d liftingPoint = Eigen::Vector3d::Zero(); ///< Q in the study frame, m
    std::optional<Eigen::Vector3d> pedestal; ///< slewing axis of the side's crane, ship axes
    double horizontalOffset = 0.0; ///< |P − Q| in the horizontal plane, m (0: over the boat)
    /// Horizontal distance from the slewing axis to Q, m (NaN without a pedestal).
    double reachNeeded = std::numeric_limits<double>::quiet_NaN();
    bool pinned = false;     ///< the study pins the tip
    bool withinReach = true; ///< Q is within the outreach range (always without a pedestal)
    bool sideServed = true;  ///< the crane serves the boat's side
    std::vector<std::string> warnings;
};

/// The crane tip for a boat whose lifting point is at `liftingPointStudy` (study frame) on
/// `side` (rule in the header comment). `ship` gives the default x and height (its
/// "crane_tip" point) when the crane has no pedestal or tip height. Never throws for a
/// placement outside the reach (that is a warning); throws InputError when a needed point is
/// missing.
CranePlacement placeCrane(const CraneSpec& crane, BoatSide side,
                          const Eigen::Vector3d& liftingPointStudy, const Vessel& ship);

/// The crane's x: its pedestal's, else the ship's "crane_tip" point's (m, ship axes).
double craneX(const CraneSpec& crane, const Vessel& ship);

/// The three panel-method problems of a study.
enum class HydroProblem { Pair, ShipAlone, BoatAlone };
inline constexpr std::array<HydroProblem, 3> kHydroProblems = {
    HydroProblem::Pair, HydroProblem::ShipAlone, HydroProblem::BoatAlone};
/// "pair", "ship alone", "boat alone".
const char* toString(HydroProblem p);

/// Everything before the panel method: vessels, meshes, placement, grids.
struct StudySetup {
    Study study;
    StudyVessel ship, boat;
    Eigen::Vector3d boatPosition = Eigen::Vector3d::Zero(); ///< boat reference point, study frame
    double boatYaw = 0.0;                                   ///< rad
    Eigen::Vector3d craneTip = Eigen::Vector3d::Zero();     ///< P, ship axes (water axes)
    Eigen::Vector3d liftingPoint = Eigen::Vector3d::Zero(); ///< Q, boat axes (water axes)
    CranePlacement crane;
    /// η(P) field point of the ship-alone solution: P's horizontal position, z = 0.
    Eigen::Vector3d surfacePointBelowP = Eigen::Vector3d::Zero();
    /// The pair's field point: the middle of the gap at Q's station, z = 0.
    Eigen::Vector3d gapSurfacePoint = Eigen::Vector3d::Zero();
    std::vector<double> hydroOmegas; ///< panel-method frequencies, rad/s
    /// The encounter-frequency scattering every configuration solves (forward_speed.h): the
    /// incident waves (headings x wave frequencies) each panel-method frequency scatters so that
    /// every speed 0..max of the study finds its ω_e bracketed.
    std::shared_ptr<const ScatteringPlan> scattering;
    std::vector<std::string> warnings;

    /// The solver bodies of a problem: {ship, boat}, {ship} or {boat}.
    std::vector<HydroBody> bodies(HydroProblem problem) const;
    /// The solver options of a problem: the pair takes the study's gap damping lid and the gap
    /// field point, the ship alone the field point below P, the boat alone none.
    HydroOptions hydroOptions(HydroProblem problem) const;
};

/// The vessels to use instead of the study's files (edited definitions in memory); empty:
/// read the files.
struct VesselOverrides {
    std::optional<Vessel> ship, boat;
};

/// What prepareStudy does with a statically unstable vessel (docs/cli.md, "Static stability").
enum class StabilityRule {
    Require, ///< refuse it (InputError naming the study file, the key and GM, KG, KM): a run
    Report,  ///< keep it with its warning: showing the scene, a panel-method-only database
};

/// Loads (or takes) the vessels and hulls, clips and lids them, places the boat and the crane.
/// The vessels' warnings (equilibrium, stability, mesh), the crane's and the placement's are in
/// StudySetup::warnings, each logged once. Throws InputError / FileError naming the problem
/// (missing file, overlap, impossible gap; an unstable vessel under StabilityRule::Require);
/// a vessel's own error is prefixed with the study file and its key ("ship" or "boat").
StudySetup prepareStudy(const Study& study, StabilityRule stability = StabilityRule::Require,
                        const VesselOverrides& vessels = {});

/// The roll amplitude (rad) up to which linear roll theory is trusted for a vessel: the smallest
/// heel |φ| (1° steps to 40°, both sides) at which its GZ curve (mesh/stability.h, the closed
/// hull wet + dry at the vessel's centre of gravity) departs from the linear GM·φ by more than
/// 10 % of GM·φ (GM the upright slope). A wall-sided hull departs by ½ (BM/GM) tan² φ
/// (Rawson & Tupper §4). ∞ when it stays within 10 % up to 40°, or when the curve cannot be
/// computed (open hull, GM <= 0): then `warning`, if given, says why.
double linearRollLimit(const StudyVessel& vessel, std::string* warning = nullptr);

/// The per-vessel inputs of the cell flags (ops/cell_flags.h): Froude number U/√(g Lpp) of
/// each vessel at every speed of the study, and their linear-roll limits; the warnings of
/// linearRollLimit are appended to `warnings`.
CellFlagInputs cellFlagInputs(const StudySetup& setup, std::vector<std::string>& warnings);

/// The panel-method frequency grid of a study: k·Δω (Δω = hydro.omega_e_step_rad_s) up to the
/// larger of hydro.omega_e_max_rad_s and the highest wave frequency.
std::vector<double> hydroFrequencyGrid(const Study& study);

} // namespace davit
