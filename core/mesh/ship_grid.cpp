#include "mesh/ship_grid.h"

#include "base/error.h"
#include "mesh/mesh_ops.h"
#include "mesh/paving.h"
#include "mesh/waterline.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace davit::detail {

double polyLength(const Poly2& p)
{
    double L = 0;
    for (std::size_t k = 0; k + 1 < p.size(); ++k)
        L += (p[k + 1] - p[k]).norm();
    return L;
}

/// n segments of equal arc length along p; endpoints exact.
Poly2 resample(const Poly2& p, int n)
{
    Poly2 out;
    const double L = polyLength(p);
    if (p.size() < 2 || L <= 0) {
        out.assign(static_cast<std::size_t>(n) + 1,
                   p.empty() ? Eigen::Vector2d::Zero() : p.front());
        return out;
    }
    std::size_t seg = 0;
    double s0 = 0; // arc length at p[seg]
    out.push_back(p.front());
    for (int k = 1; k < n; ++k) {
        const double s = L * k / n;
        while (seg + 2 < p.size() && s0 + (p[seg + 1] - p[seg]).norm() < s) {
            s0 += (p[seg + 1] - p[seg]).norm();
            ++seg;
        }
        const double l = (p[seg + 1] - p[seg]).norm();
        const double t = l > 0 ? std::clamp((s - s0) / l, 0.0, 1.0) : 0.0;
        out.push_back(p[seg] + t * (p[seg + 1] - p[seg]));
    }
    out.push_back(p.back());
    return out;
}

namespace {

/// `total` segments shared among `pieces` in proportion to their lengths, at least one each
/// (one each when all lengths are 0); the largest share gives or takes the rounding rest.
std::vector<int> lengthShares(const std::vector<Poly2>& pieces, int total)
{
    double L = 0;
    for (const auto& p : pieces)
        L += polyLength(p);
    std::vector<int> counts(pieces.size(), 1);
    for (std::size_t k = 0; k < pieces.size() && L > 0; ++k)
        counts[k] = std::max(1, static_cast<int>(std::lround(total * polyLength(pieces[k]) / L)));
    int used = std::accumulate(counts.begin(), counts.end(), 0);
    while (used != total && !counts.empty()) {
        auto it = std::max_element(counts.begin(), counts.end());
        if (used > total) {
            if (*it <= 1)
                break;
            --*it;
            --used;
        } else {
            ++*it;
            ++used;
        }
    }
    return counts;
}

} // namespace

Poly2 resamplePieces(const std::vector<Poly2>& pieces, std::vector<int> counts, int total,
                     std::vector<int>* usedCounts)
{
    if (pieces.empty())
        return {};
    if (counts.size() != pieces.size())
        counts = lengthShares(pieces, total);
    Poly2 out;
    for (std::size_t k = 0; k < pieces.size(); ++k) {
        Poly2 r = resample(pieces[k], counts[k]);
        out.insert(out.end(), r.begin() + (k == 0 ? 0 : 1), r.end());
    }
    if (usedCounts)
        *usedCounts = counts;
    return out;
}

/// Splits a section into pieces at its corners and at z = 0: wet pieces then dry pieces.
void splitSection(const Section& s, std::vector<Poly2>& wet, std::vector<Poly2>& dry)
{
    wet.clear();
    dry.clear();
    Poly2 cur{s.pts.front()};
    auto flush = [&]() {
        if (cur.size() >= 2) {
            const double zm = 0.5 * (cur.front().y() + cur.back().y());
            (zm < 0 ? wet : dry).push_back(cur);
        }
        cur = {cur.back()};
    };
    for (std::size_t k = 0; k + 1 < s.pts.size(); ++k) {
        const Eigen::Vector2d a = s.pts[k], b = s.pts[k + 1];
        if ((a.y() < 0 && b.y() > 0) || (a.y() > 0 && b.y() < 0)) {
            const double t = a.y() / (a.y() - b.y());
            Eigen::Vector2d c = a + t * (b - a);
            c.y() = 0.0;
            cur.push_back(c);
            flush();
        }
        cur.push_back(b);
        if (b.y() == 0.0 && k + 2 < s.pts.size())
            flush();
        if (std::find(s.corners.begin(), s.corners.end(), static_cast<int>(k + 1)) !=
            s.corners.end())
            flush();
    }
    flush();
}

