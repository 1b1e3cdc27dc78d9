#include "mesh/generators.h"

#include "base/error.h"
#include "base/input_file.h"
#include "base/paths.h"
#include "base/text.h"
#include "base/units.h"
#include "mesh/hydrostatics.h"
#include "mesh/lid.h"
#include "mesh/mesh_ops.h"
#include "mesh/paving.h"
#include "mesh/waterline.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <numeric>
#include <sstream>

namespace fs = std::filesystem;

namespace davit {

namespace {

using Poly2 = std::vector<Eigen::Vector2d>; // (y, z)

void requirePositive(double v, const char* what)
{
    DAVIT_REQUIRE(std::isfinite(v) && v > 0, std::string(what) + " must be positive",
                  std::to_string(v), "> 0");
}

int panelsArg(int n)
{
    DAVIT_REQUIRE(n >= 8 && n <= 200000, "number of panels out of range", std::to_string(n),
                  "8 .. 200000", "give --panels between 8 and 200000");
    return n;
}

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

/// Concatenated resampling of consecutive pieces with the given segment counts.
Poly2 resamplePieces(const std::vector<Poly2>& pieces, std::vector<int> counts, int total)
{
    if (pieces.empty())
        return {};
    if (counts.size() != pieces.size()) {
        // Allocate in proportion to length, at least one segment each.
        double L = 0;
        for (const auto& p : pieces)
            L += polyLength(p);
        counts.assign(pieces.size(), 1);
        int used = static_cast<int>(pieces.size());
        for (std::size_t k = 0; k < pieces.size() && L > 0; ++k) {
            const int c =
                std::max(1, static_cast<int>(std::lround(total * polyLength(pieces[k]) / L)));
            counts[k] = c;
        }
        used = std::accumulate(counts.begin(), counts.end(), 0);
        while (used != total) {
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
    }
    Poly2 out;
    for (std::size_t k = 0; k < pieces.size(); ++k) {
        Poly2 r = resample(pieces[k], counts[k]);
        out.insert(out.end(), r.begin() + (k == 0 ? 0 : 1), r.end());
    }
    return out;
}

/// A section from keel (y = 0) to deck edge with corner points that must stay grid lines.
struct Section {
    Poly2 pts;
    std::vector<int> corners;
};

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

struct ShipGrid {
    std::vector<double> x;   // stations, aft to forward
    std::vector<Poly2> rows; // per station: nWet + nDry + 1 points (y, z)
    int nWet = 0, nDry = 0, nDeck = 1;
};

/// Resamples a section into the grid rows: wet part nWet segments, dry part nDry.
Poly2 sectionRows(const Section& s, int nWet, int nDry, const std::vector<int>& wetRef,
                  const std::vector<int>& dryRef)
{
    std::vector<Poly2> wet, dry;
    splitSection(s, wet, dry);
    Poly2 w = wet.empty() ? Poly2(static_cast<std::size_t>(nWet) + 1, s.pts.front())
                          : resamplePieces(wet, wetRef, nWet);
    Poly2 d = dry.empty() ? Poly2(static_cast<std::size_t>(nDry) + 1, s.pts.back())
                          : resamplePieces(dry, dryRef, nDry);
    if (!wet.empty())
        w.back().y() = 0.0;
    if (!dry.empty() && !wet.empty())
        d.front() = w.back();
    w.insert(w.end(), d.begin() + 1, d.end());
    w.front().x() = 0.0; // keel on the centreline
    return w;
}

/// Reference piece counts from a representative (midship) section.
void referenceCounts(const Section& s, int nWet, int nDry, std::vector<int>& wetRef,
                     std::vector<int>& dryRef)
{
    std::vector<Poly2> wet, dry;
    splitSection(s, wet, dry);
    auto alloc = [](const std::vector<Poly2>& pcs, int total) {
        Poly2 dummy;
        std::vector<int> c;
        double L = 0;
        for (const auto& p : pcs)
            L += polyLength(p);
        for (const auto& p : pcs)
            c.push_back(std::max(1, static_cast<int>(std::lround(total * polyLength(p) / L))));
        int used = std::accumulate(c.begin(), c.end(), 0);
        while (used != total && !c.empty()) {
            auto it = std::max_element(c.begin(), c.end());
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
        return c;
    };
    wetRef = alloc(wet, nWet);
    dryRef = alloc(dry, nDry);
}

/// Port half of a ship-like hull from the grid (side, deck, end caps), then mirrored and
/// tagged wet/dry at z = 0.
PanelMesh hullFromGrid(const ShipGrid& g, const std::string& name)
{
    std::vector<Eigen::Vector3d> v;
    std::vector<Panel> panels;
    const int nx = static_cast<int>(g.x.size()) - 1;
    const int nr = g.nWet + g.nDry;
    const int nd = g.nDeck;
    auto side = [&](int i, int j) { return i * (nr + 1) + j; };
    for (int i = 0; i <= nx; ++i)
        for (int j = 0; j <= nr; ++j) {
            const Eigen::Vector2d& p =
                g.rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
            v.emplace_back(g.x[static_cast<std::size_t>(i)], p.x(), p.y());
        }
    auto quad = [&](int a, int b, int c, int d) {
        Panel p;
        p.vertices = {a, b, c, d};
        panels.push_back(p);
    };
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < nr; ++j)
            quad(side(i, j), side(i, j + 1), side(i + 1, j + 1), side(i + 1, j));
    // Points across the deck and the end caps: y scaled by (1 - k/nd), the same expression
    // everywhere so that shared points are bit-identical.
    auto across = [&](int i, int j, int k) {
        const Eigen::Vector2d& p = g.rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
        v.emplace_back(g.x[static_cast<std::size_t>(i)],
                       p.x() * (1.0 - static_cast<double>(k) / nd), p.y());
        return static_cast<int>(v.size()) - 1;
    };
    std::vector<std::vector<int>> deck(static_cast<std::size_t>(nx) + 1);
    for (int i = 0; i <= nx; ++i)
        for (int k = 0; k <= nd; ++k)
            deck[static_cast<std::size_t>(i)].push_back(across(i, nr, k));
    for (int i = 0; i < nx; ++i)
        for (int k = 0; k < nd; ++k) {
            const auto& a = deck[static_cast<std::size_t>(i)];
            const auto& b = deck[static_cast<std::size_t>(i + 1)];
            quad(a[static_cast<std::size_t>(k)], a[static_cast<std::size_t>(k + 1)],
                 b[static_cast<std::size_t>(k + 1)], b[static_cast<std::size_t>(k)]);
        }
    // End caps (transoms) in the planes x = x_0 and x = x_n: paved in the (z, y) plane as the
    // half region between the section, the deck line and the centreline.
    double hSize = (g.x.back() - g.x.front()) / nx;
    for (int end = 0; end < 2; ++end) {
        const int i = end == 0 ? 0 : nx;
        const auto& row = g.rows[static_cast<std::size_t>(i)];
        double ymax = 0;
        for (const auto& p : row)
            ymax = std::max(ymax, p.x());
        if (ymax <= 0)
            continue;
        std::vector<int> chain; // deck centreline, deck line out, section down to the keel
        for (int k = nd; k > 0; --k)
            chain.push_back(deck[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)]);
        for (int j = nr; j >= 0; --j)
            chain.push_back(side(i, j));
        std::vector<int> uniq;
        for (int c : chain)
            if (uniq.empty() ||
                v[static_cast<std::size_t>(c)] != v[static_cast<std::size_t>(uniq.back())])
                uniq.push_back(c);
        std::vector<Eigen::Vector3d> plane;
        std::vector<int> local;
        for (int c : uniq) {
            const Eigen::Vector3d& p = v[static_cast<std::size_t>(c)];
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
                v.emplace_back(g.x[static_cast<std::size_t>(i)], q.y(), q.x());
                map[static_cast<std::size_t>(k)] = static_cast<int>(v.size()) - 1;
            }
        }
        for (Panel p : capPanels) {
            const int nvp = p.nVertices();
            for (int k = 0; k < nvp; ++k)
                p.vertices[static_cast<std::size_t>(k)] =
                    map[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])];
            if (end == 1) { // the paving's normal is -x: reverse for the forward end
                if (nvp == 4)
                    std::swap(p.vertices[1], p.vertices[3]);
                else
                    std::swap(p.vertices[1], p.vertices[2]);
            }
            p.kind = PanelKind::WetHull;
            panels.push_back(p);
        }
    }
    PanelMesh half(std::move(v), std::move(panels));
    mergeCoincidentVertices(half, 0.0);
    double amax = 0;
    for (const auto& gg : half.geometry())
        amax = std::max(amax, gg.area);
    removeDegeneratePanels(half, 1e-12 * amax);
    mergeCoincidentVertices(half, 0.0);
    // Warped quads (where sections change shape quickly) become two flat triangles, split
    // along the shorter diagonal.
    {
        std::vector<Panel> ps;
        for (int i = 0; i < half.nPanels(); ++i) {
            Panel p = half.panel(i);
            if (p.nVertices() == 4 && half.geometry(i).warp > 0.02) {
                const auto c = half.corners(i);
                // A triangle with all corners on y = 0 would coincide with its mirror image.
                auto onCl = [&](int k) { return c[static_cast<std::size_t>(k)].y() == 0.0; };
                const bool bad02 =
                    (onCl(0) && onCl(1) && onCl(2)) || (onCl(0) && onCl(2) && onCl(3));
                const bool bad13 =
                    (onCl(0) && onCl(1) && onCl(3)) || (onCl(1) && onCl(2) && onCl(3));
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
            } else {
                ps.push_back(p);
            }
        }
        std::vector<Eigen::Vector3d> hv = half.vertices();
        half.assign(std::move(hv), std::move(ps));
    }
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

