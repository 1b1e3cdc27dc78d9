#pragma once
// From a vessel file to what the panel method and the motions need: the hull read, moved to
// body axes (reference point, draft), heeled and trimmed, clipped at the waterline, lidded
// (core/mesh), its hydrostatics and the buoyancy part of its restoring matrix.
// The caller (CLI, core/study) passes `bem` to solveHydro as a HydroBody and `buoyancy` to
// makeVesselDynamics().

#include "mesh/hydrostatics.h"
#include "mesh/lid.h"
#include "mesh/panel_mesh.h"
#include "motion/vessel.h"

#include <string>
#include <vector>

namespace davit {

struct PreparedVessel {
    PanelMesh bem;                        ///< WetHull + Lid panels, body axes (floating position)
    PanelMesh dry;                        ///< DryHull panels (display)
    Hydrostatics hydrostatics;            ///< of the wet hull, body axes (floating position)
    Matrix6d buoyancy = Matrix6d::Zero(); ///< ρg(...) part of C (no gravity), about the origin
    double rho = 0.0, g = 0.0;            ///< what it was prepared with
    LidSource lidSource = LidSource::Generated; ///< where the lid came from (mesh/lid.h)
    std::vector<std::string> notes;             ///< e.g. "hull file ... contains 52 lid panels ..."
    std::vector<std::string> warnings;          ///< equilibrium, stability and mesh warnings
};

/// Reads vessel.hullPath() (any format core/mesh reads), translates it so that the reference
/// point is the origin, positions it at the vessel's draft, trim and heel, clips and lids it
/// (with the vessel's lid file when it has one, else the hull file's own lid panels, else
/// Davit's lid; mesh/lid.h). Throws InputError naming the vessel and key 'draft' when the draft
/// exceeds the hull's height, and naming the vessel and key 'hull' or 'lid' (then the reader's
/// file:line: problem) when a mesh cannot be read. Warns when the displacement ρ∇ differs from the
/// mass by more than 1 % or the centre of buoyancy and gravity are more than 0.5 % of Lpp apart
/// horizontally (not in equilibrium), and when the vessel is statically unstable (below).
PreparedVessel prepareVessel(const Vessel& vessel, double rho, double g);

/// Initial (small-angle) static stability of a prepared vessel, water axes, heights above the
/// keel (keel = the waterline minus the draft): KG = z_G + T, KM = z_B + BM + T, GM = KM − KG
/// (mesh/hydrostatics.h); c44, c55 are the total restoring (buoyancy + gravity + external
/// stiffness, vesselRestoring) that the equations of motion use.
struct StaticStability {
    double kg = 0.0;             ///< m
    double kmT = 0.0, kmL = 0.0; ///< m
    double gmT = 0.0, gmL = 0.0; ///< m
    double c44 = 0.0, c55 = 0.0; ///< N m/rad
    bool stable() const { return c44 > 0.0 && c55 > 0.0; }
};
StaticStability staticStability(const Vessel& vessel, const PreparedVessel& prepared);

/// Decision (docs/cli.md, "Static stability"): a vessel used in a study or by `motions` must
/// be statically stable in roll and pitch (c44 > 0 and c55 > 0, i.e. GM > 0 unless external
/// stiffness holds it). Throws InputError naming the vessel, GM, KG, KM and the fix otherwise.
/// `vessel info` does not call it (it reports the warning of prepareVessel instead).
void checkStaticStability(const Vessel& vessel, const PreparedVessel& prepared);

/// `count` equally spaced wave frequencies (rad/s) that bracket the heave, roll and pitch
/// natural frequencies: from 0.35 × the lowest to 1.1 × the highest natural frequency computed
/// WITHOUT added mass (added mass only lowers them). For solving the panel method before
/// naturalPeriods().
std::vector<double> naturalPeriodOmegas(const Vessel& vessel, const PreparedVessel& prepared,
                                        double g, int count = 16);

} // namespace davit
