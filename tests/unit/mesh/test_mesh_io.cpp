// Mesh readers and writers: symmetry expansion, triangles, round trips, load transforms and
// the malformed-file suite tests/data/bad/ (each must give a FileError naming line or panel).
#include "base/error.h"
#include "mesh/hydrostatics.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_ops.h"

#include <QTest>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace davit;
namespace fs = std::filesystem;

namespace {
const fs::path kData = fs::path(DAVIT_TEST_DATA) / "mesh";
const fs::path kBad = fs::path(DAVIT_TEST_DATA) / "bad";

fs::path tempPath(const std::string& name)
{
    const fs::path dir = fs::path(DAVIT_BINARY_DIR) / "test_tmp" / "mesh_io";
    fs::create_directories(dir);
    return dir / name;
}
} // namespace

class TestMeshIo : public QObject {
    Q_OBJECT
private slots:
    void gdfSymmetryExpansion()
    {
        // Quarter of a wet box 2 x 1 x 0.5 m (ISX = ISY = 1): the expanded mesh is the whole
        // open box, volume exactly 1 m³ in all three integrals (closed with z = 0).
        MeshFileInfo info;
        const PanelMesh m = readGdf(kData / "box_quarter.gdf", {}, &info);
        QVERIFY(info.symmetricX && info.symmetricY);
        QCOMPARE(info.panelsInFile, 3);
        QCOMPARE(m.nPanels(), 12);
        QVERIFY(isMirroredY(m)); // expanded as [A, mirror_y(A)]
        // Mirror images are merged: no two vertices coincide after reading.
        PanelMesh copy = m;
        QCOMPARE(mergeCoincidentVertices(copy, 1e-12), 0);
        const Hydrostatics h = computeHydrostatics(m);
        QVERIFY(std::abs(h.volumeX - 1.0) < 1e-14);
        QVERIFY(std::abs(h.volumeY - 1.0) < 1e-14);
        QVERIFY(std::abs(h.volumeZ - 1.0) < 1e-14);
        QVERIFY(std::abs(h.waterplaneArea - 2.0) < 1e-14);
    }

    void gdfTrianglesAndFortranExponents()
    {
        const PanelMesh m = readGdf(kData / "box_quarter_tri.gdf");
        QCOMPARE(m.nPanels(), 16);
        int tris = 0;
        for (const Panel& p : m.panels())
            tris += p.nVertices() == 3;
        QCOMPARE(tris, 8);
        QVERIFY(std::abs(computeHydrostatics(m).volume - 1.0) < 1e-14);
    }

    void nemohSymmetry()
    {
        MeshFileInfo info;
        const PanelMesh m = readNemoh(kData / "box_half.dat", {}, &info);
        QVERIFY(info.symmetricY);
        const Hydrostatics h = computeHydrostatics(m);
        QVERIFY(std::abs(h.volumeZ - 1.0) < 1e-14);
        QVERIFY(h.closureError < 1e-14);
    }

    void loadTransform()
    {
        // Scale 2 multiplies the volume by 8; a rotation about z keeps it. A translation in z by
        // -0.1 m moves the bottom (2 m², n_z = -1) of the open box to z = -0.6, so ∮z n_z dS
        // = 0.6 x 2 = 1.2 m³: the 1 m³ box plus the 2 x 1 x 0.1 m slab between the open top
        // (now z = -0.1) and z = 0, which the closure at z = 0 counts as wet. ∮x n_x and ∮y n_y
        // see only the sides, unchanged: 1 m³ each.
        MeshLoadOptions o;
        o.scale = 2.0;
        o.rotation = rotationXYZ(0, 0, 0.3);
        const PanelMesh m = readGdf(kData / "box_quarter.gdf", o);
        QVERIFY(std::abs(computeHydrostatics(m).volumeZ - 8.0) < 1e-12);
        MeshLoadOptions t;
        t.translation = Eigen::Vector3d(0, 0, -0.1);
        const Hydrostatics d = computeHydrostatics(readGdf(kData / "box_quarter.gdf", t));
        QVERIFY(std::abs(d.volumeZ - (1.0 + 2 * 1 * 0.1)) < 1e-12);
        QVERIFY(std::abs(d.volumeX - 1.0) < 1e-12 && std::abs(d.volumeY - 1.0) < 1e-12);
    }

