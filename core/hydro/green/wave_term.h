#pragma once
// The wave term of the deep-water free-surface Green function (Wehausen & Laitone 1960,
// Newman 1985 "Algorithms for the free-surface Green function", J. Eng. Math. 19):
//
//   F(h, v) = PV ∫₀^∞ e^{v t} J0(h t) / (t − 1) dt,   h = K R >= 0,  v = K (z + ζ) <= 0,
//
// with its derivatives Fh = ∂F/∂h and Fv = ∂F/∂v. Identities used (derived in wave_term.cpp):
//   Fv = F + 1/ρ,  ρ = √(h² + v²);
//   F(h, 0) = −(π/2)[H0(h) + Y0(h)]  (Struve H0, Bessel Y0);
//   F(h, v) = e^{v} F(h, 0) − ∫₀^{|v|} e^{w−|v|} / √(h² + w²) dw;
//   near the origin F = −ln(ρ + |v|) + ln 2 − γ + O(ρ ln ρ).
// F is +∞ at h = v = 0 (the only singular point); Fh = 0 on h = 0.
//
// deepWaveTerm (fast) splits the domain in ρ, with y = |v|/ρ (no atan2 needed):
//   ρ < 1:      Q = F + e^{v} ln ρ and T = [Fh + e^{v} h/(ρ(ρ + |v|))]/sin α are smooth in
//               (ln ρ, y) (the singular part −e^{v} ln(ρ + |v|) and its h-derivative removed
//               analytically); 26 × 2 tensor Chebyshev patches of degree 9, ρ clamped at 1e-9;
//   1 <= ρ < 31: F and Fh/sin α on tensor Chebyshev patches in (ρ, y), bands 0.5–2 wide in
//               ρ, angular patches uniform in α with a phase ρΔα <= 2 of the oscillation;
//   ρ >= 31:    F = −π e^{v} Y0(h) − Σ_k k! P_k(|v|/ρ) / ρ^{k+1} (asymptotic, error ~ e^{−ρ});
//   Fv = F + 1/ρ exactly.
// Each patch also holds e^{v} J0(h) and e^{v} J1(h)/sin α (for deepWaveTermBessel), and in the
// inner region the singular parts are removed with e^{v} J0 in place of e^{v} (no exp needed):
// the four functions are evaluated together in 4-wide vector multiply-adds, in a clone for
// x86-64-v3 (AVX2 + FMA, chosen at load time) and one for the x86-64 baseline.
// The patches (~300, 1 MB) are fitted once, on first use (thread-safe, ~0.5 s of CPU spread
// over the hardware threads), to the integral form below.
// Accuracy, measured in tests/unit/green against deepWaveTermReference on 3000 random points
// over ρ ∈ [1e-7, 1e3] (including v = 0, h = 0, v → 0⁻): max |error| / max(|value|, 1e-2) is
// 1e-7 for F, 1.2e-8 for Fh, 8e-8 for Fv, 1.3e-8 / 3e-8 for e^{v} J0, e^{v} J1 — the target
// 1e-6 relative or 1e-8 absolute is met.
//
// deepWaveTermReference: adaptive quadrature of the integral form above after removing the
// logarithmic singularity analytically; ~1e-11 absolute / relative; microseconds per call.
//
// Both throw InputError for h < 0, v > 0 or non-finite input.

namespace davit {

struct WaveTerm {
    double F = 0, Fh = 0, Fv = 0; ///< F(h, v), ∂F/∂h, ∂F/∂v
};

WaveTerm deepWaveTerm(double h, double v);

/// F, Fh, Fv with eJ0 = e^{v} J0(h) and eJ1 = e^{v} J1(h), the Bessel parts of the Green
/// function's imaginary part and its gradient (deep_green.h), at the cost of deepWaveTerm: they
/// are tabulated on the same patches (e^{v} J1(h) / sin α) for ρ < 31, and from besselJY01
/// beyond (0 for v < −45, where e^{v} < 3e-20).
struct WaveTermBessel {
    double F = 0, Fh = 0, Fv = 0;
    double eJ0 = 0, eJ1 = 0;
};
WaveTermBessel deepWaveTermBessel(double h, double v);
WaveTerm deepWaveTermReference(double h, double v);

} // namespace davit
