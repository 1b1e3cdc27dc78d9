// The study pipeline's results cache (issue 9): motions, statistics and polar grids are stored
// by content key, so a rerun computes nothing, a limits-only change recomputes only the grids,
// and a mass change recomputes the motions of the configurations with that vessel but no panel
// solution. A small box pair (a few hundred panels) keeps the test fast; every comparison is an
// identity (a cached result must be bit-identical to the computed one), so no tolerances.
#include "base/error.h"
#include "base/feedback.h"
#include "mesh/generators.h"
#include "mesh/mesh_io.h"
#include "store/cache.h"
#include "study/pipeline.h"
#include "study/study.h"

#include "box_study.h"

#include <QtTest>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include <unistd.h>

using namespace davit;
namespace fs = std::filesystem;

namespace {

using boxstudy::boxVessel;
using boxstudy::writeText;

std::vector<double> flat(const PolarGrid& g)
{
    return {g.values.data(), g.values.data() + g.values.size()};
}

/// The sources of a run follow from what the cache held before it: a stage whose key was
/// stored (`known`: by an earlier run, or by an earlier stage of this run with the same key) is
/// "from cache", any other is "computed" and stored; motionSolves counts the computed motions.
void checkSources(const StudyResults& r, std::set<std::string>& known)
{
    int motionsComputed = 0;
    QCOMPARE(r.resultProvenance.size(), std::size_t(5));
    for (const ResultProvenance& p : r.resultProvenance) {
        const bool stored = known.count(p.key) > 0;
        QVERIFY2(p.source == (stored ? "from cache" : "computed"),
                 (p.stage + ": " + p.source).c_str());
        if (stored)
            QVERIFY(p.storedSeconds > 0.0);
        else if (p.stage.rfind("motions", 0) == 0)
            ++motionsComputed;
        known.insert(p.key);
    }
    QCOMPARE(r.motionSolves, motionsComputed);
}

std::set<std::string> keysOf(const StudyResults& r)
{
    std::set<std::string> k;
    for (const auto& p : r.resultProvenance)
        k.insert(p.key);
    return k;
}

const ResultProvenance& stage(const StudyResults& r, const std::string& name)
{
    for (const auto& p : r.resultProvenance)
        if (p.stage == name)
            return p;
    throw InputError("no provenance for stage", name, {}, {});
}

} // namespace

class TestPipelineCache : public QObject {
    Q_OBJECT

    fs::path m_dir;
    Study m_study;
    StudyResults m_first; ///< the first run, into m_dir/base.sqlite

    /// A copy of the cache filled by the first run (one set of panel solves for all tests).
    fs::path cacheCopy(const std::string& name) const
    {
        const fs::path to = m_dir / (name + ".sqlite");
        fs::copy_file(m_dir / "base.sqlite", to, fs::copy_options::overwrite_existing);
        if (fs::exists(m_dir / "base.sqlite-wal"))
            fs::copy_file(m_dir / "base.sqlite-wal", m_dir / (name + ".sqlite-wal"),
                          fs::copy_options::overwrite_existing);
        return to;
    }

    StudyResults run(const Study& s, const fs::path& cache)
    {
        PipelineOptions o;
        o.cachePath = cache;
        Feedback fb;
        return runStudy(s, o, fb);
    }