PanelMesh shipFromSections(const std::function<Section(double)>& station, double xAft, double xFwd,
                           double xMid, int wetPanels, const std::string& name)
{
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
    for (int i = 0; i <= nx; ++i) {
        const double x = i == nx ? xFwd : xAft + (xFwd - xAft) * i / nx;
        g.x.push_back(x);
        g.rows.push_back(sectionRows(station(x), g.nWet, g.nDry, wetRef, dryRef));
    }
    return hullFromGrid(g, name);
}

/// Scales z of every vertex below the waterline so that the volume becomes `target`.
PanelMesh matchVolume(const PanelMesh& m, double target)
{
    const double v = computeHydrostatics(m).volume;
    DAVIT_REQUIRE(v > 0, "generated hull has no displacement", std::to_string(v));
    const double s = target / v;
    std::vector<Eigen::Vector3d> verts = m.vertices();
    for (auto& p : verts)
        if (p.z() < 0)
            p.z() *= s;
    PanelMesh out(std::move(verts), m.panels());
    out.name = m.name;
    return out;
}

/// Flat horizontal face: paves the half region between the CCW chain `polygon` (from y = 0
/// over y > 0 back to y = 0, at one height) and the centreline, appending its
/// vertices and panels; normal +z (up = true) or -z.
void flatFace(std::vector<Eigen::Vector3d>& v, std::vector<Panel>& panels,
              const std::vector<int>& polygon, double h, bool up, PanelKind kind)
{
    std::vector<Panel> out;
    detail::Paver pv{v, out, 0, kind, v[static_cast<std::size_t>(polygon.front())].z()};
    pv.pave(polygon, h, true);
    for (Panel& p : out) {
        if (!up) {
            if (p.nVertices() == 4)
                std::swap(p.vertices[1], p.vertices[3]);
            else
                std::swap(p.vertices[1], p.vertices[2]);
        }
        panels.push_back(p);
    }
}

} // namespace

