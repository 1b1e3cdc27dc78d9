// The crane over the boat (issue 17 item 2, core/study/setup.h placeCrane and prepareStudy):
// the tip is put horizontally over the lifting point for the chosen side, gap and offset; a
// pedestal with an outreach range keeps it within reach (nearest reachable point on the line
// from the slewing axis to Q) and says how far from over the boat it is; a pinned tip and a side
// the crane does not serve are warnings. Every expected number is geometry worked by hand in
// the comments (Pythagoras on the horizontal plane), compared to 1e-12 m (rounding).
#include "base/error.h"
#include "study/pipeline.h"
#include "study/setup.h"
#include "study/study.h"

#include <QtTest>

#include <filesystem>

using namespace davit;
namespace fs = std::filesystem;

namespace {

Vessel shipWithTip()
{
    Vessel v;
    v.name = "ship";
    v.points["crane_tip"] = Eigen::Vector3d(0.0, -8.8, 8.0);
    return v;
}

bool contains(const std::vector<std::string>& w, const std::string& text)
{
    for (const auto& s : w)
        if (s.find(text) != std::string::npos)
            return true;
    return false;
}

const Eigen::Vector3d kQ(-1.1, -10.0, 1.5); // a lifting point to starboard, study frame

} // namespace

class TestCrane : public QObject {
    Q_OBJECT
private slots:
    void tipOverTheLiftingPointByDefault()
    {
        // No pedestal: no reach check; the tip at Q's (x, y), the height of the ship's
        // crane_tip point (8 m) unless tip_height_m is given.
        const CranePlacement c = placeCrane(CraneSpec{}, BoatSide::Starboard, kQ, shipWithTip());
        QCOMPARE(c.tip, Eigen::Vector3d(-1.1, -10.0, 8.0));
        QCOMPARE(c.horizontalOffset, 0.0);
        QVERIFY(c.warnings.empty());
        QVERIFY(c.withinReach && c.sideServed && !c.pinned);
        CraneSpec h;
        h.tipHeight = 9.5;
        QCOMPARE(placeCrane(h, BoatSide::Starboard, kQ, shipWithTip()).tip.z(), 9.5);
    }

    void outOfReachIsAWarningAtTheNearestReach()
    {
        // Slewing axis (0, ∓5.8); Q − axis = (−1.1, −4.2), |d| = √(1.21 + 17.64) = 4.3417 m.
        CraneSpec k;
        k.pedestal = Eigen::Vector3d(0.0, 5.8, 6.0);
        k.outreachMin = 2.0;
        k.outreachMax = 6.0;
        const CranePlacement in = placeCrane(k, BoatSide::Starboard, kQ, shipWithTip());
        QVERIFY(in.withinReach);
        QVERIFY(std::abs(in.reachNeeded - std::sqrt(1.21 + 17.64)) < 1e-12);
        QVERIFY(in.horizontalOffset < 1e-12);
        QVERIFY(in.warnings.empty());
        QCOMPARE(*in.pedestal, Eigen::Vector3d(0.0, -5.8, 6.0)); // mirrored to starboard

        k.outreachMax = 3.0; // the tip stops 3 m from the axis, 1.3417 m short of over Q
        const CranePlacement out = placeCrane(k, BoatSide::Starboard, kQ, shipWithTip());
        QVERIFY(!out.withinReach);
        const double need = std::sqrt(1.21 + 17.64);
        QVERIFY(std::abs(out.horizontalOffset - (need - 3.0)) < 1e-12);
        const Eigen::Vector2d expected =
            Eigen::Vector2d(0.0, -5.8) + 3.0 / need * Eigen::Vector2d(-1.1, -4.2);
        QVERIFY((out.tip.head<2>() - expected).norm() < 1e-12);
        QVERIFY(contains(out.warnings, "outside its outreach"));

        // The port side is the mirror image: Q (−1.1, +10), axis (0, +5.8).
        const Eigen::Vector3d qPort(kQ.x(), -kQ.y(), kQ.z());
        const CranePlacement port = placeCrane(k, BoatSide::Port, qPort, shipWithTip());
        QVERIFY(std::abs(port.tip.x() - out.tip.x()) < 1e-12);
        QVERIFY(std::abs(port.tip.y() + out.tip.y()) < 1e-12);
        QVERIFY(std::abs(port.horizontalOffset - out.horizontalOffset) < 1e-12);

        // Inside the minimum reach: pushed out to it along the same line.
        k.outreachMin = 5.0;
        k.outreachMax = 8.0;
        const CranePlacement near = placeCrane(k, BoatSide::Starboard, kQ, shipWithTip());
        QVERIFY(!near.withinReach);
        QVERIFY(std::abs(near.horizontalOffset - (5.0 - need)) < 1e-12);
    }