    static void compareGrids(const StudyResults& a, const StudyResults& b)
    {
        QCOMPARE(a.grids.size(), b.grids.size());
        for (std::size_t k = 0; k < a.grids.size(); ++k) {
            QCOMPARE(a.grids[k].parameter, b.grids[k].parameter);
            QCOMPARE(a.grids[k].configuration, b.grids[k].configuration);
            QCOMPARE(flat(a.grids[k]), flat(b.grids[k])); // bit-identical (identity)
        }
    }

private slots:
    void initTestCase()
    {
        m_dir = fs::temp_directory_path() / ("davit_pipeline_cache_" + std::to_string(::getpid()));
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
        // Ship 20 x 4 x 1.5 m (123 t), boat 5 x 2 x 0.5 m (5.1 t): displacement = mass.
        writeGdf(makeBox(20.0, 4.0, 1.5, 1.0, 120), m_dir / "ship.gdf");
        writeGdf(makeBox(5.0, 2.0, 0.5, 0.5, 50), m_dir / "boat.gdf");
        writeText(m_dir / "ship.json",
                  boxVessel("ship", "ship.gdf", 1025.0 * 20 * 4 * 1.5, 1.5, -0.2, 1.6, 5.0, 20.0,
                            4.0, R"("crane_tip": [0, -2.5, 6])"));
        writeText(m_dir / "boat.json",
                  boxVessel("boat", "boat.gdf", 1025.0 * 5 * 2 * 0.5, 0.5, 0.0, 0.8, 1.3, 5.0, 2.0,
                            R"("lifting_point": [0, 0, 1])"));
        writeText(m_dir / "study.davit", R"({"format": "davit-study", "version": 1,
            "name": "cache test", "ship": "ship.json", "boat": "boat.json",
            "placement": {"side": "starboard", "gap_m": 1.0},
            "sea": {"name": "test sea", "spectrum": "jonswap", "hs_m": 1.0, "tp_s": 7.0,
                    "gamma": 3.3, "spreading_s": 0},
            "speeds_kn": [0, 5], "headings_deg": {"from": 0, "to": 315, "step": 45},
            "omega_rad_s": {"from": 0.4, "to": 1.6, "step": 0.2},
            "hydro": {"lids": true, "omega_e_max_rad_s": 2.0, "omega_e_step_rad_s": 0.25}})");
        m_study = readStudy(m_dir / "study.davit");
        m_first = run(m_study, m_dir / "base.sqlite");
    }

    void cleanupTestCase() { fs::remove_all(m_dir); }

    void rerunComputesNothing()
    {
        const fs::path cache = cacheCopy("rerun");
        const StudyResults& first = m_first;
        QVERIFY(first.solverCalls > 0);
        std::set<std::string> known;
        checkSources(first, known); // an empty cache: computed (or just stored by this run)
        QVERIFY(first.motionSolves >= 1);
        QCOMPARE(stage(first, "motions pair").source, std::string("computed"));

        const StudyResults second = run(m_study, cache);
        QCOMPARE(second.solverCalls, 0);
        QCOMPARE(second.motionSolves, 0);
        for (const auto& p : second.resultProvenance) {
            QCOMPARE(p.source, std::string("from cache"));
            QVERIFY(p.storedSeconds > 0.0);
        }
        for (std::size_t k = 0; k < 5; ++k)
            QCOMPARE(second.resultProvenance[k].key, first.resultProvenance[k].key);
        compareGrids(first, second);
        QCOMPARE(second.statistics.seaState, first.statistics.seaState);
        QCOMPARE(second.statistics.rms[1][0], first.statistics.rms[1][0]);
        // Stage 1 is rebuilt from the cached motions: identical to the computed one.
        QCOMPARE(second.transfer.speeds, first.transfer.speeds);

        store::Cache c = store::Cache::open(cache);
        const auto info = c.info();
        std::map<std::string, std::int64_t> counts;
        for (const auto& b : info.blobs)
            counts[b.kind] = b.count;
        std::set<std::string> motionKeys;
        for (const auto& p : first.resultProvenance)
            if (p.stage.rfind("motions", 0) == 0)
                motionKeys.insert(p.key);
        QCOMPARE(counts["motion"], std::int64_t(motionKeys.size()));
        QCOMPARE(counts["statistics"], std::int64_t(1));
        QCOMPARE(counts["polar"], std::int64_t(1));
        QVERIFY(c.check().ok());
    }

    void depthChangeRecomputesAndStaysApart()
    {
        // environment.depth_m = 6 m (4 ship drafts): every panel solution, motion, statistic and
        // grid gets a new key and is computed (nothing of the deep-water run is reused); the
        // launch-and-recovery encounter frequencies use the finite-depth k (ω_e = ω + kU in
        // head seas, k tanh 6k = ω²/g); a second run at that depth takes everything from the
        // cache, and the deep-water keys stay where they were.
        const fs::path cache = cacheCopy("depth");
        Study s = m_study;
        s.depth = 6.0;
        const StudyResults shallow = run(s, cache);
        QVERIFY(shallow.solverCalls > 0);
        QCOMPARE(shallow.motionSolves, m_first.motionSolves); // the alone motions share a key
        QCOMPARE(shallow.pair.depth, 6.0);
        for (const auto& p : shallow.provenance)
            QCOMPARE(p.fromCache, 0);
        for (std::size_t k = 0; k < shallow.provenance.size(); ++k)
            QVERIFY(shallow.provenance[k].key != m_first.provenance[k].key);
        const std::set<std::string> deepKeys = keysOf(m_first);
        for (const auto& key : keysOf(shallow))
            QVERIFY(deepKeys.count(key) == 0);
        const LarTransferFunctions& t = shallow.transfer;
        int head = -1, fiveKn = -1;
        for (int h = 0; h < t.nHeadings(); ++h)
            if (std::abs(t.headings[static_cast<std::size_t>(h)] - std::acos(-1.0)) < 1e-9)
                head = h;
        for (int u = 0; u < t.nSpeeds(); ++u)
            if (t.speeds[static_cast<std::size_t>(u)] > 0.0)
                fiveKn = u;
        QVERIFY(head >= 0 && fiveKn >= 0);
        for (int w = 0; w < t.nOmegas(); ++w) {
            const double om = t.omegas[static_cast<std::size_t>(w)];
            double k = om * om / s.g; // Newton on k tanh 6k = ω²/g
            for (int i = 0; i < 60; ++i)
                k -= (k * std::tanh(6 * k) - om * om / s.g) /
                     (std::tanh(6 * k) + 6 * k / std::pow(std::cosh(6 * k), 2));
            const double expected = om + k * t.speeds[static_cast<std::size_t>(fiveKn)];
            QVERIFY(std::abs(t.omegaE[t.cell(fiveKn, head, w)] - expected) < 1e-9);
        }
        // Something at 6 m differs from deep water (the lowest ω has kh = 0.33 there).
        double largestChange = 0.0;
        for (std::size_t k = 0; k < shallow.grids.size(); ++k) {
            const auto a = flat(shallow.grids[k]), b = flat(m_first.grids[k]);
            for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
                if (std::isfinite(a[i]) && std::isfinite(b[i]) && b[i] != 0.0)
                    largestChange = std::max(largestChange, std::abs(a[i] / b[i] - 1.0));
        }
        qInfo("largest change of a grid value between deep water and 6 m: %.1f %%",
              100 * largestChange);
        QVERIFY(largestChange > 0.01);

        const StudyResults again = run(s, cache);
        QCOMPARE(again.solverCalls, 0);
        QCOMPARE(again.motionSolves, 0);
        QCOMPARE(keysOf(again), keysOf(shallow));
        compareGrids(shallow, again);
    }

    void limitsOnlyReusesMotionsAndStatistics()
    {
        const fs::path cache = cacheCopy("limits");
        const StudyResults& first = m_first;
        Study s = m_study;
        s.limits["crane_tip_vertical_acceleration"] = 0.5;
        const StudyResults second = run(s, cache);
        QCOMPARE(second.solverCalls, 0);
        QCOMPARE(second.motionSolves, 0);
        std::set<std::string> known = keysOf(first);
        checkSources(second, known);
        for (const char* m : {"motions pair", "motions alone", "motions free_floating"})
            QCOMPARE(stage(second, m).source, std::string("from cache"));
        QCOMPARE(stage(second, "statistics").source, std::string("from cache"));
        QCOMPARE(stage(second, "polar grids").source, std::string("computed"));
        compareGrids(first, second); // the values do not depend on the limits
        QCOMPARE(second.grid("crane_tip_vertical_acceleration", "alone").limit, 0.5);

        // The same what-if in memory (the GUI's path): motions kept, no motion solve.
        StudyResults r = first;
        r.cachePath = cache; // where the limits run stored its grids
        Feedback fb;
        recomputeStatistics(r, s, fb);
        QCOMPARE(r.motionSolves, 0);
        QCOMPARE(stage(r, "motions pair").source, std::string("kept"));
        QCOMPARE(stage(r, "polar grids").source, std::string("from cache"));
        compareGrids(r, second);
        // Statistic significant -> RMS: grids differ by exactly the factor 2 (significant =
        // 2 RMS, lar_statistics.h), statistics and motions reused.
        s.statistic = "rms";
        recomputeStatistics(r, s, fb);
        QCOMPARE(r.motionSolves, 0);
        QCOMPARE(stage(r, "statistics").source, std::string("from cache"));
        const auto a = flat(first.grid("ship_roll", "interaction"));
        const auto b = flat(r.grid("ship_roll", "interaction"));
        for (std::size_t k = 0; k < a.size(); ++k)
            QCOMPARE(b[k] * 2.0, a[k]);
    }

    void massChangeRecomputesMotionsOnly()
    {
        const fs::path cache = cacheCopy("mass");
        const StudyResults& first = m_first;
        // The same ship 2 % heavier at the same draft (the hull mesh, hence the panel key, is
        // unchanged): the motions of every configuration with the ship are recomputed.
        std::ifstream in(m_dir / "ship.json");
        std::string text((std::istreambuf_iterator<char>(in)), {});
        const std::string mass = "\"mass\": " + std::to_string(1025.0 * 20 * 4 * 1.5);
        QVERIFY(text.find(mass) != std::string::npos);
        text.replace(text.find(mass), mass.size(),
                     "\"mass\": " + std::to_string(1.02 * 1025.0 * 20 * 4 * 1.5));
        writeText(m_dir / "ship_heavy.json", text);
        Study s = m_study;
        s.ship = m_dir / "ship_heavy.json";
        const StudyResults second = run(s, cache);
        QCOMPARE(second.solverCalls, 0);
        std::set<std::string> known = keysOf(first);
        checkSources(second, known);
        QVERIFY(second.motionSolves >= 2);
        QCOMPARE(stage(second, "motions pair").source, std::string("computed"));
        QCOMPARE(stage(second, "motions alone").source, std::string("computed"));
        QCOMPARE(stage(second, "statistics").source, std::string("computed"));
        QVERIFY(flat(second.grid("ship_roll", "alone")) != flat(first.grid("ship_roll", "alone")));
        QVERIFY(flat(second.grid("ship_roll", "interaction")) !=
                flat(first.grid("ship_roll", "interaction")));
    }

    void seaChangeRecomputesStatistics()
    {
        const fs::path cache = cacheCopy("sea");
        const StudyResults& first = m_first;
        Study s = m_study;
        s.sea.hs = 2.0;
        const StudyResults second = run(s, cache);
        QCOMPARE(second.solverCalls, 0);
        std::set<std::string> known = keysOf(first);
        checkSources(second, known);
        QCOMPARE(stage(second, "statistics").source, std::string("computed"));
        QCOMPARE(stage(second, "polar grids").source, std::string("computed"));
        // Back to the first sea: everything from the cache again, identical grids.
        const StudyResults third = run(m_study, cache);
        QCOMPARE(third.motionSolves, 0);
        QCOMPARE(stage(third, "polar grids").source, std::string("from cache"));
        compareGrids(first, third);
    }

    void damagedBlobIsRecomputed()
    {
        const fs::path cache = cacheCopy("damaged");
        const StudyResults& first = m_first;
        {
            store::Cache c = store::Cache::open(cache);
            c.storeBlob(store::kBlobMotion, first.resultProvenance[0].key, store::Bytes(7, 0xab));
        }
        const StudyResults second = run(m_study, cache);
        QCOMPARE(second.motionSolves, 1);
        QCOMPARE(stage(second, "motions pair").source, std::string("computed"));
        QCOMPARE(stage(second, "statistics").source, std::string("from cache"));
        compareGrids(first, second);
    }

    /// A cache used read-only (issue 15, item 9) is named in the run's warnings, which go to
    /// summary.json and the GUI's messages: its hits are served, what the run computes (the
    /// pair's motions, damaged here) is not stored, and the file is left as it was.
    void readOnlyCacheIsInTheRunsWarnings()
    {
        const fs::path cache = cacheCopy("readonly");
        const StudyResults& first = m_first;
        const store::Bytes damaged(7, 0xab);
        {
            store::Cache c = store::Cache::open(cache);
            c.storeBlob(store::kBlobMotion, first.resultProvenance[0].key, damaged);
        }
        PipelineOptions o;
        o.cachePath = cache;
        o.cacheReadOnly = true;
        Feedback fb;
        const StudyResults r = runStudy(m_study, o, fb);
        QCOMPARE(r.solverCalls, 0);
        QCOMPARE(r.motionSolves, 1);
        QCOMPARE(stage(r, "motions pair").source, std::string("computed"));
        compareGrids(first, r);
        const std::string said = "the cache " + cache.string() +
                                 " is read-only (it was opened read-only): results found in it "
                                 "are used, results computed now are not stored";
        QCOMPARE(std::count(r.warnings.begin(), r.warnings.end(), said), std::ptrdiff_t(1));
        for (const std::string& w : first.warnings) // a writable cache is not mentioned
            QVERIFY2(w.find("read-only") == std::string::npos, w.c_str());
        store::Cache c = store::Cache::open(cache);
        const auto kept = c.loadBlob(store::kBlobMotion, first.resultProvenance[0].key);
        QVERIFY(kept && kept->data == damaged); // not replaced by the read-only run
    }

    /// Static stability (docs/cli.md, "Static stability"; issue 15, item 8): a run on a
    /// statically unstable vessel is refused before any work (not even the cache file is
    /// made), naming the study file, the key, the vessel and its GM; the scene
    /// (StabilityRule::Report) keeps the vessel with the same text as a warning. The ship with G
    /// 10 m above the waterline: KB = T/2 = 0.75 m, BM_T = B²/(12T) = 16/18 m, KG = 11.5 m, so
    /// GM_T = 0.75 + 0.889 - 11.5 = -9.861 m (the box's hydrostatics are exact to rounding).
    void unstableVesselIsRefusedBeforeAnyWork()
    {
        writeText(m_dir / "ship_high.json",
                  boxVessel("ship_high", "ship.gdf", 1025.0 * 20 * 4 * 1.5, 1.5, 10.0, 1.6, 5.0,
                            20.0, 4.0, R"("crane_tip": [0, -2.5, 6])"));
        Study s = m_study;
        s.ship = m_dir / "ship_high.json";
        const fs::path cache = m_dir / "unstable.sqlite";
        try {
            run(s, cache);
            QFAIL("a statically unstable ship was run");
        } catch (const InputError& e) {
            const std::string what = e.what();
            const std::string head = (m_dir / "study.davit").string() +
                                     ": key 'ship': vessel 'ship_high' is statically unstable "
                                     "in roll (KG = 11.500 m";
            QVERIFY2(what.rfind(head, 0) == 0, what.c_str());
            QVERIFY2(what.find("GM_T = -9.861 m") != std::string::npos, what.c_str());
        }
        QVERIFY(!fs::exists(cache));
        const StudySetup setup = prepareStudy(s, StabilityRule::Report);
        int said = 0;
        for (const std::string& w : setup.warnings)
            said += w.find("vessel 'ship_high' is statically unstable in roll") == 0;
        QCOMPARE(said, 1);
    }
};

QTEST_APPLESS_MAIN(TestPipelineCache)
#include "test_pipeline_cache.moc"
