#pragma once
// The panel-method solver for N >= 1 bodies (core/hydro/bem). Zero forward speed, deep water
// or a flat sea floor at depth h (HydroOptions::depth), e^{iωt}, potential (Green's second
// identity) formulation with waterplane lids against irregular frequencies. Conventions:
// ../shared/conventions.md; outputs: hydro/hydro_result.h.
//
// Finite depth (HydroOptions::depth = h < ∞): the Green function of green/finite_depth_green.h
// (its floor image 1/r₂ with the frequency-independent Rankine part, one FiniteDepthGreen per
// frequency, the deep-water function above Kh = 200: bem/kernels.h); incident waves
// φ_I = (i g/ω₀) cosh k(z+h)/cosh kh e^{−ik(x cos μ + y sin μ)} with k tanh kh = ω₀²/g.
// The limits at finite depth (docs/validation.md, "Finite depth in the solver"):
//   ω -> 0: G has no limit; the solver solves the rigid-lid channel problem with
//     G0 = 1/r + 1/r₁ + 1/r₂ + W0 (W0 the K = 0 regular part of finite_depth_green.h, gauge
//     −(2/h) ln(R/h) far away). For K -> 0, W(K) = W0 + c(K) + o(1) with the constant
//     c(K) = −(2/h)[ln(k0h/2) + γ] − iπ/h, which shifts the potential of a body condition of
//     net flux Q = ∫σ dS by −cQ/(4π); hence, with Q_j = ∫ n_j dS (heave −A_wp, roll −∫y dA,
//     pitch ∫x dA over each body's waterplane),
//       A(ω) = A(0) − (ρ/(2πh)) [ln(k0h/2) + γ] Q Qᵀ + o(1),   B(ω) = ρω Q Qᵀ/(4h) + o(ω),
//     and HydroDatabase::addedMassZero holds the regular part A(0) (finite; heave, roll and
//     pitch entries of the true A(ω) diverge like −ln ω where Q ≠ 0), the K = 0 scattering
//     likewise (its right-hand side's flux). Modes and right-hand sides without net flux
//     (surge, sway, yaw) have a true limit, which A(0) is.
//   ω -> ∞: φ = 0 on z = 0 and ∂φ/∂z = 0 on z = −h, G∞ by the images of
//     green/strip_images.h.
// The mesh is checked against the floor: a wet or lid vertex below z = −h is an InputError
// naming the panel, and so is a downward-facing panel touching the floor (the keel on the
// floor: no fluid under it); walls standing on the floor (bottom-mounted bodies, meshed
// without their bottom) are allowed; a keel clearance smaller than the panel size is a warning.

#include "base/feedback.h"
#include "hydro/hydro_result.h"
#include "mesh/panel_mesh.h"

#include <Eigen/Core>

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace davit {

/// One body of the problem. The mesh is in the body's own axes (origin = reference point on
/// the calm waterline, x forward, z up) and holds its WetHull panels and, if lids are used,
/// its Lid panels (DryHull panels are ignored). The placement moves it into the study frame:
/// x_study = Rz(yaw) x_body + position (position.z is normally 0).
struct HydroBody {
    std::string name;
    PanelMesh mesh;
    Eigen::Vector3d position = Eigen::Vector3d::Zero(); ///< m, study frame
    double yaw = 0.0;                                   ///< rad, about +z
};

struct HydroOptions {
    std::vector<double> omegas;   ///< rad/s, > 0
    std::vector<double> headings; ///< rad, relative sea direction μ
    double rho = 1025.0;
    double g = 9.80665;
    /// Water depth h (m, > 0), sea floor z = −h in the study frame; +∞ (default): deep water.
    double depth = std::numeric_limits<double>::infinity();
    bool useLids = true; ///< false: plain equation (irregular frequencies appear)
    bool useSymmetry =
        true; ///< exploit y = 0 / x = 0 mirror symmetry when the whole problem has it
    bool computeLimits = true; ///< A(0) and A(∞)
    /// Points on the calm free surface (study frame) where elevation is returned.
    std::vector<Eigen::Vector3d> fieldPoints;
    /// Points in the fluid (study frame, z <= 0, also below the surface) where the potential
    /// and the fluid velocity ∇φ are returned (HydroFrequencyResult::*Potential, *Velocity).
    std::vector<Eigen::Vector3d> velocityPoints;
    /// Encounter-frequency scattering (forward speed, hydro_result.h ScatteringSet): the
    /// incident waves (direction, own wave frequency ω₀) to scatter with the free-surface
    /// condition of each solved frequency ω (= the encounter frequency ω_e), as extra
    /// right-hand sides of that frequency's factorisation. Called once per frequency with ω;
    /// empty function or empty list: none. A wave equal to (headings[h], ω) reuses the
    /// zero-speed diffraction column h (bit-identical).
    std::function<std::vector<IncidentWave>(double omega)> scatteringWaves;
    /// The same at encounter frequency 0 (rigid free surface, G = 1/r + 1/r₁; finite depth: the
    /// regular part of the header, G0 = 1/r + 1/r₁ + 1/r₂ + W0), solved with the
    /// ω -> 0 limit's factorisation (requires computeLimits): HydroDatabase::scatteringZero.
    std::vector<IncidentWave> scatteringWavesZero;
    /// Gap damping lid (Chen 2005, "damping lid"): on a strip of the calm free surface
    /// between each pair of hulls (bem::gapLidPanels of placement.h) the free-surface
    /// condition becomes ∂φ/∂z = K(1 − iε)φ instead of ∂φ/∂z = Kφ (e^{iωt}: ε > 0 makes waves
    /// decay as they cross the strip, e^{−εKx}, i.e. it DISSIPATES energy; it is a Rayleigh
    /// pressure ρεωφ on the surface there). Adds one unknown φ per strip panel. 0 = off
    /// (results identical to a run without it); typical 0.01–0.1; allowed 0..1. Tune ε so the
    /// gap resonance peak matches model tests or CFD: potential flow has no viscous loss.
    double gapDamping = 0.0;
    /// Largest local gap width covered by the gap lid, m (0 = the smaller waterplane extent
    /// across the gap), and the lid's panel size, m (0 = the smaller median waterline edge).
    double gapWidth = 0.0;
    double gapPanelSize = 0.0;
    /// Called (on the calling thread) with each frequency's result as soon as it is solved,
    /// before the next frequency starts, so a caller can commit it to a cache (crash safety).
    std::function<void(const HydroFrequencyResult&)> onFrequency;
};

/// Solves radiation (6N modes) and diffraction (every heading) at every frequency.
/// A frequency that fails holds NaN and its reason (HydroFrequencyResult::ok/failure); the run
/// goes on. Reports progress per frequency and honours cancellation (throws CancelledError).
/// Throws InputError for bad input (no wet panels, overlapping bodies, ω <= 0, depth <= 0, a
/// panel below the sea floor or a keel touching it, ...).
HydroDatabase solveHydro(const std::vector<HydroBody>& bodies, const HydroOptions& options,
                         Feedback& feedback);

} // namespace davit
