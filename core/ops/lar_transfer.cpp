#include "ops/lar_transfer.h"

#include "base/error.h"

#include <cmath>
#include <string>

namespace davit {

namespace {

Eigen::Vector3d yawed(double yaw, const Eigen::Vector3d& v)
{
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z()};
}

void requireFinite(const std::vector<double>& v, const char* what, const char* fix)
{
    for (std::size_t i = 0; i < v.size(); ++i)
        DAVIT_REQUIRE(std::isfinite(v[i]), std::string(what) + " has a non-finite value",
                      "entry " + std::to_string(i), "finite", fix);
}

// s = ξ_t + ξ_r × r for a complex motion ξ and a real arm r (study axes).
Eigen::Vector3cd pointDisplacement(const Vector6cd& xi, const Eigen::Vector3d& r)
{
    const Complex r4 = xi[3], r5 = xi[4], r6 = xi[5];
    return {xi[0] + r5 * r.z() - r6 * r.y(), xi[1] + r6 * r.x() - r4 * r.z(),
            xi[2] + r4 * r.y() - r5 * r.x()};
}

} // namespace

Eigen::Vector3d LarGeometry::craneTipArm() const
{
    return yawed(shipYaw, craneTip);
}
Eigen::Vector3d LarGeometry::liftingPointArm() const
{
    return yawed(boatYaw, liftingPoint);
}

Complex incidentElevation(double k, double x, double y, double mu)
{
    return std::exp(Complex(0.0, -k * (x * std::cos(mu) + y * std::sin(mu))));
}

void LarInput::allocate()
{
    for (LarMotionSet& m : motions) {
        m.ship.assign(nCells(), Vector6cd::Zero());
        m.boat.assign(nCells(), Vector6cd::Zero());
        m.surfaceElevationAtP.assign(nCells(), Complex(0.0));
    }
}

void LarInput::validate() const
{
    DAVIT_REQUIRE(!speeds.empty() && !headings.empty() && omegas.size() >= 2,
                  "launch-and-recovery grids are empty",
                  std::to_string(speeds.size()) + " speeds, " + std::to_string(headings.size()) +
                      " headings, " + std::to_string(omegas.size()) + " frequencies",
                  ">= 1 speed, >= 1 heading, >= 2 frequencies", "give the study grids");
    requireFinite(speeds, "speed list", "give speeds in m/s");
    requireFinite(headings, "heading list", "give headings in rad");
    requireFinite(omegas, "frequency list", "give wave frequencies in rad/s");
    for (double u : speeds)
        DAVIT_REQUIRE(u >= 0.0, "ship speed must be >= 0", std::to_string(u) + " m/s", ">= 0",
                      "use headings for the direction, speeds >= 0");
    for (std::size_t i = 0; i < omegas.size(); ++i) {
        DAVIT_REQUIRE(omegas[i] > 0.0, "wave frequency must be > 0",
                      std::to_string(omegas[i]) + " rad/s", "> 0", "remove ω <= 0");
        if (i > 0)
            DAVIT_REQUIRE(omegas[i] > omegas[i - 1], "wave frequencies must be strictly ascending",
                          std::to_string(omegas[i - 1]) + " then " + std::to_string(omegas[i]),
                          "ascending", "sort the frequencies and remove duplicates");
    }
    DAVIT_REQUIRE(wavenumbers.empty() || wavenumbers.size() == omegas.size(),
                  "one wavenumber per frequency is needed", std::to_string(wavenumbers.size()),
                  std::to_string(omegas.size()) + " or 0 (deep water)",
                  "leave wavenumbers empty for deep water");
    requireFinite(wavenumbers, "wavenumber list", "give k in rad/m");
    for (double k : wavenumbers)
        DAVIT_REQUIRE(k > 0.0, "wavenumber must be > 0", std::to_string(k), "> 0",
                      "give k in rad/m");
    DAVIT_REQUIRE(std::isfinite(g) && g > 0.0, "gravity must be > 0", std::to_string(g), "> 0",
                  "use 9.80665 m/s²");
    const LarGeometry& q = geometry;
    DAVIT_REQUIRE(q.shipReference.allFinite() && q.boatReference.allFinite() &&
                      q.craneTip.allFinite() && q.liftingPoint.allFinite() &&
                      std::isfinite(q.shipYaw) && std::isfinite(q.boatYaw),
                  "launch-and-recovery geometry has a non-finite coordinate", "", "finite",
                  "check the crane tip, lifting point and placement");
    for (int c = 0; c < kConfigurationCount; ++c) {
        const LarMotionSet& m = motions[c];
        const std::string name = toString(static_cast<Configuration>(c));
        DAVIT_REQUIRE(m.ship.size() == nCells() && m.boat.size() == nCells() &&
                          m.surfaceElevationAtP.size() == nCells(),
                      "motion set '" + name + "' has the wrong size",
                      std::to_string(m.ship.size()) + "/" + std::to_string(m.boat.size()) + "/" +
                          std::to_string(m.surfaceElevationAtP.size()),
                      std::to_string(nCells()) + " (speeds x headings x frequencies)",
                      "call LarInput::allocate() and fill every cell");
        DAVIT_REQUIRE(m.flags.empty() || m.flags.size() == nCells(),
                      "motion flags of '" + name + "' have the wrong size",
                      std::to_string(m.flags.size()), std::to_string(nCells()) + " or 0",
                      "one entry per cell");
    }
}

