#pragma once
// The study document: what the user sets up in the GUI and what `davit-cli run` reads.
// A study is a JSON file (extension .davit, JSON inside) that references the vessel definition
// files of the mother ship and the small craft (core/motion vessel JSON, paths relative to the
// study file) and holds the placement of the boat, the environment, the sea state, the
// speed x heading x frequency grids, the operator limits and the statistic.
//
// Units inside: SI and radians; the file uses the unit-suffixed keys below (knots and degrees
// only in the file and the UI, conventions.md).
//
//   {
//     "format": "davit-study", "version": 1,
//     "name": "Demo ...",
//     "ship": "../vessels/frigate.json",           // vessel with the crane tip point
//     "boat": "../vessels/rhib.json",              // vessel with the lifting point
//     "placement": { "side": "starboard",          // or "port"
//                    "gap_m": 1.5,                 // ship side to boat side at the waterline
//                    "longitudinal_offset_m": 0.0, // boat reference x minus the crane's x
//                    "yaw_deg": 0.0 },             // boat heading relative to the ship
//     "crane": { "sides": ["starboard", "port"],   // sides the crane serves
//                "pedestal_m": [0, 5.8, 6.0],      // slewing axis (x, |y|, z), ship axes
//                "outreach_m": [2.0, 6.0],         // horizontal reach from the axis (max null:
//                none) "tip_height_m": 8.0,              // z of the crane tip "tip_m": [x, y, z]
//                },             // optional: pins the tip there
//     "environment": { "rho_kg_m3": 1025.0, "g_m_s2": 9.80665,
//                      "depth_m": 30.0 },           // water depth; absent: deep water
//     "sea": { "name": "upper Sea State 3", "spectrum": "jonswap",  // or "bretschneider"
//              "hs_m": 1.25, "tp_s": 7.5, "gamma": 3.3,
//              "spreading_s": 0 },                 // 0: long-crested; s > 0: cos^2s
//     "speeds_kn": [0, 2, 4, 6, 8, 10, 12],
//     "headings_deg": { "from": 0, "to": 345, "step": 15 },   // or a list
//     "omega_rad_s": { "from": 0.2, "to": 2.0, "step": 0.05 }, // wave frequencies, or a list
//     "statistic": "significant",                   // or "rms"
//     "limits": { "crane_tip_vertical_acceleration": 1.96, ... },  // in the parameter's unit
//     "hydro": { "lids": true, "omega_e_max_rad_s": 4.0, "omega_e_step_rad_s": 0.1 },
//     "imported_hulls": [ ... ]   // optional, owned by the application (ui/study_document.h);
//                                 // core checks only that it is a list
//   }
//
// Reading is strict (base/json_reader.h, docs/cli.md "Input rules"): unknown keys (with the
// nearest known one), values of the wrong type, null, keys given twice, numbers outside a
// double, "version" other than the whole number 1 and limits of unknown parameters are
// FileErrors naming the file and the key path; values out of range are named by validate().
// Plain lists and {from, to, step} ranges hold at most 100000 values.

#include <Eigen/Core>

#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace davit {

enum class BoatSide { Starboard, Port };

struct Placement {
    BoatSide side = BoatSide::Starboard;
    double gap = 1.5;                ///< m, ship side to boat side at the waterline (> 0)
    double longitudinalOffset = 0.0; ///< m, boat reference x minus the crane's x (ship axes)
    double yaw = 0.0;                ///< rad, boat heading relative to the ship
};

