#pragma once
// Exact integrals of a piecewise-linear function against cos(s x) and sin(s x) (Filon's idea
// with linear instead of quadratic pieces): for f linear between nodes x_0 < x_1 < ... < x_{n-1},
//     ∫_{x_0}^{x_{n-1}} f(x) cos(s x) dx = Σ_k wc_k(s) f_k,   ∫ f(x) sin(s x) dx = Σ_k ws_k(s) f_k.
// On one piece [a, b] (h = b − a) with end values fa, fb:
//     ∫ f cos(sx) = (fb sin sb − fa sin sa)/s + (fb − fa)(cos sb − cos sa)/(h s²)
//     ∫ f sin(sx) = (fa cos sa − fb cos sb)/s + (fb − fa)(sin sb − sin sa)/(h s²)
// evaluated with cos sb − cos sa = −2 sin(s(a+b)/2) sin(sh/2) (and the like) so that small s h
// does not cancel; s h < 1e-4 uses the trapezoid rule (error O((sh)²) relative, < 1e-8).
// The weights are exact for any s, so the transforms of retardation functions do not alias
// at long times the way a trapezoid sum does: the only error is that of the linear interpolant.

#include <vector>

namespace davit {

/// Adds the weights of ∫ f(x) cos(s x) dx (cosine = true) or ∫ f(x) sin(s x) dx over the
/// nodes x (ascending, size n >= 2) to w (size n; not cleared).
void addFilonWeights(const std::vector<double>& x, double s, bool cosine, std::vector<double>& w);

} // namespace davit
