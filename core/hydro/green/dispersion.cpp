#include "hydro/green/dispersion.h"

#include "base/error.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace davit {

namespace {
constexpr double kPiD = std::numbers::pi;

void checkDepthAndK(double K, double h, bool infiniteDepthAllowed)
{
    DAVIT_REQUIRE(std::isfinite(K) && K >= 0.0, "dispersion relation: K = ω²/g invalid",
                  std::to_string(K) + " 1/m", "finite, >= 0", "pass K = ω²/g");
    DAVIT_REQUIRE(h > 0.0 && (infiniteDepthAllowed || std::isfinite(h)),
                  "dispersion relation: water depth invalid", std::to_string(h) + " m",
                  infiniteDepthAllowed ? "> 0 (or +inf for deep water)" : "finite, > 0",
                  "give the water depth in metres");
}

// x tanh x = y, x > 0, for y > 0. Bracket: tanh x <= x gives x >= √y; tanh x < 1 gives x > y;
// tanh x >= x / (1 + x) gives x <= (y + √(y² + 4y)) / 2. Start: Fenton & McKee (1990),
// x0 = y / tanh(y^{3/4})^{2/3} (within 1.5 % everywhere), then Newton, bisecting whenever a step
// leaves the bracket.
double propagatingRoot(double y)
{
    if (y > 40.0)
        return y; // tanh y = 1 − 2e^{−80}: x = y (1 + 2e^{−2y}) = y to the last bit
    double lo = std::max(y, std::sqrt(y));
    double hi = 0.5 * (y + std::sqrt(y * y + 4.0 * y));
    double x = y / std::pow(std::tanh(std::pow(y, 0.75)), 2.0 / 3.0);
    x = std::clamp(x, lo, hi);
    for (int it = 0; it < 100; ++it) {
        const double t = std::tanh(x);
        const double f = x * t - y;
        if (f == 0.0)
            return x;
        (f > 0.0 ? hi : lo) = x;
        const double df = t + x * (1.0 - t * t);
        double next = x - f / df;
        if (!(next > lo && next < hi))
            next = 0.5 * (lo + hi);
        const double step = std::abs(next - x);
        x = next;
        if (step <= 4e-16 * x || hi - lo <= 4e-16 * x)
            break;
    }
    return x;
}

// x tan x = −y with x = nπ − θ, θ ∈ [0, π/2): g(θ) = (nπ − θ) sin θ − y cos θ = 0 (no poles),
// g(0) = −y <= 0 < g(π/2) = (n − ½)π. Start θ0 = atan(y / (nπ − π/4)), safeguarded Newton.
double evanescentRoot(int n, double y)
{
    const double a = n * kPiD;
    if (y == 0.0)
        return a;
    double lo = 0.0, hi = 0.5 * kPiD;
    double th = std::atan(y / (a - 0.25 * kPiD));
    for (int it = 0; it < 100; ++it) {
        const double s = std::sin(th), c = std::cos(th);
        const double g = (a - th) * s - y * c;
        if (g == 0.0)
            break;
        (g > 0.0 ? hi : lo) = th;
        const double dg = -s + (a - th) * c + y * s;
        double next = th - g / dg;
        if (!(next > lo && next < hi))
            next = 0.5 * (lo + hi);
        const double step = std::abs(next - th);
        th = next;
        if (step <= 1e-16 * (a - th) || hi - lo <= 1e-16 * a)
            break;
    }
    return a - th;
}
} // namespace

double propagatingWaveNumber(double K, double h)
{
    checkDepthAndK(K, h, true);
    DAVIT_REQUIRE(K > 0.0, "dispersion relation: no propagating wave at K = 0", "K = 0", "> 0",
                  "use the zero-frequency limit");
    if (!std::isfinite(h))
        return K;
    return propagatingRoot(K * h) / h;
}

double evanescentWaveNumber(int n, double K, double h)
{
    checkDepthAndK(K, h, false);
    DAVIT_REQUIRE(n >= 1, "dispersion relation: evanescent root index invalid", std::to_string(n),
                  ">= 1", "number the evanescent modes from 1");
    return evanescentRoot(n, K * h) / h;
}

std::vector<double> evanescentWaveNumbers(int count, double K, double h)
{
    checkDepthAndK(K, h, false);
    DAVIT_REQUIRE(count >= 0, "dispersion relation: evanescent root count invalid",
                  std::to_string(count), ">= 0", "ask for 0 or more roots");
    std::vector<double> k(static_cast<std::size_t>(count));
    for (int n = 1; n <= count; ++n)
        k[static_cast<std::size_t>(n - 1)] = evanescentRoot(n, K * h) / h;
    return k;
}

double groupVelocity(double omega, double h, double g)
{
    DAVIT_REQUIRE(std::isfinite(omega) && omega > 0.0, "group velocity: frequency invalid",
                  std::to_string(omega) + " rad/s", "finite, > 0", "pass ω in rad/s");
    DAVIT_REQUIRE(std::isfinite(g) && g > 0.0, "group velocity: gravity invalid",
                  std::to_string(g) + " m/s²", "finite, > 0", "pass g in m/s²");
    const double K = omega * omega / g;
    const double k = propagatingWaveNumber(K, h);
    const double kh = k * h;
    // 2kh / sinh 2kh, with its limits: 1 at kh → 0, 0 (underflow-free) at kh → ∞.
    const double ratio = !std::isfinite(h) || kh > 350.0 ? 0.0
                         : kh < 1e-8                     ? 1.0
                                                         : 2.0 * kh / std::sinh(2.0 * kh);
    return 0.5 * omega / k * (1.0 + ratio);
}

} // namespace davit