    void roundTrips()
    {
        // GDF -> STL (ASCII, 17 digits) -> GDF and GDF -> NEMOH -> GDF keep the volume to 1e-9
        // relative (issue 3); quads are split the way the volume integral splits them.
        PanelMesh m = readGdf(kData / "box_quarter.gdf");
        // Make it less trivial: a rotated, scaled copy with non-round coordinates.
        m.transform(rotationXYZ(0.1, 0.2, 0.3), Eigen::Vector3d(0.123456789, -1.5, 0.7));
        const double v0 = computeHydrostatics(m).volumeZ;
        writeGdf(m, tempPath("a.gdf"));
        writeStl(readGdf(tempPath("a.gdf")), tempPath("a.stl"));
        writeGdf(readStl(tempPath("a.stl")), tempPath("b.gdf"));
        const PanelMesh back = readGdf(tempPath("b.gdf"));
        QVERIFY(std::abs(computeHydrostatics(back).volumeZ - v0) < 1e-9 * std::abs(v0));
        const double eStl = computeHydrostatics(back).volumeZ / v0 - 1;
        writeNemoh(m, tempPath("a.dat"));
        const PanelMesh n = readNemoh(tempPath("a.dat"));
        QCOMPARE(n.nPanels(), m.nPanels());
        QVERIFY(std::abs(computeHydrostatics(n).volumeZ - v0) < 1e-9 * std::abs(v0));
        writeGdf(n, tempPath("c.gdf"));
        const PanelMesh nBack = readGdf(tempPath("c.gdf"));
        QCOMPARE(nBack.nPanels(), m.nPanels());
        const double eNemoh = computeHydrostatics(nBack).volumeZ / v0 - 1;
        QVERIFY(std::abs(eNemoh) < 1e-9);
        // Binary STL stores floats: relative error of order 1e-7 (float epsilon 6e-8 per
        // coordinate, a few coordinates per term).
        writeStl(m, tempPath("a_bin.stl"), true);
        MeshFileInfo info;
        const PanelMesh b = readStl(tempPath("a_bin.stl"), {}, &info);
        QVERIFY(info.format == MeshFormat::StlBinary);
        QCOMPARE(b.nPanels(), 2 * m.nPanels());
        const double eBin = computeHydrostatics(b).volumeZ / v0 - 1;
        qInfo("round trips, relative volume change: GDF-STL-GDF %.1e, GDF-NEMOH-GDF %.1e, "
              "binary STL %.1e",
              eStl, eNemoh, eBin);
        QVERIFY(std::abs(eBin) < 1e-6);
        // Merged vertices: the triangulated box has the same vertices as the quad box.
        QCOMPARE(b.nVertices(), m.nVertices());
        // Written through base/atomic_file.h: no temporary (<file>.tmp-<pid>-<n>) is left.
        for (const auto& e : fs::directory_iterator(tempPath("a.stl").parent_path()))
            QVERIFY2(e.path().filename().string().find(".tmp") == std::string::npos,
                     e.path().c_str());
    }

    void writeFailureLeavesNothing()
    {
        const PanelMesh m = readGdf(kData / "box_quarter.gdf");
        QVERIFY_THROWS_EXCEPTION(FileError, writeGdf(m, "/nonexistent-folder/x.gdf"));
        QVERIFY_THROWS_EXCEPTION(FileError, writeMesh(m, tempPath("x.obj")));
    }

    void badFiles_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("expected");
        std::ifstream in(kBad / "expected.txt");
        QVERIFY(in.good());
        std::string line;
        int n = 0;
        while (std::getline(in, line)) {
            if (line.empty() || line[0] == '#')
                continue;
            const auto sp = line.find(' ');
            std::string want = line.substr(sp + 1);
            for (char& c : want)
                if (c == '_')
                    c = ' ';
            const std::string file = line.substr(0, sp);
            QTest::newRow(file.c_str())
                << QString::fromStdString(file) << QString::fromStdString(want);
            ++n;
        }
        QVERIFY(n >= 25);
    }

    void badFiles()
    {
        QFETCH(QString, file);
        QFETCH(QString, expected);
        const fs::path p = kBad / file.toStdString();
        QVERIFY(fs::exists(p));
        try {
            readMesh(p);
            QFAIL("no FileError");
        } catch (const FileError& e) {
            const std::string what = e.what();
            QVERIFY2(what.find(p.filename().string()) != std::string::npos, what.c_str());
            QVERIFY2(what.find(expected.toStdString()) != std::string::npos, what.c_str());
            QVERIFY2(what.find('\n') == std::string::npos, what.c_str());
        }
    }
};

QTEST_APPLESS_MAIN(TestMeshIo)
#include "test_mesh_io.moc"
