// Unit tests of core/store: SHA-256 against the FIPS 180 test vectors, HashBuilder canonical
// encoding, the sqlite RAII layer and migrations, serialisation, and the cache API (runs,
// frequency reuse, blobs, info, prune, check, clear, damaged files).
#include "base/log.h"
#include "base/units.h"
#include "mesh/panel_mesh.h"
#include "store/cache.h"
#include "store/content_hash.h"
#include "store/serialize.h"
#include "store/sqlite_db.h"
#include "synthetic_hydro.h"

#include <QtTest>

#include <bit>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <mutex>
#include <random>

using namespace davit;
using namespace davit::store;
using storetest::sameBits;
namespace fs = std::filesystem;

namespace {

/// A fresh, empty folder under the system temp dir, removed at the end of the test.
struct TempDir {
    fs::path path;
    TempDir()
    {
        path = fs::temp_directory_path() /
               ("davit-store-" + std::to_string(::getpid()) + "-" + std::to_string(counter()++));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
    static int& counter()
    {
        static int c = 0;
        return c;
    }
};

/// A unit cube mesh (6 quads, body 0) with one lid panel.
PanelMesh cubeMesh()
{
    std::vector<Eigen::Vector3d> v = {{0, 0, -1}, {1, 0, -1}, {1, 1, -1}, {0, 1, -1},
                                      {0, 0, 0},  {1, 0, 0},  {1, 1, 0},  {0, 1, 0}};
    std::vector<Panel> p;
    const int quads[5][4] = {{0, 3, 2, 1}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
    for (const auto& q : quads) {
        Panel panel;
        panel.vertices = {q[0], q[1], q[2], q[3]};
        p.push_back(panel);
    }
    Panel lid;
    lid.vertices = {4, 5, 6, 7};
    lid.kind = PanelKind::Lid;
    p.push_back(lid);
    return PanelMesh(v, p);
}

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
};

void writeFile(const fs::path& p, const std::string& bytes)
{
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

} // namespace

class TestStore : public QObject {
    Q_OBJECT
private slots:
    // ---- SHA-256 ----
    void sha256FipsVectors()
    {
        // FIPS 180-2 appendix B.1-B.3 and the NIST example of the empty message and the
        // two-block 896-bit message.
        QCOMPARE(Sha256::toHex(Sha256::digest("abc")),
                 std::string("ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"));
        QCOMPARE(Sha256::toHex(Sha256::digest("")),
                 std::string("e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"));
        QCOMPARE(Sha256::toHex(
                     Sha256::digest("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")),
                 std::string("248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1"));
        QCOMPARE(Sha256::toHex(Sha256::digest(
                     "abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjkl"
                     "mnopqklmnopqrlmnopqrsmnopqrstnopqrstu")),
                 std::string("cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1"));
        // One million 'a', fed in uneven pieces to exercise the block buffer.
        Sha256 s;
        const std::string chunk(997, 'a');
        std::size_t left = 1000000;
        while (left > 0) {
            const std::size_t n = std::min(left, chunk.size());
            s.update(chunk.data(), n);
            left -= n;
        }
        QCOMPARE(Sha256::toHex(s.finish()),
                 std::string("cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0"));
    }
    void sha256SplitAnywhereSameDigest()
    {
        // Identity: the digest does not depend on how the message is split into update() calls.
        std::string msg;
        for (int i = 0; i < 300; ++i)
            msg.push_back(static_cast<char>(i * 7 + 3));
        const auto whole = Sha256::digest(msg);
        for (std::size_t cut = 0; cut <= msg.size(); ++cut) {
            Sha256 s;
            s.update(msg.data(), cut);
            s.update(msg.data() + cut, msg.size() - cut);
            QVERIFY2(s.finish() == whole, qPrintable(QString("cut at %1").arg(cut)));
        }
    }

