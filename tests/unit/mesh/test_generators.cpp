// Generated hulls: closed, y-symmetric (exact mirror layout), panel counts, reference
// particulars (S175, Wigley closed form) and the demo vessels' displacement. qInfo lines print
// the measured deviations (quoted in docs/validation.md).
#include "base/error.h"
#include "mesh/generators.h"
#include "mesh/hydrostatics.h"
#include "mesh/lid.h"
#include "mesh/mesh_checks.h"
#include "mesh/mesh_ops.h"
#include "mesh/waterline.h"

#include <QTest>

#include <cmath>
#include <filesystem>
#include <map>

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
const std::filesystem::path kS175 =
    std::filesystem::path(DAVIT_RESOURCES) / "hulls" / "s175" / "S175_offsets_shipx_geometry.mgf";
} // namespace

class TestGenerators : public QObject {
    Q_OBJECT
private slots:
    void closedSymmetricClean_data()
    {
        QTest::addColumn<int>("kind");
        for (int k = 0; k < 7; ++k)
            QTest::newRow(std::to_string(k).c_str()) << k;
    }
    void closedSymmetricClean()
    {
        QFETCH(int, kind);
        PanelMesh m;
        switch (kind) {
        case 0: m = makeHemisphere(5); break;
        case 1: m = makeCylinder(5, 10, 5); break;
        case 2: m = makeBox(10, 5, 2, 2); break;
        case 3: m = makeWigley(); break;
        case 4: m = makeS175(9.5, 1500, kS175); break;
        case 5: m = makeFrigate(); break;
        default: m = makeRhib(); break;
        }
        QVERIFY(isMirroredY(m));
        QCOMPARE(openEdges(m), 0);
        QVERIFY(m.count(PanelKind::WetHull) > 0 && m.count(PanelKind::DryHull) > 0);
        PanelMesh c = m;
        const MeshCheckReport r = checkMesh(c);
        QVERIFY2(r.issues.empty(), r.issues.empty() ? "" : r.issues[0].message.c_str());
        // The design waterline is a row of vertices: clipping at z = 0 changes nothing.
        QCOMPARE(clipAtWaterline(m).nPanels(), m.nPanels());
        QVERIFY(computeHydrostatics(m).closureError < 1e-12);
    }

    void s175Particulars()
    {
        // S175 at T = 9.5 m: Δ = 24 589 t and KB = 5.207 m (shared/README.md); issue 3 asks
        // for 1 % and 2 %. ρ = 1025 kg/m³.
        const Hydrostatics h = computeHydrostatics(makeS175(9.5, 1500, kS175));
        const double disp = 1025.0 * h.volume / 1000.0;
        const double kb = 9.5 + h.centreOfBuoyancy.z();
        qInfo("S175, 1500 panels: displacement %.1f t (published 24589, %+.3f %%), KB %.4f m "
              "(5.207, %+.3f %%), x_B %.4f m (-2.547, %+.4f m)",
              disp, 100 * (disp - 24589.0) / 24589.0, kb, 100 * (kb - 5.207) / 5.207,
              h.centreOfBuoyancy.x(), h.centreOfBuoyancy.x() + 2.547);
        QVERIFY2(std::abs(disp - 24589.0) / 24589.0 < 0.01, qPrintable(QString::number(disp)));
        QVERIFY2(std::abs(kb - 5.207) / 5.207 < 0.02, qPrintable(QString::number(kb)));
        QVERIFY(std::abs(h.centreOfBuoyancy.y()) < 1e-9);
        // Bow to +x (conventions.md): the published LCB is 2.547 m AFT of midship (VERES
        // input.hyd, MSS toolbox: LCB 84.953 m from the AP, Lpp 175 m). Not tightened: how the
        // reference integrated these offsets is not published, so the bound is the
        // discretisation's. Faceting changes the volume by δV (-0.49 % here, printed), lost or
        // gained anywhere along the hull, which moves x_B by at most |δV|/V (Lpp/2 + |x_B|)
        // = 0.005 x 90 m = 0.44 m. 0.5 m (0.3 % of Lpp) is that bound; it still excludes a
        // reversed hull (x_B = +2.547 m).
        QVERIFY2(std::abs(h.centreOfBuoyancy.x() - (-2.547)) < 0.5,
                 qPrintable(QString::number(h.centreOfBuoyancy.x())));
    }

