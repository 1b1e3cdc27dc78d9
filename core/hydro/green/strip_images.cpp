#include "hydro/green/strip_images.h"

#include "base/error.h"

#include <cmath>
#include <string>

namespace davit {

namespace {

/// Taper weight of the term |n| = N − T + i (i = 1..T): the share of the 2^T binomial partial
/// sums S_{N−T+j}, j >= i, that contain it; 1 below.
double taperWeight(int absN)
{
    const int i = absN - (kStripImageTerms - kStripImageTaper);
    if (i <= 0)
        return 1.0;
    double binom = 1.0, sum = 0.0; // C(T, j) for j = 0 .. T
    for (int j = 0; j <= kStripImageTaper; ++j) {
        if (j >= i)
            sum += binom;
        binom = binom * (kStripImageTaper - j) / (j + 1);
    }
    return sum / std::ldexp(1.0, kStripImageTaper);
}

} // namespace

std::vector<StripImage> highFrequencyStripImages(double h)
{
    DAVIT_REQUIRE(std::isfinite(h) && h > 0.0, "water depth must be positive and finite",
                  std::to_string(h) + " m", "> 0");
    std::vector<StripImage> out;
    for (int n = -kStripImageTerms; n <= kStripImageTerms; ++n) {
        if (n == 0)
            continue;
        const double w = ((n % 2 == 0) ? 1.0 : -1.0) * taperWeight(std::abs(n));
        out.push_back({w, 1.0, 2.0 * n * h});    // 1/|x + 2nh ẑ − ξ|
        out.push_back({-w, -1.0, -2.0 * n * h}); // −1/|x̄ − 2nh ẑ − ξ|
    }
    return out;
}

double highFrequencyStripGreen(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, double h)
{
    const Eigen::Vector3d xm(x.x(), x.y(), -x.z());
    double g = 1.0 / (x - xi).norm() - 1.0 / (xm - xi).norm();
    for (const StripImage& s : highFrequencyStripImages(h)) {
        const Eigen::Vector3d p(x.x(), x.y(), s.zSign * x.z() + s.zShift);
        g += s.weight / (p - xi).norm();
    }
    return g;
}

} // namespace davit
