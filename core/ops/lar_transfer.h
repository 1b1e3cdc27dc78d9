#pragma once
// Stage 1 of the launch-and-recovery statistics: complex transfer functions of the nine
// parameters (lar_parameters.h) per (configuration, speed, heading, ω), from the vessels'
// motions. This stage is computed once per hydrodynamic/motion solution and KEPT; changing the
// sea state, the spreading, the statistic or the limits only re-runs stage 2
// (lar_statistics.h), which is a few dot products per cell.
//
// Conventions (conventions.md): study frame = ship axes (x forward, y port, z up); time factor
// e^{iωe t} in the frame moving with the ship; every complex amplitude is per unit incident wave
// amplitude with its phase relative to the incident wave elevation at the study origin
// (an elevation e^{−ik(x cos μ + y sin μ)} at (x, y)); μ is the relative sea direction.
//
// The input is plain data, independent of core/motion's types, so the study pipeline fills it:
//   - grids: speeds U (m/s, >= 0), headings μ (rad), wave frequencies ω (rad/s, ascending, > 0),
//     optional wavenumbers k(ω) (rad/m; empty = deep water k = ω²/g);
//   - geometry: reference points of both vessels in the study frame, their yaw, the crane tip P
//     in ship axes (relative to the ship reference point), the lifting point Q in boat axes
//     (relative to the boat reference point);
//   - per configuration and per cell (speed, heading, ω): the ship's and the boat's 6-DOF RAO
//     ξ = (ξ1..ξ6) = (surge, sway, heave in m/m; roll, pitch, yaw in rad/m) about the vessel's
//     reference point along the STUDY axes, and the complex free-surface elevation η(P) directly
//     below P (incident + diffracted + radiated of every vessel of that configuration, m/m).
//     "alone" holds the ship from the ship-only solution, the boat from the boat-only solution
//     (phases referred to the study origin, e.g. with incidentElevation()) and η(P) of the
//     ship-only solution; "interaction" holds the coupled two-body solution.
//
// Parameters, with s(p) = ξ_t + ξ_r × (p − o) (o the vessel's reference point, study axes),
// ωe = ω − k U cos μ, and the time derivative in the moving frame d/dt = iωe:
//   1 crane_tip_vertical_acceleration          −ωe² s_z(P)
//   2 crane_tip_vertical_velocity_rel_surface  iωe (s_z(P) − η(P))
//   3 boat_vertical_acceleration               −ωe² s_z(Q)
//   4 relative_vertical_velocity               iωe (s_z(P) − s_z(Q))
//   5 relative_lateral_velocity                iωe (s_y(P) − s_y(Q))
//   6 relative_vertical_displacement           s_z(P) − s_z(Q)
//   7 relative_lateral_displacement            s_y(P) − s_y(Q)
//   8 boat_roll                                ξ_r(boat) · x̂_boat (roll about the boat's own
//                                              x axis: ξ4 cos ψ_b + ξ5 sin ψ_b, ψ_b its yaw)
//   9 ship_roll                                ξ_r(ship) · x̂_ship
// Lateral means along the study y axis. The displacements are those of the material points P
// and Q (the mean separation of P and Q does not enter). Units SI, roll in rad.

#include "ops/lar_parameters.h"

#include <Eigen/Core>

#include <array>
#include <complex>
#include <cstdint>
#include <vector>

namespace davit {

using Complex = std::complex<double>;
using Vector6cd = Eigen::Matrix<Complex, 6, 1>;

struct LarGeometry {
    Eigen::Vector3d shipReference = Eigen::Vector3d::Zero(); ///< study frame, m
    double shipYaw = 0.0;                                    ///< rad (0: ship axes = study)
    Eigen::Vector3d boatReference = Eigen::Vector3d::Zero(); ///< study frame, m
    double boatYaw = 0.0;                                    ///< rad, boat x from study x
    Eigen::Vector3d craneTip = Eigen::Vector3d::Zero();      ///< P, ship axes, m
    Eigen::Vector3d liftingPoint = Eigen::Vector3d::Zero();  ///< Q, boat axes, m

