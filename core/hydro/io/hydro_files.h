#pragma once
// Writing and reading the results of the panel method (hydro/hydro_result.h) as files that
// people and other programs read: CSV tables in SI units, WAMIT-style numeric files read by
// OpenFAST/HydroDyn and BEMRosetta (WEC-Sim's BEMIO needs a WAMIT .out: not written), run.json.
//
// Conventions (../shared/conventions.md), stated again in every CSV header and in
// davit_wamit_README.txt:
//  - time factor e^{iωt}: a real quantity is Re{X e^{iωt}}; phases are leads, in degrees;
//  - phases relative to the incident wave crest at the study origin; incident wave
//    η = Re{A e^{i(ωt − k(x cos μ + y sin μ))}}, k = ω²/g (deep water) or k tanh kh = ω²/g at
//    the depth h of the run (run.json depth_m, the CSV header line "depth = ...");
//  - heading μ = direction in which the waves travel, from +x counter-clockwise seen from above
//    (0° following, 90° travelling to port, 180° head seas);
//  - modes i = 1..6N: body b (1-based) has modes 6(b−1)+1..6(b−1)+6 = surge, sway, heave, roll,
//    pitch, yaw about its own reference point, along the study axes;
//  - A, B from F_i = −(−ω² A_ij + iω B_ij) ξ_j; excitation per unit wave amplitude.
//
// Files written by writeHydroResults() into a folder:
//   added_mass.csv          omega,i,j,value            [kg, kg·m, kg·m²]
//   damping.csv             omega,i,j,value            [N·s/m, N·s, N·m·s]
//   added_mass_limits.csv   limit,i,j,value            limit = zero | infinity (ω → 0, ω → ∞)
//   excitation.csv          omega,heading_deg,i,component,re,im  component = froude_krylov |
//                           diffraction | total       [N/m, N·m/m]
//   hydrostatics.csv        body,quantity,i,j,value   (volume, centre of buoyancy, waterplane,
//                           hydrostatic stiffness about the reference point)
//   davit.1 davit.3 davit.3fk davit.3sc davit.hst     WAMIT numeric output, ULEN = 1
//   davit_wamit_README.txt  what the WAMIT files contain and how they were nondimensionalised
//   run.json                mesh hashes, settings, ρ, g, timings, identity checks, warnings
//
// WAMIT files (WAMIT User Manual, ch. 4 "Output files"; ULEN = L = 1 m):
//   .1   PER I J Abar Bbar,     Abar = A/(ρ L^k), Bbar = B/(ρ ω L^k),
//        k = 3 (both translations), 4 (one rotation), 5 (both rotations);
//        PER = −1: ω → 0 limit (infinite period), PER = 0: ω → ∞ limit (zero period); these
//        lines carry Abar only.
//   .3   PER BETA I |Xbar| phase Re Im,  Xbar = X/(ρ g A L^m), m = 2 (force), 3 (moment),
//        phase in degrees. (.3fk Froude–Krylov part, .3sc diffraction = scattering part.)
//   .hst I J Cbar, Cbar = C/(ρ g L^k), k = 2 + (number of rotational indices).
//   WAMIT, like Davit, uses e^{+iωt} and the incident potential φ0 = (ig/ω) e^{kz}
//   e^{−ik(x cos β + y sin β)}, whose elevation is Re{A e^{i(ωt − kx cos β − ky sin β)}}: the same
//   wave, the same phase reference (global origin) and β = μ. The complex values are therefore
//   written WITHOUT conjugation. (Nemoh and Capytaine use e^{−iωt}: their excitation is the
//   complex conjugate of WAMIT's and Davit's.) The numeric files have no comment lines because
//   OpenFAST/HydroDyn reads them list-directed from the first line; the README beside them says
//   all of this. Failed frequencies (NaN) are left out of the WAMIT files (never out of the CSV).
//
// Every file is written to a temporary name in the same folder and renamed when complete, so no
// half-written file is left behind; writeHydroResults() renames only when every file was written.
// Errors: FileError (cannot create or write, names the file); InputError for inconsistent input.

#include "hydro/hydro_result.h"
#include "mesh/panel_mesh.h"

#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace davit {

