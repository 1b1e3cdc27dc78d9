// The cache survives a kill at EVERY point where a run changes its files. From the same
// pre-state each time (no file; or a schema-2 file with 2 rows, which the run migrates), the
// helper store_writer_helper runs once uninterrupted and counts its file-changing calls (xWrite,
// xSync, xTruncate on the database, WAL and journal, and file deletions: kill_vfs.h); then, for
// every N from 1 to that total, it runs again and kills itself at call N (before it, or with
// half of the write done). Every run makes the same calls, so every kill lands at its N by
// construction, whatever the machine's speed. After each kill the file must open without being
// set aside, check() must find nothing (integrity, schema, every checksum), every stored row,
// the run data and every blob must be bit-identical to the uninterrupted run's, what is stored
// must only grow with N, and resuming must reuse exactly what was stored and complete the run
// with identical numbers. One CTest entry per pre-state and write mode (test_store_crash_kill_*).
#include "crash_helpers.h"
#include "old_cache.h"

#include <QtTest>

using namespace davit;
using namespace davit::store;
using namespace davit::storetest;
namespace fs = std::filesystem;

class TestStoreKill : public QObject {
    Q_OBJECT

    /// Kills the helper at every file-changing call of its run (see the top of this file).
    static void killAtEveryWrite(bool fromOldFile, bool torn)
    {
        // 4 frequencies of 2 bodies, 24 headings, 2 field points (rows of ~12 KB: several
        // pages each, so a kill also lands between the pages of one row), a motion blob per
        // row and a polar blob. From an old file: 2 rows, their blobs and the run data exist
        // in schema 2 and are migrated (checksums computed) by the run.
        constexpr int nFreq = 4, nPoints = 2, nOld = 2;
        TempDir dir(true);
        fs::path pristine;
        if (fromOldFile) {
            pristine = dir.path / "pristine.sqlite";
            const auto omegas = syntheticOmegas(nFreq);
            writeSchema2Cache(pristine, kKey, syntheticRun(2, 24, nPoints),
                              {omegas.begin(), omegas.begin() + nOld}, false);
        }
        const std::vector<std::string> args = {
            (dir.path / "c.sqlite").string(), kKey,     std::to_string(nFreq), "--points",
            std::to_string(nPoints),          "--blobs"};
        const fs::path file = dir.path / "c.sqlite", out = dir.path / "out.txt";

        // The uninterrupted run: how many file-changing calls it makes.
        resetTo(file, pristine);
        auto countArgs = args;
        countArgs.push_back("--count-writes");
        const auto [rcRef, outRef] = runHelper(countArgs, out);
        QCOMPARE(rcRef, 0);
        int reused = 0, computed = 0;
        long long total = 0;
        QVERIFY2(parseOutput(outRef, reused, computed, total), outRef.c_str());
        QCOMPARE(reused, fromOldFile ? nOld : 0);
        QCOMPARE(reused + computed, nFreq);
        QVERIFY2(total > 50, qPrintable(QString::number(total)));
        std::int64_t rows = 0;
        const std::string ref = verifyStored(file, nFreq, nPoints, true, rows);
        QVERIFY2(ref.empty(), ref.c_str());

        std::int64_t previousRows = 0;
        for (long long n = 1; n <= total; ++n) {
            resetTo(file, pristine);
            auto killArgs = args;
            killArgs.insert(killArgs.end(), {"--die-at-write", std::to_string(n)});
            if (torn)
                killArgs.push_back("--torn");
            const std::string at =
                "kill at call " + std::to_string(n) + " of " + std::to_string(total) + ": ";
            // Every run makes the same calls: the kill lands at call n by construction.
            QVERIFY2(runHelper(killArgs, out).first == -SIGKILL, (at + "not killed").c_str());
            const std::string killed = verifyStored(file, nFreq, nPoints, false, rows);
            QVERIFY2(killed.empty(), (at + killed).c_str());
            // What is committed only grows with n (an identity of a run that only adds).
            QVERIFY2(rows >= previousRows, (at + "fewer rows than the kill before").c_str());
            previousRows = rows;
            // Resuming reuses every stored row and computes only the rest.
            const auto [rc, resumed] = runHelper(args, out);
            QVERIFY2(rc == 0, (at + "resume failed: " + resumed).c_str());
            long long unused = 0;
            QVERIFY2(parseOutput(resumed, reused, computed, unused), resumed.c_str());
            QVERIFY2(reused == rows && computed == nFreq - rows, (at + resumed).c_str());
            const std::string done = verifyStored(file, nFreq, nPoints, true, rows);
            QVERIFY2(done.empty(), (at + "after resume: " + done).c_str());
        }
        QCOMPARE(previousRows, std::int64_t(nFreq)); // the last kill (final checkpoint) kept all
        std::printf("kill points covered: %lld (every file-changing call of the run)\n", total);
    }

private slots:
    void newFile() { killAtEveryWrite(false, false); }
    void newFileTornWrites() { killAtEveryWrite(false, true); }
    void schema2File() { killAtEveryWrite(true, false); }
    void schema2FileTornWrites() { killAtEveryWrite(true, true); }
};

QTEST_APPLESS_MAIN(TestStoreKill)
#include "test_store_kill.moc"
