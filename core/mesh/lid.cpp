#include "mesh/lid.h"

#include "base/error.h"
#include "base/text.h"
#include "mesh/hydrostatics.h"
#include "mesh/mesh_checks.h"
#include "mesh/mesh_ops.h"
#include "mesh/paving.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace davit {

namespace {

using detail::Paver;
using detail::Points;

double medianEdge(const Points& verts, const std::vector<int>& chain, bool closed)
{
    std::vector<double> e;
    for (std::size_t k = 0; k + 1 < chain.size() + (closed ? 1 : 0); ++k)
        e.push_back((verts[static_cast<std::size_t>(chain[(k + 1) % chain.size()])] -
                     verts[static_cast<std::size_t>(chain[k])])
                        .norm());
    if (e.empty())
        return 1.0;
    std::nth_element(e.begin(), e.begin() + static_cast<long>(e.size() / 2), e.end());
    return e[e.size() / 2];
}

/// The paver's work bound: the panels the lid would get (bounding area of each contour / h²)
/// must stay below kLidPanelsPerWetPanel per wet panel (+ 1000).
void checkLidWork(const PanelMesh& wet, const std::vector<WaterlineContour>& contours,
                  const std::vector<double>& h)
{
    const double limit = kLidPanelsPerWetPanel * wet.nPanels() + 1000.0;
    double estimate = 0.0, across = 0.0, size = 0.0;
    for (std::size_t k = 0; k < contours.size(); ++k) {
        Eigen::Vector3d lo = contours[k].points.front(), hi = lo;
        for (const Eigen::Vector3d& p : contours[k].points) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        estimate += ((hi.x() - lo.x()) / h[k] + 1.0) * ((hi.y() - lo.y()) / h[k] + 1.0);
        if ((hi - lo).maxCoeff() > across) {
            across = (hi - lo).maxCoeff();
            size = h[k];
        }
        if (!(estimate <= limit))
            throw InputError("the waterplane of '" + wet.name + "' is " + formatNumber(across) +
                                 " m across against waterline panels of " + formatNumber(size) +
                                 " m: its lid would need about " + formatNumber(estimate) +
                                 " panels",
                             formatNumber(estimate) + " lid panels",
                             "at most " + formatNumber(limit) + " (" +
                                 formatNumber(kLidPanelsPerWetPanel) + " per wet panel + 1000)",
                             "check the hull for a stray vertex or a unit error, or give it a "
                             "waterline of more even panels");
    }
}

/// Lid panels for a wet mesh whose vertices are `verts` (appended to), general path.
bool paveAll(const PanelMesh& wet, Points& verts, std::vector<Panel>& out, bool allowHalf, int body)
{
    const auto contours = waterlineContours(wet, 0.0);
    std::vector<double> hs;
    for (const auto& c : contours)
        hs.push_back(medianEdge(verts, c.vertices, c.closed));
    checkLidWork(wet, contours, hs);
    Paver pv{verts, out, body};
    for (std::size_t k = 0; k < contours.size(); ++k) {
        const WaterlineContour& c = contours[k];
        const double h = hs[k];
        if (c.closed) {
            std::vector<int> poly = c.vertices;
            if (c.area < 0) // should not happen for outward normals; pave it the right way
                std::reverse(poly.begin(), poly.end());
            pv.pave(poly, h);
            continue;
        }
        const Eigen::Vector3d a = verts[static_cast<std::size_t>(c.vertices.front())];
        const Eigen::Vector3d b = verts[static_cast<std::size_t>(c.vertices.back())];
        if (!allowHalf || a.y() != 0.0 || b.y() != 0.0)
            return false;
        pv.pave(c.vertices, h, true);
    }
    return true;
}

} // namespace

