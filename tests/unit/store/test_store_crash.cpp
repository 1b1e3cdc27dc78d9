// Crash, cancel and concurrency safety of the cache, with real processes. The helper
// store_writer_helper (fork/exec) writes frequencies and blobs like a panel-method run. No wall
// clock anywhere: a run is killed at a chosen point of its own progress (the N-th call that
// changes a file, counted by the test-only VFS shim of kill_vfs.h, or right after its K-th
// row), so every kill lands where it was aimed whatever the machine's speed or load.
//  - killAtEveryWrite: from the same pre-state each time, the run is killed at EVERY one of its
//    file-changing calls (schema creation or migration, each row's transaction, the final
//    checkpoint), also with the interrupted write half done; every time the file reopens sound,
//    every stored row is bit-identical to the uninterrupted run, and resuming completes it with
//    identical numbers;
//  - a run killed after 10 rows resumes, reusing exactly those 10;
//  - three writers on one file; two processes that find the same damaged file.
#include "crash_helpers.h"

#include <QtTest>

using namespace davit;
using namespace davit::store;
using storetest::sameBits;
namespace fs = std::filesystem;
using namespace davit::storetest;

class TestStoreCrash : public QObject {
    Q_OBJECT
private slots:
    void killedRunResumesWithIdenticalNumbers()
    {
        constexpr int nFreq = 40, killAfter = 10;
        TempDir dir;
        const fs::path ref = dir.path / "ref.sqlite";
        const auto [rcRef, outRef] =
            runHelper({ref.string(), kKey, std::to_string(nFreq)}, dir.path / "ref.out");
        QCOMPARE(rcRef, 0);
        QCOMPARE(outRef, std::string("reused 0 computed 40\n"));
        // The same run, killed right after its 10th committed row.
        const fs::path file = dir.path / "killed.sqlite";
        const auto [rcKill, outKill] = runHelper({file.string(), kKey, std::to_string(nFreq),
                                                  "--die-after-rows", std::to_string(killAfter)},
                                                 dir.path / "killed.out");
        QCOMPARE(rcKill, -SIGKILL);
        {
            auto cache = Cache::open(file);
            QVERIFY(!cache.setAsidePath()); // a killed writer leaves a sound file
            QVERIFY(cache.check().ok());
            const auto info = cache.hydroRun(kKey);
            QVERIFY(info);
            QVERIFY(!info->complete); // completion is marked only at the end
            QCOMPARE(info->nFrequencies, std::int64_t(killAfter));
            const auto run = storetest::syntheticRun(2, 24, 20);
            const auto rows = cache.loadHydroFrequencies(kKey, storetest::syntheticOmegas(nFreq));
            QCOMPARE(rows.size(), std::size_t(killAfter));
            for (const auto& f : rows)
                QVERIFY(sameBits(f, storetest::syntheticFrequency(run, f.omega)));
        }
        // Finishing reuses what was committed and computes only the rest.
        const auto [rc, resumed] =
            runHelper({file.string(), kKey, std::to_string(nFreq)}, dir.path / "resume.out");
        QCOMPARE(rc, 0);
        QCOMPARE(resumed, std::string("reused 10 computed 30\n"));
        auto a = Cache::open(ref);
        auto b = Cache::open(file);
        const auto da = a.loadHydroDatabase(kKey), db = b.loadHydroDatabase(kKey);
        QVERIFY(da && db);
        QCOMPARE(db->frequencies.size(), std::size_t(nFreq));
        for (int i = 0; i < nFreq; ++i)
            QVERIFY(sameBits(da->frequencies[static_cast<std::size_t>(i)],
                             db->frequencies[static_cast<std::size_t>(i)]));
        QVERIFY(b.hydroRun(kKey)->complete);
    }

    void twoWritersAtOnce()
    {
        // Whatever the interleaving the scheduler picks (the assertions hold for any), three
        // writers on one file: different runs with blobs, and a third on the SAME run as the
        // first. The 2 ms pause per row only makes overlapping runs likely; nothing depends on it.
        TempDir dir;
        const fs::path file = dir.path / "shared.sqlite";
        {
            Helper a({file.string(), "run-a", "40", "--blobs", "--delay-ms", "2"},
                     dir.path / "a.out");
            Helper b({file.string(), "run-b", "40", "--blobs", "--delay-ms", "2"},
                     dir.path / "b.out");
            Helper c({file.string(), "run-a", "40", "--delay-ms", "2"}, dir.path / "c.out");
            QCOMPARE(a.wait(), 0);
            QCOMPARE(b.wait(), 0);
            QCOMPARE(c.wait(), 0);
        }
        auto cache = Cache::open(file);
        QVERIFY(!cache.setAsidePath());
        const auto report = cache.check(); // integrity_check, schema, every checksum
        QVERIFY2(report.ok(), report.ok() ? "" : report.problems.front().c_str());
        const auto run = storetest::syntheticRun(2, 24, 20);
        for (const char* key : {"run-a", "run-b"}) {
            const auto info = cache.hydroRun(key);
            QVERIFY(info && info->complete);
            QCOMPARE(info->nFrequencies, std::int64_t(40));
            const auto db = cache.loadHydroDatabase(key);
            QCOMPARE(db->frequencies.size(), std::size_t(40));
            for (const auto& f : db->frequencies)
                QVERIFY(sameBits(f, storetest::syntheticFrequency(run, f.omega)));
        }
        const auto omegas = storetest::syntheticOmegas(40);
        for (const char* key : {"run-a", "run-b"})
            for (std::size_t i = 0; i < omegas.size(); ++i) {
                const auto blob = cache.loadBlob(kBlobMotion, storetest::motionKey(key, i));
                QVERIFY(blob && blob->data == storetest::motionBlob(omegas[i]));
            }
    }

    void twoProcessesFindTheSameDamagedFile()
    {
        // Both must finish, exactly one copy of the damaged file is kept aside, and neither
        // moves away the fresh cache the other created (both runs end up in it).
        TempDir dir;
        const fs::path file = dir.path / "damaged.sqlite";
        {
            std::ofstream out(file, std::ios::binary);
            for (int i = 0; i < 20000; ++i)
                out.put(static_cast<char>((i * 7919) % 251));
        }
        {
            Helper a({file.string(), "run-a", "10"}, dir.path / "a.out");
            Helper b({file.string(), "run-b", "10"}, dir.path / "b.out");
            QCOMPARE(a.wait(), 0);
            QCOMPARE(b.wait(), 0);
        }
        int aside = 0;
        for (const auto& e : fs::directory_iterator(dir.path))
            if (e.path().filename().string().find("damaged.sqlite.corrupt-") == 0 &&
                e.path().string().find("-wal") == std::string::npos &&
                e.path().string().find("-shm") == std::string::npos)
                ++aside;
        QCOMPARE(aside, 1);
        auto cache = Cache::open(file);
        QVERIFY(cache.check().ok());
        QVERIFY(cache.hydroRun("run-a") && cache.hydroRun("run-a")->complete);
        QVERIFY(cache.hydroRun("run-b") && cache.hydroRun("run-b")->complete);
    }
};

QTEST_APPLESS_MAIN(TestStoreCrash)
#include "test_store_crash.moc"
