// Mesh checks: each defect is detected and named by its 1-based panel number; normals fixed.
// Covers every MeshIssueKind: degenerate, warped (against the closed form of the warp),
// inconsistent and inward normals, non-manifold edge, hole, panels crossing the waterline.
#include "mesh/generators.h"
#include "mesh/hydrostatics.h"
#include "mesh/mesh_checks.h"
#include "mesh/mesh_ops.h"
#include "mesh/waterline.h"

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace davit;

namespace {
PanelMesh wetBox()
{
    return makeBox(10, 5, 2, 2, 200).select({PanelKind::WetHull});
}

PanelMesh withPanels(const PanelMesh& m, std::vector<Panel> panels)
{
    return PanelMesh(m.vertices(), std::move(panels));
}

/// Whether panel p runs through the edge (a, b) in either direction.
bool usesEdge(const Panel& p, int a, int b)
{
    for (int k = 0; k < p.nVertices(); ++k) {
        const int u = p.vertices[static_cast<std::size_t>(k)];
        const int w = p.vertices[static_cast<std::size_t>((k + 1) % p.nVertices())];
        if ((u == a && w == b) || (u == b && w == a))
            return true;
    }
    return false;
}

const MeshIssue* find(const MeshCheckReport& r, MeshIssueKind k)
{
    for (const auto& i : r.issues)
        if (i.kind == k)
            return &i;
    return nullptr;
}
} // namespace

class TestMeshChecks : public QObject {
    Q_OBJECT
private slots:
    void cleanMeshHasNoIssues()
    {
        PanelMesh m = wetBox();
        const MeshCheckReport r = checkMesh(m);
        QVERIFY2(r.issues.empty(), r.issues.empty() ? "" : r.issues[0].message.c_str());
    }

    void inconsistentNormalsFixed()
    {
        PanelMesh m = wetBox();
        const double v0 = computeHydrostatics(m).volume;
        flipPanel(m, 4);
        flipPanel(m, 9);
        const MeshCheckReport r = checkMesh(m);
        const MeshIssue* i = find(r, MeshIssueKind::InconsistentNormals);
        QVERIFY(i);
        QCOMPARE(i->panels, (std::vector<int>{4, 9}));
        QVERIFY(i->message.find("5, 10") != std::string::npos); // 1-based in the message
        QCOMPARE(r.flippedPanels, 2);
        QVERIFY(std::abs(computeHydrostatics(m).volume - v0) < 1e-12 * v0);
    }

    void inwardNormalsFixed()
    {
        PanelMesh m = wetBox();
        const double v0 = computeHydrostatics(m).volume;
        std::vector<Panel> ps = m.panels();
        for (Panel& p : ps)
            std::reverse(p.vertices.begin(), p.vertices.begin() + p.nVertices());
        PanelMesh in = withPanels(m, ps);
        QVERIFY(computeHydrostatics(in).volume < 0);
        const MeshCheckReport r = checkMesh(in);
        QVERIFY(find(r, MeshIssueKind::InwardNormals));
        QVERIFY(!find(r, MeshIssueKind::InconsistentNormals));
        QVERIFY(std::abs(computeHydrostatics(in).volume - v0) < 1e-12 * v0);
    }

    void holeDegenerateWarped()
    {
        PanelMesh m = wetBox();
        std::vector<Panel> ps = m.panels();
        // A hole where old panel 4 was: the Hole issue names the panels around it (those
        // sharing an edge with it, renumbered after the erase) and counts its open edges
        // (those with a vertex off the waterline z = 0).
        const Panel removed = ps[3];
        ps.erase(ps.begin() + 3);
        std::vector<int> around;
        int openEdgesBelow = 0;
        for (int k = 0; k < removed.nVertices(); ++k) {
            const int a = removed.vertices[static_cast<std::size_t>(k)];
            const int b = removed.vertices[static_cast<std::size_t>((k + 1) % removed.nVertices())];
            openEdgesBelow += (m.vertex(a).z() != 0.0 || m.vertex(b).z() != 0.0) ? 1 : 0;
            for (int i = 0; i < static_cast<int>(ps.size()); ++i)
                if (usesEdge(ps[static_cast<std::size_t>(i)], a, b) &&
                    (m.vertex(a).z() != 0.0 || m.vertex(b).z() != 0.0))
                    around.push_back(i);
        }
        std::sort(around.begin(), around.end());
        around.erase(std::unique(around.begin(), around.end()), around.end());
        QVERIFY(openEdgesBelow >= 3 && !around.empty());
        Panel d;
        d.vertices = {0, 1, 1, -1}; // repeated vertex
        ps.push_back(d);
        PanelMesh h = withPanels(m, ps);
        MeshCheckOptions o;
        o.fixNormals = false;
        const MeshCheckReport r = checkMesh(h, o);
        const MeshIssue* hole = find(r, MeshIssueKind::Hole);
        QVERIFY(hole);
        qInfo("%s", hole->message.c_str());
        QVERIFY(hole->message.find("hole") != std::string::npos);
        QCOMPARE(hole->panels, around);
        QVERIFY(hole->message.find(std::to_string(openEdgesBelow) + " open edge(s)") !=
                std::string::npos);
        QVERIFY(hole->message.find("at panel(s) " + panelList(around)) != std::string::npos);
        const MeshIssue* deg = find(r, MeshIssueKind::Degenerate);
        QVERIFY(deg);
        QCOMPARE(deg->panels.back(), static_cast<int>(ps.size()) - 1);
        QVERIFY(deg->message.find("panel " + std::to_string(ps.size())) != std::string::npos);
        // Warped quad: a flat unit square with one corner lifted by hgt. By the definition of
        // PanelGeometry::warp (panel_mesh.cpp: largest distance of a corner from the plane
        // through the centroid normal to the diagonal cross product, over √area): vector area
        // (-hgt/2, -hgt/2, 1), centroid height hgt/3, the corners next to the lifted one are
        // hgt/3 from that plane, so warp = hgt / (3 (1 + hgt²/2)^(3/4)): 0.06568 for hgt = 0.2
        // (> 0.05: reported), 0.03321 for hgt = 0.1 (not reported).
        o.checkWaterline = false;
        for (double hgt : {0.2, 0.1}) {
            std::vector<Eigen::Vector3d> v{{0, 0, -1}, {1, 0, -1}, {1, 1, -1 + hgt}, {0, 1, -1}};
            Panel q;
            q.vertices = {0, 1, 2, 3};
            PanelMesh w(v, {q});
            const double warp = hgt / (3 * std::pow(1 + hgt * hgt / 2, 0.75));
            qInfo("quad lifted %.1f m: warp %.6f (closed form %.6f)", hgt, w.geometry(0).warp,
                  warp);
            QVERIFY(std::abs(w.geometry(0).warp - warp) < 1e-14);
            const MeshCheckReport rw = checkMesh(w, o);
            const MeshIssue* wi = find(rw, MeshIssueKind::Warped);
            QCOMPARE(wi != nullptr, warp > o.maxWarp);
            if (wi) {
                QCOMPARE(wi->panels, std::vector<int>{0});
                QVERIFY(wi->message.find("panel 1 ") != std::string::npos);
            }
        }
    }

