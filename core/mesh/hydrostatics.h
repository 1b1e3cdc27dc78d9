#pragma once
// Hydrostatics and mass properties about the reference point (the origin of body axes, on
// the calm waterline z = 0; conventions.md: x forward, y port, z up). SI units.
//
// Integrals: over the wetted hull S (the WetHull panels, normals out of the body) closed by
// the waterplane WP at z = 0 (normal +z). By the divergence theorem, with every panel split
// into the triangles (0,1,2), (0,2,3) and integrated exactly (linear and quadratic functions
// on flat triangles):
//   volume   V = ∮ x n_x dS = ∮ y n_y dS = ∮ z n_z dS (WP adds nothing to any of them), their
//            spread (max - min) / mean is the closure measure (0 for a closed wetted surface);
//   buoyancy x_B = ∮ x² n_x dS / 2V, y_B = ∮ y² n_y dS / 2V, z_B = ∮ z² n_z dS / 2V;
//   waterplane ∫_WP f dA = -∫_S f n_z dS for f = 1, x, y, x², y², xy (∮ f n_z dS = 0 when f
//            does not depend on z), so no lid panels are needed.
// Stiffness C (6x6, modes surge..yaw about the reference point), WAMIT convention (WAMIT User
// Manual v7, §3.1 "Hydrostatic data", eq. 3.1–3.3), with m the body mass and (x_G, y_G, z_G)
// its centre of gravity:
//   C33 = ρg Awp,  C34 = C43 = ρg ∫y dA,  C35 = C53 = -ρg ∫x dA,
//   C44 = ρg(∫y² dA + V z_B) - m g z_G,  C55 = ρg(∫x² dA + V z_B) - m g z_G,
//   C45 = C54 = -ρg ∫xy dA,  C46 = -ρg V x_B + m g x_G,  C56 = -ρg V y_B + m g y_G,
// all others 0 (C64 = C65 = 0: the matrix is not symmetric when the CoG and CoB are not
// on one vertical).
// Metacentric heights: GM_T = z_B + I_T / V - z_G, I_T = ∫y² dA - Awp y_F², and likewise
// GM_L with x; for a free-floating body (m = ρV, x_G = x_B) C44 = ρgV·GM_T when y_F = 0.

#include "mesh/panel_mesh.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace davit {

struct Hydrostatics {
    double volumeX = 0, volumeY = 0, volumeZ = 0; ///< the three volume integrals, m³
    double volume = 0;                            ///< their mean, m³
    double closureError =
        0; ///< (max - min) / |mean| of the three volumes (inf: mean 0, spread > 0)
    Eigen::Vector3d centreOfBuoyancy = Eigen::Vector3d::Zero();   ///< m, body axes
    double wettedArea = 0;                                        ///< m²
    double waterplaneArea = 0;                                    ///< Awp, m²
    Eigen::Vector2d waterplaneCentroid = Eigen::Vector2d::Zero(); ///< (x_F, y_F), m
    double sx = 0, sy = 0;                                        ///< ∫x dA, ∫y dA over WP, m³
    double sxx = 0, syy = 0, sxy = 0; ///< ∫x² dA, ∫y² dA, ∫xy dA over WP, m⁴
    double bmT = 0, bmL = 0;          ///< I_T/V, I_L/V (about the centroid of WP), m
    Eigen::Vector3d lower = Eigen::Vector3d::Zero(),
                    upper = Eigen::Vector3d::Zero(); ///< wet bounds
};

/// Hydrostatics of the WetHull panels of `mesh` (any other panel kind is ignored). Throws
/// InputError when there are no wet panels, or when an integral is not finite (coordinates so
/// large that their 4th power overflows: a unit error).
Hydrostatics computeHydrostatics(const PanelMesh& mesh);

/// Transverse and longitudinal metacentric heights for a CoG height zG (m, above the
/// waterline; negative below).
double metacentricHeightT(const Hydrostatics& h, double zG);
double metacentricHeightL(const Hydrostatics& h, double zG);

/// Rigid-body mass properties: mass (kg), centre of gravity (m, body axes), inertia tensor
/// about the CoG (kg m², body axes).
struct MassProperties {
    double mass = 0;
    Eigen::Vector3d cog = Eigen::Vector3d::Zero();
    Eigen::Matrix3d inertiaAtCog = Eigen::Matrix3d::Zero();
};

/// Mass properties from radii of gyration about axes through the CoG parallel to x, y, z (m):
/// Ixx = m rxx², Iyy = m ryy², Izz = m rzz², no products of inertia.
MassProperties massFromGyradii(double mass, const Eigen::Vector3d& cog, double rxx, double ryy,
                               double rzz);

/// Displacement mass ρV with the CoG above the centre of buoyancy at height zG.
MassProperties massFromDisplacement(const Hydrostatics& h, double rho, double zG, double rxx,
                                    double ryy, double rzz);

/// Rigid-body mass matrix about the reference point (origin), modes surge..yaw:
///   M = [ m I        -m [r_G]× ]      [a]× b = a × b,
///       [ m [r_G]×    I_O      ],     I_O = I_G + m (|r_G|² I - r_G r_Gᵀ).
/// E.g. M15 = m z_G, M24 = -m z_G, M16 = -m y_G, M26 = m x_G (WAMIT's mass matrix).
Eigen::Matrix<double, 6, 6> rigidBodyMassMatrix(const MassProperties& mp);

/// The hydrostatic-gravitational stiffness matrix above. rho kg/m³, g m/s².
Eigen::Matrix<double, 6, 6> hydrostaticStiffness(const Hydrostatics& h, const MassProperties& mp,
                                                 double rho, double g);

} // namespace davit
