#pragma once
// Vessel definition: what a vessel is for the motion calculation (hull, loading condition, mass
// properties, hull particulars for roll damping, appendages, named points, external matrices).
// Read and written as JSON ("davit-vessel" files, shared with the GUI and core/study).
//
// ## Frames (../shared/conventions.md)
// Body axes: x forward, y to port, z up, origin at the reference point ON THE CALM WATERLINE.
// The hull file uses the same axis directions but may have any origin. Body axes are the hull
// file's axes translated so that
//   - the waterline (z_body = 0) lies `draft` metres above the lowest point of the hull file
//     (so a file with z = 0 on the keel and one with z = 0 on the waterline both work), and
//   - the origin lies at `reference_point` = [x, y] of the hull file.
// Heel then trim rotate the hull about the origin into the floating position, R = Ry(trim)
// Rx(heel) (positive trim = bow down = positive pitch; positive heel = starboard down). Every
// position in the file (centre of gravity, points, appendages) is in body axes BEFORE trim and
// heel; the motion model rotates them with the hull (bodyToWater()).
//
// ## JSON format (SI units; angles only in keys ending in _deg)
// Read strictly (base/json_reader.h): unknown keys, wrong types, null values, keys given twice
// and numbers outside their range are errors naming the file and the key path.
// {
//   "format": "davit-vessel", "version": 1,  // optional; if given, exactly these (integer 1)
//   "name": "frigate",
//   "hull": "../hulls/frigate.gdf",          // path relative to this JSON file
//   "lid": "../hulls/frigate_lid.gdf",       // optional: the waterplane lid as a separate mesh
//                                            // file in the hull file's axes (mesh/lid.h)
//   "draft": 4.5,                            // m, keel to waterline (see Frames)
//   "reference_point": [60.0, 0.0],          // m, hull-file x, y of the body origin
//   "trim_deg": 0, "heel_deg": 0,            // optional, default 0
//   "mass": 3.713e6,                         // kg
//   "centre_of_gravity": [0.0, 0.0, 1.2],    // m, body axes (z above the waterline)
//   "radii_of_gyration": [5.4, 30.0, 30.0],  // m, about axes through G parallel to body axes
//     or "inertia_tensor": [[Ixx,Ixy,Ixz],[..],[..]],  // kg m², about G (exactly one of the two)
//   "particulars": { "lpp": 120, "beam": 14.5, "draft": 4.5, "cb": 0.5, "cm": 0.8,
//                    "bilge_radius": 1.8 },  // m; used by roll damping and Froude number
//   "appendages": {                          // optional; every list may be empty
//     "bilge_keels": [ {"length": 30, "breadth": 0.5, "position": [0, -6.5, -3.6]} ],
//         // each entry is a PAIR of keels; position = mid-length of the starboard keel
//     "skeg":  {"area": 6.0, "span": 1.5, "position": [-45, 0, -4.5]},   // optional
//     "rudders": [ {"area": 5.0, "span": 2.5, "position": [-55, 0, -3.5]} ],
//     "fins": [ {"area": 2.0, "span": 1.2, "position": [5, -6.8, -3.0], "dihedral_deg": 0} ],
//         // a fin's lifting normal is z turned by dihedral_deg about +x (0 = horizontal fin)
//     "propellers": [ {"diameter": 3.5, "position": [-50, 3.0, -4.0]} ]   // display only
//   },
//   "points": { "crane_tip": [0, -9.0, 8.0], "bridge": [20, 0, 12] },     // m, body axes
//   "external_stiffness": [[...6...] x6],    // optional, N/m, N, N m about the origin, water axes
//   "external_damping":   [[...6...] x6],    // optional, N s/m, ... (moorings, fenders, lines)
//   "alongside_stiffness": [[...6...] x6],   // optional, small craft only: lines/fenders/helm
//   "alongside_damping":   [[...6...] x6],   //   holding it ALONGSIDE the mother ship, acting on
//         // its motion RELATIVE to the mother-ship point at its reference point (alongside.h);
//         // N/m ... about the reference point, its body axes; used in both configurations
//   "roll_damping": { "model": "ikeda",      // "none" | "percent_critical" | "ikeda"
//                     "percent_critical": 5, // for percent_critical: ADDED to potential damping
//                     "reference_roll_amplitude_deg": 5 },  // amplitude for regular-wave RAOs
//   "target_roll_period": 8.9                // s, optional: for tuneRollPeriod()
// }
// A structural mistake is an InputError/FileError that names the JSON key ("vessel.json:
// key 'particulars.cb' ..."). Ranges (validate()): mass <= 1e10 kg; every position (centre of
// gravity, points, appendages) within ±kMaxVesselLength; radii of gyration <= 1000 m;
// |inertia| <= 1e18 kg m²; matrices |entry| <= 1e20; 1 mm <= draft <= 1000 m (and, when the hull is
// read, within the hull's height: mesh/waterline.h); target roll period <= 100 s.