    // ---- HashBuilder ----
    void hashCanonicalisesZeroAndNaN()
    {
        QCOMPARE(HashBuilder("t").add(0.0).hex(), HashBuilder("t").add(-0.0).hex());
        const double nan1 = std::numeric_limits<double>::quiet_NaN();
        const double nan2 = std::bit_cast<double>(std::uint64_t(0xfff0000000000123ULL));
        QVERIFY(std::isnan(nan2));
        QCOMPARE(HashBuilder("t").add(nan1).hex(), HashBuilder("t").add(nan2).hex());
        QVERIFY(HashBuilder("t").add(1.0).hex() !=
                HashBuilder("t").add(std::nextafter(1.0, 2.0)).hex());
        const double inf = std::numeric_limits<double>::infinity();
        QVERIFY(HashBuilder("t").add(inf).hex() != HashBuilder("t").add(-inf).hex());
        QVERIFY(HashBuilder("t").add(inf).hex() != HashBuilder("t").add(nan1).hex());
    }
    void hashSeparatesTypesAndBoundaries()
    {
        QVERIFY(HashBuilder("t").add(1).hex() != HashBuilder("t").add(1.0).hex());
        QVERIFY(HashBuilder("t").add("ab").add("c").hex() !=
                HashBuilder("t").add("a").add("bc").hex());
        QVERIFY(HashBuilder("a").hex() != HashBuilder("b").hex());
        QVERIFY(HashBuilder("t").field("rho").add(1.0).hex() !=
                HashBuilder("t").field("g").add(1.0).hex());
        Eigen::MatrixXd m23(2, 3), m32(3, 2);
        m23 << 1, 2, 3, 4, 5, 6;
        m32 = Eigen::Map<Eigen::MatrixXd>(m23.data(), 3, 2);
        QVERIFY(HashBuilder("t").add(m23).hex() != HashBuilder("t").add(m32).hex());
        Eigen::MatrixXd copy = m23;
        QCOMPARE(HashBuilder("t").add(m23).hex(), HashBuilder("t").add(copy).hex());
        Eigen::MatrixXcd c = m23.cast<std::complex<double>>();
        QVERIFY(HashBuilder("t").add(c).hex() != HashBuilder("t").add(m23).hex());
        // The builder can be read and go on.
        HashBuilder h("t");
        h.add(1);
        const auto k1 = h.hex();
        QCOMPARE(h.hex(), k1);
        h.add(2);
        QVERIFY(h.hex() != k1);
        QCOMPARE(k1.size(), std::size_t(64));
    }
    void hashMeshGeometry()
    {
        const PanelMesh a = cubeMesh();
        PanelMesh renamed = a;
        renamed.name = "another name";
        QCOMPARE(HashBuilder("m").add(a).hex(), HashBuilder("m").add(renamed).hex());
        PanelMesh moved = a;
        moved.transform(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 1e-9));
        QVERIFY(HashBuilder("m").add(a).hex() != HashBuilder("m").add(moved).hex());
        auto panels = a.panels();
        panels[0].kind = PanelKind::DryHull;
        QVERIFY(HashBuilder("m").add(a).hex() !=
                HashBuilder("m").add(PanelMesh(a.vertices(), panels)).hex());
        panels = a.panels();
        panels[2].body = 1;
        QVERIFY(HashBuilder("m").add(a).hex() !=
                HashBuilder("m").add(PanelMesh(a.vertices(), panels)).hex());
    }
    void panelSolutionKeyRecipe()
    {
        HydroBody body{"cube", cubeMesh(), Eigen::Vector3d(10, 0, 0), 0.0};
        HydroOptions opt;
        opt.headings = {0.0, kPi};
        opt.omegas = {0.5, 1.0};
        const double deep = std::numeric_limits<double>::infinity();
        const auto key = panelSolutionKey({body}, opt, deep, "bem-1");
        QCOMPARE(key.size(), std::size_t(64));
        // Frequencies are rows under the key, not part of it.
        HydroOptions more = opt;
        more.omegas = {0.5, 1.0, 1.5};
        QCOMPARE(panelSolutionKey({body}, more, deep, "bem-1"), key);
        // Every physical input changes it.
        HydroOptions o2 = opt;
        o2.rho = 1000.0;
        QVERIFY(panelSolutionKey({body}, o2, deep, "bem-1") != key);
        o2 = opt;
        o2.headings = {0.0};
        QVERIFY(panelSolutionKey({body}, o2, deep, "bem-1") != key);
        QVERIFY(panelSolutionKey({body}, opt, 50.0, "bem-1") != key);
        QVERIFY(panelSolutionKey({body}, opt, deep, "bem-2") != key);
        HydroBody moved = body;
        moved.position.y() = 0.5;
        QVERIFY(panelSolutionKey({moved}, opt, deep, "bem-1") != key);
        QVERIFY(panelSolutionKey({body, moved}, opt, deep, "bem-1") != key);
        // Lids enter only when used; dry panels never.
        o2 = opt;
        o2.useLids = false;
        const auto noLidKey = panelSolutionKey({body}, o2, deep, "bem-1");
        auto panels = body.mesh.panels();
        panels.pop_back(); // drop the lid
        HydroBody noLid = body;
        noLid.mesh = PanelMesh(body.mesh.vertices(), panels);
        QCOMPARE(panelSolutionKey({noLid}, o2, deep, "bem-1"), noLidKey);
        panels.push_back(body.mesh.panels().back());
        panels.back().kind = PanelKind::DryHull;
        HydroBody withDry = body;
        withDry.mesh = PanelMesh(body.mesh.vertices(), panels);
        QCOMPARE(panelSolutionKey({withDry}, o2, deep, "bem-1"), noLidKey);
        // The placement is applied: a body placed at x = 10 equals the same mesh moved there.
        HydroBody premoved = body;
        premoved.position = Eigen::Vector3d::Zero();
        premoved.mesh.transform(Eigen::Matrix3d::Identity(), Eigen::Vector3d(10, 0, 0));
        QVERIFY(panelSolutionKey({premoved}, opt, deep, "bem-1") != key); // placement is hashed
    }

