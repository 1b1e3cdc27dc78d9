#pragma once
// Placement checks of several bodies in the study frame (core/hydro/bem).
//
// Touching: wet panels of two bodies lying on each other (opposite normals, within 1e-3 of
// their size, footprints overlapping: coincident facing walls, no water between them) are an
// InputError naming both, the place and how to mesh it.
// Overlap: a body's wet panel centroid inside another body is an InputError naming both.
// "Inside" is decided by the solid angle that the other body's wet hull closed by its mirror
// image about z = 0 subtends (4π inside, 0 outside; Van Oosterom & Strackee 1983 triangle
// formula), so hulls without a lid or deck are handled.
// Gap: when the closest pair of panel centroids of two bodies is nearer than the larger of the
// two panels' sizes (√area), a warning advises refining the meshes near the gap.

#include "mesh/panel_mesh.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace davit::bem {

struct PlacedHull {
    std::string name;
    PanelMesh wetHull; ///< WetHull panels only, already placed in the study frame
};

/// Solid angle (sr, sign by orientation) of the wet hull closed by its z = 0 mirror image,
/// seen from x: ±4π inside, 0 outside, ±2π on the surface.
double closedHullSolidAngle(const PanelMesh& wetHull, const Eigen::Vector3d& x);

/// True when x (z <= 0) lies inside the wet hull closed by its mirror image.
bool insideHull(const PanelMesh& wetHull, const Eigen::Vector3d& x);

/// Throws InputError when two bodies overlap; returns warnings (narrow gaps).
std::vector<std::string> checkPlacement(const std::vector<PlacedHull>& bodies);

// Gap damping lid panels (HydroOptions::gapDamping). Choice: a strip of the calm free surface
// z = 0 between the FACING waterlines of each pair of bodies, in the pair's gap frame: n is
// the direction from body a's waterline point nearest to body b to b's nearest point, t the
// horizontal direction with (t, n, z) right-handed. At a station t the strip runs across the
// gap from n_a(t) = the largest n of a's waterline polygon on that station to n_b(t) = the
// smallest n of b's; it covers the stations where both waterlines exist and the local gap
// width n_b − n_a is at most `maxWidth`. Stations are every facing waterline vertex of either
// body (so the strip follows both piecewise-linear waterlines exactly) plus subdivisions to
// at most `panelSize`; across, a uniform division into ceil(max width / panelSize) >= 2
// panels. Panels are quads (normal +z) on z = 0.

struct GapLidOptions {
    /// Largest local gap width covered, m; 0 = the smaller of the two waterplanes' extents
    /// across the gap (e.g. the RHIB's waterline beam beside a frigate).
    double maxWidth = 0.0;
    /// Target panel size, m; 0 = the smaller median waterline edge length of the pair.
    double panelSize = 0.0;
};

struct GapLidPanel {
    std::array<Eigen::Vector3d, 4> corners; ///< counter-clockwise seen from above, z = 0
    int bodyA = 0, bodyB = 0;               ///< the pair whose gap it lies in
};

/// Gap lid panels for every pair of bodies that has a gap (empty for one body). Pairs with no
/// facing stations within maxWidth give a warning naming both and no panels.
std::vector<GapLidPanel> gapLidPanels(const std::vector<PlacedHull>& bodies,
                                      const GapLidOptions& options,
                                      std::vector<std::string>& warnings);

} // namespace davit::bem