LarTransferFunctions computeLarTransferFunctions(const LarInput& in)
{
    in.validate();
    LarTransferFunctions tf;
    tf.speeds = in.speeds;
    tf.headings = in.headings;
    tf.omegas = in.omegas;
    const std::size_t n = in.nCells();
    tf.omegaE.resize(n);
    for (int s = 0; s < in.nSpeeds(); ++s)
        for (int h = 0; h < in.nHeadings(); ++h)
            for (int w = 0; w < in.nOmegas(); ++w) {
                const double om = in.omegas[w];
                const double k = in.wavenumbers.empty() ? om * om / in.g : in.wavenumbers[w];
                tf.omegaE[in.cell(s, h, w)] = om - k * in.speeds[s] * std::cos(in.headings[h]);
            }

    const Eigen::Vector3d rP = in.geometry.craneTipArm();
    const Eigen::Vector3d rQ = in.geometry.liftingPointArm();
    const double cb = std::cos(in.geometry.boatYaw), sb = std::sin(in.geometry.boatYaw);
    const double cs = std::cos(in.geometry.shipYaw), ss = std::sin(in.geometry.shipYaw);
    for (int c = 0; c < kConfigurationCount; ++c) {
        const LarMotionSet& m = in.motions[c];
        auto& v = tf.values[c];
        for (auto& p : v)
            p.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            const Complex iwe(0.0, tf.omegaE[i]);
            const double we2 = tf.omegaE[i] * tf.omegaE[i];
            const Eigen::Vector3cd sP = pointDisplacement(m.ship[i], rP);
            const Eigen::Vector3cd sQ = pointDisplacement(m.boat[i], rQ);
            const Complex dz = sP.z() - sQ.z(), dy = sP.y() - sQ.y();
            v[index(LarParameter::CraneTipVerticalAcceleration)][i] = -we2 * sP.z();
            v[index(LarParameter::CraneTipVerticalVelocityRelSurface)][i] =
                iwe * (sP.z() - m.surfaceElevationAtP[i]);
            v[index(LarParameter::BoatVerticalAcceleration)][i] = -we2 * sQ.z();
            v[index(LarParameter::RelativeVerticalVelocity)][i] = iwe * dz;
            v[index(LarParameter::RelativeLateralVelocity)][i] = iwe * dy;
            v[index(LarParameter::RelativeVerticalDisplacement)][i] = dz;
            v[index(LarParameter::RelativeLateralDisplacement)][i] = dy;
            v[index(LarParameter::BoatRoll)][i] = cb * m.boat[i][3] + sb * m.boat[i][4];
            v[index(LarParameter::ShipRoll)][i] = cs * m.ship[i][3] + ss * m.ship[i][4];
        }
        tf.motionFlags[c] = m.flags.empty() ? std::vector<std::uint8_t>(n, 0) : m.flags;
        for (int p = 0; p < kLarParameterCount; ++p) {
            tf.absH2[c][p].resize(n);
            for (std::size_t i = 0; i < n; ++i)
                tf.absH2[c][p][i] = std::norm(v[p][i]);
        }
    }
    return tf;
}

} // namespace davit