PanelMesh addLid(const PanelMesh& wetHull)
{
    PanelMesh wet = wetHull.select({PanelKind::WetHull});
    const int body = wet.nPanels() ? wet.panel(0).body : 0;
    if (isMirroredY(wet)) {
        PanelMesh half = portHalf(wet);
        Points verts = half.vertices();
        std::vector<Panel> panels = half.panels();
        std::vector<Panel> lid;
        if (paveAll(half, verts, lid, true, body)) {
            panels.insert(panels.end(), lid.begin(), lid.end());
            PanelMesh h(std::move(verts), std::move(panels));
            h.name = wet.name;
            return mirrorY(h, 0.0);
        }
    }
    Points verts = wet.vertices();
    std::vector<Panel> panels = wet.panels();
    std::vector<Panel> lid;
    if (!paveAll(wet, verts, lid, false, body))
        throw InputError("the waterline of '" + wet.name + "' is not closed", "open contour",
                         "closed loops", "close the hull at the waterline (check for holes)");
    panels.insert(panels.end(), lid.begin(), lid.end());
    PanelMesh m(std::move(verts), std::move(panels));
    m.name = wet.name;
    return m;
}

PanelMesh makeLid(const PanelMesh& wetHull)
{
    return addLid(wetHull).select({PanelKind::Lid});
}

const char* toString(LidSource source)
{
    switch (source) {
    case LidSource::Generated: return "generated by Davit";
    case LidSource::HullFile: return "from the hull file";
    case LidSource::LidFile: return "from the lid file";
    case LidSource::None: return "none";
    }
    return "?";
}

