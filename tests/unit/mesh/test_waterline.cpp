// Positioning (sign conventions), exact clipping at z = 0, waterline contours, lids.
#ifndef Q_MOC_RUN // moc cannot parse <numbers>
#include "base/units.h"
#endif
#include "base/error.h"
#include "mesh/generators.h"
#include "mesh/hydrostatics.h"
#include "mesh/lid.h"
#include "mesh/mesh_checks.h"
#include "mesh/mesh_ops.h"
#include "mesh/waterline.h"

#include <QTest>

#include <cmath>
#include <map>

using namespace davit;

namespace {

/// Number of edges used by exactly one panel (0 for a closed surface).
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
        n += c == 1;
    return n;
}

double lidArea(const PanelMesh& m)
{
    double a = 0;
    for (int i = 0; i < m.nPanels(); ++i)
        if (m.panel(i).kind == PanelKind::Lid)
            a += m.geometry(i).area;
    return a;
}

} // namespace

class TestWaterline : public QObject {
    Q_OBJECT
private slots:
    void signConventions()
    {
        // conventions.md: positive heel lowers starboard (y < 0), positive trim the bow (x > 0).
        std::vector<Eigen::Vector3d> v{{10, -2, 0}, {10, 2, 0}, {-10, 0, -1}};
        Panel p;
        p.vertices = {0, 1, 2, -1};
        const PanelMesh m(v, {p});
        HullPosition heel;
        heel.heelRad = degToRad(5);
        const PanelMesh h = positionHull(m, heel);
        QVERIFY(h.vertex(0).z() < 0 && h.vertex(1).z() > 0);
        HullPosition trim;
        trim.trimRad = degToRad(2);
        const PanelMesh t = positionHull(m, trim);
        QVERIFY(t.vertex(0).z() < 0 && t.vertex(1).z() < 0);
        // A draft puts the lowest point at z = -T; a draft beyond the hull's height (1 m here)
        // would submerge it and is refused (issue 15).
        HullPosition d;
        d.draft = 0.75;
        QCOMPARE(positionHull(m, d).bounds().first.z(), -0.75);
        d.draft = 3.0;
        QVERIFY_THROWS_EXCEPTION(InputError, positionHull(m, d));
    }

    void heeledBoxExact()
    {
        // Wall-sided box heeled by φ about the waterline centre: V = LBT unchanged, and the
        // centre of buoyancy in body axes moves to y = -b² tanφ/(3T), z = -T/2 + b² tan²φ/(6T)
        // (wedge formula, exact while neither deck nor bottom edge crosses the water).
        const double L = 10, B = 5, T = 2, F = 2, b = B / 2, phi = degToRad(10);
        const PanelMesh box = makeBox(L, B, T, F, 300);
        HullPosition pos;
        pos.heelRad = phi;
        const PanelMesh c = positionAndClip(box, pos);
        QVERIFY(!isMirroredY(c));
        const Hydrostatics h = computeHydrostatics(c);
        QVERIFY(std::abs(h.volume - L * B * T) < 1e-10 * L * B * T);
        QVERIFY(h.closureError < 1e-12);
        const Eigen::Vector3d body(0, -b * b * std::tan(phi) / (3 * T),
                                   -T / 2 + b * b * std::tan(phi) * std::tan(phi) / (6 * T));
        const Eigen::Vector3d earth = heelTrimRotation(phi, 0) * body;
        QVERIFY((h.centreOfBuoyancy - earth).norm() < 1e-10);
        // Split exactly at z = 0: every vertex of a wet panel has z <= 0, of a dry one z >= 0.
        for (int i = 0; i < c.nPanels(); ++i)
            for (const auto& q : c.corners(i))
                QVERIFY(c.panel(i).kind == PanelKind::WetHull ? q.z() <= 0 : q.z() >= 0);
        // The split surface is still closed (cut points are shared by both neighbours).
        QCOMPARE(openEdges(c), 0);
        const auto contours = waterlineContours(c);
        QCOMPARE(contours.size(), std::size_t(1));
        QVERIFY(contours[0].closed);
        // Area of the waterline: L x B / cos φ, counter-clockwise (positive).
        QVERIFY(std::abs(contours[0].area - L * B / std::cos(phi)) < 1e-9 * L * B);
        QVERIFY(std::abs(h.waterplaneArea - L * B / std::cos(phi)) < 1e-9 * L * B);
    }

