#pragma once
// From a Vessel definition to the MotionBody of the equations of motion, its natural periods,
// its roll damping components, and the roll-period tuning tool.
//
// Frames: the vessel's positions are in body axes before trim/heel (vessel.h); they are rotated
// by Vessel::bodyToWater() and then by the placement yaw of database body `body`
// (HydroBodyInfo::yaw) into study axes, about the body's reference point.
// The buoyancy part of the restoring matrix (6x6, about the reference point, water axes; from
// the hull's hydrostatics in core/mesh: PreparedVessel::buoyancy of vessel_hydro.h) is an input:
// the gravity part and the external stiffness are added here.
//
// Roll damping settings (Vessel::rollDamping):
//   none              appendage lift only;
//   percent_critical  B44 += (p/100) 2 sqrt(C44 I_roll(ω_φ)) (I_roll as natural_periods.h),
//                     ADDED to the potential damping, speed independent; + appendage lift;
//   ikeda             RollDampingComponents::additional() of roll_damping.h, evaluated at EACH
//                     encounter frequency ω = max(|ω_e|, lowest computed frequency) of the
//                     equations of motion, at the roll amplitude of the linearisation
//                     φa = v/ω_φ (v = the MotionBody's roll velocity amplitude, initially
//                     ω_φ × reference_roll_amplitude; after statistical linearisation
//                     sqrt(9π/8) σ_φ̇, so φa is the amplitude of the narrow-band roll at its
//                     natural frequency ω_φ), with the potential B44(ω) of the database for the
//                     wave speed factor; + appendage lift. Ikeda's components are harmonic
//                     equivalents B(ω, φa, U): friction ∝ ω C_f ∝ sqrt(ω) (times 1 + 4.1U/(ωL)),
//                     eddy ∝ ω φa (times the speed factor in K = ωL/U), bilge keels ∝ ω̂ f(φa),
//                     lift ∝ U (no ω). At ω = ω_φ this is the value evaluated once at ω_φ
//                     before (tests/unit/motion). The alternative of a fixed roll VELOCITY
//                     amplitude (φa = v/ω, making the eddy term frequency independent) was not
//                     chosen: it drives Kawahara's bilge-keel regression (fitted for φa ≤ ~15°)
//                     far outside its range at low ω.
//   percent_critical  and the appendage lift are frequency independent.

#include "hydro/hydro_result.h"
#include "mesh/hydrostatics.h"
#include "motion/motion_system.h"
#include "motion/natural_periods.h"
#include "motion/roll_damping.h"
#include "motion/vessel.h"

namespace davit {

struct VesselModelOptions {
    double rho = 1025.0;
    double g = 9.80665;
    double nu = 1.19e-6; ///< m²/s
};

/// Rotation body axes -> study axes: Rz(placement yaw of db body) · bodyToWater().
Eigen::Matrix3d vesselToStudy(const Vessel& vessel, double placementYaw);

/// Mass, centre of gravity and inertia about G in study axes (trim, heel and yaw applied).
MassProperties vesselMassProperties(const Vessel& vessel, double placementYaw = 0.0);

/// Rigid-body mass matrix about the reference point in study axes.
Matrix6d vesselMassMatrix(const Vessel& vessel, double placementYaw = 0.0);

/// Buoyancy (given, water axes; e.g. PreparedVessel::buoyancy) + gravity + external stiffness,
/// in study axes.
Matrix6d vesselRestoring(const Vessel& vessel, const Matrix6d& buoyancy, double g,
                         double placementYaw = 0.0);

struct VesselDynamics {
    MotionBody body;
    NaturalPeriods periods;
    RollDampingComponents rollDamping; ///< at ω_φ, reference amplitude, zero speed
    std::vector<std::string> warnings;
};

/// Builds everything for database body `body`.
VesselDynamics makeVesselDynamics(const Vessel& vessel, const Matrix6d& buoyancy,
                                  const HydroDatabase& db, int body,
                                  const VesselModelOptions& options = {});

/// Roll damping components of a vessel at speed U (m/s), roll amplitude φa (rad), at roll
/// frequency `omegaRoll` (its natural roll frequency for the report of `vessel info`; any ω for
/// the per-frequency value); appendages = roll part of the foil damping.
RollDampingComponents vesselRollDamping(const Vessel& vessel, const HydroDatabase& db, int body,
                                        double omegaRoll, double speed, double rollAmplitude,
                                        double criticalRollDamping,
                                        const VesselModelOptions& options = {});

enum class RollTuning {
    CentreOfGravityHeight, ///< changes centre_of_gravity z (body axes)
    RollRadiusOfGyration,  ///< changes radii_of_gyration x (or inertia_tensor xx)
};

struct RollTuningResult {
    double value = 0.0;             ///< the new zG (m) or r44 (m)
    double period = 0.0;            ///< natural roll period reached, s
    double metacentricHeight = 0.0; ///< GMt = C44 / (ρ g ∇), m (∇ = m/ρ)
    int iterations = 0;
};

/// Changes `vessel` so that its natural roll period (incl. added inertia at that period) equals
/// `targetPeriod` (s) to 1e-6 s: scans zG ∈ [−d, zG at GMt = 0) or r44 ∈ [0.01 B, 2 B] for a
/// bracket (the one nearest the current value) and bisects it. Throws InputError when the target
/// cannot be reached (the message gives the reachable range).
RollTuningResult tuneRollPeriod(Vessel& vessel, const Matrix6d& buoyancy, const HydroDatabase& db,
                                int body, double targetPeriod, RollTuning what,
                                const VesselModelOptions& options = {});

} // namespace davit