namespace {

/// A wet hull's extent against its median panel size (stray vertices, mixed units), before
/// paving and before the panel method sees it.
void checkExtent(const PanelMesh& wet, const std::string& name)
{
    std::vector<double> areas;
    for (const PanelGeometry& g : wet.geometry())
        areas.push_back(g.area);
    std::nth_element(areas.begin(), areas.begin() + static_cast<long>(areas.size() / 2),
                     areas.end());
    const double h = std::sqrt(std::max(areas[areas.size() / 2], 0.0));
    const auto [lo, hi] = wet.bounds();
    const double extent = (hi - lo).maxCoeff();
    if (extent <= kMaxExtentToPanelRatio * h)
        return;
    // Name the vertex farthest from the median point of all vertices.
    Eigen::Vector3d median;
    for (int a = 0; a < 3; ++a) {
        std::vector<double> c;
        for (const Eigen::Vector3d& v : wet.vertices())
            c.push_back(v(a));
        std::nth_element(c.begin(), c.begin() + static_cast<long>(c.size() / 2), c.end());
        median(a) = c[c.size() / 2];
    }
    int far = 0;
    for (int i = 0; i < wet.nVertices(); ++i)
        if ((wet.vertex(i) - median).norm() > (wet.vertex(far) - median).norm())
            far = i;
    const Eigen::Vector3d& v = wet.vertex(far);
    throw InputError("the wet hull of '" + name + "' is " + formatNumber(extent) +
                         " m across but its median panel is " + formatNumber(h) + " m",
                     "ratio " + formatNumber(h > 0 ? extent / h : INFINITY),
                     "at most " + formatNumber(kMaxExtentToPanelRatio),
                     "the vertex at (" + formatNumber(v.x()) + ", " + formatNumber(v.y()) + ", " +
                         formatNumber(v.z()) +
                         ") m is far from the rest: remove the stray vertex or fix the units");
}

/// Kind Lid, normals +z (vertex order reversed where they pointed down, first vertex kept).
PanelMesh asLid(const PanelMesh& lid, int body)
{
    std::vector<Panel> panels = lid.panels();
    for (std::size_t i = 0; i < panels.size(); ++i) {
        Panel& p = panels[i];
        p.kind = PanelKind::Lid;
        p.body = body;
        if (lid.geometry(static_cast<int>(i)).normal.z() < 0)
            std::swap(p.vertices[1], p.vertices[static_cast<std::size_t>(p.nVertices() - 1)]);
    }
    PanelMesh m(lid.vertices(), std::move(panels));
    m.name = lid.name;
    return m;
}

/// The separate lid mesh moved with the hull; every vertex must then lie on z = 0.
PanelMesh positionLid(const PanelMesh& lid, const PanelMesh& hull, const HullPosition& position,
                      double tol, const std::string& lidName, int body)
{
    DAVIT_REQUIRE(lid.nPanels() > 0, "the lid file '" + lidName + "' has no panels", {}, {},
                  "give a mesh of the waterplane");
    const auto [R, t] = hullTransform(hull, position);
    std::vector<Eigen::Vector3d> verts = lid.vertices();
    for (std::size_t i = 0; i < verts.size(); ++i) {
        verts[i] = R * verts[i] + t;
        if (!(std::abs(verts[i].z()) <= tol))
            throw InputError("vertex " + std::to_string(i + 1) + " of the lid file '" + lidName +
                                 "' is not on the waterline once positioned with the hull",
                             "z = " + formatNumber(verts[i].z()) + " m",
                             "|z| <= " + formatNumber(tol) + " m",
                             "give the lid in the hull file's axes at the waterline of this "
                             "draft, trim and heel, or drop it (Davit then makes its own)");
        verts[i].z() = 0.0;
    }
    PanelMesh m(std::move(verts), lid.panels());
    m.name = lidName;
    return asLid(m, body);
}

/// Wet hull + lid with shared vertices, in the mirror layout when both halves allow it.
PanelMesh combine(const PanelMesh& wet, const PanelMesh& lid)
{
    if (isMirroredY(wet) && isMirroredY(lid)) {
        PanelMesh half = portHalf(wet);
        half.append(portHalf(lid));
        mergeCoincidentVertices(half, 0.0);
        PanelMesh m = mirrorY(half, 0.0);
        m.name = wet.name;
        return m;
    }
    PanelMesh m = wet;
    m.append(lid);
    mergeCoincidentVertices(m, relativeTolerance(m, 1e-9));
    m.name = wet.name;
    return m;
}

/// A lid from the input must cover the waterplane, have no degenerate panels and (preferably)
/// share the hull's waterline vertices.
void checkGivenLid(const PanelMesh& wet, const PanelMesh& combined, const std::string& what,
                   std::vector<std::string>& warnings)
{
    const double waterplane = computeHydrostatics(wet).waterplaneArea;
    std::vector<double> areas;
    double area = 0.0;
    for (int i = 0; i < combined.nPanels(); ++i)
        if (combined.panel(i).kind == PanelKind::Lid) {
            areas.push_back(combined.geometry(i).area);
            area += areas.back();
        }
    std::vector<double> sorted = areas;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2),
                     sorted.end());
    const double median = sorted[sorted.size() / 2];
    const auto degenerate =
        std::count_if(areas.begin(), areas.end(), [&](double a) { return !(a > 1e-8 * median); });
    if (degenerate > 0)
        throw InputError(what + " have " + std::to_string(degenerate) +
                             " panel(s) of (near) zero area",
                         {}, "area > 1e-8 × the median lid panel (" + formatNumber(median) + " m²)",
                         "remove the degenerate lid panels, or the whole lid (Davit then makes "
                         "its own)");
    if (!(std::abs(area - waterplane) <= 1e-3 * waterplane))
        throw InputError(what + " cover " + formatNumber(area) +
                             " m² but the waterplane of the "
                             "wet hull is " +
                             formatNumber(waterplane) + " m²",
                         formatNumber(area) + " m²", formatNumber(waterplane) + " m² ± 0.1 %",
                         "give a lid that closes the whole waterline once, or remove it (Davit "
                         "then makes its own)");
    std::vector<char> onLid(static_cast<std::size_t>(combined.nVertices()), 0);
    for (const Panel& p : combined.panels())
        if (p.kind == PanelKind::Lid)
            for (int k = 0; k < p.nVertices(); ++k)
                onLid[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])] = 1;
    int total = 0, missing = 0;
    for (const WaterlineContour& c : waterlineContours(combined, 0.0))
        for (int v : c.vertices) {
            ++total;
            missing += onLid[static_cast<std::size_t>(v)] ? 0 : 1;
        }
    if (missing > 0)
        warnings.push_back(what + " do not share " + std::to_string(missing) + " of the " +
                           std::to_string(total) +
                           " waterline vertices of the hull: irregular-frequency spikes may "
                           "remain (remove the lid to let Davit make one that does)");
}

} // namespace

