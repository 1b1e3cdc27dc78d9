#pragma once
// Positioning a hull in the calm water and splitting it at the waterline z = 0.
//
// Frame and signs (conventions.md): body axes x forward, y to port, z up, origin at the
// reference point. Positioning maps body coordinates to the calm-water frame by
//   x_w = R (x_b + (0, 0, dz)),   R = Ry(trim) Rx(heel)
// i.e. first the hull is raised or lowered by dz so that the waterline in upright trim is at
// z = 0 (dz = -draft - z_keel, z_keel = lowest z of the hull, when a draft is given;
// dz = 0 when not: the file's z = 0 is then the waterline), then heeled and trimmed about
// the origin. Positive heel (right-hand rotation about +x) lowers the starboard side (y < 0);
// positive trim (right-hand about +y) lowers the bow (x > 0). Angles in radians.
//
// Clipping splits every panel that crosses z = 0 exactly there: the intersection of an edge
// with z = 0 is computed once (from its wet end) and shared by both panels of the edge, with
// z set to exactly 0. The pieces below z = 0 are WetHull, those above DryHull; a piece with
// three corners is a triangle, four a quad, five a quad plus a triangle; a quad whose corners
// alternate above/below is first split into two triangles. Vertices within the snap
// tolerance of z = 0 are moved onto it. Lid panels pass through unchanged.
// Lids in the file: a panel whose corners all lie within the lid tolerance of z = 0 is put
// exactly on z = 0; if its centroid lies inside the waterline of the other wet panels it is
// a lid panel (a WAMIT .gdf with its interior free-surface panels, a hull closed at the
// waterline): it becomes PanelKind::Lid with normal +z whatever its orientation in the file
// (vertex order reversed, first vertex kept, so mirror layouts stay), and is never treated as
// hull. Only panels tagged WetHull (as every reader tags them) are candidates: a generator's
// deck, tagged DryHull, stays a deck. Flat panels outside the waterline keep the wet/dry rule
// of their normal. How many lid panels a mesh has: count(PanelKind::Lid).
// Positioning refuses a draft that is not positive or larger than the hull's height.
// y-symmetry: a mirror-laid-out mesh (mesh/mesh_ops.h) clipped without heel stays
// mirror-laid-out with exact mirror pairs (the port half is clipped and mirrored).

#include "mesh/panel_mesh.h"

#include <limits>
#include <utility>
#include <vector>

namespace davit {

struct HullPosition {
    /// Depth of the waterline above the lowest point of the hull (m); NaN = keep the file's
    /// z = 0 as the waterline.
    double draft = std::numeric_limits<double>::quiet_NaN();
    double trimRad = 0.0; ///< positive bow down
    double heelRad = 0.0; ///< positive starboard down
};

/// The rigidly moved hull (all panels keep their kind). Throws InputError for a draft that is
/// not positive or larger than the hull's height (keel to the top of the mesh).
PanelMesh positionHull(const PanelMesh& hull, const HullPosition& position);

/// The transform x_w = R x + t that positionHull applies to `hull` (so that another mesh in
/// the same axes, such as a separate lid file, can be moved with it).
std::pair<Eigen::Matrix3d, Eigen::Vector3d> hullTransform(const PanelMesh& hull,
                                                          const HullPosition& position);

struct ClipOptions {
    /// Vertices with |z| <= snapTolerance * (largest extent) are put on z = 0.
    double snapTolerance = 1e-9;
    /// Panels with every corner within lidTolerance * (largest extent) of z = 0 are put on it
    /// (lid candidates).
    double lidTolerance = 1e-6;
};

/// Splits at z = 0 and tags WetHull / DryHull (see above). Body indices are kept.
PanelMesh clipAtWaterline(const PanelMesh& mesh, const ClipOptions& options = {});

/// positionHull then clipAtWaterline.
PanelMesh positionAndClip(const PanelMesh& hull, const HullPosition& position,
                          const ClipOptions& options = {});

/// A waterline polyline: vertex indices into the mesh it was extracted from, counter-
/// clockwise seen from above (so a lid following it has normal +z). `closed` loops return
/// to their first vertex (not repeated); open chains are what a half hull has.
struct WaterlineContour {
    std::vector<int> vertices;
    std::vector<Eigen::Vector3d> points;
    bool closed = false;
    double length = 0.0; ///< m
    double area = 0.0;   ///< enclosed area (shoelace, closed loops only), m²
};

/// Waterline contours of the WetHull panels: their boundary edges with both ends within
/// `tolerance` (m) of z = 0, chained. Several contours for several bodies or hulls.
std::vector<WaterlineContour> waterlineContours(const PanelMesh& mesh, double tolerance = 0.0);

} // namespace davit