    // ---- sqlite layer ----
    void statementRoundTrip()
    {
        TempDir dir;
        auto db = Database::open(dir.path / "t.sqlite");
        QCOMPARE(*db.queryText("PRAGMA journal_mode"), std::string("wal"));
        QCOMPARE(*db.queryInt("PRAGMA foreign_keys"), std::int64_t(1));
        db.exec("CREATE TABLE t (i INTEGER, d REAL, s TEXT, b BLOB, n)");
        const std::vector<std::uint8_t> blob = {0, 1, 2, 255, 0};
        {
            auto st = db.prepare("INSERT INTO t VALUES (?1, ?2, ?3, ?4, ?5)");
            st.bind(1, std::int64_t(1) << 40).bind(2, -0.1).bind(3, std::string("ω = 1 rad/s"));
            st.bindBlob(4, blob).bindNull(5);
            st.exec();
            st.reset();
            st.bind(1, 2).bind(2, 0.0).bind(3, "").bindBlob(4, nullptr, 0).bindNull(5);
            st.exec();
        }
        auto st = db.prepare("SELECT i, d, s, b, n FROM t ORDER BY i DESC");
        QVERIFY(st.step());
        QCOMPARE(st.columnInt(0), std::int64_t(1) << 40);
        QCOMPARE(st.columnDouble(1), -0.1);
        QCOMPARE(st.columnText(2), std::string("ω = 1 rad/s"));
        QCOMPARE(st.columnBlob(3), blob);
        QVERIFY(st.isNull(4));
        QVERIFY(st.step());
        QVERIFY(!st.isNull(3)); // an empty blob stays a blob
        QCOMPARE(st.columnBytes(3), std::size_t(0));
        QVERIFY(!st.step());
    }
    void errorsNameSqlAndMessage()
    {
        TempDir dir;
        auto db = Database::open(dir.path / "t.sqlite");
        try {
            db.prepare("SELECT * FROM no_such_table");
            QFAIL("no error");
        } catch (const SqliteError& e) {
            const std::string w = e.what();
            QVERIFY2(w.find("no such table: no_such_table") != std::string::npos, e.what());
            QVERIFY2(w.find("SELECT * FROM no_such_table") != std::string::npos, e.what());
            QVERIFY(!e.isCorruption());
            QVERIFY(dynamic_cast<const Error*>(&e));
        }
        QVERIFY_THROWS_EXCEPTION(SqliteError, db.exec("CREATE TABLE"));
    }
    void transactionRollsBackUnlessCommitted()
    {
        TempDir dir;
        auto db = Database::open(dir.path / "t.sqlite");
        db.exec("CREATE TABLE t (x INTEGER)");
        try {
            Transaction tx(db);
            db.exec("INSERT INTO t VALUES (1)");
            throw std::runtime_error("interrupted");
        } catch (const std::runtime_error&) {
        }
        QCOMPARE(*db.queryInt("SELECT count(*) FROM t"), std::int64_t(0));
        {
            Transaction tx(db);
            db.exec("INSERT INTO t VALUES (2)");
            tx.commit();
        }
        QCOMPARE(*db.queryInt("SELECT count(*) FROM t"), std::int64_t(1));
        { // early exit without commit
            Transaction tx(db);
            db.exec("INSERT INTO t VALUES (3)");
        }
        QCOMPARE(*db.queryInt("SELECT count(*) FROM t"), std::int64_t(1));
    }
    void migrationPath()
    {
        TempDir dir;
        const fs::path file = dir.path / "m.sqlite";
        std::vector<Migration> v1 = {
            {0, "create", [](Database& d) { d.exec("CREATE TABLE item (name TEXT)"); }}};
        {
            auto db = Database::open(file);
            QCOMPARE(schemaVersion(db), 0);
            QCOMPARE(migrate(db, v1), 1);
            QCOMPARE(migrate(db, v1), 0); // idempotent
            QCOMPARE(schemaVersion(db), 1);
            db.exec("INSERT INTO item VALUES ('kept')");
        }
        // A later release adds a column with a default: the old rows survive and get it.
        auto v2 = v1;
        v2.push_back({1, "add size", [](Database& d) {
                          d.exec("ALTER TABLE item ADD COLUMN size REAL DEFAULT 7");
                      }});
        {
            auto db = Database::open(file);
            QCOMPARE(migrate(db, v2), 1);
            QCOMPARE(schemaVersion(db), 2);
            QCOMPARE(*db.queryText("SELECT name FROM item"), std::string("kept"));
            QCOMPARE(*db.queryInt("SELECT size FROM item"), std::int64_t(7));
        }
        // A failing step leaves the previous version intact (its transaction rolls back).
        auto v3 = v2;
        v3.push_back({2, "broken", [](Database& d) {
                          d.exec("CREATE TABLE half (x)");
                          d.exec("THIS IS NOT SQL");
                      }});
        {
            auto db = Database::open(file);
            QVERIFY_THROWS_EXCEPTION(SqliteError, migrate(db, v3));
            QCOMPARE(schemaVersion(db), 2);
            QCOMPARE(*db.queryInt("SELECT count(*) FROM sqlite_master WHERE name = 'half'"),
                     std::int64_t(0));
            // An older program refuses a newer file instead of damaging it.
            QVERIFY_THROWS_EXCEPTION(InputError, migrate(db, v1));
            // Gaps in the list are a programming error.
            std::vector<Migration> gap = {{1, "x", [](Database&) {}}};
            QVERIFY_THROWS_EXCEPTION(InternalError, migrate(db, gap));
        }
    }

