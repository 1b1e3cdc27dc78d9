// Hull files with their own lid, separate lid files, and the limits that keep hostile meshes
// from overflowing the hydrostatics or blowing up the lid paver (issue 15, items 5, 7, 10).
// Data: tests/data/inputs (made by make_inputs.py there): a 4 m x 2 m x 1 m box, 20 wet
// panels, its lid of 8 panels at z = 0.
#include "base/error.h"
#include "mesh/generators.h"
#include "mesh/hydrostatics.h"
#include "mesh/lid.h"
#include "mesh/mesh_io.h"
#include "mesh/waterline.h"

#include <QTest>

#include <unistd.h>

#include <cmath>
#include <filesystem>

using namespace davit;
namespace fs = std::filesystem;

namespace {

const fs::path kData = fs::path(DAVIT_TEST_DATA) / "inputs";

template <class E, class F> std::string errorOf(F&& f)
{
    try {
        f();
    } catch (const E& e) {
        return e.what();
    } catch (const std::exception& e) {
        return std::string("(another exception) ") + e.what();
    }
    return {};
}

bool has(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

/// Every lid panel lies on z = 0 with normal +z.
bool lidsFaceUp(const PanelMesh& m)
{
    for (int i = 0; i < m.nPanels(); ++i)
        if (m.panel(i).kind == PanelKind::Lid) {
            if (!(m.geometry(i).normal.z() > 1.0 - 1e-12))
                return false;
            for (const auto& c : m.corners(i))
                if (c.z() != 0.0)
                    return false;
        }
    return true;
}

} // namespace

class TestLidInput : public QObject {
    Q_OBJECT
private slots:
    // ---- lids in the hull file ----
    void lidPanelsOfTheFileAreRecognisedWhateverTheirNormal_data()
    {
        QTest::addColumn<QString>("file");
        QTest::newRow("normals up") << "box_with_lid.gdf";
        QTest::newRow("normals down") << "box_with_lid_down.gdf";
    }
    void lidPanelsOfTheFileAreRecognisedWhateverTheirNormal()
    {
        QFETCH(QString, file);
        const PanelMesh m = positionAndClip(readMesh(kData / file.toStdString()), {});
        QCOMPARE(m.count(PanelKind::Lid), 8);
        QCOMPARE(m.count(PanelKind::WetHull), 20);
        QVERIFY(lidsFaceUp(m));
        // The hull's hydrostatics ignore the lid: box L x B x T = 4 x 2 x 1 m, so V = 8 m³,
        // Awp = L B = 8 m², BM_T = B² / (12 T) = 1/3 m (exact for a box; rounding only).
        const Hydrostatics h = computeHydrostatics(m);
        QVERIFY(std::abs(h.volume - 8.0) < 1e-12);
        QVERIFY(std::abs(h.waterplaneArea - 8.0) < 1e-12);
        QVERIFY(std::abs(h.bmT - 1.0 / 3.0) < 1e-12);
    }
    void generatedDecksStayDecks()
    {
        // makeHemisphere closes the hull with a deck on z = 0 tagged DryHull: a deck, not a
        // lid. Written to a file (where nothing says "deck") and read back, the same panels
        // are a lid in the file.
        const PanelMesh hemi = makeHemisphere(5.0, 200);
        const int deck = hemi.count(PanelKind::DryHull);
        QVERIFY(deck > 0);
        QCOMPARE(positionAndClip(hemi, {}).count(PanelKind::Lid), 0);
        const fs::path p =
            fs::temp_directory_path() / ("davit_hemi_" + std::to_string(getpid()) + ".gdf");
        writeGdf(hemi, p);
        const PanelMesh back = positionAndClip(readMesh(p), {});
        fs::remove(p);
        QCOMPARE(back.count(PanelKind::Lid), deck);
        QVERIFY(lidsFaceUp(back));
    }
    void aHullFileLidIsUsedAsTheLid()
    {
        const BemBody b = prepareBodyForBem(readMesh(kData / "box_with_lid.gdf"));
        QCOMPARE(b.lidSource, LidSource::HullFile);
        QCOMPARE(b.mesh.count(PanelKind::Lid), 8); // no second lid
        QCOMPARE(b.mesh.count(PanelKind::WetHull), 20);
        QCOMPARE(b.notes.size(), std::size_t(1));
        QVERIFY2(has(b.notes[0], "contains 8 lid panels at z = 0: used as the lid"),
                 b.notes[0].c_str());
        QVERIFY(b.warnings.empty()); // it shares the waterline vertices
        QVERIFY(lidsFaceUp(b.mesh));
    }
    void noLidIsRefusedForAHullFileWithALid()
    {
        BemBodyOptions o;
        o.makeLid = false;
        const std::string e = errorOf<InputError>(
            [&] { prepareBodyForBem(readMesh(kData / "box_with_lid.gdf"), {}, o); });
        QVERIFY2(has(e, "contains 8 lid panels") && has(e, "drop --no-lid"), e.c_str());
        // Without a lid in the file, no lid is fine: the wet hull alone.
        const BemBody b = prepareBodyForBem(readMesh(kData / "box_wet.gdf"), {}, o);
        QCOMPARE(b.lidSource, LidSource::None);
        QCOMPARE(b.mesh.count(PanelKind::Lid), 0);
    }

