#pragma once
// Constants and unit conversions. Inside core everything is SI (m, kg, s, rad, N, N·m);
// degrees and knots exist only at the edges and carry the unit in their names.

#include <numbers>

namespace davit {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kKnot = 0.514444;          ///< m/s per knot (conventions.md)
inline constexpr double kRhoDefault = 1025.0;      ///< sea water density, kg/m³
inline constexpr double kGravityDefault = 9.80665; ///< m/s²

/// Plausible ranges checked wherever ρ or g enter (CLI options, studies; docs/cli.md): water
/// from fresh to dense brine with a wide margin, and gravity on Earth with a wide margin.
inline constexpr double kRhoMin = 500.0, kRhoMax = 2000.0;     ///< kg/m³
inline constexpr double kGravityMin = 9.0, kGravityMax = 10.5; ///< m/s²
/// Wave frequencies a person may give (CLI options, studies): below 1e-3 rad/s (a period of
/// 1.7 h) there is no sea wave, and a denormal such as 1e-320 would make k = ω²/g vanish.
inline constexpr double kOmegaMin = 1e-3, kOmegaMax = 20.0; ///< rad/s

constexpr double degToRad(double deg)
{
    return deg * kPi / 180.0;
}
constexpr double radToDeg(double rad)
{
    return rad * 180.0 / kPi;
}
constexpr double knotsToMs(double kn)
{
    return kn * kKnot;
}
constexpr double msToKnots(double ms)
{
    return ms / kKnot;
}

/// Deep-water wavenumber k = ω²/g.
constexpr double deepWaterWavenumber(double omega, double g)
{
    return omega * omega / g;
}

} // namespace davit
