#pragma once
// Roll damping beyond potential flow, as equivalent LINEAR coefficients (N m s/rad) about the
// body origin, for a roll amplitude φa (rad) at frequency ω (rad/s) and ship speed U (m/s).
//
// Ikeda's component method (Ikeda, Himeno & Tanaka 1978, "A prediction method for ship roll
// damping", Rep. 00405, Univ. Osaka Prefecture; ITTC Recommended Procedure 7.5-02-07-04.5,
// 2011) with the zero-speed friction, eddy and bilge-keel components from the simplified
// regression formulas of Kawahara, Maekawa & Ikeda (2011), "A simple prediction formula of
// roll damping of conventional cargo ships on the basis of Ikeda's method and its limitation"
// (Contemporary Ideas on Ship Stability and Capsizing in Waves, Springer, 465-486).
// Nondimensional B̂ = B / (ρ ∇ B²) · sqrt(B / 2g), ∇ = Lpp B d Cb, ω̂ = ω sqrt(B / 2g).
//   friction  B_F = (4/3π) ρ S r_f³ φa ω C_f (Kato), S = L(1.7 d + Cb B),
//             r_f = d[(0.887 + 0.145 Cb)(1.7 + Cb B/d) − 2 OG/d]/π,
//             C_f = 1.328 (3.22 r_f² φa² / (T ν))^(-1/2); speed: × (1 + 4.1 U/(ω L)).
//   eddy      B̂_E0 = 4 ω̂ φa C_R / (3π Cb (B/d)³), C_R Kawahara's regression in Cb, Cm, B/d,
//             OG/d; speed: × (0.04K)² / (1 + (0.04K)²), K = ω L / U (Ikeda).
//   lift      B_L = ½ ρ L d U k_N l₀ l_R [1 − 1.4 OG/l_R + 0.7 OG²/(l₀ l_R)], l₀ = 0.3 d,
//             l_R = 0.5 d, k_N = 2π d/L + κ(4.1 B/L − 0.045), κ = 0 / 0.1 / 0.3 for Cm ≤ 0.92 /
//             ≤ 0.97 / > 0.97 (zero at zero speed).
//   bilge keels  B̂_BK Kawahara's regression (normal force + hull pressure), independent of
//             speed (Ikeda: the speed effect on bilge keel damping is small).
//   wave      the panel method's potential B44(ω) (already in the equations of motion); at
//             speed Ikeda's factor B_W/B_W0 = ½{A₂ + 1 + (A₂ − 1) tanh[20(τ − 0.3)]
//             + (2A₁ − A₂ − 1) e^{−150(τ − 0.25)²}}, τ = Uω/g, ξ_d = ω² d/g,
//             A₁ = 1 + ξ_d^{−1.2} e^{−2ξ_d}, A₂ = 0.5 + ξ_d^{−1} e^{−2ξ_d}; the ADDITIONAL damping
//             (factor − 1) B44 is what roll damping adds.
// OG is the height of the waterline above the roll axis (= −zG, roll axis through G), metres,
// Kawahara's "downward positive". Validity (Kawahara): 0.5 ≤ Cb ≤ 0.85, 2.5 ≤ B/d ≤ 4.5,
// −1.5 ≤ OG/d ≤ 0.2, 0.9 ≤ Cm ≤ 0.99, 0.01 ≤ b_BK/B ≤ 0.06, 0.05 ≤ l_BK/L ≤ 0.4, ω̂ ≤ 1;
// ikedaWarnings() lists what is outside.
//
// Appendage lift (rudders, skeg, fins): each foil is a lifting surface at position r with unit
// lifting normal n (rudder/skeg: y; fin: z turned by its dihedral about x). A velocity v of
// the foil gives an angle of attack v·n / U and the lift −½ ρ U A C_Lα (v·n) n, so the foil
// adds the (symmetric, positive semi-definite) damping matrix
//     B_foil = ½ ρ U A C_Lα · Jᵀ n nᵀ J,   J = pointTransfer(r),
// coupling sway, roll and yaw (rudder, skeg) or heave, roll, pitch (fins). Lift slope:
// Helmbold (1942) C_Lα = 2πΛ / (2 + sqrt(Λ² + 4)) with the effective aspect ratio of a foil
// mounted on the hull Λ = 2 span²/area (hull as a reflection plane).
// The lift of the body's ANGLE (a manoeuvring stiffness, the weathervane effect of a rudder or a
// skeg): a rotation θ of the body turns the foil's normal to n + θ × n, so the inflow −U x̂ gets
// the normal component U (x̂ × n)·θ and the lift ½ ρ U² A C_Lα ((x̂ × n)·θ) n, i.e. the
// stiffness (per U², not symmetric; force F = −U² C ξ)
//     C_foil = −½ ρ A C_Lα · Jᵀ n [0₃ᵀ (x̂ × n)ᵀ],
// for a rudder at x < 0 C₆₆ = ½ ρ A C_Lα |x| > 0: it holds the yaw against the hull's Munk
// moment −U² A₂₂ of the speed terms (forward_speed.h). The hull's own lift (its trailing-edge
// Kutta condition at the stern) is not modelled.

