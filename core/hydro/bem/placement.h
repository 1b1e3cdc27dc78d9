#pragma once
// Placement of several bodies in the study frame (core/hydro/bem): the ONE rule that puts a
// boat alongside a ship (placeAlongside, used by the study pipeline and `davit-cli motions`),
// the waterline queries behind it (WaterlinePlan, also used by the gap damping lid), and the
// solver's checks of a placement.
//
// Alongside (placeAlongside): the boat's reference point is put at x = xBoat (study frame =
// ship axes) and at the y for which the smallest lateral distance between the two waterlines,
// taken at every waterline vertex of the boat (turned by its yaw), equals the gap: on the
// starboard side y_b = min over boat vertices q of (y_ship,min(x_b + q_x) − gap − q_y), on the
// port side the mirror image (max, + gap). A boat vertex whose station the ship's waterline
// does not reach does not constrain it; when none is reached InputError. Exact mirror image:
// a ship whose waterline is y-symmetric gives y_b(port) = −y_b(starboard) to rounding.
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
#include <optional>
#include <string>
#include <vector>

namespace davit::bem {

/// The waterline of a wet hull (its WetHull panels' boundary edges on z = 0, mesh/waterline.h
/// waterlineContours) as segments in the horizontal plane of the mesh's frame.
class WaterlinePlan {
public:
    struct Segment {
        Eigen::Vector2d a, b;
    };
    WaterlinePlan() = default;
    /// The waterline of `wetHull`, turned by `yaw` (rad, about z) and moved by `offset` (m).
    explicit WaterlinePlan(const PanelMesh& wetHull, double yaw = 0.0,
                           const Eigen::Vector2d& offset = Eigen::Vector2d::Zero());

    bool empty() const { return m_segments.empty(); }
    const std::vector<Segment>& segments() const { return m_segments; }
    /// Length of each segment, m (same order).
    const std::vector<double>& edgeLengths() const { return m_lengths; }
    /// The outermost y of the waterline at station x: the smallest (starboard) or largest
    /// (port); nullopt where the waterline does not reach x.
    std::optional<double> sideAt(double x, bool starboard) const;
    /// Is the horizontal point p inside the closed waterline (crossing number)?
    bool contains(const Eigen::Vector2d& p) const;

private:
    std::vector<Segment> m_segments;
    std::vector<double> m_lengths;
};

/// The boat's reference point alongside the ship (rule in the header comment): `shipWet` in
/// the study frame, `boatWet` in the boat's body axes (reference point at the origin), the
/// boat turned by `yaw` (rad). Returns (x_b, y_b, 0), m. Throws InputError when a hull has no
/// waterline, the gap is not positive, or the boat is not beside the ship at xBoat.
Eigen::Vector3d placeAlongside(const PanelMesh& shipWet, const PanelMesh& boatWet, bool starboard,
                               double gap, double xBoat, double yaw);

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
