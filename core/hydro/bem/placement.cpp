#include "hydro/bem/placement.h"

#include "base/error.h"
#include "mesh/waterline.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

namespace davit::bem {

namespace {

/// Signed solid angle of triangle (a, b, c) seen from the origin (Van Oosterom & Strackee).
double triangleSolidAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          const Eigen::Vector3d& c)
{
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    return 2.0 * std::atan2(num, den);
}

std::string fmt(double v)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

std::string fmtPoint(const Eigen::Vector3d& p)
{
    return "(" + fmt(p.x()) + ", " + fmt(p.y()) + ", " + fmt(p.z()) + ")";
}

bool boxesOverlap(const std::pair<Eigen::Vector3d, Eigen::Vector3d>& a,
                  const std::pair<Eigen::Vector3d, Eigen::Vector3d>& b, double margin)
{
    for (int k = 0; k < 3; ++k)
        if (a.first[k] > b.second[k] + margin || b.first[k] > a.second[k] + margin)
            return false;
    return true;
}

} // namespace

double closedHullSolidAngle(const PanelMesh& hull, const Eigen::Vector3d& x)
{
    double omega = 0.0;
    for (int i = 0; i < hull.nPanels(); ++i) {
        const Panel& p = hull.panel(i);
        const int nv = p.nVertices();
        Eigen::Vector3d c[4], m[4];
        for (int k = 0; k < nv; ++k) {
            c[k] = hull.vertex(p.vertices[static_cast<std::size_t>(k)]) - x;
            const Eigen::Vector3d v = hull.vertex(p.vertices[static_cast<std::size_t>(k)]);
            m[k] = Eigen::Vector3d(v.x(), v.y(), -v.z()) - x;
        }
        for (int t = 1; t + 1 < nv; ++t) {
            omega += triangleSolidAngle(c[0], c[t], c[t + 1]);
            // The mirror image reverses orientation: swap two corners to keep it outward.
            omega += triangleSolidAngle(m[0], m[t + 1], m[t]);
        }
    }
    return omega;
}

bool insideHull(const PanelMesh& hull, const Eigen::Vector3d& x)
{
    return std::abs(closedHullSolidAngle(hull, x)) > 2.0 * std::numbers::pi;
}