    // ---- a separate lid file ----
    void aLidFileIsUsedAndShared()
    {
        const PanelMesh lid = readMesh(kData / "box_lid.gdf");
        BemBodyOptions o;
        o.lid = &lid;
        const BemBody b = prepareBodyForBem(readMesh(kData / "box_wet.gdf"), {}, o);
        QCOMPARE(b.lidSource, LidSource::LidFile);
        QCOMPARE(b.mesh.count(PanelKind::Lid), 8);
        QVERIFY(b.warnings.empty()); // all 12 waterline vertices shared
        QVERIFY(lidsFaceUp(b.mesh));
        // Same mesh as the hull file with the lid inside: same vertices, same panels.
        const BemBody inFile = prepareBodyForBem(readMesh(kData / "box_with_lid.gdf"));
        QCOMPARE(b.mesh.nVertices(), inFile.mesh.nVertices());
        QCOMPARE(b.mesh.nPanels(), inFile.mesh.nPanels());
    }
    void aPartialLidIsRefused()
    {
        const PanelMesh lid = readMesh(kData / "box_lid_partial.gdf");
        BemBodyOptions o;
        o.lid = &lid;
        const std::string e =
            errorOf<InputError>([&] { prepareBodyForBem(readMesh(kData / "box_wet.gdf"), {}, o); });
        QVERIFY2(has(e, "cover 4 m²") && has(e, "waterplane of the wet hull is 8 m²"), e.c_str());
    }
    void aLidFileOffTheWaterlineIsRefused()
    {
        // Draft 0.5 m lifts the hull (keel at z = -1 in the file) by 0.5 m, and the lid with it.
        const PanelMesh lid = readMesh(kData / "box_lid.gdf");
        BemBodyOptions o;
        o.lid = &lid;
        HullPosition pos;
        pos.draft = 0.5;
        const std::string e = errorOf<InputError>(
            [&] { prepareBodyForBem(readMesh(kData / "box_wet.gdf"), pos, o); });
        QVERIFY2(has(e, "is not on the waterline") && has(e, "z = 0.5 m"), e.c_str());
        // Two lids at once are refused.
        const std::string two = errorOf<InputError>(
            [&] { prepareBodyForBem(readMesh(kData / "box_with_lid.gdf"), {}, o); });
        QVERIFY2(has(two, "give one lid"), two.c_str());
    }