BemBody prepareBodyForBem(const PanelMesh& hull, const HullPosition& position,
                          const BemBodyOptions& opt)
{
    BemBody b;
    const std::string name = opt.hullName.empty() ? hull.name : opt.hullName;
    const PanelMesh clipped = positionAndClip(hull, position);
    PanelMesh wet = clipped.select({PanelKind::WetHull});
    b.dry = clipped.select({PanelKind::DryHull});
    DAVIT_REQUIRE(wet.nPanels() > 0, "the hull '" + name + "' has no panels below the waterline",
                  "0 wet panels", "> 0", "increase the draft or check the hull's z axis");
    checkExtent(wet, name);
    const int fileLid = clipped.count(PanelKind::Lid);
    const std::string lidName =
        opt.lidName.empty() ? (opt.lid ? opt.lid->name : std::string()) : opt.lidName;
    const std::string n = std::to_string(fileLid);
    if (fileLid > 0 && !opt.makeLid)
        throw InputError("the hull file '" + name + "' contains " + n +
                             " lid panels at z = 0 inside the waterline, but no lid is wanted "
                             "(--no-lid)",
                         {}, {},
                         "remove the lid panels from the file, or drop --no-lid; a lid in the "
                         "file is never treated as hull");
    if (fileLid > 0 && opt.lid)
        throw InputError("the hull file '" + name + "' contains " + n +
                             " lid panels and the lid file '" + lidName + "' is given too",
                         {}, {}, "give one lid: remove the lid panels or drop the lid file");
    DAVIT_REQUIRE(opt.makeLid || !opt.lid,
                  "a lid file '" + lidName + "' is given but no lid is wanted (--no-lid)", {}, {},
                  "drop the lid file or --no-lid");
    const bool wasMirrored = isMirroredY(wet);
    MeshCheckOptions o;
    o.maxWarp = 0.1;
    const MeshCheckReport rep = checkMesh(wet, o);
    b.warnings = rep.warnings();
    const int body = wet.panel(0).body;
    if (!opt.makeLid) {
        b.mesh = wet;
        b.lidSource = LidSource::None;
    } else if (fileLid > 0) {
        b.mesh = combine(wet, asLid(clipped.select({PanelKind::Lid}), body));
        b.lidSource = LidSource::HullFile;
        const std::string what = "the " + n + " lid panels of the hull file '" + name + "'";
        checkGivenLid(wet, b.mesh, what, b.warnings);
        b.notes.push_back("hull file '" + name + "' contains " + n +
                          " lid panels at z = 0: used as the lid");
    } else if (opt.lid) {
        const double tol = relativeTolerance(clipped, 1e-6);
        b.mesh = combine(wet, positionLid(*opt.lid, hull, position, tol, lidName, body));
        b.lidSource = LidSource::LidFile;
        const std::string what = "the " + std::to_string(opt.lid->nPanels()) +
                                 " panels of the lid file '" + lidName + "'";
        checkGivenLid(wet, b.mesh, what, b.warnings);
        b.notes.push_back("lid file '" + lidName + "' (" + std::to_string(opt.lid->nPanels()) +
                          " panels): used as the lid of '" + name + "'");
    } else {
        b.mesh = addLid(wet);
    }
    const Hydrostatics h = computeHydrostatics(b.mesh);
    DAVIT_REQUIRE(h.volume > 0, "the wetted surface of '" + name + "' encloses no volume",
                  formatNumber(h.volume) + " m³", "> 0",
                  "check the normals (out of the body), the draft and that the hull is closed "
                  "below the waterline");
    b.symmetricY = wasMirrored && isMirroredY(b.mesh);
    b.waterline = waterlineContours(b.mesh, 0.0);
    return b;
}

} // namespace davit