std::vector<std::string> checkPlacement(const std::vector<PlacedHull>& bodies)
{
    std::vector<std::string> warnings;
    for (std::size_t a = 0; a < bodies.size(); ++a) {
        for (std::size_t b = a + 1; b < bodies.size(); ++b) {
            const PanelMesh& ha = bodies[a].wetHull;
            const PanelMesh& hb = bodies[b].wetHull;
            if (ha.nPanels() == 0 || hb.nPanels() == 0)
                continue;
            const auto ba = ha.bounds(), bb = hb.bounds();
            double sizeMax = 0.0;
            for (const auto& g : ha.geometry())
                sizeMax = std::max(sizeMax, std::sqrt(g.area));
            for (const auto& g : hb.geometry())
                sizeMax = std::max(sizeMax, std::sqrt(g.area));
            if (!boxesOverlap(ba, bb, sizeMax))
                continue; // far apart: neither overlap nor a narrow gap is possible

            // Touching walls: panels of one lying on panels of the other and facing them (a
            // float sliding on a column meshed as two bodies): no water between them. Checked
            // before the overlap, which such a pair would trip by chance (a centroid on the
            // other surface is neither inside nor outside).
            int touching = 0;
            Eigen::Vector3d firstTouch = Eigen::Vector3d::Zero();
            for (const auto& ga : ha.geometry())
                for (const auto& gb : hb.geometry()) {
                    if (ga.normal.dot(gb.normal) > -0.99)
                        continue;
                    const double size = std::sqrt(std::max(ga.area, gb.area));
                    const Eigen::Vector3d c = gb.centroid - ga.centroid;
                    if (c.squaredNorm() > size * size)
                        continue;
                    const double d = std::abs(ga.normal.dot(c));
                    if (d > 1e-3 * size || (c - ga.normal.dot(c) * ga.normal).norm() > 0.5 * size)
                        continue;
                    if (touching++ == 0)
                        firstTouch = 0.5 * (ga.centroid + gb.centroid);
                }
            if (touching > 0)
                throw InputError(
                    "bodies '" + bodies[a].name + "' and '" + bodies[b].name +
                        "' touch: their wet surfaces lie on each other, facing, with no water "
                        "between them (" +
                        std::to_string(touching) + " panel pairs, the first at " +
                        fmtPoint(firstTouch) + " m)",
                    "gap 0 m", "water between every pair of facing walls",
                    "a float sliding on a column: mesh the two as one body without the touching "
                    "walls (they carry no flow), or give the float's inner wall a clearance of "
                    "at least a panel size");

            // Overlap: centroids of one inside the other (both ways).
            auto overlapOf = [&](const PanelMesh& from, const PanelMesh& into,
                                 const std::pair<Eigen::Vector3d, Eigen::Vector3d>& box) {
                for (const auto& g : from.geometry()) {
                    const Eigen::Vector3d& c = g.centroid;
                    if ((c.array() < box.first.array()).any() ||
                        (c.array() > box.second.array()).any())
                        continue;
                    if (insideHull(into, c))
                        return g.centroid;
                }
                return Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0, 0);
            };
            Eigen::Vector3d hit = overlapOf(ha, hb, bb);
            if (std::isnan(hit.x()))
                hit = overlapOf(hb, ha, ba);
            if (!std::isnan(hit.x()))
                throw InputError("bodies '" + bodies[a].name + "' and '" + bodies[b].name +
                                     "' overlap",
                                 "a hull point at " + fmtPoint(hit) + " m lies inside the other",
                                 "bodies must not intersect",
                                 "move the bodies apart (--at x,y,z,yaw) or check their yaw");

            // Narrow gap: closest centroid pair against the local panel size.
            double best = std::numeric_limits<double>::infinity(), localSize = 0.0;
            Eigen::Vector3d where = Eigen::Vector3d::Zero();
            for (const auto& ga : ha.geometry())
                for (const auto& gb : hb.geometry()) {
                    const double d = (ga.centroid - gb.centroid).norm();
                    if (d < best) {
                        best = d;
                        localSize = std::max(std::sqrt(ga.area), std::sqrt(gb.area));
                        where = 0.5 * (ga.centroid + gb.centroid);
                    }
                }
            if (best < localSize)
                warnings.push_back(
                    "bodies '" + bodies[a].name + "' and '" + bodies[b].name + "' are only " +
                    fmt(best) + " m apart (panel centroids near " + fmtPoint(where) +
                    " m), less than the local panel size " + fmt(localSize) +
                    " m: refine both meshes near the gap (results near gap resonances are "
                    "unreliable)");
        }
    }
    return warnings;
}

namespace {
using Vec2 = Eigen::Vector2d;
using Segment = WaterlinePlan::Segment;
} // namespace

WaterlinePlan::WaterlinePlan(const PanelMesh& wet, double yaw, const Eigen::Vector2d& offset)
{
    double extent = 1.0;
    for (const auto& v : wet.vertices())
        extent = std::max(extent, v.cwiseAbs().maxCoeff());
    const Eigen::Matrix2d R = Eigen::Rotation2Dd(yaw).toRotationMatrix();
    for (const WaterlineContour& c : waterlineContours(wet, 1e-9 * extent)) {
        const std::size_t n = c.points.size();
        const std::size_t nSeg = c.closed ? n : (n > 0 ? n - 1 : 0);
        for (std::size_t k = 0; k < nSeg; ++k) {
            const Eigen::Vector2d p = c.points[k].head<2>();
            const Eigen::Vector2d q = c.points[(k + 1) % n].head<2>();
            m_segments.push_back({R * p + offset, R * q + offset});
            m_lengths.push_back((q - p).norm());
        }
    }
}

