#include "mesh/waterline.h"

#include "base/error.h"
#include "base/text.h"
#include "mesh/mesh_ops.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <unordered_map>

namespace davit {

std::pair<Eigen::Matrix3d, Eigen::Vector3d> hullTransform(const PanelMesh& hull,
                                                          const HullPosition& pos)
{
    DAVIT_REQUIRE(std::isfinite(pos.trimRad) && std::isfinite(pos.heelRad),
                  "trim and heel must be finite", "", "", "give angles in degrees at the edges");
    double dz = 0.0;
    if (!std::isnan(pos.draft)) {
        DAVIT_REQUIRE(std::isfinite(pos.draft) && pos.draft > 0, "the draft must be positive",
                      formatNumber(pos.draft) + " m", "> 0 m", "give the draft in metres");
        DAVIT_REQUIRE(hull.nVertices() > 0, "cannot position an empty mesh");
        const auto [lo, hi] = hull.bounds();
        const double height = hi.z() - lo.z();
        DAVIT_REQUIRE(pos.draft <= height * (1.0 + 1e-9),
                      "the draft is larger than the hull '" + hull.name + "' is high",
                      formatNumber(pos.draft) + " m",
                      "<= " + formatNumber(height) + " m (keel to top of the mesh)",
                      "give the depth of the waterline above the keel, within the hull");
        dz = -pos.draft - lo.z();
    }
    const Eigen::Matrix3d R = heelTrimRotation(pos.heelRad, pos.trimRad);
    return {R, R * Eigen::Vector3d(0, 0, dz)};
}

PanelMesh positionHull(const PanelMesh& hull, const HullPosition& pos)
{
    PanelMesh m = hull;
    const auto [R, t] = hullTransform(hull, pos);
    if (!t.isZero() || !R.isIdentity(0.0))
        m.transform(R, t);
    return m;
}

namespace {

struct Clipper {
    std::vector<Eigen::Vector3d> verts;
    std::vector<Panel> out;
    std::vector<char> lidCandidate; ///< per panel of out: a file panel lying flat on z = 0
    std::unordered_map<std::uint64_t, int> cut; // edge -> intersection vertex

    int intersection(int a, int b)
    {
        const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) |
                                  static_cast<std::uint64_t>(std::max(a, b));
        auto it = cut.find(key);
        if (it != cut.end())
            return it->second;
        // Always from the wet end: the mirror image of an edge gives the mirror point.
        const int w = verts[static_cast<std::size_t>(a)].z() < 0 ? a : b;
        const int d = w == a ? b : a;
        const Eigen::Vector3d pw = verts[static_cast<std::size_t>(w)];
        const Eigen::Vector3d pd = verts[static_cast<std::size_t>(d)];
        const double t = pw.z() / (pw.z() - pd.z());
        Eigen::Vector3d p = pw + t * (pd - pw);
        p.z() = 0.0;
        const int idx = static_cast<int>(verts.size());
        verts.push_back(p);
        cut.emplace(key, idx);
        return idx;
    }

    static int sign(double z) { return z < 0 ? -1 : (z > 0 ? 1 : 0); }

    double quality(const std::vector<int>& poly) const
    {
        // Smaller is better: largest (edge length² / area) of the polygon.
        Eigen::Vector3d area = Eigen::Vector3d::Zero();
        double e2 = 0;
        const std::size_t n = poly.size();
        for (std::size_t k = 0; k < n; ++k) {
            const Eigen::Vector3d& a = verts[static_cast<std::size_t>(poly[k])];
            const Eigen::Vector3d& b = verts[static_cast<std::size_t>(poly[(k + 1) % n])];
            e2 = std::max(e2, (b - a).squaredNorm());
            area += a.cross(b);
        }
        const double A = 0.5 * area.norm();
        return A > 0 ? e2 / A : 1e300;
    }

    void emit(const std::vector<int>& poly, const Panel& src, PanelKind kind)
    {
        Panel p = src;
        p.kind = kind;
        const std::size_t n = poly.size();
        if (n < 3)
            return;
        if (n == 3) {
            p.vertices = {poly[0], poly[1], poly[2], -1};
            out.push_back(p);
        } else if (n == 4) {
            p.vertices = {poly[0], poly[1], poly[2], poly[3]};
            out.push_back(p);
        } else if (n == 5) {
            int best = 0;
            double bestQ = 1e301;
            for (int k = 0; k < 5; ++k) {
                auto at = [&](int j) { return poly[static_cast<std::size_t>((k + j) % 5)]; };
                const double q =
                    std::max(quality({at(0), at(1), at(2), at(3)}), quality({at(3), at(4), at(0)}));
                if (q < bestQ * (1 - 1e-12)) {
                    bestQ = q;
                    best = k;
                }
            }
            auto at = [&](int j) { return poly[static_cast<std::size_t>((best + j) % 5)]; };
            p.vertices = {at(0), at(1), at(2), at(3)};
            out.push_back(p);
            p.vertices = {at(3), at(4), at(0), -1};
            out.push_back(p);
        } else {
            // Cannot happen for 3- or 4-sided input (at most 3 corners + 2 cuts); fan it.
            for (std::size_t k = 1; k + 1 < n; ++k) {
                p.vertices = {poly[0], poly[k], poly[k + 1], -1};
                out.push_back(p);
            }
        }
    }

