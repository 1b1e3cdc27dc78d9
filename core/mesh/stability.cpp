#include "mesh/stability.h"

#include "base/error.h"
#include "base/units.h"
#include "mesh/hydrostatics.h"
#include "mesh/waterline.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace davit {

namespace {

std::string deg(double rad)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.4g°", radToDeg(rad));
    return b;
}

struct Heeled {
    Hydrostatics h;
    double dz = 0.0;
};

/// The hull heeled by φ and sunk to volume v0 (Newton from the guess dz).
Heeled sinkToVolume(const PanelMesh& hull, double phi, double v0, double dz, const GzOptions& o)
{
    const Eigen::Matrix3d r = Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()).toRotationMatrix();
    for (int it = 0; it < o.maxIterations; ++it) {
        PanelMesh m = hull;
        m.transform(r, Eigen::Vector3d(0.0, 0.0, dz));
        const Hydrostatics h = computeHydrostatics(clipAtWaterline(m));
        const double err = h.volume - v0;
        if (std::abs(err) <= o.volumeTolerance * v0)
            return {h, dz};
        DAVIT_REQUIRE(h.waterplaneArea > 0.0, "heeled hull has no waterplane",
                      "heel " + deg(phi) + ", sinkage " + std::to_string(dz) + " m", {},
                      "check that the hull is closed and floats at this draft");
        dz += err / h.waterplaneArea; // V grows as the hull goes down (dz < 0)
    }
    throw NumericalError("sinkage at constant displacement did not converge", "heel " + deg(phi),
                         std::to_string(o.maxIterations) + " iterations",
                         "check that the hull is closed above the waterline");
}

} // namespace

namespace {

/// Value (derivative = false) or slope of the Hermite interpolant at phi.
double hermite(const GzCurve& c, double phi, bool derivative)
{
    const auto& heel = c.heel;
    const auto& gz = c.gz;
    const std::size_t n = heel.size();
    DAVIT_REQUIRE(n >= 2 && phi >= heel.front() - 1e-12 && phi <= heel.back() + 1e-12,
                  "heel angle outside the GZ table", deg(phi),
                  n >= 2 ? deg(heel.front()) + " .. " + deg(heel.back()) : "no table",
                  "compute the GZ curve to larger angles");
    std::size_t k = std::size_t(std::upper_bound(heel.begin(), heel.end(), phi) - heel.begin());
    k = std::clamp<std::size_t>(k, 1, n - 1) - 1;
    auto slope = [&](std::size_t i) {
        if (heel[i] == 0.0 && std::isfinite(c.uprightSlope))
            return c.uprightSlope;
        if (i == 0)
            return (gz[1] - gz[0]) / (heel[1] - heel[0]);
        if (i == n - 1)
            return (gz[n - 1] - gz[n - 2]) / (heel[n - 1] - heel[n - 2]);
        // Derivative of the parabola through i−1, i, i+1 at i (uneven spacing).
        const double h0 = heel[i] - heel[i - 1], h1 = heel[i + 1] - heel[i];
        return (h0 * h0 * (gz[i + 1] - gz[i]) + h1 * h1 * (gz[i] - gz[i - 1])) /
               (h0 * h1 * (h0 + h1));
    };
    const double h = heel[k + 1] - heel[k], t = (phi - heel[k]) / h;
    const double t2 = t * t, t3 = t2 * t;
    if (derivative)
        return ((6 * t2 - 6 * t) * gz[k] + (-6 * t2 + 6 * t) * gz[k + 1]) / h +
               (3 * t2 - 4 * t + 1) * slope(k) + (3 * t2 - 2 * t) * slope(k + 1);
    return (2 * t3 - 3 * t2 + 1) * gz[k] + (t3 - 2 * t2 + t) * h * slope(k) +
           (-2 * t3 + 3 * t2) * gz[k + 1] + (t3 - t2) * h * slope(k + 1);
}

} // namespace

double GzCurve::evaluate(double phi) const
{
    return hermite(*this, phi, false);
}

double GzCurve::derivative(double phi) const
{
    return hermite(*this, phi, true);
}

GzCurve computeGzCurve(const PanelMesh& hull, const Eigen::Vector3d& cog,
                       const std::vector<double>& heels, const GzOptions& o)
{
    DAVIT_REQUIRE(heels.size() >= 2, "GZ curve needs at least 2 heel angles",
                  std::to_string(heels.size()));
    for (std::size_t k = 0; k < heels.size(); ++k)
        DAVIT_REQUIRE(std::abs(heels[k]) < 0.5 * kPi && (k == 0 || heels[k] > heels[k - 1]),
                      "GZ heel angles must be ascending and within ±90°", deg(heels[k]));
    DAVIT_REQUIRE(o.volumeTolerance > 0.0 && o.maxIterations > 0, "GZ options invalid");
    const PanelMesh closed = hull.select({PanelKind::WetHull, PanelKind::DryHull});
    DAVIT_REQUIRE(closed.nPanels() > 0, "GZ curve: the hull has no panels", {}, {},
                  "give the closed hull (wet and dry panels)");
    GzCurve c;
    c.centreOfGravity = cog;
    c.heel = heels;
    const Hydrostatics upright = computeHydrostatics(clipAtWaterline(closed));
    c.volume = upright.volume;
    c.uprightSlope = metacentricHeightT(upright, cog.z());
    DAVIT_REQUIRE(c.volume > 0.0, "GZ curve: the hull displaces no volume at z = 0",
                  std::to_string(c.volume) + " m³", "> 0", "position the hull at its draft");
    // March outwards from the angle nearest upright so each Newton start is close.
    const std::size_t n = heels.size();
    std::size_t k0 = 0;
    for (std::size_t k = 1; k < n; ++k)
        if (std::abs(heels[k]) < std::abs(heels[k0]))
            k0 = k;
    c.gz.assign(n, 0.0);
    c.sinkage.assign(n, 0.0);
    auto solveAt = [&](std::size_t k, double guess) {
        const Heeled s = sinkToVolume(closed, heels[k], c.volume, guess, o);
        const Eigen::Vector3d g =
            Eigen::AngleAxisd(heels[k], Eigen::Vector3d::UnitX()).toRotationMatrix() * cog;
        c.gz[k] = g.y() - s.h.centreOfBuoyancy.y();
        c.sinkage[k] = s.dz;
        if (s.h.closureError > 1e-6)
            c.warnings.push_back("heel " + deg(heels[k]) + ": the clipped hull is not closed " +
                                 "(volume integrals differ by " + std::to_string(s.h.closureError) +
                                 "): the GZ there is unreliable; close the deck/transom");
    };
    solveAt(k0, 0.0);
    for (std::size_t k = k0 + 1; k < n; ++k)
        solveAt(k, c.sinkage[k - 1]);
    for (std::size_t k = k0; k-- > 0;)
        solveAt(k, c.sinkage[k + 1]);
    return c;
}

std::vector<double> symmetricHeelAngles(double maxHeel, double step)
{
    DAVIT_REQUIRE(maxHeel > 0.0 && maxHeel < 0.5 * kPi && step > 0.0 && step <= maxHeel,
                  "GZ heel range invalid", deg(maxHeel) + " in steps of " + deg(step),
                  "0 < step <= max < 90°");
    const int m = static_cast<int>(std::ceil(maxHeel / step - 1e-9));
    std::vector<double> out;
    for (int k = -m; k <= m; ++k)
        out.push_back(maxHeel * k / m);
    return out;
}

} // namespace davit
