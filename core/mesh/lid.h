#pragma once
// Lids: panels on the interior waterplane z = 0 of a floating body, the standard remedy for
// irregular frequencies of the panel method (the "extended boundary condition" lid). Davit's
// lid lies exactly at z = 0 and SHARES the hull's waterline vertices (every waterline vertex of
// the hull is a lid vertex and the lid has no other boundary vertex): this is the variant that
// stayed free of spurious spikes in other codes (../shared/notes/bem-lessons.md).
//
// Paving (per closed waterline contour): an interior block of quads on stations across x
// (spacing h, the median length of the hull's waterline edges), inset by h from the contour,
// and a band of triangles and quads lofted between the contour and that block. Lid normals
// are +z (vertices counter-clockwise seen from above). Contours that a vertical line cuts more
// than twice are paved by ear clipping of the contour itself (triangles, no interior vertex).
// y-symmetric wet hulls (mirror layout, mesh/mesh_ops.h) get a y-symmetric lid in the same
// layout: the port half is paved against the centreline and mirrored.
//
// Work bound: before paving, the lid's panel count is estimated as the contours' bounding
// area / h²; more than kLidPanelsPerWetPanel × (wet panels) + 1000 is refused with an
// InputError naming the waterplane's size and h (a stray vertex or a unit error, not a hull),
// and so is ear clipping a contour of more than 2000 vertices.
//
// Lids in the input: a hull file that already holds its lid (panels on z = 0 inside the
// waterline, mesh/waterline.h), or a separate lid mesh (BemBodyOptions::lid, e.g. `hydro --lid
// FILE`, a vessel file's "lid"), is used as the lid instead of Davit's own; BemBody says which
// (lidSource, notes). Such a lid must cover the waterplane (its area within 0.1 % of the
// waterplane area of the wet hull, which the divergence theorem makes equal for a lid closing
// the wet surface), must not be degenerate, and should share the waterline vertices (a
// warning when it does not). Asking for no lid (BemBodyOptions::makeLid = false) with a hull
// file that has lid panels is refused: remove them from the file or keep the lid.
//
// BEM-ready body from a hull file and a draft (body axes, normals out of the body):
//     PanelMesh hull = readMesh("frigate.gdf");            // full hull, wet + dry
//     BemBody body = prepareBodyForBem(hull, {.draft = 4.5});
//     body.mesh   : WetHull panels then Lid panels sharing the waterline vertices
//                   (mirror layout [wet half, lid half, wet image, lid image] when symmetric)
//     body.dry    : the DryHull panels (display only)

#include "mesh/panel_mesh.h"
#include "mesh/waterline.h"

#include <string>
#include <vector>

namespace davit {

/// Lid panels (kind Lid, body of the hull) for the waterline of `wetHull` (its WetHull panels;
/// other kinds are ignored). Vertex coordinates on the waterline are bit-identical to the
/// hull's. Throws InputError when the waterline is not closed (open chains that are not the
/// centreline cut of a symmetric half).
PanelMesh makeLid(const PanelMesh& wetHull);

/// Lid panels allowed per wet panel in the paver's work bound (see above).
inline constexpr double kLidPanelsPerWetPanel = 10.0;
/// Largest ratio of a wet hull's extent to its median panel size (sqrt of the median area):
/// beyond it the mesh has a stray vertex or mixed units, and is refused before paving.
inline constexpr double kMaxExtentToPanelRatio = 1e4;

enum class LidSource {
    Generated, ///< paved by Davit
    HullFile,  ///< the lid panels found in the hull file
    LidFile,   ///< BemBodyOptions::lid
    None,      ///< BemBodyOptions::makeLid = false
};

struct BemBodyOptions {
    bool makeLid = true;            ///< false: wet hull only (refused when the hull has a lid)
    const PanelMesh* lid = nullptr; ///< separate lid mesh in the hull file's axes (not owned)
    std::string hullName;           ///< for messages (default: the mesh's name)
    std::string lidName;            ///< for messages (default: the lid mesh's name)
};

struct BemBody {
    PanelMesh mesh;                          ///< WetHull + Lid, shared waterline vertices
    PanelMesh dry;                           ///< DryHull panels
    std::vector<WaterlineContour> waterline; ///< contours (indices into mesh)
    bool symmetricY = false;                 ///< mesh is in the exact mirror layout
    LidSource lidSource = LidSource::Generated;
    std::vector<std::string> notes; ///< what was done ("... lid panels: used as the lid")
    std::vector<std::string> warnings;
};

/// Positions (mesh/waterline.h), clips at z = 0, checks the wetted surface (extent against
/// panel size, positive volume) and adds the lid: the hull file's own, the lid mesh given, or
/// Davit's. Throws InputError for the cases above.
BemBody prepareBodyForBem(const PanelMesh& hull, const HullPosition& position = {},
                          const BemBodyOptions& options = {});

/// "generated by Davit", "from the hull file", "from the lid file", "none".
const char* toString(LidSource source);

/// Wet hull (WetHull panels of an already clipped mesh) plus lid with shared vertices.
PanelMesh addLid(const PanelMesh& wetHull);

} // namespace davit
