#pragma once
// Large-angle transverse stability of a panelled hull: the righting lever GZ(φ) from clipping
// the CLOSED hull (wet + dry panels; lids are ignored) at heel angles φ, at constant
// displacement (free sinkage) and fixed trim.
//
// Frame (conventions.md, mesh/waterline.h): the hull is given in its floating position, body
// axes, calm waterline z = 0 (e.g. positionHull() of the vessel's draft/trim/heel). A heel φ
// (rad, positive = starboard down) rotates it by Rx(φ) about the x axis through the origin;
// then the hull is moved vertically by the sinkage dz that restores the upright displaced
// volume V₀ (Newton on V(dz) with dV/dz = −A_wp, to `volumeTolerance` relative). Trim is held
// (free trim is not modelled: the heeled centre of buoyancy may move along x).
//   GZ(φ) = y_G(φ) − y_B(φ),   y_G(φ) = (Rx(φ) G)_y = y_G cos φ − z_G sin φ,
// positive when the hull rights itself; the righting moment about +x is M = −ρ g V₀ GZ(φ)
// (the roll moment of buoyancy ρgV₀ at B and weight at G, m = ρV₀). For small φ,
// GZ ≈ GM_T sin φ (GM_T of mesh/hydrostatics.h). A wall-sided hull has, before the deck edge
// immerses or the bilge emerges, GZ = sin φ (GM + ½ BM tan² φ) (e.g. Rawson & Tupper, Basic
// Ship Theory, §4).
// The hull must be closed where the heeled waterline cuts it: the three volume integrals of
// the clipped hull agreeing (mesh/hydrostatics.h closureError) is checked at every angle;
// above 1e-6 the result carries a warning naming the angle (open deck, missing transom).
// Errors: InputError for a hull without panels or volume, heel angles not ascending or
// beyond ±π/2 (a wall-sided formula and the table both end there), a sinkage that does not
// converge (NumericalError, naming the angle).

#include "mesh/panel_mesh.h"

#include <Eigen/Core>

#include <limits>
#include <string>
#include <vector>

namespace davit {

struct GzCurve {
    std::vector<double> heel;    ///< φ, rad, ascending
    std::vector<double> gz;      ///< m
    std::vector<double> sinkage; ///< dz applied at each angle, m (negative = deeper)
    double volume = 0.0;         ///< V₀, m³
    Eigen::Vector3d centreOfGravity = Eigen::Vector3d::Zero(); ///< G, body axes, m
    /// dGZ/dφ at φ = 0, m/rad: the upright GM_T = z_B + BM_T − z_G (mesh/hydrostatics.h),
    /// used as the interpolant's slope at the node φ = 0 (the three-point slope there would be
    /// off by O(Δφ²) relative, 3e-4 for 1° steps). NaN: none (table without φ = 0).
    double uprightSlope = std::numeric_limits<double>::quiet_NaN();
    std::vector<std::string> warnings;

    /// GZ(φ) by piecewise-cubic Hermite interpolation with the slopes of the three-point
    /// formula (C¹; exact for quadratics). Throws InputError outside the table.
    double evaluate(double phi) const;
    /// dGZ/dφ of the same interpolant (m/rad). Throws InputError outside the table.
    double derivative(double phi) const;
    double minHeel() const { return heel.front(); }
    double maxHeel() const { return heel.back(); }
};

struct GzOptions {
    double volumeTolerance = 1e-10; ///< relative
    int maxIterations = 50;
};

/// GZ at each heel angle (ascending, |φ| < π/2; at least 2) of `hull` with centre of gravity
/// `cog` (body axes, m).
GzCurve computeGzCurve(const PanelMesh& hull, const Eigen::Vector3d& cog,
                       const std::vector<double>& heels, const GzOptions& options = {});

/// Evenly spaced angles −φmax .. φmax with step Δφ (rad): a symmetric table for computeGzCurve.
std::vector<double> symmetricHeelAngles(double maxHeel, double step);

} // namespace davit
