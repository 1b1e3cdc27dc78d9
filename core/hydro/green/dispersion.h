#pragma once
// The finite-depth dispersion relation of linear water waves, water depth h [m], K = ω²/g [1/m]
// (../shared/conventions.md: e^{iωt}, z up, sea floor z = −h):
//
//   propagating root   k0 tanh(k0 h) = K,                 k0 > 0 (k0 → K for Kh → ∞,
//                                                          k0 → ω/√(gh) = √(K/h) for Kh → 0);
//   evanescent roots   k_n tan(k_n h) = −K,  n = 1, 2, …   k_n ∈ ((n − ½)π/h, nπ/h)
//                      (the modes cos k_n(z + h) e^{−k_n R} of John 1950; k_n → nπ/h as K → 0,
//                      → (n − ½)π/h as K → ∞);
//   group velocity     c_g = dω/dk = (ω / 2k) (1 + 2kh / sinh 2kh).
//
// Both roots are computed by safeguarded Newton iteration in the dimensionless unknowns (x = kh,
// y = Kh) to ~1e-15 relative, for any y from 0 to the deep limit; measured in
// tests/unit/green/test_finite_depth.cpp against the identities, both limits and the HAMS roots
// of tests/data/hydro/hams_panel_integrals.csv.
// All functions throw InputError for non-finite, negative K or h <= 0 (depth may be +∞ where
// stated: deep water).

#include <vector>

namespace davit {

/// k0 > 0 with k0 tanh(k0 h) = K. K > 0, h > 0 (h = +∞ returns K). [1/m]
double propagatingWaveNumber(double K, double h);

/// The n-th evanescent root k_n (n >= 1) of k tan(kh) = −K, in ((n − ½)π/h, nπ/h); K >= 0,
/// 0 < h < ∞ (K = 0 gives nπ/h). [1/m]
double evanescentWaveNumber(int n, double K, double h);

/// k_1 … k_count of evanescentWaveNumber (count >= 0).
std::vector<double> evanescentWaveNumbers(int count, double K, double h);

/// Group velocity dω/dk [m/s] of the wave of angular frequency omega > 0 [rad/s] at depth h
/// (+∞: deep water, g / 2ω), gravity g > 0 [m/s²].
double groupVelocity(double omega, double h, double g);

} // namespace davit