// ---------------------------------------------------------------------------------------------
PanelMesh makeHemisphere(double radius, int wetPanels)
{
    requirePositive(radius, "hemisphere radius");
    panelsArg(wetPanels);
    // wetPanels ~ nt * np with square panels: np = 4 nt.
    const int nt = std::max(2, static_cast<int>(std::lround(std::sqrt(wetPanels / 4.0))));
    const int nh = 2 * nt; // half of np = 4 nt
    std::vector<Eigen::Vector3d> v{{0.0, 0.0, -radius}};
    auto at = [&](int i, int k) { return i == 0 ? 0 : 1 + (i - 1) * (nh + 1) + k; };
    for (int i = 1; i <= nt; ++i) {
        const double th = 0.5 * kPi * i / nt;
        const double s = i == nt ? 1.0 : std::sin(th), c = i == nt ? 0.0 : std::cos(th);
        for (int k = 0; k <= nh; ++k) {
            const double ph = kPi * k / nh;
            double x = radius * s * std::cos(ph), y = radius * s * std::sin(ph);
            if (k == 0) {
                x = radius * s;
                y = 0.0;
            } else if (k == nh) {
                x = -radius * s;
                y = 0.0;
            } else if (2 * k == nh) {
                x = 0.0;
            }
            v.emplace_back(x, y, -radius * c);
        }
    }
    std::vector<Panel> panels;
    for (int k = 0; k < nh; ++k) {
        Panel p;
        p.vertices = {0, at(1, k + 1), at(1, k), -1};
        panels.push_back(p);
    }
    for (int i = 1; i < nt; ++i)
        for (int k = 0; k < nh; ++k) {
            Panel p;
            p.vertices = {at(i, k), at(i, k + 1), at(i + 1, k + 1), at(i + 1, k)};
            panels.push_back(p);
        }
    PanelMesh half(std::move(v), std::move(panels));
    half.name = "hemisphere R=" + std::to_string(radius);
    // The deck at z = 0 is paved like a lid and tagged dry.
    PanelMesh withDeck = addLid(mirrorY(half, 0.0));
    std::vector<Panel> p = withDeck.panels();
    for (Panel& q : p)
        if (q.kind == PanelKind::Lid)
            q.kind = PanelKind::DryHull;
    PanelMesh m(withDeck.vertices(), std::move(p));
    m.name = half.name;
    return m;
}

