// Integrity of the cache (issue 15): every payload carries a checksum verified on read, so a
// damaged row is never served (it is treated as missing and replaced when stored again) and
// check() finds it; schema 3 migrates older files (checksums computed); a header sqlite cannot
// use is set aside; a cache that cannot be written is used read-only. The damaged files of
// tests/data/cache are the issue's cases (tests/data/cache/README.md says how each was made).
// Every comparison is an identity (bit for bit), so no tolerances.
#include "base/error.h"
#include "base/log.h"
#include "old_cache.h"
#include "store/cache.h"
#include "store/serialize.h"
#include "store/sqlite_db.h"
#include "synthetic_hydro.h"

#include <QtTest>

#include <algorithm>
#include <fstream>
#include <functional>
#include <mutex>

#include <sched.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace davit;
using namespace davit::store;
using storetest::sameBits;
namespace fs = std::filesystem;

namespace {

struct TempDir {
    fs::path path;
    TempDir()
    {
        static int counter = 0;
        path = fs::temp_directory_path() / ("davit-store-integrity-" + std::to_string(::getpid()) +
                                            "-" + std::to_string(counter++));
        fs::remove_all(path);
        fs::create_directories(path);
        fs::permissions(path, fs::perms(0755)); // readable by the unprivileged user of a test
    }
    ~TempDir() { fs::remove_all(path); }
};

/// Captures log messages while alive.
struct LogCapture {
    std::vector<std::string> messages;
    std::mutex mutex;
    LogSink previous;
    LogCapture()
    {
        previous = setLogSink([this](LogLevel, std::string_view m) {
            std::lock_guard lock(mutex);
            messages.emplace_back(m);
        });
    }
    ~LogCapture() { setLogSink(previous); }
    int count(const std::string& text)
    {
        int n = 0;
        for (const auto& m : messages)
            n += m.find(text) != std::string::npos ? 1 : 0;
        return n;
    }
};

const std::string kKey = "cccccc0000000000complete"; // the key of tests/data/cache/*.sqlite

/// What tests/data/cache/complete.sqlite holds (written by store_writer_helper with
/// `KEY 2 --points 0 --blobs`), written here through the Cache API.
void writeComplete(const fs::path& file, int nFreq = 2)
{
    auto cache = Cache::open(file);
    const auto run = storetest::syntheticRun(2, 24, 0);
    cache.beginHydroRun(kKey, "helper run");
    cache.storeHydroRunData(kKey, run);
    const auto omegas = storetest::syntheticOmegas(nFreq);
    for (std::size_t i = 0; i < omegas.size(); ++i) {
        cache.storeHydroFrequency(kKey, storetest::syntheticFrequency(run, omegas[i]));
        cache.storeBlob(kBlobMotion, storetest::motionKey(kKey, i),
                        storetest::motionBlob(omegas[i]));
    }
    cache.storeBlob(kBlobPolar, storetest::polarKey(kKey), storetest::polarBlob());
    cache.markHydroRunComplete(kKey, "{}");
}

/// Every row, the run data and every blob of writeComplete(nFreq) are served, bit-identical;
/// returns the first problem or "".
std::string servesComplete(Cache& cache, int nFreq = 2)
{
    const auto run = storetest::syntheticRun(2, 24, 0);
    const auto omegas = storetest::syntheticOmegas(nFreq);
    const auto rows = cache.loadHydroFrequencies(kKey, omegas);
    if (rows.size() != omegas.size())
        return std::to_string(rows.size()) + " rows served";
    for (const auto& f : rows)
        if (!sameBits(f, storetest::syntheticFrequency(run, f.omega)))
            return "a row differs";
    const auto db = cache.loadHydroDatabase(kKey);
    if (!db || encodeHydroRunData(*db) != encodeHydroRunData(run))
        return "the run data is not served";
    for (std::size_t i = 0; i < omegas.size(); ++i) {
        const auto b = cache.loadBlob(kBlobMotion, storetest::motionKey(kKey, i));
        if (!b || b->data != storetest::motionBlob(omegas[i]))
            return "motion blob " + std::to_string(i) + (b ? " differs" : " is not served");
    }
    const auto p = cache.loadBlob(kBlobPolar, storetest::polarKey(kKey));
    if (!p || p->data != storetest::polarBlob())
        return "the polar blob is not served";
    return {};
}

/// Replaces a payload column with `bytes` by SQL, leaving its checksum as it was: what a
/// damaged disk sector does to the row.
void overwritePayload(Cache& cache, const std::string& sql, const Bytes& bytes)
{
    Statement st(cache.database(), sql);
    st.bindBlob(1, bytes).exec();
    QCOMPARE(cache.database().changes(), 1);
}

Bytes columnBlob(Cache& cache, const std::string& sql)
{
    Statement st(cache.database(), sql);
    return st.step() ? st.columnBlob(0) : Bytes();
}

std::string readFile(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Runs `setup` then `body` in a forked child (for a mount namespace or another user); each
/// returns "" when all is well, the problem otherwise, or "SKIP: why" (setup only). Returns the
/// child's message; the parent's state is untouched.
std::string inChild(const std::function<std::string()>& setup,
                    const std::function<std::string()>& body)
{
    int fds[2];
    if (::pipe(fds) != 0)
        return "pipe failed";
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fds[0]);
        std::string message;
        try {
            message = setup();
            if (message.empty())
                message = body();
        } catch (const std::exception& e) {
            message = std::string("exception: ") + e.what();
        }
        [[maybe_unused]] const auto n = ::write(fds[1], message.data(), message.size());
        ::_exit(0);
    }
    ::close(fds[1]);
    std::string message;
    char buf[512];
    for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;)
        message.append(buf, static_cast<std::size_t>(n));
    ::close(fds[0]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (!WIFEXITED(status))
        return "the child process crashed";
    return message;
}

