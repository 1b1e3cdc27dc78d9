#pragma once
// Internal to core/mesh: paving of a planar polygon (horizontal plane) with quads where
// possible, used for lids (mesh/lid.h) and for the flat faces of generated hulls.
#include "base/error.h"
#include "mesh/panel_mesh.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace davit::detail {

using Points = std::vector<Eigen::Vector3d>;

inline double cross2(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

/// Paves the polygon `poly` (indices into verts, counter-clockwise seen from above, all at the
/// height zLevel) with panels of size about h: an interior block of quads on stations across
/// x inset by h, a lofted band of triangles/quads to the boundary, ear clipping when a vertical
/// line cuts the polygon more than twice. New vertices are appended to verts; panels (normal
/// +z) to out. Boundary vertices are used as they are (shared).
struct Paver {
    Points& verts;
    std::vector<Panel>& out;
    int body;
    PanelKind kind = PanelKind::Lid;
    double zLevel = 0.0;

    void tri(int a, int b, int c)
    {
        Panel p;
        p.vertices = {a, b, c, -1};
        p.kind = kind;
        p.body = body;
        out.push_back(p);
    }
    void quad(int a, int b, int c, int d)
    {
        Panel p;
        p.vertices = {a, b, c, d};
        p.kind = kind;
        p.body = body;
        out.push_back(p);
    }
    const Eigen::Vector3d& P(int i) const { return verts[static_cast<std::size_t>(i)]; }
    int add(double x, double y)
    {
        verts.emplace_back(x, y, zLevel);
        return static_cast<int>(verts.size()) - 1;
    }

    bool convexQuad(int a, int b, int c, int d) const
    {
        const int q[4] = {a, b, c, d};
        double emin = 1e300, emax = 0;
        for (int k = 0; k < 4; ++k) {
            if (cross2(P(q[k]), P(q[(k + 1) % 4]), P(q[(k + 2) % 4])) <= 0)
                return false;
            const double e = (P(q[(k + 1) % 4]) - P(q[k])).norm();
            emin = std::min(emin, e);
            emax = std::max(emax, e);
        }
        // Corner angles: reject very flat corners (sine below 0.25, i.e. > 165 degrees).
        for (int k = 0; k < 4; ++k) {
            const Eigen::Vector3d u = P(q[(k + 1) % 4]) - P(q[k]);
            const Eigen::Vector3d v = P(q[(k + 3) % 4]) - P(q[k]);
            const double s = (u.x() * v.y() - u.y() * v.x()) / (u.norm() * v.norm());
            if (s < 0.25)
                return false;
        }
        return emax < 4.0 * emin;
    }

    /// Ear clipping of a CCW polygon (no interior vertices): the fallback. At each step the
    /// ear with the largest smallest angle is cut, so collinear runs of boundary points (which
    /// are never ears themselves) do not end up in slivers.
    void earClip(std::vector<int> poly)
    {
        // O(n³): bounded so that no contour makes the paver run for hours.
        constexpr std::size_t kMaxEarClipVertices = 2000;
        DAVIT_REQUIRE(poly.size() <= kMaxEarClipVertices,
                      "a waterline contour is too long to pave by ear clipping",
                      std::to_string(poly.size()) + " vertices",
                      "at most " + std::to_string(kMaxEarClipVertices),
                      "re-mesh the hull with fewer waterline panels");
        auto minAngleSine = [&](int a, int b, int c) {
            const double ab = (P(b) - P(a)).norm(), bc = (P(c) - P(b)).norm(),
                         ca = (P(a) - P(c)).norm();
            const double twiceA = cross2(P(a), P(b), P(c));
            // sin of each angle = 2A / (product of the adjacent sides)
            return std::min({twiceA / (ab * ca), twiceA / (ab * bc), twiceA / (bc * ca)});
        };
        while (poly.size() > 3) {
            const std::size_t n = poly.size();
            double best = -1;
            std::size_t bestK = n;
            for (std::size_t k = 0; k < n; ++k) {
                const int a = poly[(k + n - 1) % n], b = poly[k], c = poly[(k + 1) % n];
                // Convex corner, with a margin: (nearly) collinear corners are no ears.
                if (cross2(P(a), P(b), P(c)) <= 1e-9 * (P(b) - P(a)).norm() * (P(c) - P(b)).norm())
                    continue;
                bool inside = false;
                for (std::size_t j = 0; j < n && !inside; ++j) {
                    const int v = poly[j];
                    if (v == a || v == b || v == c)
                        continue;
                    const double c1 = cross2(P(a), P(b), P(v)), c2 = cross2(P(b), P(c), P(v)),
                                 c3 = cross2(P(c), P(a), P(v));
                    const double tol = 1e-12 * (P(c) - P(a)).squaredNorm();
                    inside = c1 > -tol && c2 > -tol && c3 > -tol;
                }
                if (inside)
                    continue;
                const double q = minAngleSine(a, b, c);
                if (q > best) {
                    best = q;
                    bestK = k;
                }
            }
            if (bestK == n) { // no ear (numerically degenerate polygon): fan what is left
                for (std::size_t k = 1; k + 1 < poly.size(); ++k)
                    tri(poly[0], poly[k], poly[k + 1]);
                return;
            }
            tri(poly[(bestK + n - 1) % n], poly[bestK], poly[(bestK + 1) % n]);
            poly.erase(poly.begin() + static_cast<long>(bestK));
        }
        if (poly.size() == 3)
            tri(poly[0], poly[1], poly[2]);
    }

    /// Strip between two columns A (x smaller) and B, both listed bottom to top.
    void column(const std::vector<int>& A, const std::vector<int>& B)
    {
        const int na = static_cast<int>(A.size()) - 1, nb = static_cast<int>(B.size()) - 1;
        int i = 0, j = 0;
        while (i < na || j < nb) {
            const double da = (i + 1.0) / na, db = (j + 1.0) / nb;
            const auto a = [&](int k) { return A[static_cast<std::size_t>(k)]; };
            const auto b = [&](int k) { return B[static_cast<std::size_t>(k)]; };
            if (i < na && j < nb && std::abs(da - db) <= 0.5 / std::max(na, nb)) {
                quad(a(i), b(j), b(j + 1), a(i + 1));
                ++i;
                ++j;
            } else if (j >= nb || (i < na && da < db)) {
                tri(a(i), b(j), a(i + 1));
                ++i;
            } else {
                tri(a(i), b(j), b(j + 1));
                ++j;
            }
        }
    }

    /// Loft between the CCW boundary C and the CCW inner chain Q. Closed: both are loops
    /// (no repeated first point). Open: C runs from one end of the band to the other and Q
    /// likewise, C[0] next to Q[0] and C.back() next to Q.back().
    void band(const std::vector<int>& C0, const std::vector<int>& Q, bool closed)
    {
        const std::size_t m0 = C0.size(), q0 = Q.size();
        std::vector<int> C = C0;
        if (closed) {
            std::size_t s = 0;
            double best = 1e300;
            for (std::size_t i = 0; i < m0; ++i) {
                const double d = (P(C0[i]) - P(Q[0])).squaredNorm();
                if (d < best) {
                    best = d;
                    s = i;
                }
            }
            for (std::size_t i = 0; i < m0; ++i)
                C[i] = C0[(i + s) % m0];
        }
        // Number of steps along each: loops wrap around, chains stop at their last point.
        const std::size_t m = closed ? m0 : m0 - 1, q = closed ? q0 : q0 - 1;
        auto c = [&](std::size_t k) { return C[k % m0]; };
        auto qq = [&](std::size_t k) { return Q[k % q0]; };
        auto params = [&](auto at, std::size_t steps) {
            std::vector<double> t(steps + 1, 0.0);
            for (std::size_t k = 0; k < steps; ++k)
                t[k + 1] = t[k] + (P(at(k + 1)) - P(at(k))).norm();
            for (auto& v : t)
                v = t.back() > 0 ? v / t.back() : 0.0;
            return t;
        };
        const std::vector<double> tc = params(c, m), tq = params(qq, q);
        struct Step {
            bool advC;
            std::size_t i, j;
        };
        std::vector<Step> steps;
        std::size_t i = 0, j = 0;
        while (i < m || j < q) {
            const bool canC = i < m, canQ = j < q;
            const bool okC = canC && cross2(P(c(i)), P(c(i + 1)), P(qq(j))) > 0;
            const bool okQ = canQ && cross2(P(c(i)), P(qq(j + 1)), P(qq(j))) > 0;
            // Shortest new diagonal first (local and robust for offset-like loops); the
            // arc-length parameters break near-ties so that both sides advance evenly.
            bool advC = canC;
            if (canC && canQ) {
                const double dC = (P(c(i + 1)) - P(qq(j))).norm();
                const double dQ = (P(c(i)) - P(qq(j + 1))).norm();
                advC = std::abs(dC - dQ) > 1e-3 * (dC + dQ) ? dC < dQ : tc[i + 1] <= tq[j + 1];
            }
            if (advC && !okC && okQ)
                advC = false;
            else if (!advC && !okQ && okC)
                advC = true;
            steps.push_back({advC, i, j});
            if (advC)
                ++i;
            else
                ++j;
        }
        for (std::size_t k = 0; k < steps.size(); ++k) {
            const Step& st = steps[k];
            if (k + 1 < steps.size() && steps[k + 1].advC != st.advC) {
                // Two triangles of different kinds form the quad (C_i, C_i+1, Q_j+1, Q_j).
                const int a = c(st.i), b = c(st.i + 1), d = qq(st.j), e = qq(st.j + 1);
                if (convexQuad(a, b, e, d)) {
                    quad(a, b, e, d);
                    ++k;
                    continue;
                }
            }
            if (st.advC)
                tri(c(st.i), c(st.i + 1), qq(st.j));
            else
                tri(c(st.i), qq(st.j + 1), qq(st.j));
        }
    }

    /// Paves the CCW polygon `poly` (indices into verts) with target panel size h.
    /// halfOnCentreline: poly is an OPEN chain from a point on y = 0 over y > 0 back to y = 0
    /// (the port half of a symmetric waterline); the region is closed by the centreline, on
    /// which the paving puts its own vertices (all with y = 0 exactly).
    void pave(const std::vector<int>& poly, double h, bool halfOnCentreline = false)
    {
        const std::size_t n = poly.size();
        if (n < (halfOnCentreline ? 2u : 3u))
            return;
        double xmin = 1e300, xmax = -1e300;
        for (int v : poly) {
            xmin = std::min(xmin, P(v).x());
            xmax = std::max(xmax, P(v).x());
        }
        const int K = std::max(2, static_cast<int>(std::lround((xmax - xmin) / h)));
        const double delta = h;
        struct Col {
            double x, lo, hi;
            bool ok;
        };
        std::vector<Col> cols;
        bool simple = true;
        const std::size_t ne = halfOnCentreline ? n : n; // the closing edge is the last one
        for (int k = 1; k < K; ++k) {
            const double x = xmin + (xmax - xmin) * k / K;
            std::vector<double> ys;
            for (std::size_t e = 0; e < ne; ++e) {
                const Eigen::Vector3d& a = P(poly[e]);
                const Eigen::Vector3d& b = P(poly[(e + 1) % n]);
                const bool closing = e + 1 == n;
                if ((a.x() <= x && x < b.x()) || (b.x() <= x && x < a.x()))
                    ys.push_back(closing && halfOnCentreline
                                     ? 0.0
                                     : a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x()));
            }
            std::sort(ys.begin(), ys.end());
            if (ys.size() != 2) {
                simple = simple && ys.size() < 2;
                cols.push_back({x, 0, 0, false});
                continue;
            }
            const double lo = halfOnCentreline ? 0.0 : ys[0] + delta;
            const double hi = ys[1] - delta;
            cols.push_back({x, lo, hi, hi - lo > 0.5 * h});
        }
        int bestStart = -1, bestLen = 0;
        for (int k = 0; k < static_cast<int>(cols.size());) {
            if (!cols[static_cast<std::size_t>(k)].ok) {
                ++k;
                continue;
            }
            int e = k;
            while (e < static_cast<int>(cols.size()) && cols[static_cast<std::size_t>(e)].ok)
                ++e;
            if (e - k > bestLen) {
                bestLen = e - k;
                bestStart = k;
            }
            k = e;
        }
        if (!simple || bestLen < 2) {
            std::vector<int> closedPoly = poly;
            if (halfOnCentreline) {
                const Eigen::Vector3d a = P(poly.front()), b = P(poly.back());
                const int ns =
                    std::max(1, static_cast<int>(std::lround(std::abs(a.x() - b.x()) / h)));
                for (int k = 1; k < ns; ++k)
                    closedPoly.push_back(add(b.x() + (a.x() - b.x()) * k / ns, 0.0));
            }
            earClip(closedPoly);
            return;
        }
        std::vector<std::vector<int>> nodes;
        for (int k = bestStart; k < bestStart + bestLen; ++k) {
            const Col& cl = cols[static_cast<std::size_t>(k)];
            const int rows = std::max(1, static_cast<int>(std::lround((cl.hi - cl.lo) / h)));
            std::vector<int> col;
            for (int r = 0; r <= rows; ++r)
                col.push_back(
                    add(cl.x,
                        r == 0 ? cl.lo : (r == rows ? cl.hi : cl.lo + (cl.hi - cl.lo) * r / rows)));
            nodes.push_back(std::move(col));
        }
        for (std::size_t k = 0; k + 1 < nodes.size(); ++k)
            column(nodes[k], nodes[k + 1]);
        std::vector<int> loop;
        if (halfOnCentreline) {
            // Open inner chain: right column up, top row leftwards, left column down.
            for (std::size_t r = 0; r < nodes.back().size(); ++r)
                loop.push_back(nodes.back()[r]);
            for (std::size_t k = nodes.size() - 1; k-- > 0;)
                loop.push_back(nodes[k].back());
            for (std::size_t r = nodes.front().size() - 1; r-- > 0;)
                loop.push_back(nodes.front()[r]);
            // The chain must start at the end nearer the core's right (forward) column.
            std::vector<int> C = poly;
            if (P(C.front()).x() < P(C.back()).x())
                return earClip(C); // not the orientation a CCW port half has
            band(C, loop, false);
            return;
        }
        for (std::size_t k = 0; k < nodes.size(); ++k)
            loop.push_back(nodes[k].front());
        for (std::size_t r = 1; r < nodes.back().size(); ++r)
            loop.push_back(nodes.back()[r]);
        for (std::size_t k = nodes.size() - 1; k-- > 0;)
            loop.push_back(nodes[k].back());
        for (std::size_t r = nodes.front().size() - 1; r-- > 1;)
            loop.push_back(nodes.front()[r]);
        band(poly, loop, true);
    }
};

} // namespace davit::detail
