#pragma once
// The panel-method solver for N >= 1 bodies (core/hydro/bem). Zero forward speed, infinite
// depth, e^{iωt}, potential (Green's second identity) formulation with waterplane lids against
// irregular frequencies. Conventions: ../shared/conventions.md; outputs: hydro/hydro_result.h.

#include "base/feedback.h"
#include "hydro/hydro_result.h"
#include "mesh/panel_mesh.h"

#include <Eigen/Core>

#include <functional>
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
    /// The same at encounter frequency 0 (rigid free surface, G = 1/r + 1/r₁), solved with the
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
/// Throws InputError for bad input (no wet panels, overlapping bodies, ω <= 0, ...).
HydroDatabase solveHydro(const std::vector<HydroBody>& bodies, const HydroOptions& options,
                         Feedback& feedback);

} // namespace davit
