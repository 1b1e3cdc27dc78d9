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

#include "mesh/panel_mesh.h"

#include <filesystem>
#include <string>

namespace davit {

PanelMesh makeHemisphere(double radius, int wetPanels = 1000);
PanelMesh makeCylinder(double radius, double draft, double freeboard, int wetPanels = 600);
PanelMesh makeBox(double length, double beam, double draft, double freeboard, int wetPanels = 600);

struct WigleyParameters {
    double length = 100.0, beam = 10.0, draft = 6.25; ///< Wigley I: L/B = 10, B/T = 1.6
    double c1 = 0.2, c2 = 0.0, c3 = 1.0;
    double freeboard = 3.0;
};
PanelMesh makeWigley(const WigleyParameters& p = {}, int wetPanels = 1000);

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
};
PanelMesh makeFrigate(int wetPanels = 1400, const DemoHullParameters& p = {});
PanelMesh makeRhib(int wetPanels = 400, const DemoHullParameters& p = {});

} // namespace davit
