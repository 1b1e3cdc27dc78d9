// The study document: reading the bundled demo, round trip, and clear errors on bad input.
#include "base/error.h"
#include "base/units.h"
#include "study/pipeline.h"
#include "study/study.h"

#include <QtTest>

#include <filesystem>
#include <fstream>
#include <limits>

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
/// A minimal valid study plus `extra`, without the grid key `drop` (JSON keys are unique).
std::string minimal(const std::string& extra, const std::string& drop = {})
{
    std::string s = R"({"format":"davit-study","version":1,"ship":"s.json","boat":"b.json")";
    for (const auto& [key, value] :
         {std::pair{"speeds_kn", "[0,5]"}, std::pair{"headings_deg", "[0,90,180]"},
          std::pair{"omega_rad_s", "[0.5,1.0,1.5]"}})
        if (drop != key)
            s += std::string(",\"") + key + "\":" + value;
    return s + extra + "}";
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
                                      minimal(R"(,"omega_rad_s":{"from":2,"to":1,"step":0.1})",
                                              "omega_rad_s"))
                               << "omega_rad_s";
        QTest::newRow("unsorted") << QString::fromStdString(
                                         minimal(R"(,"omega_rad_s":[1,0.5,2])", "omega_rad_s"))
                                  << "increase";
        QTest::newRow("gap damping")
            << QString::fromStdString(minimal(R"(,"hydro":{"gap_damping":1.5})"))
            << "hydro.gap_damping";
        QTest::newRow("depth zero")
            << QString::fromStdString(minimal(R"(,"environment":{"depth_m":0})")) << "water depth";
        QTest::newRow("depth text")
            << QString::fromStdString(minimal(R"(,"environment":{"depth_m":"shallow"})"))
            << "environment.depth_m";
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
        // Issue 15, item 3: nothing is silently ignored or replaced by a default.
        QTest::newRow("typo gap")
            << QString::fromStdString(minimal(R"(,"placement":{"gap":20})"))
            << "key 'placement.gap' is not a known key (did you mean 'gap_m'?)";
        QTest::newRow("typo Hs") << QString::fromStdString(minimal(R"(,"sea":{"Hs_m":5})"))
                                 << "key 'sea.Hs_m' is not a known key (did you mean 'hs_m'?)";
        QTest::newRow("typo speed")
            << QString::fromStdString(minimal(R"(,"speed_kn":[3])"))
            << "key 'speed_kn' is not a known key (did you mean 'speeds_kn'?)";
        QTest::newRow("placement number")
            << QString::fromStdString(minimal(R"(,"placement":20)"))
            << "key 'placement' must be an object { ... } (got number 20)";
        QTest::newRow("sea string") << QString::fromStdString(minimal(R"(,"sea":"rough")"))
                                    << "key 'sea' must be an object { ... } (got string";
        QTest::newRow("environment list")
            << QString::fromStdString(minimal(R"(,"environment":[1025])"))
            << "key 'environment' must be an object { ... } (got a list of 1 values)";
        QTest::newRow("hydro null") << QString::fromStdString(minimal(R"(,"hydro":null)"))
                                    << "key 'hydro' must be an object { ... } (got null)";
        QTest::newRow("version true") << R"({"format":"davit-study","version":true})"
                                      << "key 'version'";
        QTest::newRow("version 1.0") << R"({"format":"davit-study","version":1.0})"
                                     << "whole number 1";
        QTest::newRow("format number") << R"({"format":7,"version":1})"
                                       << "key 'format'";
        QTest::newRow("1e999") << QString::fromStdString(minimal(R"(,"sea":{"hs_m":1e999})"))
                               << "outside the range of a double";
        QTest::newRow("duplicate")
            << QString::fromStdString(minimal(R"(,"sea":{"hs_m":1,"hs_m":5})"))
            << "key 'sea.hs_m' is given twice";
        QTest::newRow("duplicate grid")
            << QString::fromStdString(minimal(R"(,"omega_rad_s":[1,2,3])"))
            << "key 'omega_rad_s' is given twice";
        QTest::newRow("limit name")
            << QString::fromStdString(minimal(R"(,"limits":{"boat_rol":5})"))
            << "key 'limits.boat_rol' is not a launch-and-recovery parameter (did you mean "
               "'boat_roll'?)";
        QTest::newRow("lids number") << QString::fromStdString(minimal(R"(,"hydro":{"lids":1})"))
                                     << "key 'hydro.lids' must be true or false";
        QTest::newRow("range of too many")
            << QString::fromStdString(
                   minimal(R"(,"headings_deg":{"from":0,"to":360,"step":1e-3})", "headings_deg"))
            << "key 'headings_deg' is a range of too many values";
        QTest::newRow("rho") << QString::fromStdString(minimal(R"(,"environment":{"rho_kg_m3":0})"))
                             << "key 'environment.rho_kg_m3'";
        QTest::newRow("spectrum typo")
            << QString::fromStdString(minimal(R"(,"sea":{"spectrum":"jonswop"})"))
            << "did you mean \"jonswap\"";
        QTest::newRow("imported hulls not a list")
            << QString::fromStdString(minimal(R"(,"imported_hulls":{"name":"box"})"))
            << "key 'imported_hulls' must be a list";
        QTest::newRow("heading huge")
            << QString::fromStdString(minimal(R"(,"headings_deg":[1e300])", "headings_deg"))
            << "headings_deg[0]";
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
    void craneKeysRoundTripStrictly()
    {
        // The crane keys written by writeStudy read back exactly under the strict reader
        // (issue 15 + 17), the open outreach [min, null] included; a typo is named.
        Study s = readStudy(fs::path(DAVIT_RESOURCES) / "demo" / "demo.davit");
        s.crane.starboard = false;
        s.crane.pedestal = Eigen::Vector3d(1.0, 5.8, 6.0);
        s.crane.outreachMin = 2.0;
        s.crane.outreachMax = std::numeric_limits<double>::infinity();
        s.crane.tipHeight = 8.5;
        s.crane.pinnedTip = Eigen::Vector3d(0.5, 9.0, 8.5);
        const fs::path out = tempDir() / "crane.davit";
        writeStudy(s, out);
        const Study t = readStudy(out);
        QVERIFY(!t.crane.starboard && t.crane.port);
        QVERIFY(t.crane.pedestal && *t.crane.pedestal == *s.crane.pedestal);
        QCOMPARE(t.crane.outreachMin, 2.0);
        QVERIFY(std::isinf(t.crane.outreachMax));
        QVERIFY(t.crane.tipHeight && *t.crane.tipHeight == 8.5);
        QVERIFY(t.crane.pinnedTip && *t.crane.pinnedTip == *s.crane.pinnedTip);
        const fs::path typo = tempDir() / "crane_typo.davit";
        writeText(typo, minimal(R"(,"crane":{"outreach":[2,6]})"));
        try {
            (void)readStudy(typo);
            QFAIL("a typo in the crane keys was accepted");
        } catch (const FileError& e) {
            const std::string what = e.what();
            QVERIFY2(what.find("crane.outreach") != std::string::npos &&
                         what.find("outreach_m") != std::string::npos,
                     what.c_str());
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
    void depthReachesTheSolverAndTheKeys()
    {
        // environment.depth_m: absent = deep water (not written back), given = the depth of
        // every panel-method run and of the scattering plan; results at two depths never share
        // a cache key.
        Study s = readStudy(fs::path(DAVIT_RESOURCES) / "demo" / "demo.davit");
        QVERIFY(std::isinf(s.depth));
        QVERIFY(studyToJson(s).find("depth_m") == std::string::npos);
        s.depth = 25.0;
        const fs::path out = tempDir() / "shallow.davit";
        writeStudy(s, out);
        const Study t = readStudy(out);
        QCOMPARE(t.depth, 25.0);
        const StudySetup setup = prepareStudy(t);
        for (const HydroProblem p : kHydroProblems)
            QCOMPARE(setup.hydroOptions(p).depth, 25.0);
    }
    void missingFileIsAFileError()
    {
        QVERIFY_THROWS_EXCEPTION(FileError, readStudy("/nonexistent/x.davit"));
    }
    void foldersAndDevicesAreNoStudies()
    {
        for (const char* path : {"/tmp", "/dev/zero"}) {
            try {
                (void)readStudy(path);
                QFAIL("no error");
            } catch (const FileError& e) {
                const std::string what = e.what();
                QVERIFY2(what.find("not a study file") != std::string::npos, what.c_str());
            }
        }
    }
    void plainListsAreCappedLikeRanges()
    {
        // 100001 values in a plain list: refused like the {from, to, step} form (item 6).
        std::string list = "[";
        for (int i = 0; i < 100001; ++i)
            list += (i ? "," : "") + std::to_string(i % 360);
        list += "]";
        const fs::path p = tempDir() / "huge.davit";
        writeText(p, minimal(",\"headings_deg\":" + list, "headings_deg"));
        try {
            (void)readStudy(p);
            QFAIL("no error");
        } catch (const FileError& e) {
            const std::string what = e.what();
            QVERIFY2(what.find("key 'headings_deg' has too many values (got 100001, limit at most "
                               "100000)") != std::string::npos,
                     what.c_str());
        }
    }
    void everyExistingStudyStillReads()
    {
        // The application's own key (ui/study_document.h) is known to core: the CLI reads what
        // the GUI saved.
        const fs::path p = tempDir() / "gui.davit";
        writeText(p, minimal(R"(,"imported_hulls":[{"name":"box","file":"b.gdf","scale":1}])"));
        QCOMPARE(readStudy(p).omegas.size(), std::size_t(3));
        // The bundled demo and the test inputs (unknown keys are errors now: none may have any).
        QVERIFY(!readStudy(fs::path(DAVIT_RESOURCES) / "demo" / "demo.davit").name.empty());
        QCOMPARE(readStudy(fs::path(DAVIT_TEST_DATA) / "inputs" / "study_ok.davit").omegas.size(),
                 std::size_t(3));
    }
};

QTEST_APPLESS_MAIN(TestStudyDocument)
#include "test_study_document.moc"
