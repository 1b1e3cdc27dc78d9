// Hulls graded toward a gap (GapGrading, mesh/generators.h; issue 16): in the fine zone the
// station spacing and the steps along the sections are at most the requested panel size, the
// steps grow by at most the growth ratio from one to the next everywhere, the mesh stays closed,
// exactly y-symmetric and free of mesh-check issues, the displacement is met exactly and the
// bad parameters are refused. qInfo lines print the panel counts (quoted in docs/validation.md).
#include "base/error.h"
#include "mesh/generators.h"
#include "mesh/hydrostatics.h"
#include "mesh/lid.h"
#include "mesh/mesh_checks.h"
#include "mesh/mesh_ops.h"
#include "mesh/waterline.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

using namespace davit;

namespace {

int openEdges(const PanelMesh& m)
{
    std::map<std::pair<int, int>, int> use;
    for (const Panel& p : m.panels())
        for (int k = 0; k < p.nVertices(); ++k) {
            const int a = p.vertices[static_cast<std::size_t>(k)];
            const int b = p.vertices[static_cast<std::size_t>((k + 1) % p.nVertices())];
            ++use[{std::min(a, b), std::max(a, b)}];
        }
    int n = 0;
    for (const auto& [e, c] : use)
        n += c != 2;
    return n;
}

/// Closed, exactly mirrored, no mesh-check issue, z = 0 a row of vertices, volume integrals
/// agree (the checks test_generators applies to every generator).
void requireClean(const PanelMesh& m)
{
    QVERIFY(isMirroredY(m));
    QCOMPARE(openEdges(m), 0);
    PanelMesh c = m;
    const MeshCheckReport r = checkMesh(c);
    QVERIFY2(r.issues.empty(), r.issues.empty() ? "" : r.issues[0].message.c_str());
    QCOMPARE(clipAtWaterline(m).nPanels(), m.nPanels());
    QVERIFY(computeHydrostatics(m).closureError < 1e-12);
    // The BEM body (wet hull + lid from the project's paver) keeps the mirror layout.
    const BemBody b = prepareBodyForBem(m);
    QVERIFY(b.symmetricY);
    QVERIFY(b.mesh.count(PanelKind::Lid) > 0);
}

/// The stations: the distinct x of the waterline vertices (z = 0 exactly), aft to forward.
std::vector<double> stations(const PanelMesh& m)
{
    std::set<double> x;
    for (const Panel& p : m.panels())
        if (p.kind == PanelKind::WetHull)
            for (int k = 0; k < p.nVertices(); ++k) {
                const Eigen::Vector3d& v = m.vertex(p.vertices[static_cast<std::size_t>(k)]);
                if (v.z() == 0.0)
                    x.insert(v.x());
            }
    return {x.begin(), x.end()};
}

/// The wet section at station x (port half, y >= 0), keel to waterline: the vertices at that x
/// sorted by z (the sections of these hulls rise monotonically from the keel).
std::vector<Eigen::Vector3d> section(const PanelMesh& m, double x)
{
    std::set<int> ids;
    for (const Panel& p : m.panels())
        if (p.kind == PanelKind::WetHull)
            for (int k = 0; k < p.nVertices(); ++k) {
                const int id = p.vertices[static_cast<std::size_t>(k)];
                const Eigen::Vector3d& v = m.vertex(id);
                if (v.x() == x && v.y() >= 0.0 && v.z() <= 0.0)
                    ids.insert(id);
            }
    std::vector<Eigen::Vector3d> s;
    for (int id : ids)
        s.push_back(m.vertex(id));
    std::sort(s.begin(), s.end(), [](const auto& a, const auto& b) { return a.z() < b.z(); });
    return s;
}

struct StepReport {
    double maxRatio = 0;  ///< largest ratio of neighbouring steps (either way)
    double maxInZone = 0; ///< largest step inside the zone
    int stepsInZone = 0;
};

/// Ratios of neighbouring steps and the largest step flagged as in the zone.
StepReport steps(const std::vector<double>& lengths, const std::vector<bool>& zone)
{
    StepReport r;
    for (std::size_t k = 0; k < lengths.size(); ++k) {
        if (zone[k]) {
            r.maxInZone = std::max(r.maxInZone, lengths[k]);
            ++r.stepsInZone;
        }
        if (k > 0)
            r.maxRatio = std::max(
                r.maxRatio, std::max(lengths[k] / lengths[k - 1], lengths[k - 1] / lengths[k]));
    }
    return r;
}

/// Checks the x stations and the sections of `m` graded by `g`. The test zone is the grading's
/// zone shrunk in depth by 5 %: the generators meet the displacement by scaling the depth of
/// the wet hull after meshing (frigate 1.0078, RHIB about 1.0), which moves the zone's lower
/// edge by that factor.
void requireGraded(const PanelMesh& m, const GapGrading& g, double xAft, double xFwd)
{
    // Tolerances: the size function is integrated on sub-steps of 1 % of the finest cell, so
    // a cell can exceed its wanted size, and a ratio the growth, by at most about 1 %.
    const double sizeTol = 1.01, ratioTol = 1.01;
    const std::vector<double> xs = stations(m);
    QVERIFY(xs.size() > 4);
    QCOMPARE(xs.front(), xAft);
    QCOMPARE(xs.back(), xFwd);
    std::vector<double> dx;
    std::vector<bool> inBand;
    for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
        dx.push_back(xs[i + 1] - xs[i]);
        inBand.push_back(std::abs(xs[i] - g.centreX) <= g.halfLength &&
                         std::abs(xs[i + 1] - g.centreX) <= g.halfLength);
    }
    const StepReport sx = steps(dx, inBand);
    qInfo("%zu stations; spacing in the band at most %.4f m (%d steps), largest neighbour ratio "
          "%.4f",
          xs.size(), sx.maxInZone, sx.stepsInZone, sx.maxRatio);
    QVERIFY(sx.stepsInZone >= static_cast<int>(2 * g.halfLength / g.panelSize) - 1);
    QVERIFY2(sx.maxInZone <= g.panelSize * sizeTol, qPrintable(QString::number(sx.maxInZone)));
    QVERIFY2(sx.maxRatio <= g.growth * ratioTol, qPrintable(QString::number(sx.maxRatio)));
    // Sections (not the end stations, whose caps add vertices in their planes).
    double worstRatio = 0, worstZone = 0;
    int zoneSteps = 0;
    for (std::size_t i = 1; i + 1 < xs.size(); ++i) {
        const std::vector<Eigen::Vector3d> s = section(m, xs[i]);
        if (s.size() < 3)
            continue;
        std::vector<double> len;
        std::vector<bool> zone;
        const bool band = std::abs(xs[i] - g.centreX) <= g.halfLength;
        for (std::size_t k = 0; k + 1 < s.size(); ++k) {
            len.push_back((s[k + 1] - s[k]).norm());
            zone.push_back(band && s[k].z() >= -0.95 * g.depth);
        }
        const StepReport r = steps(len, zone);
        worstRatio = std::max(worstRatio, r.maxRatio);
        worstZone = std::max(worstZone, r.maxInZone);
        zoneSteps += r.stepsInZone;
    }
    qInfo("sections: step in the zone at most %.4f m (%d steps), largest neighbour ratio %.4f",
          worstZone, zoneSteps, worstRatio);
    QVERIFY(zoneSteps > 0);
    QVERIFY2(worstZone <= g.panelSize * sizeTol, qPrintable(QString::number(worstZone)));
    QVERIFY2(worstRatio <= g.growth * ratioTol, qPrintable(QString::number(worstRatio)));
}