    void wigleyClosedForm()
    {
        // Wigley I volume: V = B L T/2 · [2/3 · (2 - 0.8·2/3 - 0.2·2/5) + (1/3 - 1/11)·256/315]
        // (integrals of the issue's formula with c1 = 0.2, c2 = 0, c3 = 1).
        // From below: every station's half-breadth y(ζ) is concave in ζ (y'' = B/2·[-2a(1 +
        // c1ξ²) + a⁴(2 - 90ζ⁸)] < 0 with a = 1 - ξ² <= 1), so the chords of the faceted sections
        // lie inside the hull and lose volume: signed errors negative.
        // Refinement: the faceting error is O(h²) = O(1/N), a factor 1/4 for 4x the panels, but
        // makeWigley samples each station at 41 fixed points (generators.cpp) and the mesh then
        // follows that polyline: an N-independent floor, for the trapezoid rule at midship
        // (y = B/2 (1 - ζ¹⁰)) -(1/40)²/12 · 10 / (10/11) = -5.7e-4 relative, about 0.07 of the
        // default mesh's error. Expected ratio about 0.25 + 0.07; asserted < 0.4.
        const WigleyParameters w;
        const double f = 2.0 / 3.0 * (2 - 0.8 * 2.0 / 3.0 - 0.2 * 2.0 / 5.0) +
                         (1.0 / 3.0 - 1.0 / 11.0) * 256.0 / 315.0;
        const double exact = w.beam * w.length * w.draft / 2 * f;
        const PanelMesh m1 = makeWigley(w, 1000), m4 = makeWigley(w, 4000);
        const double e1 = (computeHydrostatics(m1).volume - exact) / exact;
        const double e4 = (computeHydrostatics(m4).volume - exact) / exact;
        qInfo("Wigley I: V error %.4e at %d wet panels, %.4e at %d (ratio %.3f)", e1,
              m1.count(PanelKind::WetHull), e4, m4.count(PanelKind::WetHull), e4 / e1);
        QVERIFY2(e1 < 0 && e4 < 0, qPrintable(QString::number(e1) + " " + QString::number(e4)));
        QVERIFY2(std::abs(e1) < 0.01, qPrintable(QString::number(e1)));
        QVERIFY2(std::abs(e4) < 0.4 * std::abs(e1), qPrintable(QString::number(e4)));
    }

    void demoVessels()
    {
        // Displacement within 1 % (issue 3; matched to rounding by construction), default
        // panel counts in the agreed ranges, symmetric BEM body.
        const Hydrostatics f = computeHydrostatics(makeFrigate());
        QVERIFY(std::abs(1025.0 * f.volume - 3713.0e3) / 3713.0e3 < 1e-9);
        const Hydrostatics r = computeHydrostatics(makeRhib());
        QVERIFY(std::abs(1025.0 * r.volume - 7242.0) / 7242.0 < 1e-9);
        // The ranges are those of the bulk meshes: the frigate's gap band (issue 16,
        // demoFrigateGrading) comes on top and is held to the pair's unknowns budget by
        // test_generators_graded.
        DemoHullParameters bulk;
        bulk.grading = GapGrading{};
        const int nf = makeFrigate(1400, bulk).count(PanelKind::WetHull);
        const int nr = makeRhib().count(PanelKind::WetHull);
        QVERIFY2(nf >= 1200 && nf <= 1600, qPrintable(QString::number(nf)));
        QVERIFY2(nr >= 300 && nr <= 500, qPrintable(QString::number(nr)));
        // Frigate particulars: Lpp 120, B 14.1, draft about 4.5 m, Cb about 0.48.
        const double T = -f.lower.z();
        QVERIFY(T > 4.3 && T < 4.7);
        QVERIFY(std::abs(f.upper.y() - 7.05) < 1e-9 && std::abs(f.upper.x() - 60) < 1e-9);
        const double cb = f.volume / (120 * 14.1 * T);
        QVERIFY(cb > 0.45 && cb < 0.50);
        // RHIB: immersed hull narrower than the 3.0 m overall beam (tubes): 2.2-2.5 m.
        QVERIFY(2 * r.upper.y() > 2.2 && 2 * r.upper.y() < 2.5);
        // Different displacement on request.
        DemoHullParameters p;
        p.displacement = 8000;
        QVERIFY(std::abs(1025 * computeHydrostatics(makeRhib(400, p)).volume - 8000) < 1e-6);
    }

    void badParameters()
    {
        QVERIFY_THROWS_EXCEPTION(InputError, makeHemisphere(-1));
        QVERIFY_THROWS_EXCEPTION(InputError, makeBox(10, 5, 0, 1));
        QVERIFY_THROWS_EXCEPTION(InputError, makeCylinder(1, 1, 1, 3));
        QVERIFY_THROWS_EXCEPTION(FileError, makeS175(9.5, 1000, "/nonexistent.mgf"));
    }
};

QTEST_APPLESS_MAIN(TestGenerators)
#include "test_generators.moc"