namespace {

/// Row indices where the pieces end, from the wet and dry piece counts (0 first).
std::vector<int> pieceBreaks(const std::vector<int>& wetCounts, const std::vector<int>& dryCounts)
{
    std::vector<int> b{0};
    for (const std::vector<int>* c : {&wetCounts, &dryCounts})
        for (int n : *c)
            b.push_back(b.back() + n);
    return b;
}

/// Wet rows w (keel to waterline) and dry rows d joined into one row list.
Poly2 joinRows(Poly2 w, Poly2 d, bool hasWet, bool hasDry)
{
    if (hasWet)
        w.back().y() = 0.0;
    if (hasDry && hasWet)
        d.front() = w.back();
    w.insert(w.end(), d.begin() + 1, d.end());
    w.front().x() = 0.0; // keel on the centreline
    return w;
}

} // namespace

Poly2 sectionRows(const Section& s, int nWet, int nDry, const std::vector<int>& wetRef,
                  const std::vector<int>& dryRef, std::vector<int>* breaks)
{
    std::vector<Poly2> wet, dry;
    splitSection(s, wet, dry);
    std::vector<int> wc{nWet}, dc{nDry};
    Poly2 w = wet.empty() ? Poly2(static_cast<std::size_t>(nWet) + 1, s.pts.front())
                          : resamplePieces(wet, wetRef, nWet, &wc);
    Poly2 d = dry.empty() ? Poly2(static_cast<std::size_t>(nDry) + 1, s.pts.back())
                          : resamplePieces(dry, dryRef, nDry, &dc);
    if (breaks)
        *breaks = pieceBreaks(wc, dc);
    return joinRows(std::move(w), std::move(d), !wet.empty(), !dry.empty());
}

/// Reference piece counts from a representative (midship) section.
void referenceCounts(const Section& s, int nWet, int nDry, std::vector<int>& wetRef,
                     std::vector<int>& dryRef)
{
    std::vector<Poly2> wet, dry;
    splitSection(s, wet, dry);
    wetRef = lengthShares(wet, nWet);
    dryRef = lengthShares(dry, nDry);
}

