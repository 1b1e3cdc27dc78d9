#include "mesh/hydrostatics.h"

#include "base/error.h"
#include "base/text.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace davit {

Hydrostatics computeHydrostatics(const PanelMesh& mesh)
{
    Hydrostatics h;
    double vx = 0, vy = 0, vz = 0, mx = 0, my = 0, mz = 0;
    double a0 = 0, ax = 0, ay = 0, axx = 0, ayy = 0, axy = 0, wet = 0;
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    bool any = false;
    for (int i = 0; i < mesh.nPanels(); ++i) {
        const Panel& p = mesh.panel(i);
        if (p.kind != PanelKind::WetHull)
            continue;
        any = true;
        const int n = p.nVertices();
        for (int t = 0; t + 2 < n; ++t) {
            const Eigen::Vector3d& a = mesh.vertex(p.vertices[0]);
            const Eigen::Vector3d& b = mesh.vertex(p.vertices[static_cast<std::size_t>(t + 1)]);
            const Eigen::Vector3d& c = mesh.vertex(p.vertices[static_cast<std::size_t>(t + 2)]);
            const Eigen::Vector3d s = 0.5 * (b - a).cross(c - a); // n dS
            const Eigen::Vector3d g = (a + b + c) / 3.0;
            // Edge midpoints: the 3-point rule exact for quadratics on a triangle.
            const Eigen::Vector3d m1 = 0.5 * (a + b), m2 = 0.5 * (b + c), m3 = 0.5 * (c + a);
            auto q = [&](auto f) { return (f(m1) + f(m2) + f(m3)) / 3.0; };
            vx += s.x() * g.x();
            vy += s.y() * g.y();
            vz += s.z() * g.z();
            mx += s.x() * q([](const Eigen::Vector3d& v) { return v.x() * v.x(); });
            my += s.y() * q([](const Eigen::Vector3d& v) { return v.y() * v.y(); });
            mz += s.z() * q([](const Eigen::Vector3d& v) { return v.z() * v.z(); });
            a0 -= s.z();
            ax -= s.z() * g.x();
            ay -= s.z() * g.y();
            axx -= s.z() * q([](const Eigen::Vector3d& v) { return v.x() * v.x(); });
            ayy -= s.z() * q([](const Eigen::Vector3d& v) { return v.y() * v.y(); });
            axy -= s.z() * q([](const Eigen::Vector3d& v) { return v.x() * v.y(); });
            wet += s.norm();
        }
        for (int k = 0; k < n; ++k) {
            lo = lo.cwiseMin(mesh.vertex(p.vertices[static_cast<std::size_t>(k)]));
            hi = hi.cwiseMax(mesh.vertex(p.vertices[static_cast<std::size_t>(k)]));
        }
    }
    DAVIT_REQUIRE(any, "the mesh has no wet panels", "0 wet panels", "> 0",
                  "give a draft, or check that the hull reaches below z = 0");
    h.volumeX = vx;
    h.volumeY = vy;
    h.volumeZ = vz;
    h.volume = (vx + vy + vz) / 3.0;
    const double vmax = std::max({vx, vy, vz}), vmin = std::min({vx, vy, vz});
    h.closureError = h.volume != 0 ? (vmax - vmin) / std::abs(h.volume)
                                   : (vmax == vmin ? 0.0 : std::numeric_limits<double>::infinity());
    if (vx != 0)
        h.centreOfBuoyancy.x() = mx / (2 * vx);
    if (vy != 0)
        h.centreOfBuoyancy.y() = my / (2 * vy);
    if (vz != 0)
        h.centreOfBuoyancy.z() = mz / (2 * vz);
    h.wettedArea = wet;
    h.waterplaneArea = a0;
    h.sx = ax;
    h.sy = ay;
    h.sxx = axx;
    h.syy = ayy;
    h.sxy = axy;
    if (a0 > 0)
        h.waterplaneCentroid = Eigen::Vector2d(ax / a0, ay / a0);
    if (h.volume > 0) {
        h.bmT = (ayy - a0 * h.waterplaneCentroid.y() * h.waterplaneCentroid.y()) / h.volume;
        h.bmL = (axx - a0 * h.waterplaneCentroid.x() * h.waterplaneCentroid.x()) / h.volume;
    }
    h.lower = lo;
    h.upper = hi;
    const double integrals[] = {vx, vy,  vz,  mx,  my,  mz,    a0,   ax,
                                ay, axx, ayy, axy, wet, h.bmT, h.bmL};
    bool finite = h.centreOfBuoyancy.allFinite() && h.waterplaneCentroid.allFinite();
    for (double v : integrals)
        finite = finite && std::isfinite(v);
    if (!finite) {
        const double reach = std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff());
        throw InputError("the hydrostatics of '" + mesh.name + "' overflow (not finite)",
                         "coordinates up to " + formatNumber(reach) + " m",
                         "|coordinate| well below 1e77 m (the 4th power must stay finite)",
                         "check the file's units (ULEN, --scale) and the draft");
    }
    return h;
}