PanelMesh makeCylinder(double radius, double draft, double freeboard, int wetPanels)
{
    requirePositive(radius, "cylinder radius");
    requirePositive(draft, "cylinder draft");
    DAVIT_REQUIRE(std::isfinite(freeboard) && freeboard >= 0, "freeboard must not be negative",
                  std::to_string(freeboard), ">= 0");
    panelsArg(wetPanels);
    // Side np * nz panels of about the same size h, plus the bottom (about pi R^2 / h^2).
    const double area = 2 * kPi * radius * draft + kPi * radius * radius;
    const double h = std::sqrt(area / wetPanels);
    const int nh = std::max(3, static_cast<int>(std::lround(kPi * radius / h))); // half circle
    const int nz = std::max(1, static_cast<int>(std::lround(draft / h)));
    const int nzd = freeboard > 0 ? std::max(1, static_cast<int>(std::lround(freeboard / h))) : 0;
    const double hc = kPi * radius / nh;
    std::vector<Eigen::Vector3d> v;
    std::vector<std::vector<int>> ring;
    const int rows = nz + nzd;
    for (int j = 0; j <= rows; ++j) {
        const double z =
            j < nz ? -draft + draft * j / nz
                   : (j == nz ? 0.0 : (j == rows ? freeboard : freeboard * (j - nz) / nzd));
        std::vector<int> r;
        for (int k = 0; k <= nh; ++k) {
            const double ph = kPi * k / nh;
            double x = radius * std::cos(ph), y = radius * std::sin(ph);
            if (k == 0) {
                x = radius;
                y = 0;
            } else if (k == nh) {
                x = -radius;
                y = 0;
            } else if (2 * k == nh) {
                x = 0;
            }
            v.emplace_back(x, y, z);
            r.push_back(static_cast<int>(v.size()) - 1);
        }
        ring.push_back(r);
    }
    std::vector<Panel> panels;
    for (int j = 0; j < rows; ++j)
        for (int k = 0; k < nh; ++k) {
            Panel p;
            p.vertices = {ring[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)],
                          ring[static_cast<std::size_t>(j)][static_cast<std::size_t>(k + 1)],
                          ring[static_cast<std::size_t>(j + 1)][static_cast<std::size_t>(k + 1)],
                          ring[static_cast<std::size_t>(j + 1)][static_cast<std::size_t>(k)]};
            panels.push_back(p);
        }
    // Bottom and top: half discs closed along the centreline.
    for (int face = 0; face < 2; ++face) {
        const auto& r = ring[face == 0 ? 0 : static_cast<std::size_t>(rows)];
        flatFace(v, panels, r, hc, face == 1, PanelKind::WetHull);
    }
    PanelMesh half(std::move(v), std::move(panels));
    mergeCoincidentVertices(half, 0.0);
    half.name = "cylinder R=" + std::to_string(radius) + " T=" + std::to_string(draft);
    return clipAtWaterline(mirrorY(half, 0.0));
}

