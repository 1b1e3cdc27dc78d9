#pragma once
// Rectangular box meshes for the multi-body regression tests: a box of length L (x), beam B (y)
// and draft T in body axes (origin on the calm waterline at the centre of the waterplane),
// square-ish quad panels of side about h on the four sides and the bottom (WetHull, normals out
// of the body), and, if asked, the waterplane lid at z = 0 (Lid, normal +z) sharing the
// waterline vertices (bem-lessons.md: a lid exactly at z = 0 that shares the hull's waterline
// vertices is smooth). Every face is a regular grid, so the box is exactly symmetric about x = 0
// and y = 0 up to the rounding of the grid coordinates, which is the same on both sides.

#include "mesh/mesh_ops.h"
#include "mesh/panel_mesh.h"

#include <cmath>
#include <numbers>
#include <vector>

namespace davit::test {

/// Grid coordinates in [0, 1] with n intervals: uniform for grade 0, cosine spacing for grade 1
/// (blend in between), toward both ends (both) or toward 0 only. Panels next to a sharp convex
/// edge see the r^(2/3) flow round it; grading toward the edge resolves it (README, section 2).
inline std::vector<double> gridSpacing(int n, double grade, bool both)
{
    std::vector<double> t(static_cast<std::size_t>(n) + 1);
    for (int k = 0; k <= n; ++k) {
        const double u = static_cast<double>(k) / n;
        const double c = both ? 0.5 * (1.0 - std::cos(std::numbers::pi * u))
                              : 1.0 - std::cos(0.5 * std::numbers::pi * u);
        t[static_cast<std::size_t>(k)] = grade == 0.0 ? u : (1.0 - grade) * u + grade * c;
    }
    return t;
}

inline void addGrid(std::vector<Eigen::Vector3d>& v, std::vector<Panel>& panels,
                    const Eigen::Vector3d& p0, const Eigen::Vector3d& u, const Eigen::Vector3d& w,
                    const std::vector<double>& tu, const std::vector<double>& tw, PanelKind kind)
{
    // Corners p0 + tu[a] u + tw[b] w; quad (a,b),(a+1,b),(a+1,b+1),(a,b+1): normal along u x w.
    const int nu = static_cast<int>(tu.size()) - 1, nw = static_cast<int>(tw.size()) - 1;
    const int base = static_cast<int>(v.size());
    for (int b = 0; b <= nw; ++b)
        for (int a = 0; a <= nu; ++a)
            v.push_back(p0 + u * tu[static_cast<std::size_t>(a)] +
                        w * tw[static_cast<std::size_t>(b)]);
    const auto id = [&](int a, int b) { return base + b * (nu + 1) + a; };
    for (int b = 0; b < nw; ++b)
        for (int a = 0; a < nu; ++a) {
            Panel p;
            p.vertices = {id(a, b), id(a + 1, b), id(a + 1, b + 1), id(a, b + 1)};
            p.kind = kind;
            panels.push_back(p);
        }
}

/// Box L x B x T with panels of side about h; lid at z = 0 when `lid`. grade > 0: spacing
/// graded toward the bottom and vertical edges (x and y toward both ends, z toward the bottom
/// only: grading toward the waterline does not help); grade 0: the regular grid.
inline PanelMesh box(double L, double B, double T, double h, bool lid, double grade = 0.0)
{
    const int nx = std::max(1, static_cast<int>(std::lround(L / h)));
    const int ny = std::max(1, static_cast<int>(std::lround(B / h)));
    const int nz = std::max(1, static_cast<int>(std::lround(T / h)));
    const std::vector<double> tx = gridSpacing(nx, grade, true), ty = gridSpacing(ny, grade, true);
    const std::vector<double> tz = gridSpacing(nz, grade, false); // bottom (0) to waterline (1)
    std::vector<Eigen::Vector3d> v;
    std::vector<Panel> p;
    const Eigen::Vector3d ex(L, 0, 0), ey(0, B, 0), ez(0, 0, T);
    const double x0 = -L / 2, y0 = -B / 2;
    addGrid(v, p, {x0, y0, -T}, ey, ex, ty, tx, PanelKind::WetHull);  // bottom, -z
    addGrid(v, p, {-x0, y0, -T}, ey, ez, ty, tz, PanelKind::WetHull); // x = +L/2, +x
    addGrid(v, p, {x0, y0, -T}, ez, ey, tz, ty, PanelKind::WetHull);  // x = -L/2, -x
    addGrid(v, p, {x0, -y0, -T}, ez, ex, tz, tx, PanelKind::WetHull); // y = +B/2, +y
    addGrid(v, p, {x0, y0, -T}, ex, ez, tx, tz, PanelKind::WetHull);  // y = -B/2, -y
    if (lid)
        addGrid(v, p, {x0, y0, 0.0}, ex, ey, tx, ty, PanelKind::Lid); // z = 0, +z
    PanelMesh m(std::move(v), std::move(p));
    mergeCoincidentVertices(m, 1e-9 * std::max({L, B, T}));
    m.name = "box";
    return m;
}

} // namespace davit::test
