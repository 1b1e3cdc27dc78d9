// Vessels and hulls from hostile or unusual input (issue 15): static stability (item 8), the
// vessel file's "lid" key, and a lid given in the hull file or a separate lid file giving the
// same coefficients as Davit's own lid (item 10, issue 22).
#include "base/error.h"
#include "base/feedback.h"
#include "hydro/bem/solver.h"
#include "mesh/generators.h"
#include "mesh/lid.h"
#include "mesh/mesh_io.h"
#include "mesh/waterline.h"
#include "motion/vessel.h"
#include "motion/vessel_hydro.h"

#include <QtTest>

#include <unistd.h>

#include <cmath>
#include <filesystem>

using namespace davit;
namespace fs = std::filesystem;

namespace {

const fs::path kData = fs::path(DAVIT_TEST_DATA) / "inputs";

bool has(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

/// A lid for the wet hull `wet` made the way another program might: rings of vertices at
/// radii R k / K (k = 1..K-1, fewer vertices inward) zipped into triangles, a fan at the
/// centre, the outer ring being the hull's own waterline vertices (so the lid shares them).
/// Assumes a waterline that is a circle about the origin (the hemisphere's).
PanelMesh ringLid(const PanelMesh& wet, int rings)
{
    std::vector<int> outer;
    for (int v = 0; v < wet.nVertices(); ++v)
        if (wet.vertex(v).z() == 0.0)
            outer.push_back(v);
    const auto angle = [](const Eigen::Vector3d& p) {
        const double a = std::atan2(p.y(), p.x());
        return a < 0 ? a + 2 * M_PI : a;
    };
    std::sort(outer.begin(), outer.end(),
              [&](int a, int b) { return angle(wet.vertex(a)) < angle(wet.vertex(b)); });
    const double radius = wet.vertex(outer.front()).head<2>().norm();
    std::vector<Eigen::Vector3d> verts = wet.vertices();
    std::vector<Panel> panels;
    const auto tri = [&](int a, int b, int c) {
        Panel p;
        p.vertices = {a, b, c, -1};
        p.kind = PanelKind::Lid;
        panels.push_back(p);
    };
    const int n = static_cast<int>(outer.size());
    std::vector<std::vector<int>> ring(static_cast<std::size_t>(rings) + 1);
    ring[static_cast<std::size_t>(rings)] = outer;
    for (int k = 1; k < rings; ++k) {
        const int m = std::max(6, static_cast<int>(std::lround(double(n) * k / rings)));
        for (int j = 0; j < m; ++j) {
            const double a = 2 * M_PI * j / m, r = radius * k / rings;
            ring[static_cast<std::size_t>(k)].push_back(static_cast<int>(verts.size()));
            verts.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
        }
    }
    const int centre = static_cast<int>(verts.size());
    verts.emplace_back(0.0, 0.0, 0.0);
    const auto& first = ring[1];
    for (std::size_t j = 0; j < first.size(); ++j)
        tri(centre, first[j], first[(j + 1) % first.size()]);
    for (int k = 1; k < rings; ++k) { // zip ring k (inner) and k + 1, counter-clockwise
        const auto& A = ring[static_cast<std::size_t>(k)];
        const auto& B = ring[static_cast<std::size_t>(k) + 1];
        const std::size_t na = A.size(), nb = B.size();
        std::size_t i = 0, j = 0;
        const auto at = [&](const std::vector<int>& r, std::size_t q) {
            return q >= r.size()
                       ? 2 * M_PI + angle(verts[static_cast<std::size_t>(r[q % r.size()])])
                       : angle(verts[static_cast<std::size_t>(r[q])]);
        };
        while (i < na || j < nb) {
            const bool advanceB = i >= na || (j < nb && at(B, j + 1) <= at(A, i + 1));
            if (advanceB) {
                tri(A[i % na], B[j % nb], B[(j + 1) % nb]);
                ++j;
            } else {
                tri(A[i % na], B[j % nb], A[(i + 1) % na]);
                ++i;
            }
        }
    }
    PanelMesh m(std::move(verts), std::move(panels));
    return m.select({PanelKind::Lid});
}

HydroDatabase solveOne(const PanelMesh& mesh, const std::vector<double>& omegas, bool lids)
{
    HydroOptions o;
    o.omegas = omegas;
    o.headings = {0.0};
    o.computeLimits = false;
    o.useLids = lids;
    NullFeedback fb;
    return solveHydro({HydroBody{"hemisphere", mesh, Eigen::Vector3d::Zero(), 0.0}}, o, fb);
}

double relDiff(double a, double b)
{
    return std::abs(a - b) / std::max(std::abs(a), std::abs(b));
}

} // namespace

class TestVesselInputs : public QObject {
    Q_OBJECT
private slots:
    // ---- static stability (item 8) ----
    void boxStabilityMatchesTheAnalyticValues()
    {
        // Box 4 x 2 x 1 m (tests/data/inputs): KB = T/2 = 0.5 m, BM_T = B²/(12 T) = 1/3 m,
        // BM_L = L²/(12 T) = 4/3 m; G at z = -0.3 m, i.e. KG = 0.7 m: GM_T = 2/15 m.
        const Vessel v = readVessel(kData / "box_vessel.json");
        const PreparedVessel p = prepareVessel(v, 1025.0, 9.80665);
        const StaticStability s = staticStability(v, p);
        QVERIFY(std::abs(s.kg - 0.7) < 1e-12);
        QVERIFY(std::abs(s.kmT - (0.5 + 1.0 / 3.0)) < 1e-9);
        QVERIFY(std::abs(s.kmL - (0.5 + 4.0 / 3.0)) < 1e-9);
        QVERIFY(std::abs(s.gmT - 2.0 / 15.0) < 1e-9);
        // C44 = ρ g V GM_T for a free-floating body (m = ρ V, hydrostatics.h).
        QVERIFY(relDiff(s.c44, 1025.0 * 9.80665 * 8.0 * 2.0 / 15.0) < 1e-9);
        QVERIFY(s.stable());
        checkStaticStability(v, p); // does not throw
        for (const std::string& w : p.warnings)
            QVERIFY2(!has(w, "unstable"), w.c_str());
    }
    void unstableVesselIsRefusedWithGmKgKm()
    {
        const Vessel v = readVessel(kData / "box_unstable.json");
        const PreparedVessel p = prepareVessel(v, 1025.0, 9.80665); // still prepared (vessel info)
        bool warned = false;
        for (const std::string& w : p.warnings)
            warned = warned || has(w, "statically unstable");
        QVERIFY(warned);
        try {
            checkStaticStability(v, p);
            QFAIL("no error for G 1000 m above the waterline");
        } catch (const InputError& e) {
            const std::string m = e.what();
            // KG = 1000 + 1 = 1001 m, KM_T = 0.8333 m: GM_T = -1000.167 m.
            QVERIFY2(has(m, "'box_unstable' is statically unstable in roll and pitch") &&
                         has(m, "GM_T = -1000.167 m") && has(m, "KG = 1001.000 m") &&
                         has(m, "KM_T = 0.833 m") && has(m, "lower centre_of_gravity z"),
                     m.c_str());
        }
    }
    void externalStiffnessCanHoldAnUnstableHull()
    {
        // A moored or towed body: GM < 0 but the external roll and pitch stiffness make the
        // total restoring positive. c44 = ρgV(KM_T - KG) + k44 (vessel_model.h).
        Vessel v = readVessel(kData / "box_unstable.json");
        const double deficit = 1025.0 * 9.80665 * 8.0 * (1001.0 - 0.5 - 4.0 / 3.0);
        v.externalStiffness(3, 3) = 2.0 * deficit;
        v.externalStiffness(4, 4) = 2.0 * deficit;
        const PreparedVessel p = prepareVessel(v, 1025.0, 9.80665);
        QVERIFY(staticStability(v, p).gmT < 0);
        QVERIFY(staticStability(v, p).stable());
        checkStaticStability(v, p);
    }

