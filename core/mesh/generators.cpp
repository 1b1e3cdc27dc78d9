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
#include "mesh/ship_grid.h"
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

using detail::hullFromGrid;
using detail::Poly2;
using detail::polyLength;
using detail::Section;
using detail::sectionRows;
using detail::shipCounts;
using detail::shipFromSections;
using detail::ShipGrid;
using detail::splitSection;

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

PanelMesh makeBox(double length, double beam, double draft, double freeboard, int wetPanels,
                  const GapGrading& grading)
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
                                std::to_string(draft),
                            grading);
}

PanelMesh makeWigley(const WigleyParameters& w, int wetPanels, const GapGrading& grading)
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
                            "Wigley L=" + std::to_string(w.length), grading);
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

GapGrading demoFrigateGrading()
{
    GapGrading g;
    g.panelSize = 0.6;
    g.centreX = 0.0;
    g.halfLength = 7.5;
    g.depth = 1.0;
    g.growth = 1.5;
    return g;
}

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
    PanelMesh m = shipFromSections(station, -0.5 * L, 0.5 * L, 0.0, wetPanels, "generic frigate",
                                   dp.grading.value_or(demoFrigateGrading()));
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
    PanelMesh m = shipFromSections(station, -0.5 * L, 0.5 * L, -0.2 * L, wetPanels, "RHIB",
                                   dp.grading.value_or(GapGrading{}));
    return matchVolume(m, mass / dp.rho);
}

} // namespace davit