PanelMesh makeBox(double length, double beam, double draft, double freeboard, int wetPanels)
{
    requirePositive(length, "box length");
    requirePositive(beam, "box beam");
    requirePositive(draft, "box draft");
    requirePositive(freeboard, "box freeboard");
    panelsArg(wetPanels);
    const double b = 0.5 * beam;
    auto station = [&](double) {
        Section s;
        s.pts = {{0.0, -draft}, {b, -draft}, {b, 0.0}, {b, freeboard}};
        s.corners = {1};
        return s;
    };
    // Wet area L(B + 2T) + 2BT ~ wetPanels h^2; the generic ship counts use the half girth.
    return shipFromSections(station, -0.5 * length, 0.5 * length, 0.0, wetPanels,
                            "box " + std::to_string(length) + " x " + std::to_string(beam) + " x " +
                                std::to_string(draft));
}

PanelMesh makeWigley(const WigleyParameters& w, int wetPanels)
{
    requirePositive(w.length, "Wigley length");
    requirePositive(w.beam, "Wigley beam");
    requirePositive(w.draft, "Wigley draft");
    requirePositive(w.freeboard, "Wigley freeboard");
    panelsArg(wetPanels);
    auto station = [&](double x) {
        const double xi = 2 * x / w.length;
        Section s;
        const int n = 40;
        for (int k = 0; k <= n; ++k) {
            const double z = -w.draft + w.draft * k / n;
            const double zeta = k == n ? 0.0 : z / w.draft;
            const double a = 1 - xi * xi;
            const double y =
                0.5 * w.beam *
                ((1 - zeta * zeta) * a * (1 + w.c1 * xi * xi + w.c2 * std::pow(xi, 4)) +
                 w.c3 * zeta * zeta * (1 - std::pow(zeta, 8)) * std::pow(a, 4));
            s.pts.emplace_back(std::max(0.0, y), k == n ? 0.0 : z);
        }
        s.pts.emplace_back(s.pts.back().x(), w.freeboard);
        return s;
    };
    return shipFromSections(station, -0.5 * w.length, 0.5 * w.length, 0.0, wetPanels,
                            "Wigley L=" + std::to_string(w.length));
}

