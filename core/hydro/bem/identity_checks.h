#pragma once
// Checks of a solved HydroDatabase against identities that hold for the exact solution, turned
// into warnings when a mesh does not satisfy them (core/hydro/bem; solveHydro adds them to
// HydroChecks::warnings, which the CLI prints, run.json lists and the GUI shows).
//
// Energy (Newman 1976, "The interaction of stationary vessels with regular waves", Proc. 11th
// Symp. Naval Hydrodynamics; the damping from the far field of the radiated wave): for every
// mode j,
//   B_jj = k / (8π ρ g c_g) ∫₀^{2π} |X_j(β)|² dβ,
// X_j the total excitation (Froude–Krylov + diffraction) per unit wave amplitude from direction
// β, k and c_g of the water depth (deep: c_g = g/2ω; finite depth h: c_g = (ω/2k)(1 + 2kh/sinh
// 2kh), hydro/green/dispersion.h). The integral is the trapezoidal rule over the run's
// headings, used only when they cover the circle uniformly or, for a problem mirror-symmetric
// about y = 0 (|X_j(−β)| = |X_j(β)|), the half circle [0, π] uniformly with both ends;
// otherwise the check is skipped. The rule is exact for |X_j|² of angular Fourier order below
// N = 2π/Δβ; X_j(β) of bodies within a horizontal radius R of the phase origin holds orders up
// to about kR, so a frequency is checked only when N >= 2kR + 8 (a Wigley hull, R = 50 m,
// at ω = 1 rad/s: Δβ <= 20°; 45° steps there gave factors of 0.4 … 2.6, 5° or 1° steps 0.2 %).
// A gap damping lid dissipates energy (B then exceeds the radiated power): skipped too.
//
// Measure: the largest |B_jj − E_j| over the checked frequencies divided by the largest B_jj
// of that mode over the run (the scale of the curve: near a zero of X_j the ratio B/E is
// ill-conditioned, e.g. a spar's heave excitation cancelling between its waterplane and its
// heave plate), over the modes that radiate noticeably: largest B_jj >= 1e-4 of the largest of
// the modes of the same kind (translations, rotations), so that e.g. the yaw of a body of
// revolution (zero up to round-off) is left out.

#include "hydro/hydro_result.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace davit::bem {

/// Tolerance of the identity warnings: 5 % of the scale. The validated meshes of
/// docs/validation.md hold Haskind within 2 % and the energy identity within 1.5 % (hemisphere,
/// finite depth) to 3 % (thin plate, 2–4 % of ratio near the plate's cancellation).
inline constexpr double kIdentityWarningTolerance = 0.05;

struct EnergyCheck {
    bool computed = false; ///< false: headings do not cover the circle, or gap damping
    double maxRelError = 0.0;
    int mode = -1;      ///< 0-based mode of the largest error
    double omega = 0.0; ///< rad/s, where
};

/// The energy check of the header. `mirrorY`: the problem is symmetric about y = 0; `radius`:
/// the largest horizontal distance of a wet hull point from the origin (m).
EnergyCheck energyCheck(const HydroDatabase& db, bool mirrorY, double radius);

/// Modes worth checking: per mode, true when `scale(j)` (>= 0) is at least 1e-4 of the largest
/// scale among the modes of the same kind (translations 0–2, rotations 3–5 of every body).
std::vector<bool> significantModes(const Eigen::VectorXd& scale);

/// "heave of body 'spar'" for mode i (0-based) of db.
std::string modeName(const HydroDatabase& db, int mode);

} // namespace davit::bem