std::optional<double> WaterlinePlan::sideAt(double x, bool starboard) const
{
    std::optional<double> best;
    for (const Segment& s : m_segments) {
        const double x0 = std::min(s.a.x(), s.b.x()), x1 = std::max(s.a.x(), s.b.x());
        if (x < x0 || x > x1)
            continue;
        double y;
        if (x1 - x0 < 1e-12)
            y = starboard ? std::min(s.a.y(), s.b.y()) : std::max(s.a.y(), s.b.y());
        else
            y = s.a.y() + (s.b.y() - s.a.y()) * (x - s.a.x()) / (s.b.x() - s.a.x());
        if (!best || (starboard ? y < *best : y > *best))
            best = y;
    }
    return best;
}

bool WaterlinePlan::contains(const Eigen::Vector2d& q) const
{
    int crossings = 0;
    for (const Segment& s : m_segments) {
        if ((s.a.y() > q.y()) != (s.b.y() > q.y())) {
            const double x =
                s.a.x() + (q.y() - s.a.y()) * (s.b.x() - s.a.x()) / (s.b.y() - s.a.y());
            if (x > q.x())
                ++crossings;
        }
    }
    return crossings % 2 == 1;
}

Eigen::Vector3d placeAlongside(const PanelMesh& shipWet, const PanelMesh& boatWet, bool starboard,
                               double gap, double xBoat, double yaw)
{
    DAVIT_REQUIRE(std::isfinite(gap) && gap > 0.0, "the gap between ship and boat must be > 0",
                  fmt(gap) + " m", "> 0 m", "give the ship-to-boat distance at the waterline");
    const WaterlinePlan ship(shipWet);
    const WaterlinePlan boat(boatWet, yaw);
    DAVIT_REQUIRE(!ship.empty() && !boat.empty(), "a hull has no waterline", {}, {},
                  "check the drafts: each hull must cross the calm waterline");
    std::optional<double> yBoat;
    for (const Segment& seg : boat.segments())
        for (const Vec2& q : {seg.a, seg.b}) {
            const auto side = ship.sideAt(xBoat + q.x(), starboard);
            if (!side)
                continue;
            // starboard: boat point y_b + q.y <= side - gap  ->  y_b <= side - gap - q.y
            const double c = starboard ? *side - gap - q.y() : *side + gap - q.y();
            if (!yBoat || (starboard ? c < *yBoat : c > *yBoat))
                yBoat = c;
        }
    DAVIT_REQUIRE(yBoat.has_value(), "the boat is not alongside the ship",
                  "boat reference point at x = " + fmt(xBoat) + " m",
                  "a boat station within the ship's waterline length",
                  "reduce placement.longitudinal_offset_m");
    return {xBoat, *yBoat, 0.0};
}

namespace {

Vec2 closestOnSegment(const Segment& s, const Vec2& p)
{
    const Vec2 d = s.b - s.a;
    const double l2 = d.squaredNorm();
    const double u = l2 > 0 ? std::clamp((p - s.a).dot(d) / l2, 0.0, 1.0) : 0.0;
    return s.a + u * d;
}

double median(std::vector<double> v)
{
    if (v.empty())
        return 0.0;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
}

/// Largest (wantMax) or smallest n where the station line t = const meets the segments
/// (given in (t, n) coordinates); NaN when it meets none.
double stationExtreme(const std::vector<Segment>& segs, double t, bool wantMax)
{
    double best = std::numeric_limits<double>::quiet_NaN();
    auto take = [&](double n) {
        if (std::isnan(best) || (wantMax ? n > best : n < best))
            best = n;
    };
    for (const Segment& s : segs) {
        const double t0 = s.a.x(), t1 = s.b.x();
        if (t < std::min(t0, t1) || t > std::max(t0, t1))
            continue;
        if (t1 == t0) {
            take(s.a.y());
            take(s.b.y());
        } else {
            take(s.a.y() + (t - t0) * (s.b.y() - s.a.y()) / (t1 - t0));
        }
    }
    return best;
}

} // namespace