/// Makes `dir` read-only for this (child) process: a read-only bind mount in a private mount
/// namespace (needs CAP_SYS_ADMIN: root on the project machine and CI).
std::string readOnlyMount(const fs::path& dir)
{
    if (::unshare(CLONE_NEWNS) != 0)
        return "SKIP: no private mount namespace here (unshare: " +
               std::string(std::strerror(errno)) + ")";
    if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0 ||
        ::mount(dir.c_str(), dir.c_str(), nullptr, MS_BIND, nullptr) != 0 ||
        ::mount(nullptr, dir.c_str(), nullptr, MS_REMOUNT | MS_BIND | MS_RDONLY, nullptr) != 0)
        return "SKIP: cannot make a read-only bind mount here (" +
               std::string(std::strerror(errno)) + ")";
    return {};
}

/// Becomes the unprivileged user 65534 ("nobody"), for whom file permissions apply (root
/// ignores them); a process that is not root already is such a user.
std::string becomeUnprivileged()
{
    if (::getuid() != 0)
        return {};
    if (::setgid(65534) != 0 || ::setuid(65534) != 0)
        return "SKIP: cannot switch to user 65534";
    return {};
}

/// Translates the child's message into the test's verdict.
#define CHECK_CHILD(message)                                                                       \
    do {                                                                                           \
        const std::string m_ = (message);                                                          \
        if (m_.rfind("SKIP: ", 0) == 0)                                                            \
            QSKIP(m_.c_str());                                                                     \
        QVERIFY2(m_.empty(), m_.c_str());                                                          \
    } while (false)

} // namespace