namespace {

/// The port half under construction: vertices and panels (kind set later by the clipping).
struct HalfHull {
    std::vector<Eigen::Vector3d> v;
    std::vector<Panel> panels;
    void quad(int a, int b, int c, int d)
    {
        Panel p;
        p.vertices = {a, b, c, d};
        panels.push_back(p);
    }
    void tri(int a, int b, int c)
    {
        Panel p;
        p.vertices = {a, b, c, -1};
        panels.push_back(p);
    }
};

/// The side of the grid: rows of station i against station i + 1. Structured grid: quads row by
/// row. Otherwise piece by piece (corners and the waterline stay rows) when both stations have
/// the same pieces, else the wet and the dry part each as one strip; a piece with the same row
/// count on both stations is quads row by row, otherwise a strip paired by arc length (a quad
/// where the next rows of both stations meet within a third of the smaller step, else a
/// triangle advancing the station whose next row comes first). Orientation as the quads
/// (a_j, a_j+1, b_j+1, b_j).
void sidePanels(HalfHull& h, const ShipGrid& g, const std::vector<int>& first)
{
    auto side = [&](int i, int j) { return first[static_cast<std::size_t>(i)] + j; };
    auto rows = [&](int i) {
        return static_cast<int>(g.rows[static_cast<std::size_t>(i)].size()) - 1;
    };
    auto params = [&](int st, int j0, int j1) {
        const Poly2& r = g.rows[static_cast<std::size_t>(st)];
        std::vector<double> t{0.0};
        for (int j = j0; j < j1; ++j)
            t.push_back(
                t.back() +
                (r[static_cast<std::size_t>(j + 1)] - r[static_cast<std::size_t>(j)]).norm());
        for (double& s : t)
            s = t.back() > 0 ? s / t.back() : 0.0;
        return t;
    };
    auto strip = [&](int i, int a0, int a1, int b0, int b1) {
        const std::vector<double> ta = params(i, a0, a1), tb = params(i + 1, b0, b1);
        const int na = a1 - a0, nb = b1 - b0;
        int p = 0, q = 0;
        while (p < na || q < nb) {
            const auto up = static_cast<std::size_t>(p), uq = static_cast<std::size_t>(q);
            if (p < na && q < nb &&
                std::abs(ta[up + 1] - tb[uq + 1]) <=
                    std::min(ta[up + 1] - ta[up], tb[uq + 1] - tb[uq]) / 3.0) {
                h.quad(side(i, a0 + p), side(i, a0 + p + 1), side(i + 1, b0 + q + 1),
                       side(i + 1, b0 + q));
                ++p;
                ++q;
            } else if (q >= nb || (p < na && ta[up + 1] < tb[uq + 1])) {
                h.tri(side(i, a0 + p), side(i, a0 + p + 1), side(i + 1, b0 + q));
                ++p;
            } else {
                h.tri(side(i, a0 + p), side(i + 1, b0 + q + 1), side(i + 1, b0 + q));
                ++q;
            }
        }
    };
    auto piece = [&](int i, int a0, int a1, int b0, int b1) {
        if (a1 - a0 != b1 - b0)
            return strip(i, a0, a1, b0, b1);
        for (int j = 0; j < a1 - a0; ++j)
            h.quad(side(i, a0 + j), side(i, a0 + j + 1), side(i + 1, b0 + j + 1),
                   side(i + 1, b0 + j));
    };
    const int nx = static_cast<int>(g.x.size()) - 1;
    for (int i = 0; i < nx; ++i) {
        if (g.breaks.empty()) {
            piece(i, 0, rows(i), 0, rows(i + 1));
            continue;
        }
        const std::vector<int>& ba = g.breaks[static_cast<std::size_t>(i)];
        const std::vector<int>& bb = g.breaks[static_cast<std::size_t>(i) + 1];
        const int wa = g.wetAt(static_cast<std::size_t>(i));
        const int wb = g.wetAt(static_cast<std::size_t>(i) + 1);
        const auto pa = std::find(ba.begin(), ba.end(), wa) - ba.begin();
        const auto pb = std::find(bb.begin(), bb.end(), wb) - bb.begin();
        if (ba.size() == bb.size() && pa == pb) {
            for (std::size_t k = 0; k + 1 < ba.size(); ++k)
                piece(i, ba[k], ba[k + 1], bb[k], bb[k + 1]);
        } else {
            piece(i, 0, wa, 0, wb);
            piece(i, wa, rows(i), wb, rows(i + 1));
        }
    }
}

/// End cap (transom) of station i in its plane x = x_i: the half region between the section
/// (side vertices first[i] ..), the deck line `deck` and the centreline, paved in the (z, y)
/// plane with panels of size hSize; `forward` reverses the paving's -x normal.
void endCap(HalfHull& h, const ShipGrid& g, int first, const std::vector<int>& deck, std::size_t i,
            double hSize, bool forward)
{
    const Poly2& row = g.rows[i];
    double ymax = 0;
    for (const auto& p : row)
        ymax = std::max(ymax, p.x());
    if (ymax <= 0)
        return;
    std::vector<int> chain; // deck centreline, deck line out, section down to the keel
    for (std::size_t k = deck.size() - 1; k > 0; --k)
        chain.push_back(deck[k]);
    for (int j = static_cast<int>(row.size()) - 1; j >= 0; --j)
        chain.push_back(first + j);
    std::vector<int> uniq;
    for (int c : chain)
        if (uniq.empty() ||
            h.v[static_cast<std::size_t>(c)] != h.v[static_cast<std::size_t>(uniq.back())])
            uniq.push_back(c);
    std::vector<Eigen::Vector3d> plane;
    std::vector<int> local;
    for (int c : uniq) {
        const Eigen::Vector3d& p = h.v[static_cast<std::size_t>(c)];
        plane.emplace_back(p.z(), p.y(), 0.0);
        local.push_back(static_cast<int>(plane.size()) - 1);
    }
    const int nChain = static_cast<int>(plane.size());
    std::vector<Panel> capPanels;
    detail::Paver pv{plane, capPanels, 0, PanelKind::WetHull, 0.0};
    pv.pave(local, hSize, true);
    std::vector<int> map(plane.size());
    for (int k = 0; k < static_cast<int>(plane.size()); ++k) {
        if (k < nChain) {
            map[static_cast<std::size_t>(k)] = uniq[static_cast<std::size_t>(k)];
        } else {
            const Eigen::Vector3d& q = plane[static_cast<std::size_t>(k)];
            h.v.emplace_back(g.x[i], q.y(), q.x());
            map[static_cast<std::size_t>(k)] = static_cast<int>(h.v.size()) - 1;
        }
    }
    for (Panel p : capPanels) {
        const int nvp = p.nVertices();
        for (int k = 0; k < nvp; ++k)
            p.vertices[static_cast<std::size_t>(k)] =
                map[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])];
        if (forward) { // the paving's normal is -x: reverse for the forward end
            if (nvp == 4)
                std::swap(p.vertices[1], p.vertices[3]);
            else
                std::swap(p.vertices[1], p.vertices[2]);
        }
        p.kind = PanelKind::WetHull;
        h.panels.push_back(p);
    }
}