    void nonManifoldEdge()
    {
        // A fin on the bottom of the wet box: a triangle standing on an interior bottom edge,
        // which is then used by three panels (the two bottom panels beside it and the fin).
        // NonManifold names exactly those three, 1-based in the message.
        PanelMesh m = wetBox();
        const auto [lo, hi] = m.bounds();
        int a = -1, b = -1;
        std::vector<int> users;
        for (int i = 0; i < m.nPanels() && a < 0; ++i) {
            const Panel& p = m.panel(i);
            for (int k = 0; k < p.nVertices() && a < 0; ++k) {
                const int u = p.vertices[static_cast<std::size_t>(k)];
                const int w = p.vertices[static_cast<std::size_t>((k + 1) % p.nVertices())];
                if (m.vertex(u).z() != lo.z() || m.vertex(w).z() != lo.z())
                    continue;
                std::vector<int> us;
                for (int j = 0; j < m.nPanels(); ++j)
                    if (usesEdge(m.panel(j), u, w) && m.geometry(j).normal.z() < -0.5)
                        us.push_back(j);
                if (us.size() == 2) { // interior bottom edge
                    a = u;
                    b = w;
                    users = us;
                }
            }
        }
        QVERIFY(a >= 0);
        std::vector<Eigen::Vector3d> v = m.vertices();
        v.push_back(0.5 * (v[static_cast<std::size_t>(a)] + v[static_cast<std::size_t>(b)]) +
                    Eigen::Vector3d(0, 0, 0.5));
        std::vector<Panel> ps = m.panels();
        Panel fin;
        fin.vertices = {a, b, static_cast<int>(v.size()) - 1, -1};
        ps.push_back(fin);
        users.push_back(static_cast<int>(ps.size()) - 1);
        std::sort(users.begin(), users.end());
        PanelMesh f(v, ps);
        MeshCheckOptions o;
        o.fixNormals = false;
        const MeshCheckReport r = checkMesh(f, o);
        const MeshIssue* nm = find(r, MeshIssueKind::NonManifold);
        QVERIFY(nm);
        qInfo("%s", nm->message.c_str());
        QCOMPARE(nm->panels, users);
        QVERIFY(nm->message.find("non-manifold") != std::string::npos);
        QVERIFY(nm->message.find(panelList(users)) != std::string::npos);
        // The clean box has none (every edge used exactly twice).
        PanelMesh clean = wetBox();
        QVERIFY(!find(checkMesh(clean), MeshIssueKind::NonManifold));
    }

    void crossingWaterline()
    {
        // The full box (draft 2 m, freeboard 2 m) lowered by 0.25 m without clipping: the side
        // panels spanning the old waterline row now cross z = 0; the check names exactly the
        // panels with corners on both sides. Clipped, nothing crosses and the wet part is the
        // box of draft 2.25 m: V = 10 x 5 x 2.25 m³ (exact polyhedron).
        PanelMesh m = makeBox(10, 5, 2, 2, 200);
        m.transform(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, -0.25));
        std::vector<int> crossing;
        for (int i = 0; i < m.nPanels(); ++i) {
            double zmin = 1e300, zmax = -1e300;
            for (const auto& c : m.corners(i)) {
                zmin = std::min(zmin, c.z());
                zmax = std::max(zmax, c.z());
            }
            if (zmin < 0 && zmax > 0)
                crossing.push_back(i);
        }
        QVERIFY(!crossing.empty());
        const MeshCheckReport r = checkMesh(m);
        const MeshIssue* x = find(r, MeshIssueKind::CrossesWaterline);
        QVERIFY(x);
        QCOMPARE(x->panels, crossing);
        PanelMesh c = clipAtWaterline(m);
        QVERIFY(!find(checkMesh(c), MeshIssueKind::CrossesWaterline));
        const double v = computeHydrostatics(c).volume;
        qInfo("box lowered 0.25 m, %zu crossing panels; clipped V - 112.5 m^3 = %.2e",
              crossing.size(), v - 112.5);
        QVERIFY(std::abs(v - 10 * 5 * 2.25) < 1e-12 * 112.5);
    }
};

QTEST_APPLESS_MAIN(TestMeshChecks)
#include "test_mesh_checks.moc"