double metacentricHeightT(const Hydrostatics& h, double zG)
{
    return h.centreOfBuoyancy.z() + h.bmT - zG;
}

double metacentricHeightL(const Hydrostatics& h, double zG)
{
    return h.centreOfBuoyancy.z() + h.bmL - zG;
}

MassProperties massFromGyradii(double mass, const Eigen::Vector3d& cog, double rxx, double ryy,
                               double rzz)
{
    DAVIT_REQUIRE(std::isfinite(mass) && mass > 0, "mass must be positive", std::to_string(mass),
                  "> 0 kg");
    DAVIT_REQUIRE(rxx >= 0 && ryy >= 0 && rzz >= 0, "radii of gyration must not be negative",
                  std::to_string(std::min({rxx, ryy, rzz})), ">= 0 m");
    MassProperties mp;
    mp.mass = mass;
    mp.cog = cog;
    mp.inertiaAtCog =
        Eigen::Vector3d(mass * rxx * rxx, mass * ryy * ryy, mass * rzz * rzz).asDiagonal();
    return mp;
}

MassProperties massFromDisplacement(const Hydrostatics& h, double rho, double zG, double rxx,
                                    double ryy, double rzz)
{
    const Eigen::Vector3d cog(h.centreOfBuoyancy.x(), h.centreOfBuoyancy.y(), zG);
    return massFromGyradii(rho * h.volume, cog, rxx, ryy, rzz);
}

Eigen::Matrix<double, 6, 6> rigidBodyMassMatrix(const MassProperties& mp)
{
    const double m = mp.mass;
    const Eigen::Vector3d& r = mp.cog;
    Eigen::Matrix3d rx;
    rx << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
    Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Zero();
    M.topLeftCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
    M.topRightCorner<3, 3>() = -m * rx;
    M.bottomLeftCorner<3, 3>() = m * rx;
    M.bottomRightCorner<3, 3>() =
        mp.inertiaAtCog + m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
    return M;
}

Eigen::Matrix<double, 6, 6> hydrostaticStiffness(const Hydrostatics& h, const MassProperties& mp,
                                                 double rho, double g)
{
    Eigen::Matrix<double, 6, 6> C = Eigen::Matrix<double, 6, 6>::Zero();
    const double rg = rho * g, mg = mp.mass * g;
    const Eigen::Vector3d& b = h.centreOfBuoyancy;
    const Eigen::Vector3d& G = mp.cog;
    C(2, 2) = rg * h.waterplaneArea;
    C(2, 3) = C(3, 2) = rg * h.sy;
    C(2, 4) = C(4, 2) = -rg * h.sx;
    C(3, 3) = rg * (h.syy + h.volume * b.z()) - mg * G.z();
    C(4, 4) = rg * (h.sxx + h.volume * b.z()) - mg * G.z();
    C(3, 4) = C(4, 3) = -rg * h.sxy;
    C(3, 5) = -rg * h.volume * b.x() + mg * G.x();
    C(4, 5) = -rg * h.volume * b.y() + mg * G.y();
    return C;
}

} // namespace davit