/// Hydrostatic properties of one body in its own axes (origin = reference point on the calm
/// waterline). stiffness is the hydrostatic (buoyancy + waterplane) restoring matrix about the
/// reference point, WITHOUT the gravity term of the body's mass (not known to the panel method):
/// C33 = ρgA_wp, C34 = ρg∫y dA, C35 = −ρg∫x dA, C44 = ρg(∫y² dA + V z_B),
/// C55 = ρg(∫x² dA + V z_B), C45 = −ρg∫xy dA, C46 = −ρgV x_B, C56 = −ρgV y_B (units N/m, N, N·m).
struct BodyHydrostatics {
    std::string name;
    double volume = 0.0;                                         ///< displaced volume, m³
    Eigen::Vector3d centreOfBuoyancy = Eigen::Vector3d::Zero();  ///< m, body axes
    double waterplaneArea = 0.0;                                 ///< m²
    Eigen::Vector3d centreOfFlotation = Eigen::Vector3d::Zero(); ///< m, body axes (z = 0)
    Eigen::Matrix<double, 6, 6> stiffness = Eigen::Matrix<double, 6, 6>::Zero();
};

/// Per-body description of where the mesh came from, for run.json.
struct HydroRunBody {
    std::string source;   ///< file path or generator name and parameters
    std::string meshHash; ///< hydroMeshHash() of the mesh handed to the solver
};

/// What run.json records beside the HydroDatabase.
struct HydroRunInfo {
    std::string commandLine;
    std::vector<HydroRunBody> bodies;
    /// Free-form settings (name, value as text), e.g. ("panels_target", "1000").
    std::vector<std::pair<std::string, std::string>> settings;
    /// Wall-clock seconds per phase, e.g. ("mesh", 0.2), ("solve", 12.3), ("write", 0.01).
    std::vector<std::pair<std::string, double>> timings;
    /// Warnings in addition to HydroDatabase::checks.warnings.
    std::vector<std::string> warnings;
};

/// 64-bit FNV-1a hash (16 hex digits) of the mesh's vertices, panels and panel kinds. Two meshes
/// with the same hash are the same input to the solver.
std::string hydroMeshHash(const PanelMesh& mesh);

/// Writes every file listed above into `dir` (created if missing). `hydrostatics` has one entry
/// per body or is empty (then hydrostatics.csv and davit.hst are not written).
void writeHydroResults(const std::filesystem::path& dir, const HydroDatabase& db,
                       const std::vector<BodyHydrostatics>& hydrostatics, const HydroRunInfo& info);

// The single writers (each file atomically). `wamitBase` is the path without extension.
void writeAddedMassCsv(const std::filesystem::path& file, const HydroDatabase& db);
void writeDampingCsv(const std::filesystem::path& file, const HydroDatabase& db);
void writeAddedMassLimitsCsv(const std::filesystem::path& file, const HydroDatabase& db);
void writeExcitationCsv(const std::filesystem::path& file, const HydroDatabase& db);
void writeHydrostaticsCsv(const std::filesystem::path& file, const HydroDatabase& db,
                          const std::vector<BodyHydrostatics>& hydrostatics);
void writeWamitFiles(const std::filesystem::path& wamitBase, const HydroDatabase& db,
                     const std::vector<BodyHydrostatics>& hydrostatics);
void writeRunJson(const std::filesystem::path& file, const HydroDatabase& db,
                  const HydroRunInfo& info);

/// Reads added_mass.csv, damping.csv, excitation.csv and, if present, added_mass_limits.csv
/// from `dir` back into a HydroDatabase (ρ, g, bodies and lids from the CSV headers; field-point
/// elevations and checks are not stored in the CSVs and come back empty). A frequency whose
/// values contain NaN comes back with ok = false. Throws FileError naming file and line.
HydroDatabase readHydroCsv(const std::filesystem::path& dir);

/// WAMIT numeric files converted back to SI with the given ρ, g and ULEN.
struct WamitHydroData {
    std::vector<double> omegas;               ///< rad/s, ascending
    std::vector<Eigen::MatrixXd> addedMass;   ///< per omega, nModes x nModes, SI
    std::vector<Eigen::MatrixXd> damping;     ///< per omega, SI
    Eigen::MatrixXd addedMassZero;            ///< PER = −1 lines, empty if absent
    Eigen::MatrixXd addedMassInfinity;        ///< PER = 0 lines, empty if absent
    std::vector<double> headings;             ///< rad, ascending as first seen
    std::vector<Eigen::MatrixXcd> excitation; ///< per omega (of the .3 file), nModes x nHeadings
    Eigen::MatrixXd stiffness;                ///< from .hst, SI, empty if absent
    int nModes = 0;
};

/// Reads `<base>.1` (required), `<base>.3` and `<base>.hst` (if present). `excitationExt`
/// selects ".3", ".3fk" or ".3sc". Missing entries are zero. Throws FileError.
WamitHydroData readWamitFiles(const std::filesystem::path& wamitBase, double rho, double g,
                              double ulen = 1.0, const std::string& excitationExt = ".3");

} // namespace davit
