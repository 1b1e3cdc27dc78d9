// The demo pair meets Davit's own gap rule (issue 16): bem::checkPlacement warns when the closest
// panel centroids of two bodies are nearer than the larger of the two panels' √area ("refine
// both meshes near the gap"). With the frigate graded toward the gap (demoFrigateGrading) the
// demo study, and the pair at gaps down to 1 m on either side and with the boat moved along the
// band, give no such warning; the ungraded frigate does at 1 m (the rule can fail). The shipped
// hull files are what the generators make (resources/hulls/README.md), so that this holds for
// the files the demo reads.
#include "hydro/bem/placement.h"
#include "mesh/generators.h"
#include "mesh/lid.h"
#include "mesh/mesh_io.h"
#include "mesh/waterline.h"
#include "study/pipeline.h"
#include "study/study.h"

#include <QTest>

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>

using namespace davit;

namespace {

const std::filesystem::path kResources(DAVIT_RESOURCES);

bool hasGapWarning(const std::vector<std::string>& warnings)
{
    for (const auto& w : warnings)
        if (w.find("apart") != std::string::npos) {
            qInfo("warning: %s", w.c_str());
            return true;
        }
    return false;
}

/// Extreme y (min: starboard, max: port) of the waterline points' polygon at station x.
std::optional<double> sideAt(const std::vector<WaterlineContour>& wl, double x, bool starboard)
{
    std::optional<double> best;
    for (const WaterlineContour& c : wl) {
        const std::size_t n = c.points.size();
        for (std::size_t k = 0; k < (c.closed ? n : n - 1); ++k) {
            const Eigen::Vector3d& a = c.points[k];
            const Eigen::Vector3d& b = c.points[(k + 1) % n];
            if (x < std::min(a.x(), b.x()) || x > std::max(a.x(), b.x()))
                continue;
            const double y = a.x() == b.x()
                                 ? (starboard ? std::min(a.y(), b.y()) : std::max(a.y(), b.y()))
                                 : a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x());
            if (!best || (starboard ? y < *best : y > *best))
                best = y;
        }
    }
    return best;
}

/// The demo rule (core/study/pipeline.cpp, prepareStudy): the boat's reference point at
/// x = crane tip x (0) + offset and at the y where the smallest lateral distance between the
/// two waterlines, over the boat's waterline vertices, is the gap; then checkPlacement.
std::vector<std::string> placeAndCheck(const PanelMesh& shipHull, const PanelMesh& boatHull,
                                       double gap, bool starboard, double offset)
{
    const PanelMesh ship = prepareBodyForBem(shipHull).mesh.select({PanelKind::WetHull});
    PanelMesh boat = prepareBodyForBem(boatHull).mesh.select({PanelKind::WetHull});
    const auto shipWl = waterlineContours(ship, 0.0);
    std::optional<double> yBoat;
    for (const WaterlineContour& c : waterlineContours(boat, 0.0))
        for (const Eigen::Vector3d& q : c.points) {
            const auto side = sideAt(shipWl, offset + q.x(), starboard);
            if (!side)
                continue;
            const double y = starboard ? *side - gap - q.y() : *side + gap - q.y();
            if (!yBoat || (starboard ? y < *yBoat : y > *yBoat))
                yBoat = y;
        }
    [&] { QVERIFY(yBoat.has_value()); }();
    boat.transform(Eigen::Matrix3d::Identity(), Eigen::Vector3d(offset, yBoat.value_or(0.0), 0.0));
    return bem::checkPlacement({{"frigate", ship}, {"rhib", boat}});
}

} // namespace

class TestDemoGapPlacement : public QObject {
    Q_OBJECT
private slots:
    void shippedHullsAreTheGenerators()
    {
        // resources/hulls/{frigate,rhib}.gdf = `davit-cli mesh generate frigate|rhib` (17
        // significant digits in the file: the coordinates read back exactly).
        for (int k = 0; k < 2; ++k) {
            const PanelMesh file =
                readMesh(kResources / "hulls" / (k ? "rhib.gdf" : "frigate.gdf"));
            const PanelMesh gen = k ? makeRhib() : makeFrigate();
            QCOMPARE(file.nPanels(), gen.nPanels());
            double worst = 0;
            for (int i = 0; i < gen.nPanels(); ++i) {
                const auto a = file.corners(i), b = gen.corners(i);
                for (std::size_t c = 0; c < a.size(); ++c)
                    worst = std::max(worst, (a[c] - b[c]).cwiseAbs().maxCoeff());
            }
            QVERIFY2(worst <= 1e-12, qPrintable(QString::number(worst)));
        }
    }

    void demoStudyHasNoGapWarning()
    {
        // The bundled study as the pipeline sets it up (1.5 m, starboard, offset 0), then
        // port, 1.0 m, and the boat 2.5 m forward and aft (inside the 7.5 m band).
        const Study demo = readStudy(kResources / "demo" / "demo.davit");
        QVERIFY(!hasGapWarning(prepareStudy(demo).warnings));
        for (int side = 0; side < 2; ++side)
            for (double gap : {1.5, 1.0})
                for (double offset : {-2.5, 0.0, 2.5}) {
                    Study s = demo;
                    s.placement.side = side ? BoatSide::Port : BoatSide::Starboard;
                    s.placement.gap = gap;
                    s.placement.longitudinalOffset = offset;
                    QVERIFY2(
                        !hasGapWarning(prepareStudy(s).warnings),
                        qPrintable(
                            QString("side %1 gap %2 offset %3").arg(side).arg(gap).arg(offset)));
                }
    }

    void generatedPairAgainstTheRule()
    {
        const PanelMesh frigate = makeFrigate(), rhib = makeRhib();
        for (bool starboard : {true, false})
            for (double gap : {1.5, 1.2, 1.0})
                QVERIFY2(!hasGapWarning(placeAndCheck(frigate, rhib, gap, starboard, 0.0)),
                         qPrintable(QString("gap %1").arg(gap)));
        // The ungraded frigate (the mesh before issue 16, 1.28 m panels beside the boat) fails
        // the rule at 1 m: the check can fail, and the grading is what passes it.
        DemoHullParameters p;
        p.grading = GapGrading{};
        QVERIFY(hasGapWarning(placeAndCheck(makeFrigate(1400, p), rhib, 1.0, true, 0.0)));
    }
};

QTEST_APPLESS_MAIN(TestDemoGapPlacement)
#include "test_demo_gap_placement.moc"