/// Warped quads (where sections change shape quickly) become two flat triangles, split along
/// the shorter diagonal (never into a triangle on the centreline, which would coincide with its
/// mirror image).
void splitWarpedQuads(PanelMesh& half)
{
    std::vector<Panel> ps;
    for (int i = 0; i < half.nPanels(); ++i) {
        Panel p = half.panel(i);
        if (p.nVertices() != 4 || half.geometry(i).warp <= 0.02) {
            ps.push_back(p);
            continue;
        }
        const auto c = half.corners(i);
        auto onCl = [&](int k) { return c[static_cast<std::size_t>(k)].y() == 0.0; };
        const bool bad02 = (onCl(0) && onCl(1) && onCl(2)) || (onCl(0) && onCl(2) && onCl(3));
        const bool bad13 = (onCl(0) && onCl(1) && onCl(3)) || (onCl(1) && onCl(2) && onCl(3));
        if (bad02 && bad13) {
            ps.push_back(p);
            continue;
        }
        const bool d02 = bad13 || (!bad02 && (c[2] - c[0]).norm() <= (c[3] - c[1]).norm());
        Panel a = p, b = p;
        const auto& q = p.vertices;
        a.vertices = d02 ? std::array<int, 4>{q[0], q[1], q[2], -1}
                         : std::array<int, 4>{q[0], q[1], q[3], -1};
        b.vertices = d02 ? std::array<int, 4>{q[0], q[2], q[3], -1}
                         : std::array<int, 4>{q[1], q[2], q[3], -1};
        ps.push_back(a);
        ps.push_back(b);
    }
    std::vector<Eigen::Vector3d> hv = half.vertices();
    half.assign(std::move(hv), std::move(ps));
}

} // namespace