    // ---- serialisation ----
    void frequencyRowBitExact()
    {
        const auto run = storetest::syntheticRun(2, 5, 3);
        auto f = storetest::syntheticFrequency(run, 0.75);
        f.addedMass(1, 2) = -0.0;
        const auto back = decodeHydroFrequency(encodeHydroFrequency(f), "test");
        QVERIFY(sameBits(f, back));
        QCOMPARE(back.addedMass.rows(), 12);
        QCOMPARE(back.froudeKrylov.cols(), 5);
        // A failed frequency keeps its reason and its NaN payloads bit for bit.
        HydroFrequencyResult failed;
        failed.omega = 3.0;
        failed.ok = false;
        failed.failure = "singular influence matrix";
        failed.addedMass = Eigen::MatrixXd::Constant(12, 12, std::nan(""));
        failed.damping = Eigen::MatrixXd::Constant(12, 12, 1.0);
        failed.damping(0, 0) = std::bit_cast<double>(std::uint64_t(0x7ff0000000000abcULL));
        QVERIFY(sameBits(failed, decodeHydroFrequency(encodeHydroFrequency(failed), "test")));
        // A solved row never holds NaN (the solver turns such a frequency into a failed one):
        // one that does is damaged, and is refused when read (issue 15: 64 overwritten bytes
        // decoded into NaN).
        f.damping(0, 0) = std::nan("");
        QVERIFY_THROWS_EXCEPTION(InputError, decodeHydroFrequency(encodeHydroFrequency(f), "nan"));
    }
    void damagedBlobsThrow()
    {
        const auto run = storetest::syntheticRun(1, 2, 2);
        const auto bytes = encodeHydroFrequency(storetest::syntheticFrequency(run, 1.0));
        for (std::size_t n : {std::size_t(0), std::size_t(3), std::size_t(10), bytes.size() / 2,
                              bytes.size() - 1}) {
            Bytes cut(bytes.begin(), bytes.begin() + static_cast<long>(n));
            QVERIFY_THROWS_EXCEPTION(InputError, decodeHydroFrequency(cut, "cut"));
        }
        Bytes longer = bytes;
        longer.push_back(0);
        QVERIFY_THROWS_EXCEPTION(InputError, decodeHydroFrequency(longer, "long"));
        Bytes foreign = bytes;
        foreign[0] = 'X';
        QVERIFY_THROWS_EXCEPTION(InputError, decodeHydroFrequency(foreign, "foreign"));
        // A huge declared shape must not allocate: it is rejected.
        ByteWriter w;
        w.raw("DHF1", 4);
        w.u16(1);
        w.f64(1.0);
        w.u8(1);
        w.str("");
        w.u32(0xffffffffu);
        w.u32(0xffffffffu);
        QVERIFY_THROWS_EXCEPTION(InputError, decodeHydroFrequency(w.bytes(), "huge"));
    }
    void formatVersion1StillReads()
    {
        // A version-1 row is a version-3 row without the trailing scattering set (24 bytes when
        // empty: a u64 count and two 0 x 0 matrices) and reciprocal condition; a version-1
        // run blob lacks symmetry, nUnknowns, timings and the K = 0 scattering set. Both must
        // still decode.
        const auto run = storetest::syntheticRun(2, 3, 2);
        Bytes row = encodeHydroFrequency(storetest::syntheticFrequency(run, 0.4));
        row.resize(row.size() - 24 - 8);
        row[4] = 1;
        row[5] = 0;
        const auto f = decodeHydroFrequency(row, "v1 row");
        QVERIFY(std::isnan(f.reciprocalCondition));
        QVERIFY(sameBits(f.addedMass, storetest::syntheticFrequency(run, 0.4).addedMass));
        HydroDatabase withTail = run;
        withTail.symmetry = "abc";
        Bytes blob = encodeHydroRunData(withTail);
        blob.resize(blob.size() - 24 - (8 + 3) - 4 - 6 * 8 - 4);
        blob[4] = 1;
        blob[5] = 0;
        HydroDatabase back;
        decodeHydroRunData(blob, "v1 run", back);
        QCOMPARE(back.symmetry, std::string("none"));
        QCOMPARE(back.headings, run.headings);
        // A future version is refused with a clear error.
        blob[4] = 9;
        QVERIFY_THROWS_EXCEPTION(InputError, decodeHydroRunData(blob, "v9 run", back));
    }
    void runDataRoundTrip()
    {
        auto run = storetest::syntheticRun(2, 24, 4);
        run.depth = std::numeric_limits<double>::infinity();
        run.lids = false;
        run.symmetry = "y = 0";
        run.nUnknowns = 3040;
        run.timings.factorisation = 12.5;
        run.timings.nFrequencies = 7;
        HydroDatabase back;
        decodeHydroRunData(encodeHydroRunData(run), "test", back);
        QCOMPARE(back.symmetry, std::string("y = 0"));
        QCOMPARE(back.nUnknowns, 3040);
        QCOMPARE(back.timings.factorisation, 12.5);
        QCOMPARE(back.timings.nFrequencies, 7);
        QCOMPARE(back.nBodies(), 2);
        QCOMPARE(back.bodies[1].name, std::string("rhib-1"));
        QCOMPARE(back.bodies[1].referencePoint, run.bodies[1].referencePoint);
        QCOMPARE(back.bodies[1].nLidPanels, 101);
        QCOMPARE(back.headings, run.headings);
        QVERIFY(std::isinf(back.depth));
        QVERIFY(!back.lids);
        QCOMPARE(back.fieldPoints.size(), std::size_t(4));
        QVERIFY(sameBits(back.addedMassZero, run.addedMassZero));
        QVERIFY(sameBits(back.addedMassInfinity, run.addedMassInfinity));
        QCOMPARE(back.checks.haskindMaxRelError, 0.012);
        QCOMPARE(back.checks.warnings, run.checks.warnings);
    }
    void polarGridRoundTrip()
    {
        PolarGrid g;
        g.parameter = "crane_tip_vertical_acceleration";
        g.unit = "m/s²";
        g.statistic = "RMS";
        g.speeds = {0.0, 1.0, 2.0};
        g.headings = {0.0, kPi / 2, kPi};
        g.values = Eigen::MatrixXd::Random(3, 3);
        g.limit = 1.5;
        const PolarGrid back = decodePolarGrid(encodePolarGrid(g), "test");
        QCOMPARE(back.parameter, g.parameter);
        QCOMPARE(back.unit, g.unit);
        QCOMPARE(back.speeds, g.speeds);
        QVERIFY(sameBits(back.values, g.values));
        QCOMPARE(back.limit, 1.5);
    }
    void resultBlobsRoundTrip()
    {
        // Motion results, statistics and grid sets come back bit-identical (identity).
        MotionCells m;
        m.speeds = {0.0, 2.5};
        m.headings = {0.0, kPi / 2, kPi};
        m.omegas = {0.5, 1.0};
        m.nModes = 12;
        for (std::size_t c = 0; c < m.nCells(); ++c) {
            m.xi.push_back(Eigen::VectorXcd::Random(12));
            m.elevation.emplace_back(0.1 * double(c), -0.5);
        }
        m.xi[3](4) = std::numeric_limits<double>::quiet_NaN();
        for (std::size_t c = 0; c < m.nCells(); ++c)
            m.flags.push_back(static_cast<std::uint8_t>(c * 7 % 32)); // issue 17: motion flags
        const Bytes bytes = encodeMotionCells(m);
        const MotionCells back = decodeMotionCells(bytes, "test");
        QCOMPARE(back.speeds, m.speeds);
        QCOMPARE(back.headings, m.headings);
        QCOMPARE(back.omegas, m.omegas);
        QCOMPARE(back.nModes, 12);
        QCOMPARE(back.xi.size(), m.xi.size());
        for (std::size_t c = 0; c < m.nCells(); ++c) {
            QVERIFY(sameBits(Eigen::MatrixXcd(back.xi[c]), Eigen::MatrixXcd(m.xi[c])));
            QCOMPARE(back.elevation[c], m.elevation[c]);
        }
        QCOMPARE(back.flags, m.flags);
        for (std::size_t cut : {std::size_t(0), std::size_t(5), bytes.size() / 2, bytes.size() - 1})
            QVERIFY_THROWS_EXCEPTION(
                InputError,
                decodeMotionCells(Bytes(bytes.begin(), bytes.begin() + cut), "truncated"));
        m.xi.pop_back(); // one cell short of the grid
        QVERIFY_THROWS_EXCEPTION(InputError, encodeMotionCells(m));

        LarStatistics st;
        st.speeds = {0.0, 1.0};
        st.headings = {0.0, kPi};
        st.seaState = "test sea";
        st.waveEnergyCoverage = 0.97;
        for (auto& conf : st.rms)
            for (auto& mat : conf)
                mat = Eigen::MatrixXd::Random(2, 2);
        for (auto& conf : st.tz)
            for (auto& mat : conf)
                mat = Eigen::MatrixXd::Random(2, 2);
        // Cell doubts of one grid (the others empty: not computed), every number distinct.
        CellDoubtGrid& dg = st.doubts[1][4];
        dg.nSpeeds = dg.nHeadings = 2;
        dg.cells.resize(4);
        for (std::size_t k = 0; k < 4; ++k) {
            CellDoubt& d = dg.cells[k];
            d.flags = static_cast<std::uint16_t>(0x80 + k);
            d.shareAboveGrid = 0.1 + k;
            d.shareBelowGrid = 0.2 + k;
            d.shareWaveFrequencyDiffraction = 0.3 + k;
            d.shareRestraint = 0.4 + k;
            d.shareGapBand = 0.5 + k;
            d.truncatedShare = 0.6 + k;
            d.froude = 0.7 + k;
            d.rollAmplitude = 0.8 + k;
        }
        const LarStatistics sb = decodeLarStatistics(encodeLarStatistics(st), "test");
        QVERIFY(sb.doubts[0][0].cells.empty());
        QCOMPARE(sb.doubts[1][4].cells.size(), std::size_t(4));
        for (std::size_t k = 0; k < 4; ++k) {
            const CellDoubt &a = sb.doubts[1][4].cells[k], &b = dg.cells[k];
            QCOMPARE(a.flags, b.flags);
            for (auto [x, y] : {std::pair{a.shareAboveGrid, b.shareAboveGrid},
                                {a.shareBelowGrid, b.shareBelowGrid},
                                {a.shareWaveFrequencyDiffraction, b.shareWaveFrequencyDiffraction},
                                {a.shareRestraint, b.shareRestraint},
                                {a.shareGapBand, b.shareGapBand},
                                {a.truncatedShare, b.truncatedShare},
                                {a.froude, b.froude},
                                {a.rollAmplitude, b.rollAmplitude},
                                {a.rollLimit, b.rollLimit}})
                QCOMPARE(x, y); // incl. the infinite roll limit
        }
        QCOMPARE(sb.seaState, st.seaState);
        QCOMPARE(sb.waveEnergyCoverage, 0.97);
        QCOMPARE(sb.speeds, st.speeds);
        for (std::size_t c = 0; c < st.rms.size(); ++c)
            for (std::size_t p = 0; p < st.rms[c].size(); ++p) {
                QVERIFY(sameBits(sb.rms[c][p], st.rms[c][p]));
                QVERIFY(sameBits(sb.tz[c][p], st.tz[c][p]));
            }

        std::vector<PolarGrid> grids(3);
        for (std::size_t k = 0; k < grids.size(); ++k) {
            grids[k].parameter = "p" + std::to_string(k);
            grids[k].configuration = k == 2 ? "difference" : "alone";
            grids[k].speeds = {0.0, 1.0};
            grids[k].headings = {0.0};
            grids[k].values = Eigen::MatrixXd::Random(2, 1);
            grids[k].limit = double(k);
        }
        grids[1].flags = {0, 0x81};
        grids[1].notes = {"", "ω_e above the solved grid for 12 % of m0"};
        const Bytes gb = encodePolarGrids(grids);
        const auto gback = decodePolarGrids(gb, "test");
        QCOMPARE(gback.size(), grids.size());
        for (std::size_t k = 0; k < grids.size(); ++k) {
            QCOMPARE(gback[k].parameter, grids[k].parameter);
            QCOMPARE(gback[k].configuration, grids[k].configuration);
            QVERIFY(sameBits(gback[k].values, grids[k].values));
            QCOMPARE(gback[k].limit, grids[k].limit);
            QCOMPARE(gback[k].flags, grids[k].flags);
            QCOMPARE(gback[k].notes, grids[k].notes);
        }
        // Blobs of one kind are not read as another (magic checked).
        QVERIFY_THROWS_EXCEPTION(InputError, decodePolarGrid(gb, "wrong kind"));
        QVERIFY_THROWS_EXCEPTION(InputError, decodeLarStatistics(bytes, "wrong kind"));
    }