    void clip(const Panel& p, double normalZ)
    {
        const std::size_t before = out.size();
        clipPanel(p, normalZ);
        lidCandidate.resize(out.size(), 0);
        if (out.size() == before + 1 && p.kind == PanelKind::WetHull) {
            bool flat = true;
            for (int k = 0; k < p.nVertices() && flat; ++k)
                flat =
                    verts[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])].z() ==
                    0.0;
            lidCandidate.back() = flat ? 1 : 0;
        }
    }

    void clipPanel(const Panel& p, double normalZ)
    {
        if (p.kind == PanelKind::Lid) {
            out.push_back(p);
            return;
        }
        const int n = p.nVertices();
        int s[4];
        bool anyNeg = false, anyPos = false;
        for (int k = 0; k < n; ++k) {
            s[k] =
                sign(verts[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])].z());
            anyNeg = anyNeg || s[k] < 0;
            anyPos = anyPos || s[k] > 0;
        }
        if (!anyPos && !anyNeg) {
            Panel q = p;
            q.kind = normalZ < 0 ? PanelKind::WetHull : PanelKind::DryHull;
            out.push_back(q);
            return;
        }
        if (!anyPos || !anyNeg) {
            Panel q = p;
            q.kind = anyNeg ? PanelKind::WetHull : PanelKind::DryHull;
            out.push_back(q);
            return;
        }
        if (n == 4 && s[0] * s[2] > 0 && s[1] * s[3] > 0 && s[0] * s[1] < 0) {
            Panel a = p, b = p;
            a.vertices = {p.vertices[0], p.vertices[1], p.vertices[2], -1};
            b.vertices = {p.vertices[0], p.vertices[2], p.vertices[3], -1};
            clipPanel(a, normalZ);
            clipPanel(b, normalZ);
            return;
        }
        std::vector<int> wet, dry;
        for (int k = 0; k < n; ++k) {
            const int a = p.vertices[static_cast<std::size_t>(k)];
            const int b = p.vertices[static_cast<std::size_t>((k + 1) % n)];
            const int sa = s[k], sb = s[(k + 1) % n];
            if (sa <= 0)
                wet.push_back(a);
            if (sa >= 0)
                dry.push_back(a);
            if (sa * sb < 0) {
                const int c = intersection(a, b);
                wet.push_back(c);
                dry.push_back(c);
            }
        }
        emit(wet, p, PanelKind::WetHull);
        emit(dry, p, PanelKind::DryHull);
    }
};

struct Clipped {
    PanelMesh mesh;
    std::vector<char> lidCandidate;
};

Clipped clipGeneral(const PanelMesh& mesh, const ClipOptions& o)
{
    Clipper c;
    c.verts = mesh.vertices();
    const double tol = relativeTolerance(mesh, o.snapTolerance);
    for (auto& v : c.verts)
        if (std::abs(v.z()) <= tol)
            v.z() = 0.0;
    // Panels lying flat within lidTolerance of z = 0 are put exactly on it, so that a lid in
    // the file is neither cut into slivers nor left a hair below the surface.
    const double lidTol = relativeTolerance(mesh, o.lidTolerance);
    for (const Panel& p : mesh.panels()) {
        bool flat = p.kind == PanelKind::WetHull; // as the readers tag it; generated decks are dry
        for (int k = 0; k < p.nVertices() && flat; ++k)
            flat =
                std::abs(c.verts[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])]
                             .z()) <= lidTol;
        if (flat)
            for (int k = 0; k < p.nVertices(); ++k)
                c.verts[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])].z() =
                    0.0;
    }
    c.out.reserve(static_cast<std::size_t>(mesh.nPanels()) * 5 / 4 + 8);
    for (int i = 0; i < mesh.nPanels(); ++i)
        c.clip(mesh.panel(i), mesh.geometry(i).normal.z());
    PanelMesh m(std::move(c.verts), std::move(c.out));
    m.name = mesh.name;
    mergeCoincidentVertices(m, 0.0); // drops unused vertices (panels keep their order)
    return {std::move(m), std::move(c.lidCandidate)};
}

/// Even-odd test of (x, y) against the closed contours.
bool insideContours(const std::vector<WaterlineContour>& contours, double x, double y)
{
    bool inside = false;
    for (const WaterlineContour& c : contours) {
        if (!c.closed)
            continue;
        const std::size_t n = c.points.size();
        for (std::size_t k = 0; k < n; ++k) {
            const Eigen::Vector3d& a = c.points[k];
            const Eigen::Vector3d& b = c.points[(k + 1) % n];
            if ((a.y() > y) != (b.y() > y) &&
                x < a.x() + (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y()))
                inside = !inside;
        }
    }
    return inside;
}