PanelMesh hullFromGrid(const ShipGrid& g, const std::string& name)
{
    HalfHull h;
    const int nx = static_cast<int>(g.x.size()) - 1;
    const int nd = g.nDeck;
    // Side vertices station by station.
    std::vector<int> first{0};
    for (const Poly2& r : g.rows)
        first.push_back(first.back() + static_cast<int>(r.size()));
    for (int i = 0; i <= nx; ++i)
        for (const Eigen::Vector2d& p : g.rows[static_cast<std::size_t>(i)])
            h.v.emplace_back(g.x[static_cast<std::size_t>(i)], p.x(), p.y());
    sidePanels(h, g, first);
    // Points across the deck and the end caps: y scaled by (1 - k/nd), the same expression
    // everywhere so that shared points are bit-identical.
    std::vector<std::vector<int>> deck(static_cast<std::size_t>(nx) + 1);
    for (std::size_t i = 0; i < deck.size(); ++i) {
        const Eigen::Vector2d& p = g.rows[i].back();
        for (int k = 0; k <= nd; ++k) {
            h.v.emplace_back(g.x[i], p.x() * (1.0 - static_cast<double>(k) / nd), p.y());
            deck[i].push_back(static_cast<int>(h.v.size()) - 1);
        }
    }
    for (std::size_t i = 0; i + 1 < deck.size(); ++i)
        for (std::size_t k = 0; k < static_cast<std::size_t>(nd); ++k)
            h.quad(deck[i][k], deck[i][k + 1], deck[i + 1][k + 1], deck[i + 1][k]);
    for (int end = 0; end < 2; ++end) {
        const auto i = static_cast<std::size_t>(end == 0 ? 0 : nx);
        const double cap = g.capSize[static_cast<std::size_t>(end)];
        endCap(h, g, first[i], deck[i], i, cap > 0 ? cap : (g.x.back() - g.x.front()) / nx,
               end == 1);
    }
    PanelMesh half(std::move(h.v), std::move(h.panels));
    mergeCoincidentVertices(half, 0.0);
    double amax = 0;
    for (const auto& gg : half.geometry())
        amax = std::max(amax, gg.area);
    removeDegeneratePanels(half, 1e-12 * amax);
    mergeCoincidentVertices(half, 0.0);
    splitWarpedQuads(half);
    half.name = name;
    PanelMesh full = mirrorY(half, 0.0);
    return clipAtWaterline(full);
}

/// Panel counts for a ship of length L, wet half-girth gw, dry girth gd, deck half-beam bd.
void shipCounts(int wetPanels, double L, double gw, double gd, double bd, int& nx, int& nw,
                int& ndry, int& ndeck)
{
    const double half = wetPanels / 2.0;
    nw = std::max(3, static_cast<int>(std::lround(std::sqrt(half * gw / L))));
    nx = std::max(4, static_cast<int>(std::lround(half / nw)));
    const double h = L / nx;
    ndry = std::max(1, static_cast<int>(std::lround(gd / h)));
    ndeck = std::max(1, static_cast<int>(std::lround(bd / h)));
}

// ---------------------------------------------------------------------------------------------
// Grading toward a gap.

void checkGrading(const GapGrading& g)
{
    auto need = [](bool ok, const char* what, double v, const char* limit) {
        DAVIT_REQUIRE(ok, std::string("grading ") + what + " out of range", std::to_string(v),
                      limit, std::string("give a ") + what + " within " + limit);
    };
    need(std::isfinite(g.panelSize) && g.panelSize >= 0, "panel size", g.panelSize,
         ">= 0 m (0 = no grading)");
    if (g.panelSize == 0)
        return;
    need(std::isfinite(g.centreX), "centre x", g.centreX, "a finite x (m)");
    need(std::isfinite(g.halfLength) && g.halfLength >= 0, "half length", g.halfLength, ">= 0 m");
    need(std::isfinite(g.depth) && g.depth >= 0, "depth", g.depth, ">= 0 m");
    need(std::isfinite(g.growth) && g.growth > 1.0 && g.growth <= 2.0, "growth ratio", g.growth,
         "(1, 2]");
}