class TestStoreIntegrity : public QObject {
    Q_OBJECT
private slots:
    // ---- checksums ----
    void damagedFrequencyRowIsMissingAndReplaced()
    {
        TempDir dir;
        const fs::path file = dir.path / "c.sqlite";
        writeComplete(file, 3);
        auto cache = Cache::open(file);
        const auto run = storetest::syntheticRun(2, 24, 0);
        const auto omegas = storetest::syntheticOmegas(3);
        // 64 bytes of the added-mass matrix of ω = 0.1 overwritten with 0xff (NaN if decoded).
        Bytes data = columnBlob(cache, "SELECT data FROM hydro_frequency WHERE omega = 0.1");
        std::fill_n(data.begin() + 100, 64, std::uint8_t(0xff));
        overwritePayload(cache, "UPDATE hydro_frequency SET data = ?1 WHERE omega = 0.1", data);
        LogCapture log;
        const auto rows = cache.loadHydroFrequencies(kKey, omegas);
        QCOMPARE(rows.size(), std::size_t(2)); // the damaged one is missing, the others sound
        for (const auto& f : rows) {
            QVERIFY(f.omega != omegas[1]);
            QVERIFY(sameBits(f, storetest::syntheticFrequency(run, f.omega)));
        }
        QCOMPARE(cache.loadHydroDatabase(kKey)->frequencies.size(), std::size_t(2));
        // One warning per row, naming the file and the row.
        QCOMPARE(log.count(file.string() + ": hydro row ω = 0.1 rad/s of run cccccc000000 is "
                                           "damaged (checksum mismatch)"),
                 1);
        const CheckReport report = cache.check();
        QCOMPARE(report.damagedEntries, std::int64_t(1));
        QCOMPARE(report.problems.size(), std::size_t(1));
        QVERIFY2(report.problems[0].find("hydro row ω = 0.1 rad/s of run cccccc000000") == 0,
                 report.problems[0].c_str());
        // Recomputed and stored again: replaced, sound.
        cache.storeHydroFrequency(kKey, storetest::syntheticFrequency(run, omegas[1]));
        QVERIFY(cache.check().ok());
        QCOMPARE(servesComplete(cache, 3), std::string());
    }
    void identityColumnsAreCovered()
    {
        // A damaged ω column or blob key would serve a row as another: the checksum covers them.
        TempDir dir;
        const fs::path file = dir.path / "c.sqlite";
        writeComplete(file);
        auto cache = Cache::open(file);
        cache.database().exec("UPDATE hydro_frequency SET omega = 0.3 WHERE omega = 0.1");
        QVERIFY(cache.loadHydroFrequencies(kKey, {0.3}).empty());
        cache.database().exec("UPDATE hydro_frequency SET ok = 0 WHERE omega = 0.05");
        QVERIFY(cache.loadHydroFrequencies(kKey, {0.05}).empty());
        const std::string from = storetest::motionKey(kKey, 0);
        Statement st(cache.database(), "UPDATE result_blob SET key = ?1 || 'x' WHERE key = ?1");
        st.bind(1, from).exec();
        QVERIFY(!cache.loadBlob(kBlobMotion, from + "x"));
        QCOMPARE(cache.check().damagedEntries, std::int64_t(3));
    }
    void damagedRunDataAndPolarBlob()
    {
        TempDir dir;
        const fs::path file = dir.path / "c.sqlite";
        writeComplete(file);
        auto cache = Cache::open(file);
        Bytes runData = columnBlob(cache, "SELECT run_data FROM hydro_run");
        runData[40] ^= 0x01;
        overwritePayload(cache, "UPDATE hydro_run SET run_data = ?1", runData);
        // One bit of "relative_lateral_displacement" flipped: 'a' (0x61) -> 'q' (0x71), the
        // issue's "relative_laterql_displacement" (it decodes fine: only the checksum sees it).
        Bytes polar = columnBlob(cache, "SELECT data FROM result_blob WHERE kind = 'polar'");
        const std::string name = "relative_lateral_displacement";
        const auto at = std::search(polar.begin(), polar.end(), name.begin(), name.end());
        QVERIFY(at != polar.end());
        *(at + 14) ^= 0x10;
        QCOMPARE(decodePolarGrids(polar, "flipped")[0].parameter,
                 std::string("relative_laterql_displacement"));
        overwritePayload(cache, "UPDATE result_blob SET data = ?1 WHERE kind = 'polar'", polar);
        LogCapture log;
        QVERIFY(!cache.loadHydroDatabase(kKey));
        QVERIFY(!cache.loadBlob(kBlobPolar, storetest::polarKey(kKey)));
        QCOMPARE(log.count("run data of run cccccc000000 is damaged (checksum mismatch)"), 1);
        QCOMPARE(log.count("polar blob cccccc000000 is damaged (checksum mismatch)"), 1);
        QCOMPARE(cache.check().damagedEntries, std::int64_t(2));
        // Stored again (what a run that recomputes them does): sound.
        cache.storeHydroRunData(kKey, storetest::syntheticRun(2, 24, 0));
        cache.storeBlob(kBlobPolar, storetest::polarKey(kKey), storetest::polarBlob());
        QVERIFY(cache.check().ok());
        QCOMPARE(servesComplete(cache), std::string());
    }
    void decodersRefuseDamageCleanly()
    {
        // Shapes that do not match their grid, flags that are not 0/1: InputError, no NaN
        // served and no allocation from a damaged size (sizes are checked first).
        const auto run = storetest::syntheticRun(2, 24, 1);
        const Bytes row = encodeHydroFrequency(storetest::syntheticFrequency(run, 0.5));
        Bytes flag = row;
        flag[14] = 7; // the ok byte follows magic (4), version (2) and ω (8)
        QVERIFY_THROWS_EXCEPTION(InputError, decodeHydroFrequency(flag, "flag"));
        auto f = storetest::syntheticFrequency(run, 0.5);
        f.damping.conservativeResize(12, 11);
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 decodeHydroFrequency(encodeHydroFrequency(f), "shape"));
        PolarGrid g;
        g.speeds = {0.0, 1.0};
        g.headings = {0.0};
        g.values = Eigen::MatrixXd::Zero(3, 1);
        QVERIFY_THROWS_EXCEPTION(InputError, decodePolarGrid(encodePolarGrid(g), "grid"));
        Bytes runData = encodeHydroRunData(run);
        runData[6] = 0xff; // body count (u32 after magic and version): 255 bodies cannot fit
        HydroDatabase back;
        QVERIFY_THROWS_EXCEPTION(InputError, decodeHydroRunData(runData, "bodies", back));
        // Every truncation and every single byte overwritten with 0xff, of a row, of run data,
        // of motion results and of polar grids, either decodes or throws InputError: it never
        // crashes, never allocates from a damaged size, and a solved row it returns is finite
        // (what a damaged byte changes beyond that is what the checksum is for).
        const auto small = storetest::syntheticRun(1, 2, 1);
        const std::vector<std::pair<std::string, Bytes>> payloads = {
            {"row", encodeHydroFrequency(storetest::syntheticFrequency(small, 0.5))},
            {"run data", encodeHydroRunData(small)},
            {"motion", storetest::motionBlob(0.5)},
            {"polar", storetest::polarBlob()}};
        const auto decode = [](const std::string& kind, const Bytes& b) {
            if (kind == "row") {
                const auto d = decodeHydroFrequency(b, kind);
                return !d.ok || (d.addedMass.allFinite() && d.damping.allFinite() &&
                                 d.froudeKrylov.allFinite() && d.diffraction.allFinite());
            }
            if (kind == "run data") {
                HydroDatabase db;
                decodeHydroRunData(b, kind, db);
            } else if (kind == "motion") {
                decodeMotionCells(b, kind);
            } else {
                decodePolarGrids(b, kind);
            }
            return true;
        };
        int refused = 0;
        for (const auto& [kind, bytes] : payloads) {
            QVERIFY(decode(kind, bytes));
            for (std::size_t k = 0; k < bytes.size(); ++k) {
                Bytes b = bytes;
                b[k] = 0xff;
                try {
                    QVERIFY2(decode(kind, b), (kind + " byte " + std::to_string(k)).c_str());
                } catch (const InputError&) {
                    ++refused;
                }
                QVERIFY_THROWS_EXCEPTION(InputError,
                                         decode(kind, Bytes(bytes.begin(), bytes.begin() + k)));
            }
        }
        QVERIFY(refused > 0);
    }

    void motionCellsWithoutModesAreRefused()
    {
        // Fuzz finding F5 (docs/validation.md): a motion blob with nModes = 0 and an empty
        // grid (tests/data/cache/motion_cells_zero_modes.bin, 50 bytes) decoded although
        // encodeMotionCells never writes one. The decoder now refuses what the encoder cannot
        // have written, naming the count and the limit.
        std::ifstream in(fs::path(DAVIT_TEST_DATA) / "cache" / "motion_cells_zero_modes.bin",
                         std::ios::binary);
        const Bytes blob{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        QCOMPARE(blob.size(), std::size_t(50));
        try {
            decodeMotionCells(blob, "zero modes");
            QFAIL("a motion blob without modes was decoded");
        } catch (const InputError& e) {
            const std::string what = e.what();
            QVERIFY2(what.find("zero modes is damaged") != std::string::npos, what.c_str());
            QVERIFY2(what.find("0 modes") != std::string::npos, what.c_str());
            QVERIFY2(what.find("at least 1") != std::string::npos, what.c_str());
        }
        // The same layout with one mode (nModes, u32 at offset 30) and a 1 x 0 motion matrix
        // (its row count, u32 at offset 34) is a valid empty result. The file is blob format 1
        // (version u16 at offset 4); the encoder writes format 2 (issue 17): the very same bytes
        // after the header, then the motion flags and the tail probes (empty here). What it
        // writes decodes to what encodes back to the very same bytes.
        Bytes one = blob;
        one[30] = 1;
        one[34] = 1;
        const MotionCells m = decodeMotionCells(one, "one mode");
        QCOMPARE(m.nModes, 1);
        QCOMPARE(m.nCells(), std::size_t(0));
        const Bytes two = encodeMotionCells(m);
        QCOMPARE(int(one[4]), 1);
        QCOMPARE(int(two[4]), 2);
        QVERIFY(two.size() > one.size());
        QVERIFY(std::equal(one.begin() + 6, one.end(), two.begin() + 6));
        const MotionCells back = decodeMotionCells(two, "format 2");
        QCOMPARE(back.nModes, 1);
        QVERIFY(back.flags.empty() && back.probeOmegas.empty());
        QVERIFY(encodeMotionCells(back) == two);
    }

    // ---- the issue's damaged files (tests/data/cache) ----
    void damagedFilesOfTheIssue()
    {
        TempDir dir;
        for (const char* f : {"complete", "hydro_row_damaged", "polar_bitflip", "header_offset41"})
            fs::copy_file(fs::path(DAVIT_TEST_DATA) / "cache" / (std::string(f) + ".sqlite"),
                          dir.path / (std::string(f) + ".sqlite"));
        {
            auto cache = Cache::open(dir.path / "complete.sqlite");
            QVERIFY(cache.check().ok());
            QCOMPARE(servesComplete(cache), std::string());
        }
        {
            // 64 bytes of the row ω = 0.05 overwritten inside the file: the file is sound for
            // sqlite (not set aside), the row is not served, check names it.
            LogCapture log;
            auto cache = Cache::open(dir.path / "hydro_row_damaged.sqlite");
            QVERIFY(!cache.setAsidePath());
            const auto rows = cache.loadHydroFrequencies(kKey, storetest::syntheticOmegas(2));
            QCOMPARE(rows.size(), std::size_t(1));
            QCOMPARE(rows[0].omega, 0.1);
            QCOMPARE(log.count("hydro row ω = 0.05 rad/s of run cccccc000000 is damaged"), 1);
            const auto report = cache.check();
            QCOMPARE(report.damagedEntries, std::int64_t(1));
        }
        {
            auto cache = Cache::open(dir.path / "polar_bitflip.sqlite");
            QVERIFY(!cache.setAsidePath());
            QVERIFY(!cache.loadBlob(kBlobPolar, storetest::polarKey(kKey)));
            const Bytes raw = columnBlob(cache, "SELECT data FROM result_blob WHERE kind='polar'");
            QCOMPARE(decodePolarGrids(raw, "raw")[0].parameter,
                     std::string("relative_laterql_displacement"));
            QCOMPARE(cache.check().damagedEntries, std::int64_t(1));
        }
        {
            // Header bytes 41-48 overwritten (schema format number at 44: "unsupported file
            // format"): set aside like other damage, a fresh cache works.
            const fs::path file = dir.path / "header_offset41.sqlite";
            LogCapture log;
            auto cache = Cache::open(file);
            QVERIFY(cache.setAsidePath());
            QCOMPARE(cache.setAsideReason(), std::string("unsupported file format"));
            QCOMPARE(readFile(*cache.setAsidePath()),
                     readFile(fs::path(DAVIT_TEST_DATA) / "cache" / "header_offset41.sqlite"));
            QCOMPARE(log.count(file.string() +
                               " is damaged (unsupported file format); moved it "
                               "to " +
                               cache.setAsidePath()->string()),
                     1);
            QVERIFY(cache.check().ok());
            cache.storeBlob("test", "k", Bytes(3, 1));
            QVERIFY(cache.loadBlob("test", "k"));
        }
    }

    // ---- migration ----
    void migratesSchema2AndComputesChecksums()
    {
        TempDir dir;
        const fs::path file = dir.path / "old.sqlite";
        const auto run = storetest::syntheticRun(2, 24, 0);
        const auto omegas = storetest::syntheticOmegas(3);
        storetest::writeSchema2Cache(file, kKey, run, omegas, true);
        {
            // Two entries an older Davit could have left damaged: a truncated row, a motion
            // blob that does not decode.
            Database db = Database::open(file);
            Bytes cut = encodeHydroFrequency(storetest::syntheticFrequency(run, 0.5));
            cut.resize(cut.size() / 2);
            Statement f(db, "INSERT INTO hydro_frequency VALUES (?1, 0.5, 1, ?2, 100)");
            f.bind(1, kKey).bindBlob(2, cut).exec();
            db.exec("INSERT INTO result_blob VALUES ('motion', 'bad', x'0102', '', 1, 1, 0)");
        }
        LogCapture log;
        auto cache = Cache::open(file);
        QCOMPARE(cache.info().schemaVersion, 3);
        QCOMPARE(log.count("2 entries written by an older Davit do not decode"), 1);
        const CheckReport report = cache.check();
        QCOMPARE(report.damagedEntries, std::int64_t(2));
        QCOMPARE(report.problems.size(), std::size_t(2));
        QVERIFY(report.problems[0].find("hydro row ω = 0.5 rad/s") == 0);
        QVERIFY(report.problems[1].find("motion blob bad") == 0);
        // Every sound entry of the old file is served bit-identical, under its checksum.
        QCOMPARE(servesComplete(cache, 3), std::string());
        QVERIFY(cache.loadHydroFrequencies(kKey, {0.5}).empty());
        QCOMPARE(cache.hydroRun(kKey)->description, std::string("old run"));
        QCOMPARE(cache.loadBlob(kBlobPolar, storetest::polarKey(kKey))->seconds, 2.5);
    }

    // ---- read-only ----
    void readOnlyOptionServesAndNeverWrites()
    {
        TempDir dir;
        const fs::path file = dir.path / "c.sqlite";
        writeComplete(file);
        const std::string before = readFile(file);
        LogCapture log;
        CacheOptions o;
        o.readOnly = true;
        {
            auto cache = Cache::open(file, o);
            QVERIFY(cache.isReadOnly());
            QCOMPARE(cache.readOnlyReason(), std::string("it was opened read-only"));
            QCOMPARE(servesComplete(cache), std::string());
            const auto run = storetest::syntheticRun(2, 24, 0);
            cache.beginHydroRun("other", "x");
            cache.storeHydroFrequency("other", storetest::syntheticFrequency(run, 1.0));
            cache.storeHydroRunData("other", run);
            cache.storeBlob("test", "k", Bytes(3, 1));
            cache.markHydroRunComplete("other", "");
            QVERIFY(!cache.hydroRun("other"));
            QVERIFY(!cache.loadBlob("test", "k"));
            QVERIFY_THROWS_EXCEPTION(FileError, cache.clear());
            QVERIFY_THROWS_EXCEPTION(FileError, cache.prune({0.0, std::nullopt}));
            QVERIFY_THROWS_EXCEPTION(FileError, cache.removeBlob(kBlobPolar, "x"));
            QVERIFY_THROWS_EXCEPTION(FileError, cache.removeHydroRun(kKey));
            QCOMPARE(cache.info().hydroFrequencies, std::int64_t(2));
            QVERIFY(cache.check().ok());
        }
        QCOMPARE(log.count("is read-only (it was opened read-only): results are computed but "
                           "not stored"),
                 1); // once, however many stores were skipped
        QVERIFY(readFile(file) == before);
    }
    void readOnlyOlderSchemaServesNothing()
    {
        TempDir dir;
        const fs::path file = dir.path / "old.sqlite";
        const auto run = storetest::syntheticRun(2, 24, 0);
        storetest::writeSchema2Cache(file, kKey, run, storetest::syntheticOmegas(2), true);
        LogCapture log;
        CacheOptions o;
        o.readOnly = true;
        auto cache = Cache::open(file, o);
        QCOMPARE(log.count("has schema version 2 (this Davit uses 3) and is read-only"), 1);
        QVERIFY(cache.loadHydroFrequencies(kKey, storetest::syntheticOmegas(2)).empty());
        QVERIFY(!cache.loadBlob(kBlobPolar, storetest::polarKey(kKey)));
        QCOMPARE(cache.info().schemaVersion, 2);
        QCOMPARE(cache.info().hydroFrequencies, std::int64_t(2));
        const auto report = cache.check();
        QVERIFY(!report.ok());
        QCOMPARE(report.problems.front(), std::string("schema version is 2, expected 3"));
        QCOMPARE(schemaVersion(cache.database()), 2); // not migrated
    }
    void readOnlyFileSystem()
    {
        TempDir dir;
        writeComplete(dir.path / "complete.sqlite");
        fs::copy_file(fs::path(DAVIT_TEST_DATA) / "cache" / "header_offset41.sqlite",
                      dir.path / "damaged.sqlite");
        CHECK_CHILD(inChild(
            [&] { return readOnlyMount(dir.path); },
            [&]() -> std::string {
                auto cache = Cache::open(dir.path / "complete.sqlite");
                if (!cache.isReadOnly() ||
                    cache.readOnlyReason() != "it is on a read-only file system")
                    return "not read-only: " + cache.readOnlyReason();
                if (auto e = servesComplete(cache); !e.empty())
                    return e;
                if (!cache.check().ok())
                    return "check failed";
                try {
                    Cache::open(dir.path / "damaged.sqlite");
                    return "a damaged read-only cache was opened";
                } catch (const FileError& e) {
                    if (std::string(e.what()).find("cannot be moved aside") == std::string::npos)
                        return e.what();
                }
                try {
                    Cache::open(dir.path / "missing.sqlite");
                    return "a missing cache was created on a read-only system";
                } catch (const FileError& e) {
                    if (std::string(e.what()).find("cannot be created") == std::string::npos)
                        return e.what();
                }
                return {};
            }));
        QVERIFY(!fs::exists(dir.path / "complete.sqlite-wal")); // nothing created outside
    }
    void readOnlyFileSystemWithWriteAheadLog()
    {
        // A writer killed with its last rows still in the -wal file, on a read-only file
        // system: the rows in the log are served too (sqlite reads the -wal and -shm files
        // that exist without writing them).
        TempDir dir;
        const fs::path file = dir.path / "c.sqlite";
        {
            writeComplete(file);
            auto writer = Cache::open(file); // kept open: the rows below stay in the -wal
            writer.database().exec("PRAGMA wal_autocheckpoint = 0");
            const auto run = storetest::syntheticRun(2, 24, 0);
            const double w = storetest::syntheticOmegas(3)[2];
            writer.storeHydroFrequency(kKey, storetest::syntheticFrequency(run, w));
            writer.storeBlob(kBlobMotion, storetest::motionKey(kKey, 2), storetest::motionBlob(w));
            fs::create_directories(dir.path / "ro");
            for (const char* s : {"", "-wal", "-shm"})
                fs::copy_file(file.string() + s, (dir.path / "ro" / "c.sqlite").string() + s);
        }
        QVERIFY(fs::file_size(dir.path / "ro" / "c.sqlite-wal") > 0);
        CHECK_CHILD(inChild([&] { return readOnlyMount(dir.path / "ro"); },
                            [&]() -> std::string {
                                auto cache = Cache::open(dir.path / "ro" / "c.sqlite");
                                if (!cache.isReadOnly())
                                    return "not read-only";
                                if (auto e = servesComplete(cache, 3); !e.empty())
                                    return e;
                                return {};
                            }));
    }
    void fileThisUserMayNotWrite()
    {
        // Root ignores permissions: the body runs as the unprivileged user 65534.
        TempDir dir;
        const fs::path file = dir.path / "c.sqlite";
        writeComplete(file);
        fs::permissions(file, fs::perms(0644));
        CHECK_CHILD(inChild(becomeUnprivileged, [&]() -> std::string {
            auto cache = Cache::open(file);
            if (!cache.isReadOnly() ||
                cache.readOnlyReason().find("this user may not write it") != 0)
                return "not read-only: " + cache.readOnlyReason();
            return servesComplete(cache);
        }));
    }
    void folderThisUserMayNotWrite()
    {
        // The file is the user's, its folder is not: sqlite cannot create the -wal and -shm
        // files, the read-write open fails, and the cache is used read-only instead.
        TempDir dir;
        const fs::path file = dir.path / "c.sqlite";
        writeComplete(file);
        if (::getuid() == 0 && ::chown(file.c_str(), 65534, 65534) != 0)
            QSKIP("cannot give the file to user 65534");
        CHECK_CHILD(inChild(becomeUnprivileged, [&]() -> std::string {
            if (::access(file.c_str(), W_OK) != 0)
                return "SKIP: the file is not writable by this user";
            if (::access(dir.path.c_str(), W_OK) == 0)
                return "SKIP: the folder is writable by this user";
            auto cache = Cache::open(file);
            if (!cache.isReadOnly() || cache.readOnlyReason().find("its folder") != 0)
                return "not read-only: " + cache.readOnlyReason();
            return servesComplete(cache);
        }));
    }
};

QTEST_APPLESS_MAIN(TestStoreIntegrity)
#include "test_store_integrity.moc"
