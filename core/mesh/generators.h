#pragma once
// Parametric hulls. Every generator returns a CLOSED full hull (wet and dry parts, body axes
// of conventions.md: origin on the calm waterline at the reference point, x forward, y port,
// z up, normals out of the body), panelled so that the design waterline z = 0 is a row of
// vertices. All panels are tagged WetHull/DryHull already (clipAtWaterline() keeps them).
// The meshes are y-symmetric in the exact mirror layout of mesh/mesh_ops.h: panels [0, n)
// are the port half (y >= 0), panels [n, 2n) their mirror images, coordinates bit-exact.
// `wetPanels` is the approximate number of wet panels wanted (both sides together).
//
// - hemisphere: bowl of radius R below z = 0 (latitude-longitude quads, triangles at the pole)
//   closed by a flat deck at z = 0. Closed form: V = 2/3 π R³ (faceting makes it slightly less).
// - cylinder: vertical circular cylinder, radius R, draft T, freeboard F; the cross-section is
//   a regular polygon with n corners (exact V = n/2 R² sin(2π/n) T).
// - box: L x B x T (+ freeboard F), V = L B T exactly.
// - wigley: 2y/B = (1-ζ²)(1-ξ²)(1+c1ξ²+c2ξ⁴) + c3ζ²(1-ζ⁸)(1-ξ²)⁴, ξ = 2x/L, ζ = z/T
//   (Journée 1992, Wigley I: c1 = 0.2, c2 = 0, c3 = 1), vertical sides above the waterline.
// - s175: the S175 container ship offsets (ShipX .mgf, resources/hulls/s175/, MIT licence),
//   Lpp 175 m, at the draft T (9.5 m design) measured from the baseline; the file's x
//   (positive aft) is mirrored so that the bow points to +x.
// - frigate, rhib: the demo vessels of the bundled study; particulars in
//   resources/hulls/README.md. Their displacement is matched exactly (to rounding) by
//   scaling the depth of the wet part of the hull.
//
// Grading toward a gap (box, Wigley, frigate, RHIB; GapGrading below): a hull meant to lie
// alongside another (the frigate with its boat) needs panels smaller than the gap on the side
// facing it, or the panel method misrepresents the flow in the gap (bem::checkPlacement warns
// when the closest panel centroids of two bodies are nearer than the larger panel's size). The
// grading refines a band of the hull on BOTH sides (the mesh stays exactly y-symmetric, so the
// hull alone is still solved with its mirror plane) and grows the panels smoothly away from it.
// `wetPanels` keeps its meaning: the size of the panels far from the band (bulk mesh).

#include "mesh/panel_mesh.h"

#include <filesystem>
#include <optional>
#include <string>

namespace davit {

/// Grading of a ship-like hull toward a side-by-side gap. Fine zone: |x − centreX| <=
/// halfLength and −depth <= z <= 0 (body axes, m), on both sides of the hull. There the station
/// spacing along x and the steps along each section (arc length) are at most panelSize, so a
/// panel's √area is at most panelSize up to the hull's longitudinal slope (√(1 + (dy/dx)²)).
/// Away from the zone the wanted size is h = min(h_bulk, panelSize + ln(growth) · d), d the
/// distance (m, in x and z) from the zone: neighbouring steps grow by at most the factor
/// `growth`, up to the size of the ungraded mesh of the same `wetPanels` (h_bulk: station spacing
/// L / n_x along x, wet girth / n_wet along each section). Stations whose rows differ in number
/// are joined by a strip of quads and triangles (no hanging vertices; the waterline z = 0 and
/// the corners stay rows). The dry part keeps the bulk rows (it is not in the panel method).
/// panelSize = 0: no grading, the mesh is bit-identical to the generator without it.
/// Throws InputError for a parameter out of range (panelSize < 0, halfLength or depth < 0,
/// growth outside (1, 2]) or a grading that would give more than 20 000 stations.
struct GapGrading {
    double panelSize = 0.0;  ///< m; 0 = no grading
    double centreX = 0.0;    ///< m, x of the band's centre (e.g. the crane tip)
    double halfLength = 7.5; ///< m, half length of the band along x
    double depth = 1.0;      ///< m, fine from the waterline down to z = −depth
    double growth = 1.5;     ///< largest ratio of neighbouring steps, 1 < growth <= 2
};

/// The demo frigate's grading (resources/hulls/frigate.gdf): 0.6 m panels over |x| <= 7.5 m
/// (the crane tip is at x = 0; the 9.35 m RHIB with 2.8 m to spare either way) down to 1 m
/// below the waterline (1.5 boat drafts), growth 1.5. Reasons in docs/validation.md ("Demo
/// pair meshes graded toward the gap").
GapGrading demoFrigateGrading();

PanelMesh makeHemisphere(double radius, int wetPanels = 1000);
PanelMesh makeCylinder(double radius, double draft, double freeboard, int wetPanels = 600);
PanelMesh makeBox(double length, double beam, double draft, double freeboard, int wetPanels = 600,
                  const GapGrading& grading = {});

struct WigleyParameters {
    double length = 100.0, beam = 10.0, draft = 6.25; ///< Wigley I: L/B = 10, B/T = 1.6
    double c1 = 0.2, c2 = 0.0, c3 = 1.0;
    double freeboard = 3.0;
};
PanelMesh makeWigley(const WigleyParameters& p = {}, int wetPanels = 1000,
                     const GapGrading& grading = {});

/// S175 from a ShipX .mgf offsets file (default: resources/hulls/s175/...mgf).
/// `draft` is measured from the baseline of the offsets.
PanelMesh makeS175(double draft = 9.5, int wetPanels = 1500,
                   const std::filesystem::path& offsets = {});

/// Offsets parsed from a ShipX .mgf: stations (x from midship, points (half-breadth, z above
/// the baseline)). Throws FileError naming the line on bad input.
struct ShipOffsets {
    std::string name;
    double lpp = 0;
    struct Station {
        double x;
        std::vector<Eigen::Vector2d> points; ///< (y, z), as listed
    };
    std::vector<Station> stations; ///< sorted by x
};
ShipOffsets readMgf(const std::filesystem::path& path);

/// Demo vessels: displacement (kg, in water of density rho) is met exactly.
struct DemoHullParameters {
    double displacement = 0; ///< kg; 0 = the demo value (frigate 3 713 000, RHIB 7 242)
    double rho = 1025.0;
    /// Grading toward the gap; unset = the demo mesh's (frigate: demoFrigateGrading(), RHIB:
    /// none, its 0.2-0.4 m panels are already well below the gap); GapGrading{} = ungraded.
    std::optional<GapGrading> grading;
};
PanelMesh makeFrigate(int wetPanels = 1400, const DemoHullParameters& p = {});
PanelMesh makeRhib(int wetPanels = 400, const DemoHullParameters& p = {});

} // namespace davit
