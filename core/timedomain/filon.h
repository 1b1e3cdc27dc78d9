#pragma once
// Exact integrals of a piecewise-linear function against cos(s x) and sin(s x) (Filon's idea
// with linear instead of quadratic pieces): for f linear between nodes x_0 < x_1 < ... < x_{n-1},
//     ∫_{x_0}^{x_{n-1}} f(x) cos(s x) dx = Σ_k wc_k(s) f_k,   ∫ f(x) sin(s x) dx = Σ_k ws_k(s) f_k.
// On one piece [a, b] (h = b − a, midpoint m, u = x − m, q = s h/2) with f = f̄ + f' u:
//     ∫ f cos(sx) dx = f̄ cos(sm) C0 − f' sin(sm) S1,   ∫ f sin(sx) dx = f̄ sin(sm) C0 + f' cos(sm)
//     S1, C0 = ∫ cos(su) du = h sin q / q,   S1 = ∫ u sin(su) du = (h²/2q²)(sin q − q cos q),
// with the Taylor series of C0 and S1 for small q (no cancellation at any s h).
// The weights are exact for any s, so the transforms of retardation functions do not alias
// at long times the way a trapezoid sum does: the only error is that of the linear interpolant.

#include <vector>

namespace davit {

/// Adds the weights of ∫ f(x) cos(s x) dx (cosine = true) or ∫ f(x) sin(s x) dx over the
/// nodes x (ascending, size n >= 2) to w (size n; not cleared).
void addFilonWeights(const std::vector<double>& x, double s, bool cosine, std::vector<double>& w);

} // namespace davit