/// The launch-and-recovery crane (davit) on the ship. In a launch or recovery the hook is over
/// the boat (conventions.md), so the crane tip P is put horizontally over the boat's lifting
/// point Q at `tipHeight`, for the chosen side, gap and offset, as far as the crane reaches
/// (study/setup.h placeCrane). A crane on each served side: the slewing axis of the side's
/// crane is at (x, ∓|y|, z) of `pedestal` (starboard y < 0, port y > 0), so both sides are
/// mirror images. Without a pedestal there is no reach check and the crane's x is that of the
/// ship's "crane_tip" point.
struct CraneSpec {
    bool starboard = true;                   ///< serves the starboard side
    bool port = true;                        ///< serves the port side
    std::optional<Eigen::Vector3d> pedestal; ///< m, ship axes; y used as |y| (see above)
    double outreachMin = 0.0;                ///< m, horizontal, from the slewing axis
    double outreachMax = std::numeric_limits<double>::infinity(); ///< m
    /// m above the calm waterline (ship axes z); empty: z of the ship's "crane_tip" point.
    std::optional<double> tipHeight;
    /// m, ship axes: the tip pinned there instead of over the lifting point (a warning says
    /// how far from over the boat it is).
    std::optional<Eigen::Vector3d> pinnedTip;

    bool serves(BoatSide side) const { return side == BoatSide::Starboard ? starboard : port; }
};

struct SeaStateSpec {
    std::string name = "upper Sea State 3";
    std::string spectrum = "jonswap"; ///< "jonswap" | "bretschneider"
    double hs = 1.25;                 ///< m, significant wave height
    double tp = 7.5;                  ///< s, peak period
    double gamma = 3.3;               ///< JONSWAP peak enhancement
    double spreadingS = 0.0;          ///< 0: long-crested; > 0: cos^{2s} spreading
};

struct HydroSettings {
    bool lids = true;
    double omegaEMax = 4.0;  ///< rad/s, highest encounter frequency solved by the panel method
    double omegaEStep = 0.1; ///< rad/s, spacing of the panel-method frequency grid
    /// Gap damping lid ε (dimensionless, 0 = off, typical 0.01–0.1): the free-surface condition
    /// ∂φ/∂z = K(1 − iε)φ on a strip between the two hulls damps the potential-flow gap
    /// resonance (Chen 2005; hydro/bem/solver.h HydroOptions::gapDamping). Pair only.
    double gapDamping = 0.0;
};

struct Study {
    std::string name;
    std::filesystem::path file; ///< where the study was read from / will be written
    std::filesystem::path ship; ///< vessel JSON (absolute after reading)
    std::filesystem::path boat; ///< vessel JSON (absolute after reading)
    Placement placement;
    CraneSpec crane;
    double rho = 1025.0;
    double g = 9.80665;
    /// Water depth h (m, sea floor at z = −h below the calm waterline); +∞ = deep water (the
    /// file's environment.depth_m absent).
    double depth = std::numeric_limits<double>::infinity();
    SeaStateSpec sea;
    std::vector<double> speeds;   ///< m/s
    std::vector<double> headings; ///< rad, relative sea direction μ (conventions.md)
    std::vector<double> omegas;   ///< rad/s, wave (absolute) frequencies for the statistics
    std::string statistic = "significant"; ///< "significant" | "rms"
    std::map<std::string, double> limits;  ///< parameter name -> limit (parameter's unit)
    HydroSettings hydro;

    /// Throws InputError naming the key ("key 'placement.gap_m' ...") when a value is impossible
    /// (negative gap, Hs <= 0, empty grids, more than 1e6 speed x heading x frequency cases, ...).
    void validate() const;
};

/// Reads a study file (base/input_file.h: a regular file of at most 16 MiB); relative vessel
/// paths are resolved against the study's folder. Throws FileError naming the file and the key.
Study readStudy(const std::filesystem::path& path);
/// Writes atomically (temporary file + rename); vessel paths are written relative to the
/// study's folder when possible.
void writeStudy(const Study& study, const std::filesystem::path& path);
/// The JSON text of a study (paths relative to `relativeTo` when given).
std::string studyToJson(const Study& study, const std::filesystem::path& relativeTo = {});
Study studyFromJson(const std::string& text, const std::filesystem::path& file);

/// The bundled demo study (resources/demo/demo.davit).
std::filesystem::path demoStudyPath();

} // namespace davit
