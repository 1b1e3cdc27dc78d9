// The study document: reading the bundled demo, round trip, and clear errors on bad input.
#include "base/error.h"
#include "base/units.h"
#include "study/pipeline.h"
#include "study/study.h"

#include <QtTest>

#include <filesystem>
#include <fstream>

using namespace davit;
namespace fs = std::filesystem;

namespace {
fs::path tempDir()
{
    const fs::path d =
        fs::temp_directory_path() / ("davit_study_test_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}
void writeText(const fs::path& p, const std::string& text)
{
    std::ofstream(p) << text;
}
std::string minimal(const std::string& extra)
{
    return R"({"format":"davit-study","version":1,"ship":"s.json","boat":"b.json",
               "speeds_kn":[0,5],"headings_deg":[0,90,180],"omega_rad_s":[0.5,1.0,1.5])" +
           extra + "}";
}
} // namespace

class TestStudyDocument : public QObject {
    Q_OBJECT
private slots:
    void demoStudyMatchesTheIssue()
    {
        // Issue 7: frigate + RHIB on the starboard side at a 1.5 m gap, upper Sea State 3
        // (Hs 1.25 m, Tp 7.5 s), 0-12 kn, 0-360° by 15°.
        const Study s = readStudy(fs::path(DAVIT_RESOURCES) / "demo" / "demo.davit");
        QCOMPARE(s.placement.side, BoatSide::Starboard);
        QCOMPARE(s.placement.gap, 1.5);
        QCOMPARE(s.sea.hs, 1.25);
        QCOMPARE(s.sea.tp, 7.5);
        QCOMPARE(int(s.headings.size()), 24);
        QVERIFY(std::abs(radToDeg(s.headings.back()) - 345.0) < 1e-9);
        QVERIFY(std::abs(msToKnots(s.speeds.back()) - 12.0) < 1e-9);
        QCOMPARE(s.speeds.front(), 0.0);
        QVERIFY(s.ship.is_absolute());
        QCOMPARE(s.ship.filename().string(), std::string("frigate.json"));
    }
    void roundTripKeepsEverything()
    {
        Study s = readStudy(fs::path(DAVIT_RESOURCES) / "demo" / "demo.davit");
        s.placement.gap = 2.25;
        s.placement.side = BoatSide::Port;
        s.limits["boat_roll"] = 6.0;
        s.hydro.gapDamping = 0.05;
        s.crane.port = false;
        s.crane.pedestal = Eigen::Vector3d(-1.0, 5.8, 6.0);
        s.crane.outreachMin = 2.0;
        s.crane.outreachMax = 6.5;
        s.crane.tipHeight = 8.5;
        s.crane.pinnedTip = Eigen::Vector3d(-1.0, -9.0, 8.5);
        const fs::path out = tempDir() / "copy.davit";
        writeStudy(s, out);
        const Study t = readStudy(out);
        QCOMPARE(t.placement.gap, 2.25);
        QCOMPARE(t.placement.side, BoatSide::Port);
        QCOMPARE(t.limits.at("boat_roll"), 6.0);
        QCOMPARE(t.hydro.gapDamping, 0.05);
        QVERIFY(t.crane.starboard && !t.crane.port);
        QCOMPARE(*t.crane.pedestal, *s.crane.pedestal);
        QCOMPARE(t.crane.outreachMin, 2.0);
        QCOMPARE(t.crane.outreachMax, 6.5);
        QCOMPARE(*t.crane.tipHeight, 8.5);
        QCOMPARE(*t.crane.pinnedTip, *s.crane.pinnedTip);
        QCOMPARE(t.ship, s.ship); // relative path written, resolved again
        QCOMPARE(t.headings.size(), s.headings.size());
        for (std::size_t i = 0; i < s.headings.size(); ++i)
            QVERIFY(std::abs(t.headings[i] - s.headings[i]) < 1e-12);
        for (std::size_t i = 0; i < s.speeds.size(); ++i)
            QVERIFY(std::abs(t.speeds[i] - s.speeds[i]) < 1e-12);
        QVERIFY(!fs::exists(out.string() + ".tmp"));
    }
    void badInputNamesTheKey_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("expected");
        QTest::newRow("not json") << "{oops"
                                  << "not valid JSON";
        QTest::newRow("not a study") << R"({"format":"x"})"
                                     << "format";
        QTest::newRow("negative gap")
            << QString::fromStdString(minimal(R"(,"placement":{"gap_m":-1})")) << "gap";
        QTest::newRow("bad side") << QString::fromStdString(
                                         minimal(R"(,"placement":{"side":"aft"})"))
                                  << "placement.side";
        QTest::newRow("hs zero") << QString::fromStdString(minimal(R"(,"sea":{"hs_m":0})"))
                                 << "significant wave height";
        QTest::newRow("hs string")
            << QString::fromStdString(minimal(R"(,"sea":{"hs_m":"big"})")) << "sea.hs_m";
        QTest::newRow("range") << QString::fromStdString(
                                      minimal(R"(,"omega_rad_s":{"from":2,"to":1,"step":0.1})"))
                               << "omega_rad_s";
        QTest::newRow("unsorted") << QString::fromStdString(minimal(R"(,"omega_rad_s":[1,0.5,2])"))
                                  << "increase";
        QTest::newRow("gap damping")
            << QString::fromStdString(minimal(R"(,"hydro":{"gap_damping":1.5})"))
            << "hydro.gap_damping";
        QTest::newRow("statistic")
            << QString::fromStdString(minimal(R"(,"statistic":"max")")) << "statistic";
        QTest::newRow("crane sides empty")
            << QString::fromStdString(minimal(R"(,"crane":{"sides":[]})")) << "crane.sides";
        QTest::newRow("crane side aft")
            << QString::fromStdString(minimal(R"(,"crane":{"sides":["aft"]})")) << "crane.sides";
        QTest::newRow("crane outreach reversed")
            << QString::fromStdString(minimal(R"(,"crane":{"outreach_m":[6,2]})"))
            << "crane.outreach_m";
        QTest::newRow("crane tip not a point")
            << QString::fromStdString(minimal(R"(,"crane":{"tip_m":[1,2]})")) << "crane.tip_m";
        QTest::newRow("crane pedestal NaN")
            << QString::fromStdString(minimal(R"(,"crane":{"pedestal_m":[0,"x",1]})"))
            << "crane.pedestal_m";
    }
    void badInputNamesTheKey()
    {
        QFETCH(QString, text);
        QFETCH(QString, expected);
        const fs::path p = tempDir() / "bad.davit";
        writeText(p, text.toStdString());
        try {
            (void)readStudy(p);
            QFAIL("no error");
        } catch (const FileError& e) {
            const std::string what = e.what();
            QVERIFY2(what.find(expected.toStdString()) != std::string::npos, what.c_str());
            QVERIFY2(what.find("bad.davit") != std::string::npos, what.c_str());
        }
    }
    void gapDampingReachesThePairOnly()
    {
        // The study's gap damping lid goes to the two-body problem; the single bodies have no
        // gap (the solver would ignore it with a warning, and their cache keys stay unchanged).
        Study s = readStudy(fs::path(DAVIT_RESOURCES) / "demo" / "demo.davit");
        QCOMPARE(s.hydro.gapDamping, 0.0); // off by default
        s.hydro.gapDamping = 0.05;
        const StudySetup setup = prepareStudy(s);
        QCOMPARE(setup.hydroOptions(HydroProblem::Pair).gapDamping, 0.05);
        QCOMPARE(setup.hydroOptions(HydroProblem::ShipAlone).gapDamping, 0.0);
        QCOMPARE(setup.hydroOptions(HydroProblem::BoatAlone).gapDamping, 0.0);
    }
    void missingFileIsAFileError()
    {
        QVERIFY_THROWS_EXCEPTION(FileError, readStudy("/nonexistent/x.davit"));
    }
};

QTEST_APPLESS_MAIN(TestStudyDocument)
#include "test_study_document.moc"