// ---------------------------------------------------------------------------------------------
ShipOffsets readMgf(const fs::path& path)
{
    std::istringstream in(readInputFile(path, "offsets file", kTableFileLimit));
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) {
        if (!l.empty() && l.back() == '\r')
            l.pop_back();
        lines.push_back(l);
    }
    auto nums = [&](std::size_t i, std::size_t want) {
        if (i >= lines.size())
            throw FileError(path.string(), static_cast<long>(lines.size()),
                            "offsets file ends early (truncated?)");
        std::istringstream ss(lines[i]);
        std::vector<double> v;
        std::string tok;
        while (ss >> tok) {
            double d = 0;
            auto [p, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), d);
            if (ec != std::errc() || p != tok.data() + tok.size() || !std::isfinite(d))
                throw FileError(path.string(), static_cast<long>(i + 1),
                                "expected a number, found '" + printable(tok, 24) + "'");
            v.push_back(d);
        }
        if (v.size() != want)
            throw FileError(path.string(), static_cast<long>(i + 1),
                            "expected " + std::to_string(want) + " number(s), found " +
                                std::to_string(v.size()));
        return v;
    };
    ShipOffsets o;
    if (lines.size() < 6)
        throw FileError(path.string(), static_cast<long>(lines.size()), "offsets file too short");
    o.name = lines[0];
    o.lpp = nums(4, 1)[0];
    // Then per section: id, x from midship, n, n lines "half-breadth z" (to the end).
    std::size_t i = 5;
    auto blank = [&](std::size_t k) {
        return lines[k].find_first_not_of(" \t") == std::string::npos;
    };
    while (true) {
        while (i < lines.size() && blank(i))
            ++i;
        if (i >= lines.size())
            break;
        nums(i, 1); // section id
        ShipOffsets::Station st;
        st.x = nums(i + 1, 1)[0];
        const double nn = nums(i + 2, 1)[0];
        if (nn < 2 || nn > 10000 || nn != std::floor(nn))
            throw FileError(path.string(), static_cast<long>(i + 3), "bad number of offsets");
        const int n = static_cast<int>(nn);
        for (int k = 0; k < n; ++k) {
            const auto v = nums(i + 3 + static_cast<std::size_t>(k), 2);
            st.points.emplace_back(v[0], v[1]);
        }
        i += 3 + static_cast<std::size_t>(n);
        o.stations.push_back(std::move(st));
    }
    std::sort(o.stations.begin(), o.stations.end(),
              [](const auto& a, const auto& b) { return a.x < b.x; });
    return o;
}

PanelMesh makeS175(double draft, int wetPanels, const fs::path& offsets)
{
    requirePositive(draft, "S175 draft");
    panelsArg(wetPanels);
    const fs::path file = offsets.empty()
                              ? resourceDir() / "hulls" / "s175" / "S175_offsets_shipx_geometry.mgf"
                              : offsets;
    ShipOffsets o = readMgf(file);
    DAVIT_REQUIRE(o.stations.size() >= 2, "too few stations in the offsets");
    // The ShipX offsets give x positive AFT: the station at x = -87.5 m carries the bulb
    // (widest near the keel) and the published LCB is 2.55 m aft of midship (VERES input.hyd,
    // MSS toolbox). conventions.md wants x forward, so mirror the stations in x.
    for (auto& st : o.stations)
        st.x = -st.x;
    std::reverse(o.stations.begin(), o.stations.end());
    // Each station's section from the keel up, in body axes (z = 0 at the waterline).
    std::vector<Section> secs;
    for (const auto& st : o.stations) {
        Section s;
        auto pts = st.points;
        std::sort(pts.begin(), pts.end(),
                  [](const auto& a, const auto& b) { return a.y() < b.y(); });
        if (pts.front().x() > 0)
            s.pts.emplace_back(0.0, pts.front().y() - draft);
        for (const auto& p : pts)
            s.pts.emplace_back(p.x(), p.y() - draft);
        s.pts.front().x() = 0.0;
        secs.push_back(s);
    }
    const double xAft = o.stations.front().x, xFwd = o.stations.back().x;
    // Midship section for the counts.
    std::size_t im = 0;
    for (std::size_t k = 0; k < o.stations.size(); ++k)
        if (std::abs(o.stations[k].x) < std::abs(o.stations[im].x))
            im = k;
    std::vector<Poly2> wet, dry;
    splitSection(secs[im], wet, dry);
    double gw = 0, gd = 0, bd = 0;
    for (const auto& p : wet)
        gw += polyLength(p);
    for (const auto& p : dry)
        gd += polyLength(p);
    for (const auto& p : secs[im].pts)
        bd = std::max(bd, p.x());
    ShipGrid g;
    int nx = 0;
    shipCounts(wetPanels, xFwd - xAft, gw, gd, bd, nx, g.nWet, g.nDry, g.nDeck);
    std::vector<Poly2> rows;
    for (const auto& s : secs)
        rows.push_back(sectionRows(s, g.nWet, g.nDry, {}, {}));
    // Stations evenly spaced, the given sections interpolated linearly row by row; the given
    // stations themselves are kept when they fall within a third of a spacing.
    for (int i = 0; i <= nx; ++i) {
        const double x = i == nx ? xFwd : xAft + (xFwd - xAft) * i / nx;
        std::size_t k = 0;
        while (k + 2 < o.stations.size() && o.stations[k + 1].x <= x)
            ++k;
        const double xa = o.stations[k].x, xb = o.stations[k + 1].x;
        const double t = std::clamp((x - xa) / (xb - xa), 0.0, 1.0);
        Poly2 r(rows[k].size());
        for (std::size_t j = 0; j < r.size(); ++j)
            r[j] = (1 - t) * rows[k][j] + t * rows[k + 1][j];
        r.front().x() = 0.0;
        r[static_cast<std::size_t>(g.nWet)].y() = 0.0;
        g.x.push_back(x);
        g.rows.push_back(r);
    }
    return hullFromGrid(g, o.name.empty() ? "S175" : o.name);
}