namespace {

/// The size wanted at (x, z): panelSize in the zone, growing by ln(growth) per metre of
/// distance (in x and z) from it, at most `bulk`. A size function with slope ln q divides a
/// line into cells whose lengths grow by the factor q from one to the next.
double gradedSize(const GapGrading& g, double x, double z, double bulk)
{
    const double dx = std::max(0.0, std::abs(x - g.centreX) - g.halfLength);
    const double dz = std::max(0.0, -z - g.depth) + std::max(0.0, z);
    return std::min(bulk, g.panelSize + std::log(g.growth) * std::hypot(dx, dz));
}

/// Fractional sample positions u (0 .. cum.size() - 1) that divide the cumulative count `cum`
/// (cum[0] = 0, increasing) into n equal parts; the ends exact.
std::vector<double> equidistribute(const std::vector<double>& cum, int n)
{
    const std::size_t m = cum.size() - 1;
    std::vector<double> u{0.0};
    std::size_t j = 0;
    for (int k = 1; k < n; ++k) {
        const double t = cum[m] * k / n;
        while (j + 1 < m && cum[j + 1] <= t)
            ++j;
        const double d = cum[j + 1] - cum[j];
        u.push_back(static_cast<double>(j) +
                    (d > 0 ? std::clamp((t - cum[j]) / d, 0.0, 1.0) : 0.0));
    }
    u.push_back(static_cast<double>(m));
    return u;
}

/// Cells wanted: the least integer not below the integral (so no cell exceeds its size).
int cellsFor(double integral)
{
    return std::max(1, static_cast<int>(std::ceil(integral - 1e-9)));
}

} // namespace

std::vector<double> gradedStations(double xAft, double xFwd, double bulk, const GapGrading& g)
{
    const double L = xFwd - xAft;
    // Midpoint rule on sub-steps of at most 1 % of the finest cell (the size is piecewise
    // linear in x, so this is exact where it is constant and within 1e-4 elsewhere).
    const double finest = std::min(bulk, g.panelSize);
    const auto m = static_cast<std::size_t>(std::clamp(std::ceil(L / (0.01 * finest)), 100.0, 1e7));
    std::vector<double> cum(m + 1, 0.0);
    for (std::size_t k = 0; k < m; ++k) {
        const double xm = xAft + L * (static_cast<double>(k) + 0.5) / static_cast<double>(m);
        cum[k + 1] = cum[k] + (L / static_cast<double>(m)) / gradedSize(g, xm, 0.0, bulk);
    }
    const int n = cellsFor(cum[m]);
    DAVIT_REQUIRE(n <= 20000, "the grading gives too many stations", std::to_string(n), "<= 20000",
                  "increase the grading panel size or shorten the graded band");
    std::vector<double> x;
    for (double u : equidistribute(cum, n))
        x.push_back(xAft + L * u / static_cast<double>(m));
    x.front() = xAft;
    x.back() = xFwd;
    return x;
}

bool gradingReaches(const GapGrading& g, double x, double bulk)
{
    return g.panelSize > 0 && gradedSize(g, x, 0.0, bulk) < bulk;
}