/// Largest √area of the wet panels whose corners all lie in the zone (depth shrunk by 5 %, as
/// above), or with `byCentroid` whose centroid does, and how many there are.
std::pair<double, int> zonePanels(const PanelMesh& m, const GapGrading& g, bool byCentroid = false)
{
    auto inZone = [&](const Eigen::Vector3d& c) {
        return std::abs(c.x() - g.centreX) <= g.halfLength && c.z() >= -0.95 * g.depth;
    };
    double worst = 0;
    int n = 0;
    for (int i = 0; i < m.nPanels(); ++i) {
        if (m.panel(i).kind != PanelKind::WetHull)
            continue;
        bool in = !byCentroid || inZone(m.geometry(i).centroid);
        if (!byCentroid)
            for (const Eigen::Vector3d& c : m.corners(i))
                in = in && inZone(c);
        if (!in)
            continue;
        worst = std::max(worst, std::sqrt(m.geometry(i).area));
        ++n;
    }
    return {worst, n};
}

} // namespace

class TestGeneratorsGraded : public QObject {
    Q_OBJECT
private slots:
    void frigateDemoGrading()
    {
        const GapGrading g = demoFrigateGrading();
        const PanelMesh m = makeFrigate();
        requireClean(m);
        // Displacement exact: 3 713 t in water of 1025 kg/m³ (the demo vessel), matched to
        // rounding by the depth scaling.
        QVERIFY(std::abs(1025.0 * computeHydrostatics(m).volume - 3713.0e3) / 3713.0e3 < 1e-12);
        requireGraded(m, g, -60.0, 60.0);
        // √area <= panelSize up to the hull's slope: |dy/dx| of the waterline at |x| = 7.5 m
        // is (B/2) 1.33 ξ^0.33 (2/L) = 0.079 (ξ = 0.125), √(1 + 0.079²) = 1.003, plus the
        // 1 % of the size-function integration: 1.02 covers both.
        const auto [worst, n] = zonePanels(m, g);
        qInfo("frigate: %d wet panels (%d in the zone, largest sqrt(area) %.4f m), %d dry",
              m.count(PanelKind::WetHull), n, worst, m.count(PanelKind::DryHull));
        QVERIFY(n >= 2 * 20);
        QVERIFY2(worst <= 1.02 * g.panelSize, qPrintable(QString::number(worst)));
        // The pair's unknowns (wet + lid panels of both BEM bodies; the pair has no mirror
        // plane) within issue 16's budget of 3500 (the ungraded pair had 2934; the time per
        // frequency grows like n² to n³).
        const int unknowns =
            prepareBodyForBem(m).mesh.nPanels() + prepareBodyForBem(makeRhib()).mesh.nPanels();
        qInfo("demo pair: %d unknowns", unknowns);
        QVERIFY2(unknowns <= 3500, qPrintable(QString::number(unknowns)));
        // Ungraded on request: the uniform mesh of the same generator is coarser in the band.
        DemoHullParameters p;
        p.grading = GapGrading{};
        const PanelMesh u = makeFrigate(1400, p);
        requireClean(u);
        QVERIFY(u.count(PanelKind::WetHull) < m.count(PanelKind::WetHull));
        QVERIFY(zonePanels(u, g, true).first > 1.5 * g.panelSize);
        qInfo("frigate ungraded: %d wet panels", u.count(PanelKind::WetHull));
    }