    /// P − o_ship along the study axes.
    Eigen::Vector3d craneTipArm() const;
    /// Q − o_boat along the study axes.
    Eigen::Vector3d liftingPointArm() const;
    /// P and Q in the study frame.
    Eigen::Vector3d craneTipInStudy() const { return shipReference + craneTipArm(); }
    Eigen::Vector3d liftingPointInStudy() const { return boatReference + liftingPointArm(); }
};

/// Motions of one configuration, each vector of size nSpeeds·nHeadings·nOmegas in the order of
/// LarInput::cell().
struct LarMotionSet {
    std::vector<Vector6cd> ship;
    std::vector<Vector6cd> boat;
    std::vector<Complex> surfaceElevationAtP;
    /// MotionFlag bits per cell (ops/cell_flags.h); empty = no doubts recorded.
    std::vector<std::uint8_t> flags;
};

struct LarInput {
    std::vector<double> speeds;      ///< m/s
    std::vector<double> headings;    ///< rad
    std::vector<double> omegas;      ///< rad/s, strictly ascending
    std::vector<double> wavenumbers; ///< rad/m per ω; empty: deep water ω²/g
    double g = 9.80665;
    LarGeometry geometry;
    std::array<LarMotionSet, kConfigurationCount> motions; ///< [index(Configuration)]

    int nSpeeds() const { return static_cast<int>(speeds.size()); }
    int nHeadings() const { return static_cast<int>(headings.size()); }
    int nOmegas() const { return static_cast<int>(omegas.size()); }
    std::size_t nCells() const { return speeds.size() * headings.size() * omegas.size(); }
    /// Flat index of (speed, heading, ω): (iSpeed·nHeadings + iHeading)·nOmegas + iOmega.
    std::size_t cell(int iSpeed, int iHeading, int iOmega) const
    {
        return (static_cast<std::size_t>(iSpeed) * headings.size() + iHeading) * omegas.size() +
               iOmega;
    }
    /// Sizes every motion vector to nCells() (zeros).
    void allocate();
    /// Throws InputError naming the first inconsistency (sizes, ordering, non-finite grids or
    /// geometry). NaN motions are allowed: they mark failed frequencies and propagate.
    void validate() const;
    LarMotionSet& set(Configuration c) { return motions[index(c)]; }
    const LarMotionSet& set(Configuration c) const { return motions[index(c)]; }
};

/// Complex amplitude of the incident wave elevation at (x, y) in the study frame per unit
/// amplitude at the origin: e^{−ik(x cos μ + y sin μ)}. Multiply a single-body RAO computed with
/// its phase referred to its own origin by this (at that origin) to refer it to the study origin.
Complex incidentElevation(double k, double x, double y, double mu);

/// Stage-1 result: complex transfer functions of the nine parameters (SI, roll in rad) per
/// configuration and cell, plus ωe and |H|² ready for the moments.
struct LarTransferFunctions {
    std::vector<double> speeds, headings, omegas;
    std::vector<double> omegaE; ///< per cell, rad/s
    std::array<std::array<std::vector<Complex>, kLarParameterCount>, kConfigurationCount> values;
    std::array<std::array<std::vector<double>, kLarParameterCount>, kConfigurationCount> absH2;
    /// MotionFlag bits per cell and configuration (copied from LarMotionSet::flags; zeros when
    /// none were recorded).
    std::array<std::vector<std::uint8_t>, kConfigurationCount> motionFlags;

    int nSpeeds() const { return static_cast<int>(speeds.size()); }
    int nHeadings() const { return static_cast<int>(headings.size()); }
    int nOmegas() const { return static_cast<int>(omegas.size()); }
    std::size_t cell(int iSpeed, int iHeading, int iOmega) const
    {
        return (static_cast<std::size_t>(iSpeed) * headings.size() + iHeading) * omegas.size() +
               iOmega;
    }
    const Complex& at(Configuration c, LarParameter p, int iSpeed, int iHeading, int iOmega) const
    {
        return values[index(c)][index(p)][cell(iSpeed, iHeading, iOmega)];
    }
};

/// Stage 1. Throws InputError (LarInput::validate). NaN motions (a failed frequency) propagate
/// as NaN transfer functions.
LarTransferFunctions computeLarTransferFunctions(const LarInput& input);

} // namespace davit
