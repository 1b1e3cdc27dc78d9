#pragma once
// Small meshes of bodies of revolution for the panel-method tests (built here until the mesh
// generators of core/mesh are available): a profile (r, z) from the waterline (z = 0) down to
// the axis is revolved with nAzimuth divisions; the waterline vertices are shared with a lid
// disc at z = 0 (normal +z). Azimuths start at 0 and nAzimuth is a multiple of 4, so the mesh
// is mirror-symmetric about y = 0 and x = 0 with no panel straddling either plane.

#include "mesh/panel_mesh.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

namespace davit::test {

struct ProfilePoint {
    double r, z;
};

/// Revolves `profile` (first point on z = 0, last on the axis r = 0). `lidRings` > 0 adds a
/// lid of that many rings. Hull normals point out of the body, lid normal +z: away from the
/// point (0, 0, zMin/2) (convex-enough bodies), or, with byProfile, to the right of the profile
/// walked from the waterline to the axis (the meridian normal (−dz, dr): any body whose profile
/// goes round its outside in that order, e.g. a column with a plate).
inline PanelMesh revolvedBody(const std::vector<ProfilePoint>& profile, int nAzimuth, int lidRings,
                              bool byProfile = false)
{
    const double pi = std::numbers::pi;
    std::vector<Eigen::Vector3d> verts;
    std::vector<Panel> panels;
    const int nP = static_cast<int>(profile.size());
    // Vertex index of (profile point i, azimuth k); points on the axis collapse to one vertex.
    std::vector<std::vector<int>> id(static_cast<std::size_t>(nP));
    for (int i = 0; i < nP; ++i) {
        const auto& pp = profile[static_cast<std::size_t>(i)];
        if (pp.r <= 1e-12) {
            id[static_cast<std::size_t>(i)].assign(static_cast<std::size_t>(nAzimuth),
                                                   static_cast<int>(verts.size()));
            verts.emplace_back(0.0, 0.0, pp.z);
            continue;
        }
        for (int k = 0; k < nAzimuth; ++k) {
            const double a = 2.0 * pi * k / nAzimuth;
            id[static_cast<std::size_t>(i)].push_back(static_cast<int>(verts.size()));
            verts.emplace_back(pp.r * std::cos(a), pp.r * std::sin(a), pp.z);
        }
    }
    double zMin = 0.0;
    for (const auto& pp : profile)
        zMin = std::min(zMin, pp.z);
    const Eigen::Vector3d centre(0.0, 0.0, 0.5 * zMin);

    auto addPanel = [&](std::vector<int> v, PanelKind kind, const Eigen::Vector3d& wantDir,
                        bool useCentre) {
        // Drop repeated vertices (collapsed axis points) -> triangle.
        std::vector<int> u;
        for (int x : v)
            if (std::find(u.begin(), u.end(), x) == u.end())
                u.push_back(x);
        if (u.size() < 3)
            return;
        Eigen::Vector3d c[4];
        for (std::size_t k = 0; k < u.size(); ++k)
            c[k] = verts[static_cast<std::size_t>(u[k])];
        const PanelGeometry g = computePanelGeometry(c, static_cast<int>(u.size()));
        const Eigen::Vector3d dir = useCentre ? Eigen::Vector3d(g.centroid - centre) : wantDir;
        if (g.normal.dot(dir) < 0)
            std::reverse(u.begin(), u.end());
        Panel p;
        for (std::size_t k = 0; k < u.size(); ++k)
            p.vertices[k] = u[k];
        p.kind = kind;
        panels.push_back(p);
    };
    for (int i = 0; i + 1 < nP; ++i)
        for (int k = 0; k < nAzimuth; ++k) {
            const int k1 = (k + 1) % nAzimuth;
            const auto& a = id[static_cast<std::size_t>(i)];
            const auto& b = id[static_cast<std::size_t>(i + 1)];
            const double dr =
                profile[static_cast<std::size_t>(i + 1)].r - profile[static_cast<std::size_t>(i)].r;
            const double dz =
                profile[static_cast<std::size_t>(i + 1)].z - profile[static_cast<std::size_t>(i)].z;
            const double az = 2.0 * pi * (k + 0.5) / nAzimuth;
            const Eigen::Vector3d meridian(-dz * std::cos(az), -dz * std::sin(az), dr);
            addPanel({a[static_cast<std::size_t>(k)], a[static_cast<std::size_t>(k1)],
                      b[static_cast<std::size_t>(k1)], b[static_cast<std::size_t>(k)]},
                     PanelKind::WetHull, meridian, !byProfile);
        }
    if (lidRings > 0) {
        const double r0 = profile.front().r;
        std::vector<std::vector<int>> ring(static_cast<std::size_t>(lidRings + 1));
        ring[0] = id[0];
        for (int m = 1; m <= lidRings; ++m) {
            const double r = r0 * (1.0 - double(m) / lidRings);
            if (m == lidRings) {
                ring[static_cast<std::size_t>(m)].assign(static_cast<std::size_t>(nAzimuth),
                                                         static_cast<int>(verts.size()));
                verts.emplace_back(0.0, 0.0, 0.0);
                continue;
            }
            for (int k = 0; k < nAzimuth; ++k) {
                const double a = 2.0 * pi * k / nAzimuth;
                ring[static_cast<std::size_t>(m)].push_back(static_cast<int>(verts.size()));
                verts.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
            }
        }
        for (int m = 0; m < lidRings; ++m)
            for (int k = 0; k < nAzimuth; ++k) {
                const int k1 = (k + 1) % nAzimuth;
                const auto& a = ring[static_cast<std::size_t>(m)];
                const auto& b = ring[static_cast<std::size_t>(m + 1)];
                addPanel({a[static_cast<std::size_t>(k)], a[static_cast<std::size_t>(k1)],
                          b[static_cast<std::size_t>(k1)], b[static_cast<std::size_t>(k)]},
                         PanelKind::Lid, Eigen::Vector3d::UnitZ(), false);
            }
    }
    return PanelMesh(std::move(verts), std::move(panels));
}

/// Floating hemisphere of radius a: nPolar divisions of the polar angle (waterline to pole).
inline PanelMesh hemisphere(double a, int nAzimuth, int nPolar, int lidRings)
{
    std::vector<ProfilePoint> prof;
    for (int i = 0; i <= nPolar; ++i) {
        const double t = 0.5 * std::numbers::pi * i / nPolar;
        prof.push_back({i == nPolar ? 0.0 : a * std::cos(t), -a * std::sin(t)});
    }
    return revolvedBody(prof, nAzimuth, lidRings);
}

/// Vertical circular cylinder of radius r and draft T.
inline PanelMesh cylinder(double r, double T, int nAzimuth, int nSide, int nBottom, int lidRings)
{
    std::vector<ProfilePoint> prof;
    for (int i = 0; i <= nSide; ++i)
        prof.push_back({r, -T * i / nSide});
    for (int m = 1; m <= nBottom; ++m)
        prof.push_back({r * (1.0 - double(m) / nBottom), -T});
    return revolvedBody(prof, nAzimuth, lidRings);
}

} // namespace davit::test