std::vector<GapLidPanel> gapLidPanels(const std::vector<PlacedHull>& bodies,
                                      const GapLidOptions& options,
                                      std::vector<std::string>& warnings)
{
    std::vector<GapLidPanel> out;
    const int nB = static_cast<int>(bodies.size());
    std::vector<std::vector<Segment>> segs(static_cast<std::size_t>(nB));
    std::vector<double> medianEdge(static_cast<std::size_t>(nB));
    for (int b = 0; b < nB; ++b) {
        const WaterlinePlan plan(bodies[static_cast<std::size_t>(b)].wetHull);
        segs[static_cast<std::size_t>(b)] = plan.segments();
        medianEdge[static_cast<std::size_t>(b)] = median(plan.edgeLengths());
    }
    for (int ia = 0; ia < nB; ++ia)
        for (int ib = ia + 1; ib < nB; ++ib) {
            const auto& sa = segs[static_cast<std::size_t>(ia)];
            const auto& sb = segs[static_cast<std::size_t>(ib)];
            const std::string pair = "'" + bodies[static_cast<std::size_t>(ia)].name + "' and '" +
                                     bodies[static_cast<std::size_t>(ib)].name + "'";
            if (sa.empty() || sb.empty()) {
                warnings.push_back("no gap damping lid between " + pair +
                                   ": a body has no waterline");
                continue;
            }
            // Nearest pair of waterline points (vertex of one against segments of the other).
            double dMin = std::numeric_limits<double>::infinity();
            Vec2 pa = Vec2::Zero(), pb = Vec2::Zero();
            for (int pass = 0; pass < 2; ++pass) {
                const auto& from = pass == 0 ? sa : sb;
                const auto& to = pass == 0 ? sb : sa;
                for (const Segment& s : from)
                    for (const Segment& o : to) {
                        const Vec2 q = closestOnSegment(o, s.a);
                        const double d = (q - s.a).norm();
                        if (d < dMin) {
                            dMin = d;
                            pa = pass == 0 ? s.a : q;
                            pb = pass == 0 ? q : s.a;
                        }
                    }
            }
            if (!(dMin > 0)) {
                warnings.push_back("no gap damping lid between " + pair +
                                   ": their waterlines touch");
                continue;
            }
            const Vec2 en = (pb - pa) / dMin;
            const Vec2 et(en.y(), -en.x()); // (t, n, z) right-handed
            auto toTn = [&](const Vec2& p) { return Vec2((p - pa).dot(et), (p - pa).dot(en)); };
            std::vector<Segment> ta, tb;
            double aLo = 1e300, aHi = -1e300, bLo = 1e300, bHi = -1e300;
            double naLo = 1e300, naHi = -1e300, nbLo = 1e300, nbHi = -1e300;
            for (const Segment& s : sa) {
                ta.push_back({toTn(s.a), toTn(s.b)});
                for (const Vec2& p : {ta.back().a, ta.back().b}) {
                    aLo = std::min(aLo, p.x()), aHi = std::max(aHi, p.x());
                    naLo = std::min(naLo, p.y()), naHi = std::max(naHi, p.y());
                }
            }
            for (const Segment& s : sb) {
                tb.push_back({toTn(s.a), toTn(s.b)});
                for (const Vec2& p : {tb.back().a, tb.back().b}) {
                    bLo = std::min(bLo, p.x()), bHi = std::max(bHi, p.x());
                    nbLo = std::min(nbLo, p.y()), nbHi = std::max(nbHi, p.y());
                }
            }
            const double t0 = std::max(aLo, bLo), t1 = std::min(aHi, bHi);
            const double maxWidth =
                options.maxWidth > 0 ? options.maxWidth : std::min(naHi - naLo, nbHi - nbLo);
            const double h = options.panelSize > 0
                                 ? options.panelSize
                                 : std::min(medianEdge[static_cast<std::size_t>(ia)],
                                            medianEdge[static_cast<std::size_t>(ib)]);
            if (!(t1 > t0) || !(h > 0)) {
                warnings.push_back("no gap damping lid between " + pair +
                                   ": their waterlines do not face each other");
                continue;
            }
            const double tolT = 1e-9 * std::max(1.0, t1 - t0);
            auto nA = [&](double t) { return stationExtreme(ta, t, true); };
            auto nBf = [&](double t) { return stationExtreme(tb, t, false); };
            auto width = [&](double t) { return nBf(t) - nA(t); };
            auto facing = [&](double t) {
                const double w = width(t);
                return std::isfinite(w) && w > 0 && w <= maxWidth * (1 + 1e-12);
            };
            // Breakpoints: facing vertices of both waterlines within [t0, t1].
            std::vector<double> brk{t0, t1};
            for (const Segment& s : ta)
                if (s.a.x() > t0 && s.a.x() < t1 && std::abs(s.a.y() - nA(s.a.x())) < 1e-9 * h)
                    brk.push_back(s.a.x());
            for (const Segment& s : tb)
                if (s.a.x() > t0 && s.a.x() < t1 && std::abs(s.a.y() - nBf(s.a.x())) < 1e-9 * h)
                    brk.push_back(s.a.x());
            std::sort(brk.begin(), brk.end());
            std::vector<double> st;
            for (double t : brk)
                if (st.empty() || t - st.back() > tolT + 1e-6 * h)
                    st.push_back(t);
            // Where the width crosses maxWidth between breakpoints, add the crossing.
            std::vector<double> st2;
            for (std::size_t k = 0; k < st.size(); ++k) {
                st2.push_back(st[k]);
                if (k + 1 == st.size())
                    break;
                const double wl = width(st[k]), wr = width(st[k + 1]);
                if (std::isfinite(wl) && std::isfinite(wr) && (wl - maxWidth) * (wr - maxWidth) < 0)
                    st2.push_back(st[k] + (st[k + 1] - st[k]) * (maxWidth - wl) / (wr - wl));
            }
            // Runs of facing intervals, subdivided to <= h.
            std::vector<std::vector<double>> runs;
            std::vector<double> run;
            for (std::size_t k = 0; k + 1 < st2.size(); ++k) {
                const double l = st2[k], r = st2[k + 1];
                if (r - l <= tolT)
                    continue;
                if (facing(l) && facing(r) && facing(0.5 * (l + r))) {
                    const int m = std::max(1, static_cast<int>(std::ceil((r - l) / h - 1e-9)));
                    if (run.empty())
                        run.push_back(l);
                    for (int i = 1; i <= m; ++i)
                        run.push_back(i == m ? r : l + (r - l) * i / m);
                } else if (!run.empty()) {
                    runs.push_back(std::move(run));
                    run.clear();
                }
            }
            if (!run.empty())
                runs.push_back(std::move(run));
            if (runs.empty()) {
                warnings.push_back("no gap damping lid between " + pair + ": their gap (" +
                                   fmt(dMin) + " m) exceeds the width limit " + fmt(maxWidth) +
                                   " m");
                continue;
            }
            double wMax = 0.0;
            for (const auto& r : runs)
                for (double t : r)
                    wMax = std::max(wMax, width(t));
            const int nAcross = std::max(2, static_cast<int>(std::ceil(wMax / h - 1e-9)));
            auto point = [&](double t, int k) {
                const double a = nA(t), b = nBf(t);
                const double n = k == 0 ? a : (k == nAcross ? b : a + (b - a) * k / nAcross);
                const Vec2 p = pa + t * et + n * en;
                return Eigen::Vector3d(p.x(), p.y(), 0.0);
            };
            for (const auto& r : runs)
                for (std::size_t s = 0; s + 1 < r.size(); ++s)
                    for (int k = 0; k < nAcross; ++k) {
                        GapLidPanel gp;
                        gp.bodyA = ia;
                        gp.bodyB = ib;
                        gp.corners = {point(r[s], k), point(r[s + 1], k), point(r[s + 1], k + 1),
                                      point(r[s], k + 1)};
                        out.push_back(gp);
                    }
        }
    return out;
}

} // namespace davit::bem