// ---------------------------------------------------------------------------------------------
// Demo frigate: Lpp 120 m, B 14.1 m, T about 4.5 m, Cm 0.80 (12 degree deadrise and a bilge
// radius solved for Cm), waterline half-breadth factor 1 - |xi|^1.33 forward and
// 1 - 0.3|xi|^1.5 aft (transom 70 % of B), local draft 1 - 0.8|xi|^1.5 aft (transom immersion
// 20 % of T), freeboard 5 m amidships rising to 7 m at the stem, 25 % flare forward.
namespace {
constexpr double kFrigateL = 120.0, kFrigateB = 14.1, kFrigateT = 4.5, kFrigateBeta = 12.0;

double frigateBilgeRadius()
{
    // Bisection on the midship area coefficient (bottom line, arc, vertical side).
    const double b = 0.5 * kFrigateB, T = kFrigateT, beta = degToRad(kFrigateBeta);
    auto cm = [&](double r) {
        const double tb = std::tan(beta), cb = std::cos(beta), sb = std::sin(beta);
        const double zc = (b - r) * tb - T + r / cb;
        // Half area = rectangle - bottom triangle part - bilge cut-out (exact polygon+arc).
        Poly2 p{{0, -T}, {b - r + r * sb, zc - r * cb}};
        const double a0 = -(0.5 * kPi - beta);
        for (int k = 1; k <= 400; ++k) {
            const double a = a0 * (1 - k / 400.0);
            p.emplace_back(b - r + r * std::cos(a), zc + r * std::sin(a));
        }
        p.emplace_back(b, 0.0);
        double A = 0;
        for (std::size_t k = 0; k + 1 < p.size(); ++k)
            A += 0.5 * (p[k].x() + p[k + 1].x()) * (p[k + 1].y() - p[k].y());
        return A / (b * T);
    };
    double lo = 0.05, hi = 4.4;
    for (int it = 0; it < 60; ++it) {
        const double r = 0.5 * (lo + hi);
        (cm(r) > 0.80 ? lo : hi) = r;
    }
    return 0.5 * (lo + hi);
}
} // namespace