    // ---- limits of hostile meshes ----
    void coordinatesAndScaleAreBounded()
    {
        const std::string e = errorOf<FileError>([] { readMesh(kData / "box_coords_1e300.gdf"); });
        QVERIFY2(has(e, "box_coords_1e300.gdf") && has(e, "vertex 1 lies at (-2e+300") &&
                     has(e, "limit |coordinate| <= 1e+07 m"),
                 e.c_str());
        MeshLoadOptions big;
        big.scale = 1e200;
        QVERIFY(has(errorOf<FileError>([&] { readMesh(kData / "box_wet.gdf", big); }),
                    "after --scale 1e+200"));
        MeshLoadOptions tiny;
        tiny.scale = 1e-200;
        QVERIFY(
            has(errorOf<FileError>([&] { readMesh(kData / "box_wet.gdf", tiny); }), "m across"));
        // In millimetres, a 4000 mm box is fine (so that files in mm can be read and scaled).
        MeshLoadOptions mm;
        mm.scale = 1000.0;
        QCOMPARE(readMesh(kData / "box_wet.gdf", mm).nPanels(), 20);
    }
    void draftMustLieWithinTheHull()
    {
        HullPosition pos;
        pos.draft = 1e308;
        const std::string e =
            errorOf<InputError>([&] { positionHull(readMesh(kData / "box_wet.gdf"), pos); });
        QVERIFY2(has(e, "draft is larger than the hull") && has(e, "<= 1 m"), e.c_str());
        pos.draft = 1.0; // exactly the height: fine
        QCOMPARE(positionHull(readMesh(kData / "box_wet.gdf"), pos).nPanels(), 20);
    }
    void hydrostaticsRefuseOverflow()
    {
        // Made in memory (the readers refuse such coordinates): |x|^4 overflows near 1e77 m.
        const double s = 1e90;
        std::vector<Eigen::Vector3d> v{{0, 0, -s}, {s, 0, -s}, {s, s, -s}, {0, s, 0}};
        std::vector<Panel> p(2);
        p[0].vertices = {0, 2, 1, -1};
        p[1].vertices = {0, 3, 2, -1};
        const PanelMesh m(v, p);
        QVERIFY(has(errorOf<InputError>([&] { computeHydrostatics(m); }), "overflow"));
    }
    void strayVertexIsRefusedBeforePaving()
    {
        const std::string e = errorOf<InputError>(
            [] { prepareBodyForBem(readMesh(kData / "box_stray_vertex_3e4.stl")); });
        QVERIFY2(has(e, "34002 m across") && has(e, "(34000, -1, 0)") && has(e, "stray vertex"),
                 e.c_str());
        const std::string e9 =
            errorOf<FileError>([] { readMesh(kData / "box_stray_vertex_3e9.stl"); });
        QVERIFY2(has(e9, "(3.4e+09, -1, 0)"), e9.c_str());
    }
    void paverWorkIsBounded()
    {
        // A 100 m x 100 m "barge" of 4000 wall strips 0.1 m wide and one bottom panel: the
        // lid on its 0.1 m waterline edges would need (100/0.1 + 1)² ≈ 1e6 panels, more than
        // 10 per wet panel + 1000 = 41010: refused at once, naming the size and the spacing.
        const int n = 1000;
        const double a = 100.0, h = a / n;
        std::vector<Eigen::Vector3d> v;
        std::vector<Panel> panels;
        const auto corner = [&](int k) { // the square's boundary, counter-clockwise from above
            const int side = k / n, j = k % n;
            const double t = j * h;
            switch (side) {
            case 0: return Eigen::Vector2d(t, 0.0);
            case 1: return Eigen::Vector2d(a, t);
            case 2: return Eigen::Vector2d(a - t, a);
            default: return Eigen::Vector2d(0.0, a - t);
            }
        };
        for (int k = 0; k < 4 * n; ++k) {
            const Eigen::Vector2d c = corner(k);
            v.emplace_back(c.x(), c.y(), 0.0);
            v.emplace_back(c.x(), c.y(), -1.0);
        }
        for (int k = 0; k < 4 * n; ++k) {
            const int k1 = (k + 1) % (4 * n);
            Panel p; // outward: counter-clockwise seen from outside
            p.vertices = {2 * k + 1, 2 * k1 + 1, 2 * k1, 2 * k};
            panels.push_back(p);
        }
        Panel bottom;
        bottom.vertices = {1, 2 * 3 * n + 1, 2 * 2 * n + 1, 2 * n + 1};
        panels.push_back(bottom);
        PanelMesh wet(v, panels);
        wet.name = "barge";
        const std::string e = errorOf<InputError>([&] { addLid(wet); });
        QVERIFY2(
            has(e, "the waterplane of 'barge' is 100 m across against waterline panels of 0.1 m") &&
                has(e, "at most 41010"),
            e.c_str());
    }
};

QTEST_APPLESS_MAIN(TestLidInput)
#include "test_lid_input.moc"