#include "motion/vessel.h"

#include <string>
#include <vector>

namespace davit {

struct IkedaInput {
    HullParticulars particulars;
    double og = 0.0; ///< m, waterline above the roll axis (= −zG)
    std::vector<BilgeKeel> bilgeKeels;
    double rho = 1025.0;
    double g = 9.80665;
    double nu = 1.19e-6; ///< kinematic viscosity, m²/s (sea water, 15 °C; ITTC 7.5-02-01-03)
};

/// Equivalent linear roll damping components, N m s/rad.
struct RollDampingComponents {
    double friction = 0.0;
    double eddy = 0.0;
    double lift = 0.0;
    double bilgeKeel = 0.0;
    double wave = 0.0;            ///< potential B44 at ω (from the panel method)
    double waveSpeedFactor = 1.0; ///< Ikeda's B_W(U)/B_W(0)
    double appendages = 0.0;      ///< roll part (44) of the foil damping matrix
    double percentCritical = 0.0; ///< the percent-of-critical model's damping (other model)
    /// Viscous + appendage + extra wave damping at speed: what is ADDED to potential damping.
    double additional() const
    {
        return friction + eddy + lift + bilgeKeel + appendages + percentCritical +
               (waveSpeedFactor - 1.0) * wave;
    }
    double total() const { return additional() + wave; }
};

/// Ikeda components (appendages left 0) at roll frequency ω > 0, amplitude φa > 0, speed U
/// >= 0, with the potential roll damping B44 (N m s/rad) at ω from the panel method.
RollDampingComponents ikedaRollDamping(const IkedaInput& input, double omega, double rollAmplitude,
                                       double speed, double potentialRollDamping);

/// What is outside the validity range of Kawahara's formulas (empty when all is inside).
std::vector<std::string> ikedaWarnings(const IkedaInput& input, double omega);

/// Helmbold's lift-curve slope per radian for aspect ratio Λ > 0.
double helmboldLiftSlope(double aspectRatio);

/// Damping matrix (6x6, about the origin, body axes) of one foil at speed U (m/s); zero at
/// U = 0. `lateral` = true for rudders and skegs (normal y), false for fins (z by dihedral).
Matrix6d foilDamping(const Foil& foil, bool lateral, double speed, double rho);

/// Sum over the skeg, rudders and fins of a vessel.
Matrix6d appendageDamping(const Appendages& appendages, double speed, double rho);

/// Lift stiffness per U² (C_foil above; N/m per (m/s)², ...; about the origin, body axes) of
/// one foil: the restoring of its angle of attack when the body rotates in the stream.
Matrix6d foilLiftStiffness(const Foil& foil, bool lateral, double rho);

/// Sum over the skeg, rudders and fins of a vessel (per U²).
Matrix6d appendageLiftStiffness(const Appendages& appendages, double rho);

} // namespace davit