    // ---- the vessel file's lid key (item 10) ----
    void vesselLidKeyIsReadUsedAndWritten()
    {
        const Vessel v = readVessel(kData / "box_vessel_lid.json");
        QCOMPARE(v.lidFile, fs::path("box_lid.gdf"));
        QCOMPARE(v.lidPath(), kData / "box_lid.gdf");
        const PreparedVessel p = prepareVessel(v, 1025.0, 9.80665);
        QCOMPARE(p.lidSource, LidSource::LidFile);
        QCOMPARE(p.bem.count(PanelKind::Lid), 8);
        QVERIFY(!p.notes.empty() && has(p.notes[0], "box_lid.gdf"));
        QVERIFY(has(vesselToJson(v), "\"lid\": \"box_lid.gdf\""));
        const Vessel w = parseVessel(vesselToJson(v), "again.json", kData);
        QCOMPARE(w.lidFile, v.lidFile);
        // Without the key nothing is written.
        QVERIFY(!has(vesselToJson(readVessel(kData / "box_vessel.json")), "\"lid\""));
    }

    // ---- a lid from the input gives Davit's coefficients (item 10, issue 22) ----
    void lidInTheFileGivesTheSameCoefficientsAsDavitsLid()
    {
        // Hemisphere R = 5 m. Davit's lid (a block of quads and a band, mesh/lid.h) against a
        // ring-and-fan triangle lid of the same waterline, once inside the hull file and once
        // as a separate lid file, at kR = ω²R/g = 0.18 .. 1.0, below the first irregular
        // frequency (kR ≈ 2.5 for the hemisphere), where a lid only changes the solution by
        // its own discretisation. Tolerance: the lid's effect must be well below the hull's
        // discretisation error, measured here as the change from 400 to 800 wet panels; in
        // numbers, at most 1/4 of that change and never above 0.3 % (measured below).
        const std::vector<double> omegas = {0.6, 1.0, 1.4};
        const PanelMesh hull = makeHemisphere(5.0, 400);
        const BemBody davit = prepareBodyForBem(hull);
        QCOMPARE(davit.lidSource, LidSource::Generated);
        const PanelMesh wet = davit.mesh.select({PanelKind::WetHull});
        const PanelMesh lid = ringLid(wet, 6);

        // The hull file with the ring lid inside (all panels WetHull, as a file has them).
        PanelMesh withLid = wet;
        withLid.append(lid);
        const fs::path dir = fs::temp_directory_path() / ("davit_lid_" + std::to_string(getpid()));
        fs::create_directories(dir);
        writeGdf(withLid, dir / "hemi_with_lid.gdf");
        writeGdf(lid, dir / "hemi_lid.gdf");
        writeGdf(wet, dir / "hemi_wet.gdf");
        const BemBody inFile = prepareBodyForBem(readMesh(dir / "hemi_with_lid.gdf"));
        QCOMPARE(inFile.lidSource, LidSource::HullFile);
        QCOMPARE(inFile.mesh.count(PanelKind::Lid), lid.nPanels());
        QVERIFY2(inFile.warnings.empty(),
                 inFile.warnings.empty() ? "" : inFile.warnings[0].c_str());
        const PanelMesh lidFile = readMesh(dir / "hemi_lid.gdf");
        BemBodyOptions o;
        o.lid = &lidFile;
        const BemBody separate = prepareBodyForBem(readMesh(dir / "hemi_wet.gdf"), {}, o);
        QCOMPARE(separate.lidSource, LidSource::LidFile);
        fs::remove_all(dir);

        const HydroDatabase a = solveOne(davit.mesh, omegas, true);
        const HydroDatabase b = solveOne(inFile.mesh, omegas, true);
        const HydroDatabase c = solveOne(separate.mesh, omegas, true);
        const HydroDatabase fine =
            solveOne(prepareBodyForBem(makeHemisphere(5.0, 800)).mesh, omegas, true);
        for (std::size_t k = 0; k < omegas.size(); ++k) {
            QVERIFY(a.frequencies[k].ok && b.frequencies[k].ok && c.frequencies[k].ok &&
                    fine.frequencies[k].ok);
            for (int i : {0, 2}) {
                const double a0 = a.frequencies[k].addedMass(i, i);
                const double b0 = a.frequencies[k].damping(i, i);
                const double mesh = std::max(relDiff(a0, fine.frequencies[k].addedMass(i, i)),
                                             relDiff(b0, fine.frequencies[k].damping(i, i)));
                const double lidA = relDiff(a0, b.frequencies[k].addedMass(i, i));
                const double lidB = relDiff(b0, b.frequencies[k].damping(i, i));
                qInfo("ω %.1f mode %d: lid effect A %.2e B %.2e, 400 -> 800 panels %.2e", omegas[k],
                      i + 1, lidA, lidB, mesh);
                QVERIFY(std::max(lidA, lidB) <= std::min(0.25 * mesh, 3e-3));
                // The same lid as a separate file is the same mesh: the same numbers.
                QVERIFY(relDiff(b.frequencies[k].addedMass(i, i),
                                c.frequencies[k].addedMass(i, i)) < 1e-12);
                QVERIFY(relDiff(b.frequencies[k].damping(i, i), c.frequencies[k].damping(i, i)) <
                        1e-12);
            }
        }
    }
};

QTEST_APPLESS_MAIN(TestVesselInputs)
#include "test_vessel_inputs.moc"
