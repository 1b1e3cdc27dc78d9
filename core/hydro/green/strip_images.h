#pragma once
// The high-frequency limit (ω -> ∞) of the finite-depth Green function, for the A(∞) problem of
// the panel method (core/hydro/bem): φ = 0 on the free surface z = 0, ∂φ/∂z = 0 on the sea floor
// z = −h, z up, −h <= z, ζ <= 0. By images (reflections in z = 0 change the sign, in z = −h
// keep it; the two together translate by 2h):
//
//   G∞(x, ξ) = Σ_{n ∈ Z} (−1)^n [ 1/|x + 2nh ẑ − ξ| − 1/|x̄ − 2nh ẑ − ξ| ],   x̄ = (x, y, −z),
//
// n = 0 being 1/r − 1/r₁ (the deep-water limit) and n = 1's second term the floor image +1/r₂.
// Each bracket is a difference of two sources 2|ζ| apart and falls like n⁻²; the alternating
// sum converges, and is summed here to |n| <= kStripImageTerms with the Euler (binomial) taper
// of the last kStripImageTaper terms (the mean of successive partial sums, repeated). Measured
// against the eigenfunction series G∞ = (4/h) Σ_{m>=1} sin(μ_m z) sin(μ_m ζ) K0(μ_m R),
// μ_m = (m − ½)π/h, over 0.02 <= R/h <= 6 and the whole depth
// (tests/unit/green/test_strip_images.cpp): worst 3.2e-9/h absolute (10 terms with a taper of
// 6 gave 2.9e-6/h, 20 and 12 give 3.4e-11/h). Every term is the Rankine kernel 1/|p − ξ| at a
// point p = (x, y, zSign·z + zShift), so its panel integrals are rankinePanel(p, ...) (source
// and dipole: ∂/∂n_ξ 1/|p − ξ| is the dipole integral at p). Every image point other than
// the floor image (n = 1, second term) lies at least 2h − T below the panels of a body of
// draft T, most of them many panel sizes away (bem/kernels.h stripImageIntegrals).

#include <Eigen/Core>

#include <vector>

namespace davit {

inline constexpr int kStripImageTerms = 16;
inline constexpr int kStripImageTaper = 10;

struct StripImage {
    double weight; ///< sign times taper weight
    double zSign;  ///< p.z = zSign · x.z + zShift
    double zShift; ///< m
};

/// The images of G∞ for depth h > 0 [m] without the n = 0 pair (1/r − 1/r₁, which the caller
/// has): 4 kStripImageTerms entries. Throws InputError for h <= 0 or not finite.
std::vector<StripImage> highFrequencyStripImages(double h);

/// G∞(x, ξ) [1/m] from all images (n = 0 included), for the tests.
double highFrequencyStripGreen(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, double h);

} // namespace davit