Poly2 gradedSectionRows(const Section& s, double x, int nWet, int nDry,
                        const std::vector<int>& dryRef, const GapGrading& g, int& wetCount,
                        std::vector<int>& breaks)
{
    std::vector<Poly2> wet, dry;
    splitSection(s, wet, dry);
    double girth = 0;
    for (const Poly2& p : wet)
        girth += polyLength(p);
    const double bulk = girth / nWet;
    const double finest = std::min(bulk, g.panelSize);
    Poly2 w;
    std::vector<int> wc;
    for (const Poly2& piece : wet) {
        // Sub-steps of each polygon segment (at most 1 % of the finest cell), cumulative count
        // of cells by the midpoint rule, then equal parts of it.
        Poly2 pts{piece.front()};
        std::vector<double> cum{0.0};
        for (std::size_t k = 0; k + 1 < piece.size(); ++k) {
            const Eigen::Vector2d a = piece[k], b = piece[k + 1];
            const double len = (b - a).norm();
            const int ns = std::max(1, static_cast<int>(std::ceil(len / (0.01 * finest))));
            for (int t = 0; t < ns; ++t) {
                const Eigen::Vector2d mid = a + (b - a) * ((t + 0.5) / ns);
                cum.push_back(cum.back() + (len / ns) / gradedSize(g, x, mid.y(), bulk));
                pts.push_back(t + 1 == ns ? b
                                          : Eigen::Vector2d(a + (b - a) * (double(t + 1) / ns)));
            }
        }
        const int n = cellsFor(cum.back());
        const std::vector<double> u = equidistribute(cum, n);
        for (std::size_t k = w.empty() ? 0 : 1; k < u.size(); ++k) {
            const auto j = std::min(static_cast<std::size_t>(u[k]), pts.size() - 2);
            const double f = u[k] - static_cast<double>(j);
            w.push_back(k + 1 == u.size() ? pts.back()
                                          : Eigen::Vector2d(pts[j] + f * (pts[j + 1] - pts[j])));
        }
        wc.push_back(n);
    }
    std::vector<int> dc{nDry};
    Poly2 d = dry.empty() ? Poly2(static_cast<std::size_t>(nDry) + 1, s.pts.back())
                          : resamplePieces(dry, dryRef, nDry, &dc);
    wetCount = static_cast<int>(w.size()) - 1;
    breaks = pieceBreaks(wc, dc);
    return joinRows(std::move(w), std::move(d), true, !dry.empty());
}

PanelMesh shipFromSections(const std::function<Section(double)>& station, double xAft, double xFwd,
                           double xMid, int wetPanels, const std::string& name,
                           const GapGrading& grading)
{
    checkGrading(grading);
    const Section mid = station(xMid);
    std::vector<Poly2> wet, dry;
    splitSection(mid, wet, dry);
    double gw = 0, gd = 0;
    for (const auto& p : wet)
        gw += polyLength(p);
    for (const auto& p : dry)
        gd += polyLength(p);
    double bd = 0;
    for (const auto& p : mid.pts)
        bd = std::max(bd, p.x());
    ShipGrid g;
    int nx = 0;
    shipCounts(wetPanels, xFwd - xAft, gw, gd, bd, nx, g.nWet, g.nDry, g.nDeck);
    std::vector<int> wetRef, dryRef;
    referenceCounts(mid, g.nWet, g.nDry, wetRef, dryRef);
    const double bulk = (xFwd - xAft) / nx;
    g.capSize = {bulk, bulk};
    if (grading.panelSize <= 0) {
        for (int i = 0; i <= nx; ++i) {
            const double x = i == nx ? xFwd : xAft + (xFwd - xAft) * i / nx;
            g.x.push_back(x);
            g.rows.push_back(sectionRows(station(x), g.nWet, g.nDry, wetRef, dryRef));
        }
        return hullFromGrid(g, name);
    }
    g.x = gradedStations(xAft, xFwd, bulk, grading);
    // End caps inside the graded region: paved at the size wanted at their waterline.
    g.capSize = {gradedSize(grading, xAft, 0.0, bulk), gradedSize(grading, xFwd, 0.0, bulk)};
    long total = 0;
    for (double x : g.x) {
        const Section s = station(x);
        std::vector<Poly2> sw, sd;
        splitSection(s, sw, sd);
        double girth = 0;
        for (const auto& p : sw)
            girth += polyLength(p);
        int wc = g.nWet;
        std::vector<int> br;
        if (!sw.empty() && gradingReaches(grading, x, girth / g.nWet))
            g.rows.push_back(gradedSectionRows(s, x, g.nWet, g.nDry, dryRef, grading, wc, br));
        else
            g.rows.push_back(sectionRows(s, g.nWet, g.nDry, wetRef, dryRef, &br));
        g.wet.push_back(wc);
        g.breaks.push_back(std::move(br));
        total += static_cast<long>(g.rows.back().size());
        DAVIT_REQUIRE(total <= 400000, "the grading gives too many panels",
                      std::to_string(total) + " side vertices so far", "<= 400000",
                      "increase the grading panel size or shorten the graded band");
    }
    return hullFromGrid(g, name);
}

} // namespace davit::detail