    void frigateFinerAndOffCentre()
    {
        // A finer band, off centre and deeper: the same properties.
        GapGrading g;
        g.panelSize = 0.35;
        g.centreX = -10.0;
        g.halfLength = 6.0;
        g.depth = 1.5;
        g.growth = 1.3;
        DemoHullParameters p;
        p.grading = g;
        const PanelMesh m = makeFrigate(1400, p);
        requireClean(m);
        QVERIFY(std::abs(1025.0 * computeHydrostatics(m).volume - 3713.0e3) / 3713.0e3 < 1e-12);
        requireGraded(m, g, -60.0, 60.0);
        const auto [worst, n] = zonePanels(m, g);
        qInfo("frigate 0.35 m band: %d wet panels, largest sqrt(area) in the zone %.4f m",
              m.count(PanelKind::WetHull), worst);
        QVERIFY(n > 0);
        QVERIFY2(worst <= 1.02 * g.panelSize, qPrintable(QString::number(worst)));
    }

    void rhibGraded()
    {
        // The RHIB (hard chine: a corner row) graded over its whole length, 0.15 m panels down
        // to 0.5 m: corners stay rows, the strips between stations with different rows close.
        GapGrading g;
        g.panelSize = 0.15;
        g.halfLength = 10.0;
        g.depth = 0.5;
        DemoHullParameters p;
        p.grading = g;
        const PanelMesh m = makeRhib(400, p);
        requireClean(m);
        QVERIFY(std::abs(1025.0 * computeHydrostatics(m).volume - 7242.0) / 7242.0 < 1e-12);
        const auto [worst, n] = zonePanels(m, g);
        qInfo("RHIB 0.15 m grading: %d wet panels (ungraded %d), largest sqrt(area) in the zone "
              "%.4f m",
              m.count(PanelKind::WetHull), makeRhib().count(PanelKind::WetHull), worst);
        QVERIFY(n > 0);
        QVERIFY2(worst <= 1.02 * g.panelSize, qPrintable(QString::number(worst)));
        // The default RHIB is the ungraded one.
        DemoHullParameters off;
        off.grading = GapGrading{};
        QCOMPARE(makeRhib().nPanels(), makeRhib(400, off).nPanels());
    }

    void boxAndWigleyGraded()
    {
        GapGrading g;
        g.panelSize = 0.4;
        g.halfLength = 2.0;
        g.depth = 1.0;
        const PanelMesh b = makeBox(10, 5, 2, 2, 300, g);
        requireClean(b);
        // Box: V = L B T exactly (flat faces, no faceting).
        QVERIFY(std::abs(computeHydrostatics(b).volume - 100.0) < 1e-9);
        requireGraded(b, g, -5.0, 5.0);
        GapGrading gw;
        gw.panelSize = 1.0;
        gw.halfLength = 15.0;
        gw.depth = 2.0;
        const PanelMesh w = makeWigley({}, 600, gw);
        requireClean(w);
        requireGraded(w, gw, -50.0, 50.0);
    }

    void badGrading()
    {
        auto frigate = [](GapGrading g) {
            DemoHullParameters p;
            p.grading = g;
            return makeFrigate(1400, p);
        };
        GapGrading g = demoFrigateGrading();
        g.panelSize = -0.1;
        QVERIFY_THROWS_EXCEPTION(InputError, frigate(g));
        g = demoFrigateGrading();
        g.growth = 1.0;
        QVERIFY_THROWS_EXCEPTION(InputError, frigate(g));
        g.growth = 2.5;
        QVERIFY_THROWS_EXCEPTION(InputError, frigate(g));
        g = demoFrigateGrading();
        g.halfLength = -1;
        QVERIFY_THROWS_EXCEPTION(InputError, frigate(g));
        g = demoFrigateGrading();
        g.depth = std::nan("");
        QVERIFY_THROWS_EXCEPTION(InputError, frigate(g));
        // A grading that would need more than 20 000 stations: 1 mm panels over 120 m.
        g = demoFrigateGrading();
        g.panelSize = 0.001;
        g.halfLength = 60;
        QVERIFY_THROWS_EXCEPTION(InputError, frigate(g));
    }
};

QTEST_APPLESS_MAIN(TestGeneratorsGraded)
#include "test_generators_graded.moc"