    void pinnedTipAndUnservedSideAreWarnings()
    {
        // Pinned at the ship's crane_tip (0, −8.8): |(1.1, −1.2)| = √(1.21 + 1.44) = 1.6279 m
        // from over Q (the case of issue 17: the tip stayed where the vessel file put it).
        CraneSpec k;
        k.pinnedTip = Eigen::Vector3d(0.0, -8.8, 8.0);
        const CranePlacement c = placeCrane(k, BoatSide::Starboard, kQ, shipWithTip());
        QVERIFY(c.pinned);
        QCOMPARE(c.tip, *k.pinnedTip);
        QVERIFY(std::abs(c.horizontalOffset - std::sqrt(1.21 + 1.44)) < 1e-12);
        QVERIFY(contains(c.warnings, "not over the boat"));
        CraneSpec s;
        s.port = false;
        const CranePlacement p =
            placeCrane(s, BoatSide::Port, Eigen::Vector3d(-1.1, 10.0, 1.5), shipWithTip());
        QVERIFY(!p.sideServed);
        QVERIFY(contains(p.warnings, "does not serve the port side"));
    }

    void demoPlacementFollowsTheBoat()
    {
        // The demo, starboard at 1.5 m, port, and a 3 m gap with a 4 m offset: the tip is
        // over Q in every case, η(P) is taken below the tip, the gap point between the hulls.
        Study s = readStudy(fs::path(DAVIT_RESOURCES) / "demo" / "demo.davit");
        const StudySetup star = prepareStudy(s);
        const Eigen::Vector3d q = star.crane.liftingPoint;
        QVERIFY((star.craneTip.head<2>() - q.head<2>()).norm() < 1e-12);
        QCOMPARE(star.craneTip.z(), 8.0); // the frigate's crane_tip height
        QCOMPARE(star.surfacePointBelowP, Eigen::Vector3d(q.x(), q.y(), 0.0));
        QVERIFY(star.crane.warnings.empty());
        // The gap point lies between the ship's side (|y| = 7.05 m, beam 14.1) and the boat.
        QVERIFY(star.gapSurfacePoint.y() < -7.0 && star.gapSurfacePoint.y() > q.y());

        s.placement.side = BoatSide::Port;
        const StudySetup port = prepareStudy(s);
        QVERIFY((port.craneTip.head<2>() - port.crane.liftingPoint.head<2>()).norm() < 1e-12);
        QVERIFY(port.craneTip.y() > 0.0);
        // The frigate's hull is port-starboard symmetric: the boat's place is the mirror image
        // to the mesh's rounding (1e-9 m).
        QVERIFY(std::abs(port.boatPosition.y() + star.boatPosition.y()) < 1e-9);
        QVERIFY(std::abs(port.boatPosition.x() - star.boatPosition.x()) < 1e-12);

        // y_b = min over the boat's waterline of (ship side − gap − q_y): linear in the gap.
        s.placement.side = BoatSide::Starboard;
        s.placement.gap = 3.0;
        const StudySetup wide = prepareStudy(s);
        QVERIFY((wide.craneTip.head<2>() - wide.crane.liftingPoint.head<2>()).norm() < 1e-12);
        QVERIFY(std::abs(wide.boatPosition.y() - (star.boatPosition.y() - 1.5)) < 1e-9);
        s.placement.longitudinalOffset = 4.0;
        const StudySetup aft = prepareStudy(s);
        QVERIFY((aft.craneTip.head<2>() - aft.crane.liftingPoint.head<2>()).norm() < 1e-12);
        QVERIFY(std::abs(aft.craneTip.x() - (star.craneTip.x() + 4.0)) < 1e-12);

        // A pinned tip over the deck is refused (η(P) needs open water below it).
        s.crane.pinnedTip = Eigen::Vector3d(0.0, -2.0, 8.0);
        QVERIFY_THROWS_EXCEPTION(InputError, prepareStudy(s));
    }
};

QTEST_APPLESS_MAIN(TestCrane)
#include "test_crane.moc"