    void pentagonSplit()
    {
        // A quad with one corner above water becomes a wet quad + triangle and a dry triangle.
        std::vector<Eigen::Vector3d> v{{0, 0, -1}, {1, 0, -1}, {1, 0, 1}, {0, 0, -0.5}};
        Panel p;
        p.vertices = {0, 1, 2, 3};
        const PanelMesh c = clipAtWaterline(PanelMesh(v, {p}));
        QCOMPARE(c.count(PanelKind::WetHull), 2);
        QCOMPARE(c.count(PanelKind::DryHull), 1);
        double wet = 0;
        for (int i = 0; i < c.nPanels(); ++i)
            if (c.panel(i).kind == PanelKind::WetHull)
                wet += c.geometry(i).area;
        // Whole quad 1.25 m² (trapezoid split): dry triangle has corners (1,0,1), (1,0,0) and
        // the cut of edge 2-3 at x = 1/3 (from z = 1 to -0.5): area 1/2 · 2/3 · 1 = 1/3.
        QVERIFY(std::abs(wet - (1.25 - 1.0 / 3.0)) < 1e-14);
    }

    void symmetricClipStaysMirrored()
    {
        // Trim keeps y-symmetry: the clipped mesh keeps the exact mirror layout.
        const PanelMesh f = makeFrigate(600);
        QVERIFY(isMirroredY(f));
        HullPosition pos;
        pos.trimRad = degToRad(0.5);
        const PanelMesh c = positionAndClip(f, pos);
        QVERIFY(isMirroredY(c));
        QVERIFY(isMirroredY(c.select({PanelKind::WetHull})));
        QCOMPARE(openEdges(c), 0);
    }

    void lidSharesWaterlineVertices_data()
    {
        QTest::addColumn<int>("hull");
        QTest::addColumn<double>("heelDeg");
        QTest::newRow("hemisphere") << 0 << 0.0;
        QTest::newRow("cylinder") << 1 << 0.0;
        QTest::newRow("box heeled") << 2 << 7.0;
        QTest::newRow("frigate") << 3 << 0.0;
        QTest::newRow("frigate heeled") << 3 << 10.0;
        QTest::newRow("rhib") << 4 << 0.0;
        QTest::newRow("rhib heeled") << 4 << 5.0;
        QTest::newRow("wigley") << 5 << 0.0;
    }

    void lidSharesWaterlineVertices()
    {
        QFETCH(int, hull);
        QFETCH(double, heelDeg);
        PanelMesh m;
        switch (hull) {
        case 0: m = makeHemisphere(5.0, 400); break;
        case 1: m = makeCylinder(5.0, 10.0, 5.0, 400); break;
        case 2: m = makeBox(10, 5, 2, 2, 300); break;
        case 3: m = makeFrigate(); break;
        case 4: m = makeRhib(); break;
        default: m = makeWigley(); break;
        }
        HullPosition pos;
        pos.heelRad = degToRad(heelDeg);
        const BemBody b = prepareBodyForBem(m, pos);
        // Wet hull + lid is a closed surface: every lid boundary edge is a hull waterline
        // edge with the same two vertices (shared, not merely coincident).
        QCOMPARE(openEdges(b.mesh), 0);
        const Hydrostatics h = computeHydrostatics(b.mesh);
        QVERIFY(std::abs(lidArea(b.mesh) - h.waterplaneArea) < 1e-9 * h.waterplaneArea);
        for (int i = 0; i < b.mesh.nPanels(); ++i) {
            if (b.mesh.panel(i).kind != PanelKind::Lid)
                continue;
            QVERIFY(b.mesh.geometry(i).normal.z() > 1 - 1e-12);
            for (const auto& q : b.mesh.corners(i))
                QCOMPARE(q.z(), 0.0);
        }
        QCOMPARE(b.symmetricY, heelDeg == 0.0);
        QCOMPARE(isMirroredY(b.mesh), heelDeg == 0.0);
        // Quads where possible: at least half of the lid panels are quads.
        int quads = 0, lids = 0;
        for (const Panel& p : b.mesh.panels())
            if (p.kind == PanelKind::Lid) {
                ++lids;
                quads += p.nVertices() == 4;
            }
        QVERIFY2(2 * quads >= lids, qPrintable(QString("%1 of %2").arg(quads).arg(lids)));
        // Whole mesh consistent and outward; no degenerate lid panels.
        PanelMesh copy = b.mesh;
        MeshCheckOptions o;
        o.checkWaterline = false;
        const MeshCheckReport rep = checkMesh(copy, o);
        QVERIFY2(
            !rep.has(MeshIssueKind::Degenerate) && !rep.has(MeshIssueKind::InconsistentNormals) &&
                !rep.has(MeshIssueKind::InwardNormals) && !rep.has(MeshIssueKind::NonManifold),
            qPrintable(QString::fromStdString(rep.warnings().empty() ? "" : rep.warnings()[0])));
        QCOMPARE(b.mesh.count(PanelKind::DryHull), 0);
        QVERIFY(b.dry.count(PanelKind::DryHull) > 0);
    }
};

QTEST_APPLESS_MAIN(TestWaterline)
#include "test_waterline.moc"