/// The lid candidates (file panels lying flat on z = 0) whose centroid lies inside the
/// waterline of the other wet panels become Lid panels with normal +z.
void markLidPanels(PanelMesh& mesh, const std::vector<char>& candidate)
{
    std::vector<Panel> panels = mesh.panels();
    std::vector<int> flat;
    for (int i = 0; i < mesh.nPanels(); ++i)
        if (candidate[static_cast<std::size_t>(i)] && mesh.geometry(i).area > 0.0) {
            flat.push_back(i);
            panels[static_cast<std::size_t>(i)].kind = PanelKind::DryHull;
        }
    if (flat.empty())
        return;
    // The waterline of the wet panels without the flat ones: what a lid would close.
    const PanelMesh rest(mesh.vertices(), panels);
    const std::vector<WaterlineContour> contours = waterlineContours(rest, 0.0);
    for (int i : flat) {
        Panel& p = panels[static_cast<std::size_t>(i)];
        const PanelGeometry& g = mesh.geometry(i);
        if (insideContours(contours, g.centroid.x(), g.centroid.y())) {
            p.kind = PanelKind::Lid;
            if (g.normal.z() < 0) // keep the first vertex first (the mirror layout's rule)
                std::swap(p.vertices[1], p.vertices[static_cast<std::size_t>(p.nVertices() - 1)]);
        } else {
            p.kind = mesh.panel(i).kind;
        }
    }
    std::vector<Eigen::Vector3d> verts = mesh.vertices();
    const std::string name = mesh.name;
    mesh.assign(std::move(verts), std::move(panels));
    mesh.name = name;
}

} // namespace

PanelMesh clipAtWaterline(const PanelMesh& mesh, const ClipOptions& options)
{
    if (isMirroredY(mesh)) {
        Clipped half = clipGeneral(portHalf(mesh), options);
        PanelMesh out = mirrorY(half.mesh, 0.0);
        std::vector<char> candidate = half.lidCandidate;
        candidate.insert(candidate.end(), half.lidCandidate.begin(), half.lidCandidate.end());
        markLidPanels(out, candidate);
        return out;
    }
    Clipped c = clipGeneral(mesh, options);
    markLidPanels(c.mesh, c.lidCandidate);
    return std::move(c.mesh);
}

PanelMesh positionAndClip(const PanelMesh& hull, const HullPosition& position,
                          const ClipOptions& options)
{
    return clipAtWaterline(positionHull(hull, position), options);
}

std::vector<WaterlineContour> waterlineContours(const PanelMesh& mesh, double tol)
{
    // Directed boundary edges of the wet panels: an edge used once.
    std::map<std::pair<int, int>, int> use; // undirected -> count
    std::vector<std::pair<int, int>> directed;
    for (const Panel& p : mesh.panels()) {
        if (p.kind != PanelKind::WetHull)
            continue;
        const int n = p.nVertices();
        for (int k = 0; k < n; ++k) {
            const int a = p.vertices[static_cast<std::size_t>(k)];
            const int b = p.vertices[static_cast<std::size_t>((k + 1) % n)];
            if (a == b)
                continue;
            ++use[{std::min(a, b), std::max(a, b)}];
            directed.emplace_back(a, b);
        }
    }
    // Reversed (b -> a) so that the contour runs counter-clockwise seen from above.
    std::unordered_map<int, std::vector<int>> nextOf;
    std::unordered_map<int, int> indeg;
    for (auto [a, b] : directed) {
        if (use[{std::min(a, b), std::max(a, b)}] != 1)
            continue;
        if (std::abs(mesh.vertex(a).z()) > tol || std::abs(mesh.vertex(b).z()) > tol)
            continue;
        nextOf[b].push_back(a);
        ++indeg[a];
    }
    std::vector<WaterlineContour> result;
    auto take = [&](int start) {
        WaterlineContour c;
        int v = start;
        c.vertices.push_back(v);
        while (true) {
            auto it = nextOf.find(v);
            if (it == nextOf.end() || it->second.empty())
                break;
            const int w = it->second.back();
            it->second.pop_back();
            if (w == start) {
                c.closed = true;
                break;
            }
            c.vertices.push_back(w);
            v = w;
        }
        for (int i : c.vertices)
            c.points.push_back(mesh.vertex(i));
        const std::size_t n = c.points.size();
        for (std::size_t k = 0; k + 1 < n + (c.closed ? 1 : 0); ++k) {
            const Eigen::Vector3d& a = c.points[k];
            const Eigen::Vector3d& b = c.points[(k + 1) % n];
            c.length += (b - a).norm();
            if (c.closed)
                c.area += 0.5 * (a.x() * b.y() - b.x() * a.y());
        }
        if (n >= 2)
            result.push_back(std::move(c));
    };
    // Open chains first (start where nothing arrives), then the loops.
    std::vector<int> starts;
    for (const auto& [v, nx] : nextOf)
        if (!nx.empty() && indeg[v] == 0)
            starts.push_back(v);
    std::sort(starts.begin(), starts.end());
    for (int s : starts)
        take(s);
    std::vector<int> rest;
    for (const auto& [v, nx] : nextOf)
        if (!nx.empty())
            rest.push_back(v);
    std::sort(rest.begin(), rest.end());
    for (int s : rest)
        if (!nextOf[s].empty())
            take(s);
    return result;
}

} // namespace davit