PanelMesh makeFrigate(int wetPanels, const DemoHullParameters& dp)
{
    panelsArg(wetPanels);
    const double mass = dp.displacement > 0 ? dp.displacement : 3713.0e3;
    requirePositive(dp.rho, "water density");
    const double L = kFrigateL, b = 0.5 * kFrigateB, T = kFrigateT;
    const double beta = degToRad(kFrigateBeta), r = frigateBilgeRadius();
    const double tb = std::tan(beta), cb = std::cos(beta), sb = std::sin(beta);
    const double zc = (b - r) * tb - T + r / cb;
    auto station = [=](double x) {
        const double xi = std::clamp(2 * x / L, -1.0, 1.0);
        const double f = xi >= 0 ? 1 - std::pow(xi, 1.33) : 1 - 0.3 * std::pow(-xi, 1.5);
        const double d = xi >= 0 ? 1.0 : 1 - 0.8 * std::pow(-xi, 1.5);
        const double F = 5.0 + 2.0 * std::pow(std::max(0.0, xi), 2);
        const double flare = 1 + 0.25 * std::max(0.0, xi);
        Section s;
        auto add = [&](double y, double z) { s.pts.emplace_back(f * y, d * z); };
        add(0, -T);
        add(b - r + r * sb, zc - r * cb);
        const double a0 = -(0.5 * kPi - beta);
        for (int k = 1; k <= 24; ++k) {
            const double a = a0 * (1 - k / 24.0);
            add(b - r + r * std::cos(a), zc + r * std::sin(a));
        }
        add(b, 0.0);
        s.pts.back().y() = 0.0;
        const double ywl = s.pts.back().x();
        for (int k = 1; k <= 4; ++k) {
            const double z = F * k / 4.0;
            s.pts.emplace_back(ywl * (1 + (flare - 1) * z / F), z);
        }
        return s;
    };
    PanelMesh m = shipFromSections(station, -0.5 * L, 0.5 * L, 0.0, wetPanels, "generic frigate");
    return matchVolume(m, mass / dp.rho);
}

// Demo RHIB hull: 9.35 m, deep V (22 degree deadrise aft, rising to 42 degrees at the bow),
// hard chine at half-breadth 1.15 m (chine beam 2.30 m, tubes not modelled), sides flared 12
// degrees to the sheer 0.55 m above the waterline (1.0 m at the bow), keel level aft of 0.3 L/2
// forward of midships and rising to the sheer at the stem, full-width transom.
PanelMesh makeRhib(int wetPanels, const DemoHullParameters& dp)
{
    panelsArg(wetPanels);
    const double mass = dp.displacement > 0 ? dp.displacement : 7242.0;
    requirePositive(dp.rho, "water density");
    const double L = 9.35, Tk = 0.664;
    auto station = [=](double x) {
        const double xi = std::clamp(2 * x / L, -1.0, 1.0);
        const double zk = xi < 0.3 ? -Tk : -Tk + (Tk + 1.0) * std::pow((xi - 0.3) / 0.7, 2);
        const double yc = xi <= 0.2 ? 1.15 : 1.15 * (1 - std::pow((xi - 0.2) / 0.8, 2));
        const double beta = degToRad(22 + 20 * std::pow(std::max(0.0, (xi - 0.2) / 0.8), 1.5));
        const double F = 0.55 + 0.45 * std::pow(std::max(0.0, xi), 2);
        const double zc = zk + yc * std::tan(beta);
        Section s;
        s.pts.emplace_back(0.0, zk);
        if (zc >= F || yc <= 0) {
            s.pts.emplace_back(std::max(0.0, (F - zk) / std::tan(beta)) * (yc > 0 ? 1.0 : 0.0), F);
            return s;
        }
        s.pts.emplace_back(yc, zc);
        s.corners = {1};
        s.pts.emplace_back(yc + (F - zc) * std::tan(degToRad(12.0)), F);
        return s;
    };
    PanelMesh m = shipFromSections(station, -0.5 * L, 0.5 * L, -0.2 * L, wetPanels, "RHIB");
    return matchVolume(m, mass / dp.rho);
}

} // namespace davit