#include <Eigen/Core>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace davit {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
/// Every position of a vessel file (m) lies within ±kMaxVesselLength; lengths are below it.
inline constexpr double kMaxVesselLength = 1e4;
using Vector6d = Eigen::Matrix<double, 6, 1>;

/// Hull particulars used by the roll damping formulas and the Froude number (m, -).
struct HullParticulars {
    double lpp = 0.0;         ///< length between perpendiculars, m
    double beam = 0.0;        ///< waterline beam, m
    double draft = 0.0;       ///< mean draft, m
    double cb = 0.0;          ///< block coefficient
    double cm = 0.0;          ///< midship section coefficient
    double bilgeRadius = 0.0; ///< m
};

/// One pair of bilge keels (port and starboard). position: mid-length of the starboard keel.
struct BilgeKeel {
    double length = 0.0;  ///< m (of one keel)
    double breadth = 0.0; ///< m
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

/// A lifting surface (rudder, skeg, stabilizer fin): coefficient model of its lift, see
/// roll_damping.h. A rudder or skeg lifts along y; a fin along z turned by dihedral about x.
struct Foil {
    double area = 0.0;                                  ///< projected area, m²
    double span = 0.0;                                  ///< m
    Eigen::Vector3d position = Eigen::Vector3d::Zero(); ///< centre of pressure, body axes, m
    double dihedral = 0.0;                              ///< rad (fins only)
};

struct Propeller {
    double diameter = 0.0;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

struct Appendages {
    std::vector<BilgeKeel> bilgeKeels;
    std::optional<Foil> skeg;
    std::vector<Foil> rudders;
    std::vector<Foil> fins;
    std::vector<Propeller> propellers;
};

enum class RollDampingModel { None, PercentCritical, Ikeda };

struct RollDampingSettings {
    RollDampingModel model = RollDampingModel::None;
    double percentCritical = 0.0; ///< % of critical, added to potential damping
    double referenceRollAmplitude = 5.0 * 3.14159265358979323846 / 180.0; ///< rad
};

struct Vessel {
    std::string name;
    std::filesystem::path hullFile; ///< as written in the file (relative to baseDir)
    std::filesystem::path lidFile;  ///< optional separate lid mesh (relative to baseDir)
    std::filesystem::path baseDir;  ///< folder of the JSON file (empty: current folder)
    double draft = 0.0;             ///< m
    Eigen::Vector2d referencePoint = Eigen::Vector2d::Zero();  ///< hull-file x, y, m
    double trim = 0.0;                                         ///< rad, bow down positive
    double heel = 0.0;                                         ///< rad, starboard down positive
    double mass = 0.0;                                         ///< kg
    Eigen::Vector3d centreOfGravity = Eigen::Vector3d::Zero(); ///< body axes, m
    /// Exactly one of these two is set (the file's choice is kept when writing).
    std::optional<Eigen::Vector3d> radiiOfGyration; ///< m, about G
    std::optional<Eigen::Matrix3d> inertiaTensor;   ///< kg m², about G
    HullParticulars particulars;
    Appendages appendages;
    std::map<std::string, Eigen::Vector3d> points; ///< named points, body axes, m
    Matrix6d externalStiffness = Matrix6d::Zero();
    Matrix6d externalDamping = Matrix6d::Zero();
    /// Station keeping relative to the mother ship (alongside.h), about the reference point,
    /// body axes; zero = none.
    Matrix6d alongsideStiffness = Matrix6d::Zero();
    Matrix6d alongsideDamping = Matrix6d::Zero();
    RollDampingSettings rollDamping;
    std::optional<double> targetRollPeriod; ///< s

    /// Hull file resolved against baseDir.
    std::filesystem::path hullPath() const;
    /// Lid file resolved against baseDir (empty when there is none).
    std::filesystem::path lidPath() const;
    /// Inertia tensor about G (kg m²), from the radii of gyration or the tensor.
    Eigen::Matrix3d inertiaAboutCog() const;
    /// Rotation from body axes to the floating (water) axes: R = Ry(trim) Rx(heel).
    Eigen::Matrix3d bodyToWater() const;
    /// A named point in water axes (rotated by trim/heel). Throws InputError naming the
    /// available points when `name` is unknown.
    Eigen::Vector3d point(const std::string& name) const;

    /// Checks physical sanity (mass > 0, radii > 0, particulars > 0, ...): InputError naming
    /// the JSON key on failure.
    void validate(const std::string& source = "vessel") const;
};

/// Parses a vessel from JSON text; `source` names it in error messages and `baseDir` is the
/// folder relative hull paths are resolved against. Throws InputError naming the key.
Vessel parseVessel(const std::string& jsonText, const std::string& source,
                   const std::filesystem::path& baseDir = {});
/// Reads a vessel file. Throws FileError (cannot open / parse) or InputError (bad values).
Vessel readVessel(const std::filesystem::path& path);
/// JSON text of the vessel (2-space indented, keys as documented above).
std::string vesselToJson(const Vessel& vessel);
/// Writes the vessel atomically (temp file + rename). The hull path is written as stored.
void writeVessel(const Vessel& vessel, const std::filesystem::path& path);

} // namespace davit
