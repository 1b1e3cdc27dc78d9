#pragma once
// Panel mesh files: WAMIT low-order geometric data files (.gdf), NEMOH meshes (.dat) and STL
// (ASCII and binary). All readers return a PanelMesh whose panels are tagged WetHull, body 0;
// clipping (mesh/waterline.h) sorts them into wet and dry parts.
//
// Orientation: all three formats list a panel's vertices counter-clockwise seen from the fluid
// (WAMIT User Manual, "Geometric data file", low-order method; NEMOH and STL likewise by
// the right-hand rule), which is PanelMesh's convention: normals out of the body.
//
// Symmetry: a .gdf with ISX = 1 (symmetric about x = 0) and/or ISY = 1 (about y = 0), or a
// NEMOH file with symmetry flag 1 (about y = 0), holds one half or quarter; the reader
// expands the mirror images (reversing their vertex order so that their normals stay outward)
// unless MeshLoadOptions::expandSymmetry is false. The header values are returned in
// MeshFileInfo.
//
// Load-time transform: x' = R (s x) + t with s = scale, R = rotation, t = translation,
// applied after the symmetry expansion (symmetry planes are those of the file). A hull in mm
// with its origin at the keel: scale = 0.001, translation = (0, 0, -T).
//
// Errors: every problem (missing file, truncated data, wrong counts, NaN/Inf, non-numeric or
// binary garbage, out-of-range vertex numbers) throws davit::FileError naming the file and the
// line (text formats) or the triangle (binary STL). Readers never allocate more than the file
// size justifies, so a lying count cannot exhaust memory. Files are read through
// base/input_file.h: folders, FIFOs, devices and files over 256 MiB are refused before reading.
// After the load-time transform every coordinate must lie within ±kMaxMeshCoordinate and the
// mesh must be at least kMinMeshExtent across (else FileError: units or a stray vertex).
// Writers write to a temporary file and rename it, so a failed write leaves no partial file.

#include "mesh/panel_mesh.h"

#include <filesystem>
#include <string>

namespace davit {

/// Largest |coordinate| of a mesh after loading, m: 10 km in millimetres, so that files in mm
/// can still be read and scaled, while what overflows the hydrostatics (|x|^4 near 1e308 at
/// 1e77 m) or is a stray vertex is refused.
inline constexpr double kMaxMeshCoordinate = 1e7;
/// Smallest extent of a mesh after loading, m (below it the hydrostatics underflow).
inline constexpr double kMinMeshExtent = 1e-3;

struct MeshLoadOptions {
    double scale = 1.0;
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();
    bool expandSymmetry = true;
    /// Merge vertices closer than mergeTolerance times the largest extent of the mesh.
    bool mergeVertices = true;
    double mergeTolerance = 1e-9;
};

enum class MeshFormat { Gdf, Nemoh, StlAscii, StlBinary };

/// What the file said about itself (header values).
struct MeshFileInfo {
    MeshFormat format = MeshFormat::Gdf;
    std::string title;        ///< first line of a .gdf, solid name of an STL
    double ulen = 1.0;        ///< .gdf ULEN (kept for writing; coordinates are dimensional)
    double gravity = 9.80665; ///< .gdf GRAV
    bool symmetricX = false;  ///< ISX = 1 in the file
    bool symmetricY = false;  ///< ISY = 1 (.gdf) or symmetry flag 1 (NEMOH) in the file
    int panelsInFile = 0;     ///< panels (or triangles) listed in the file
};

PanelMesh readGdf(const std::filesystem::path& path, const MeshLoadOptions& options = {},
                  MeshFileInfo* info = nullptr);
PanelMesh readNemoh(const std::filesystem::path& path, const MeshLoadOptions& options = {},
                    MeshFileInfo* info = nullptr);
/// ASCII or binary, recognised from the content (binary when the size is 84 + 50 n).
PanelMesh readStl(const std::filesystem::path& path, const MeshLoadOptions& options = {},
                  MeshFileInfo* info = nullptr);
/// By extension: .gdf, .dat (NEMOH), .stl. Throws FileError for any other extension.
PanelMesh readMesh(const std::filesystem::path& path, const MeshLoadOptions& options = {},
                   MeshFileInfo* info = nullptr);

/// Writes every panel (full mesh, ISX = ISY = 0), 17 significant digits. Triangles repeat
/// their third vertex.
void writeGdf(const PanelMesh& mesh, const std::filesystem::path& path, double ulen = 1.0,
              double gravity = 9.80665);
/// NEMOH mesh, symmetry flag 0, triangles repeat their first vertex as the fourth.
void writeNemoh(const PanelMesh& mesh, const std::filesystem::path& path);
/// STL; quads are split into triangles (0,1,2) and (0,2,3) (the split every Davit integral
/// uses, so volumes are preserved). ASCII uses 17 significant digits; binary stores floats
/// (about 7 digits).
void writeStl(const PanelMesh& mesh, const std::filesystem::path& path, bool binary = false);
/// By extension: .gdf, .dat, .stl (ASCII, full precision).
void writeMesh(const PanelMesh& mesh, const std::filesystem::path& path);

} // namespace davit