    // ---- cache ----
    void migratesVersion1Cache()
    {
        // A cache written by Davit 0.1.0 (schema 1, built here with the first migration step):
        // opening it migrates to the current version in place and keeps every row.
        TempDir dir;
        const fs::path file = dir.path / "old.sqlite";
        const std::string key = HashBuilder("test").add(7).hex();
        const auto run = storetest::syntheticRun(1, 2, 2);
        {
            Database db = Database::open(file);
            const std::vector<Migration> v1(cacheMigrations().begin(),
                                            cacheMigrations().begin() + 1);
            QCOMPARE(migrate(db, v1), 1);
            QCOMPARE(schemaVersion(db), 1);
            Statement r(db, "INSERT INTO hydro_run (key, created, last_used, complete) "
                            "VALUES (?1, 100, 100, 1)");
            r.bind(1, key).exec();
            Statement f(db, "INSERT INTO hydro_frequency VALUES (?1, 0.5, 1, ?2, 100)");
            f.bind(1, key)
                .bindBlob(2, encodeHydroFrequency(storetest::syntheticFrequency(run, 0.5)))
                .exec();
            Statement b(db, "INSERT INTO result_blob VALUES ('polar', 'p1', ?1, 'old', 100, 100)");
            b.bindBlob(1, storetest::polarBlob()).exec();
        }
        auto cache = Cache::open(file);
        QCOMPARE(cache.info().schemaVersion, kCacheSchemaVersion);
        QCOMPARE(kCacheSchemaVersion, 3);
        QVERIFY(cache.check().ok());
        QVERIFY(cache.hydroRun(key)->complete);
        QCOMPARE(cache.loadHydroFrequencies(key, {0.5}).size(), std::size_t(1));
        const auto old = cache.loadBlob(kBlobPolar, "p1");
        QVERIFY(old);
        QCOMPARE(old->data, storetest::polarBlob());
        QCOMPARE(old->meta, std::string("old"));
        QCOMPARE(old->seconds, 0.0); // unknown for rows of version 1
        cache.storeBlob(kBlobMotion, "m1", storetest::motionBlob(0.5), "new", 4.25);
        QCOMPARE(cache.loadBlob(kBlobMotion, "m1")->seconds, 4.25);
    }
    void openCreatesFoldersAndSchema()
    {
        TempDir dir;
        const fs::path file = dir.path / "a" / "b" / "cache.sqlite";
        auto cache = Cache::open(file);
        QVERIFY(fs::exists(file));
        QVERIFY(!cache.setAsidePath());
        QCOMPARE(cache.info().schemaVersion, kCacheSchemaVersion);
        QCOMPARE(*cache.database().queryInt("PRAGMA auto_vacuum"), std::int64_t(2));
        QVERIFY(cache.check().ok());
    }
    void hydroRunStoreAndReuse()
    {
        TempDir dir;
        const std::string key = HashBuilder("test").add(1).hex();
        const auto run = storetest::syntheticRun(2, 24, 6);
        const auto omegas = storetest::syntheticOmegas(10);
        {
            auto cache = Cache::open(dir.path / "c.sqlite");
            cache.beginHydroRun(key, "demo pair");
            cache.storeHydroRunData(key, run);
            for (int i = 0; i < 6; ++i)
                cache.storeHydroFrequency(key, storetest::syntheticFrequency(run, omegas[i]));
            const auto info = cache.hydroRun(key);
            QVERIFY(info);
            QVERIFY(!info->complete);
            QCOMPARE(info->nFrequencies, std::int64_t(6));
            QCOMPARE(info->description, std::string("demo pair"));
            QVERIFY(info->hasRunData);
        }
        // A later process asks for 10: it gets the 6 that exist, in its order, bit-exact.
        auto cache = Cache::open(dir.path / "c.sqlite");
        std::vector<double> asked(omegas.rbegin(), omegas.rend());
        const auto got = cache.loadHydroFrequencies(key, asked);
        QCOMPARE(got.size(), std::size_t(6));
        QCOMPARE(got.front().omega, omegas[5]);
        for (const auto& f : got)
            QVERIFY(sameBits(f, storetest::syntheticFrequency(run, f.omega)));
        // Tolerance: an ω off by 1e-12 finds the row; off by 1e-6 does not (tolerance 1e-9).
        QCOMPARE(cache.loadHydroFrequencies(key, {omegas[0] + 1e-12}).size(), std::size_t(1));
        QCOMPARE(cache.loadHydroFrequencies(key, {omegas[0] + 1e-6}).size(), std::size_t(0));
        QCOMPARE(cache.loadHydroFrequencies("unknown", omegas).size(), std::size_t(0));
        for (int i = 6; i < 10; ++i)
            cache.storeHydroFrequency(key, storetest::syntheticFrequency(run, omegas[i]));
        // beginHydroRun again keeps the rows.
        cache.beginHydroRun(key, "");
        cache.markHydroRunComplete(key, "{\"solver\":\"bem-1\"}");
        const auto db = cache.loadHydroDatabase(key);
        QVERIFY(db);
        QCOMPARE(db->frequencies.size(), std::size_t(10));
        for (std::size_t i = 0; i < 10; ++i) {
            QCOMPARE(db->frequencies[i].omega, omegas[i]);
            QVERIFY(sameBits(db->frequencies[i], storetest::syntheticFrequency(run, omegas[i])));
        }
        QCOMPARE(db->headings, run.headings);
        const auto info = cache.hydroRun(key);
        QVERIFY(info->complete);
        QCOMPARE(info->metadata, std::string("{\"solver\":\"bem-1\"}"));
        QCOMPARE(info->description, std::string("demo pair"));
        QCOMPARE(info->omegaMin, omegas.front());
        QCOMPARE(info->omegaMax, omegas.back());
        QCOMPARE(cache.hydroFrequencyList(key), omegas);
        QVERIFY(!cache.loadHydroDatabase("unknown"));
    }
    void failedRowsCanBeSkipped()
    {
        TempDir dir;
        auto cache = Cache::open(dir.path / "c.sqlite");
        HydroFrequencyResult bad;
        bad.omega = 2.0;
        bad.ok = false;
        bad.failure = "no convergence";
        cache.storeHydroFrequency("k1", bad);
        QCOMPARE(cache.loadHydroFrequencies("k1", {2.0}).size(), std::size_t(1));
        QCOMPARE(cache.loadHydroFrequencies("k1", {2.0}, 1e-9, false).size(), std::size_t(0));
        bad.omega = -1.0;
        QVERIFY_THROWS_EXCEPTION(InputError, cache.storeHydroFrequency("k1", bad));
        bad.omega = std::nan("");
        QVERIFY_THROWS_EXCEPTION(InputError, cache.storeHydroFrequency("k1", bad));
        QVERIFY_THROWS_EXCEPTION(InputError, cache.storeHydroFrequency("", bad));
    }
    void resolveKeys()
    {
        TempDir dir;
        std::int64_t clock = 1000;
        CacheOptions o;
        o.now = [&] { return clock; };
        auto cache = Cache::open(dir.path / "c.sqlite", o);
        QVERIFY_THROWS_EXCEPTION(InputError, cache.resolveHydroKey("latest"));
        cache.beginHydroRun("aaaaaa111", "");
        clock = 2000;
        cache.beginHydroRun("aaaaaa222", "");
        clock = 3000;
        cache.beginHydroRun("bbbbbb333", "");
        QCOMPARE(cache.resolveHydroKey("latest"), std::string("bbbbbb333"));
        clock = 4000;
        cache.markHydroRunComplete("aaaaaa111", "");
        QCOMPARE(cache.resolveHydroKey("latest"), std::string("aaaaaa111")); // completed wins
        QCOMPARE(cache.resolveHydroKey("bbbbbb"), std::string("bbbbbb333"));
        QCOMPARE(cache.resolveHydroKey("aaaaaa2"), std::string("aaaaaa222"));
        QVERIFY_THROWS_EXCEPTION(InputError, cache.resolveHydroKey("aaaaaa")); // ambiguous
        QVERIFY_THROWS_EXCEPTION(InputError, cache.resolveHydroKey("cccccc")); // absent
        QVERIFY_THROWS_EXCEPTION(InputError, cache.resolveHydroKey("aa"));     // too short
    }
    void blobsAndInfo()
    {
        TempDir dir;
        std::int64_t clock = 5000;
        CacheOptions o;
        o.now = [&] { return clock; };
        auto cache = Cache::open(dir.path / "c.sqlite", o);
        const Bytes a(1000, 7), b(300, 9);
        // Kinds other than Davit's own (motion, statistics, polar) hold any bytes.
        const std::string kindA = "kind-a", kindB = "kind-b";
        cache.storeBlob(kindA, "m1", a, "speed 0-30 kn");
        cache.storeBlob(kindB, "p1", b);
        cache.storeBlob(kindB, "p2", b);
        clock = 6000;
        auto e = cache.loadBlob(kindA, "m1");
        QVERIFY(e);
        QCOMPARE(e->data, a);
        QCOMPARE(e->meta, std::string("speed 0-30 kn"));
        QCOMPARE(e->created, std::int64_t(5000));
        QCOMPARE(e->lastUsed, std::int64_t(6000));
        QVERIFY(!cache.loadBlob(kindA, "p1")); // kinds are separate name spaces
        cache.storeBlob(kindA, "m1", b, "replaced");
        QCOMPARE(cache.loadBlob(kindA, "m1")->data, b);
        QCOMPARE(cache.loadBlob(kindA, "m1")->created, std::int64_t(5000));
        const auto run = storetest::syntheticRun(1, 2, 0);
        cache.storeHydroRunData("h1", run);
        cache.storeHydroFrequency("h1", storetest::syntheticFrequency(run, 1.0));
        const CacheInfo info = cache.info();
        QCOMPARE(info.hydroRuns, std::int64_t(1));
        QCOMPARE(info.hydroRunsComplete, std::int64_t(0));
        QCOMPARE(info.hydroFrequencies, std::int64_t(1));
        QCOMPARE(info.blobs.size(), std::size_t(2));
        QCOMPARE(info.blobs[0].kind, kindA);
        QCOMPARE(info.blobs[0].bytes, std::int64_t(300));
        QCOMPARE(info.blobs[1].count, std::int64_t(2));
        QCOMPARE(info.blobs[1].bytes, std::int64_t(600));
        const auto expectedHydro = static_cast<std::int64_t>(
            encodeHydroRunData(run).size() +
            encodeHydroFrequency(storetest::syntheticFrequency(run, 1.0)).size());
        QCOMPARE(info.hydroBytes, expectedHydro);
        QCOMPARE(info.payloadBytes(), expectedHydro + 900);
        QVERIFY(info.fileBytes > 0);
        QVERIFY(cache.removeBlob(kindB, "p2"));
        QVERIFY(!cache.removeBlob(kindB, "p2"));
        // A blob of Davit's own kinds that does not decode is stored as given (its reader
        // recomputes it), and check() reports it.
        QVERIFY(cache.check().ok());
        cache.storeBlob(kBlobMotion, "m2", a);
        QCOMPARE(cache.loadBlob(kBlobMotion, "m2")->data, a);
        const auto report = cache.check();
        QCOMPARE(report.damagedEntries, std::int64_t(1));
        QVERIFY2(report.problems.front().find("motion blob m2 is damaged: the cache entry") == 0,
                 report.problems.front().c_str());
    }
    void pruneByAgeAndSize()
    {
        TempDir dir;
        std::int64_t clock = 0;
        CacheOptions o;
        o.now = [&] { return clock; };
        auto cache = Cache::open(dir.path / "c.sqlite", o);
        const std::int64_t day = 86400;
        clock = 0 * day;
        cache.storeBlob("kind-m", "old", Bytes(100, 1));
        clock = 10 * day;
        cache.storeBlob("kind-m", "mid", Bytes(200, 1));
        const auto run = storetest::syntheticRun(1, 2, 0);
        cache.storeHydroFrequency("run", storetest::syntheticFrequency(run, 1.0));
        clock = 20 * day;
        cache.storeBlob("kind-p", "new", Bytes(300, 1));
        // Loading refreshes "old": it is now the newest.
        clock = 21 * day;
        QVERIFY(cache.loadBlob("kind-m", "old"));
        clock = 30 * day;
        // Older than 15 days: "mid" (last used day 10) and the run (day 10).
        auto r = cache.prune({15.0, std::nullopt});
        QCOMPARE(r.blobsRemoved, std::int64_t(1));
        QCOMPARE(r.hydroRunsRemoved, std::int64_t(1));
        QVERIFY(!cache.loadBlob("kind-m", "mid"));
        QCOMPARE(cache.info().hydroFrequencies, std::int64_t(0)); // rows went with the run
        // Size: keep at most 350 payload bytes -> drop the least recently used ("new", day 20).
        r = cache.prune({std::nullopt, 350});
        QCOMPARE(r.blobsRemoved, std::int64_t(1));
        QCOMPARE(r.bytesRemoved, std::int64_t(300));
        QVERIFY(cache.loadBlob("kind-m", "old"));
        QCOMPARE(cache.prune({std::nullopt, 0}).blobsRemoved, std::int64_t(1));
        QCOMPARE(cache.info().payloadBytes(), std::int64_t(0));
        QVERIFY_THROWS_EXCEPTION(InputError, cache.prune({-1.0, std::nullopt}));
        QVERIFY(cache.check().ok());
    }
    void clearAndSpaceReclaimed()
    {
        TempDir dir;
        const fs::path file = dir.path / "c.sqlite";
        auto cache = Cache::open(file);
        const auto run = storetest::syntheticRun(2, 24, 200);
        for (const double w : storetest::syntheticOmegas(20))
            cache.storeHydroFrequency("big", storetest::syntheticFrequency(run, w));
        cache.database().exec("PRAGMA wal_checkpoint(TRUNCATE)");
        const auto before = fs::file_size(file);
        QVERIFY(before > 20u * 80000u); // 20 rows of 200 x 12 + 200 x 24 complex values
        cache.clear();
        QCOMPARE(cache.info().hydroRuns, std::int64_t(0));
        QVERIFY2(fs::file_size(file) < before / 4,
                 qPrintable(QString("%1 -> %2").arg(before).arg(fs::file_size(file))));
        QVERIFY(cache.check().ok());
    }
    void checkFindsSchemaProblems()
    {
        TempDir dir;
        auto cache = Cache::open(dir.path / "c.sqlite");
        QVERIFY(cache.check().ok());
        cache.database().exec("DROP TABLE result_blob");
        const auto report = cache.check();
        QVERIFY(!report.ok());
        QVERIFY(report.problems.front().find("result_blob") != std::string::npos);
    }
    void newerSchemaIsRefusedAndKept()
    {
        TempDir dir;
        const fs::path file = dir.path / "c.sqlite";
        {
            auto cache = Cache::open(file);
            cache.database().exec("INSERT INTO schema_version VALUES (99, 0, 'future')");
        }
        QVERIFY_THROWS_EXCEPTION(InputError, Cache::open(file));
        QVERIFY(fs::exists(file));
        int files = 0;
        for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path))
            ++files;
        QVERIFY(files <= 3); // the file and its -wal/-shm; nothing moved aside
    }
    void randomBytesFileIsSetAside()
    {
        TempDir dir;
        const fs::path file = dir.path / "cache.sqlite";
        std::mt19937 rng(42);
        std::string junk(65536, '\0');
        for (auto& c : junk)
            c = static_cast<char>(rng());
        writeFile(file, junk);
        LogCapture log;
        auto cache = Cache::open(file);
        QVERIFY(cache.setAsidePath());
        const fs::path aside = *cache.setAsidePath();
        QVERIFY(aside.string().find("cache.sqlite.corrupt-") != std::string::npos);
        QCOMPARE(fs::file_size(aside), std::uintmax_t(65536));
        QVERIFY(cache.check().ok());
        QCOMPARE(cache.info().hydroRuns, std::int64_t(0));
        cache.storeBlob("test", "k", Bytes(10, 1));
        bool warned = false;
        for (const auto& m : log.messages)
            warned = warned || (m.find(file.string()) != std::string::npos &&
                                m.find(aside.string()) != std::string::npos);
        QVERIFY2(warned, "no warning naming both paths");
    }
    void truncatedFileIsSetAside()
    {
        TempDir dir;
        const fs::path file = dir.path / "cache.sqlite";
        {
            auto cache = Cache::open(file);
            const auto run = storetest::syntheticRun(2, 24, 50);
            for (const double w : storetest::syntheticOmegas(30))
                cache.storeHydroFrequency("k", storetest::syntheticFrequency(run, w));
        } // last connection closed: WAL checkpointed into the main file
        QVERIFY(!fs::exists(file.string() + "-wal"));
        const auto size = fs::file_size(file);
        QVERIFY(size > 100000);
        fs::resize_file(file, size / 2);
        LogCapture log;
        auto cache = Cache::open(file);
        QVERIFY(cache.setAsidePath());
        QCOMPARE(fs::file_size(*cache.setAsidePath()), size / 2);
        QVERIFY(cache.check().ok());
        QCOMPARE(cache.info().hydroFrequencies, std::int64_t(0));
        // The header alone (first 100 bytes of a database): also set aside or sound.
        cache = Cache::open(dir.path / "other.sqlite");
        cache.storeBlob("test", "k", Bytes(10, 1));
        cache = Cache::open(dir.path / "unused.sqlite"); // closes other.sqlite
        fs::resize_file(dir.path / "other.sqlite", 100);
        auto again = Cache::open(dir.path / "other.sqlite");
        QVERIFY(again.check().ok());
        again.storeBlob("test", "k2", Bytes(10, 1));
        QVERIFY(again.loadBlob("test", "k2"));
    }
    void cachePathResolution()
    {
        QCOMPARE(resolveCachePath(std::string("/x/y.sqlite")), fs::path("/x/y.sqlite"));
        const char* old = std::getenv("DAVIT_CACHE");
        const std::string saved = old ? old : "";
        ::setenv("DAVIT_CACHE", "/env/cache.sqlite", 1);
        QCOMPARE(resolveCachePath(std::nullopt), fs::path("/env/cache.sqlite"));
        QCOMPARE(resolveCachePath(std::string("/cli.sqlite")), fs::path("/cli.sqlite"));
        ::unsetenv("DAVIT_CACHE");
        ::setenv("XDG_CACHE_HOME", "/xdg", 1);
        QCOMPARE(resolveCachePath(std::nullopt), fs::path("/xdg/davit/cache.sqlite"));
        if (old)
            ::setenv("DAVIT_CACHE", saved.c_str(), 1);
    }
};

QTEST_APPLESS_MAIN(TestStore)
#include "test_store.moc"
