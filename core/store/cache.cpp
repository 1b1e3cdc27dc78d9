#include "store/cache.h"

#include "base/error.h"
#include "base/log.h"
#include "base/paths.h"
#include "store/sqlite_db.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <map>
#include <set>
#include <system_error>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace davit::store {

namespace fs = std::filesystem;

namespace {

// ---- schema ---------------------------------------------------------------------------------

// Version 1. Timestamps are integer seconds since the epoch (UTC).
constexpr const char* kSchemaV1 = R"sql(
CREATE TABLE hydro_run (
    key         TEXT PRIMARY KEY NOT NULL,
    description TEXT NOT NULL DEFAULT '',
    created     INTEGER NOT NULL,
    last_used   INTEGER NOT NULL,
    complete    INTEGER NOT NULL DEFAULT 0,
    completed   INTEGER NOT NULL DEFAULT 0,
    metadata    TEXT NOT NULL DEFAULT '',
    run_data    BLOB
);
CREATE TABLE hydro_frequency (
    run_key TEXT NOT NULL REFERENCES hydro_run(key) ON DELETE CASCADE,
    omega   REAL NOT NULL,
    ok      INTEGER NOT NULL,
    data    BLOB NOT NULL,
    created INTEGER NOT NULL,
    PRIMARY KEY (run_key, omega)
);
CREATE TABLE result_blob (
    kind      TEXT NOT NULL,
    key       TEXT NOT NULL,
    data      BLOB NOT NULL,
    meta      TEXT NOT NULL DEFAULT '',
    created   INTEGER NOT NULL,
    last_used INTEGER NOT NULL,
    PRIMARY KEY (kind, key)
);
CREATE INDEX result_blob_last_used ON result_blob(last_used);
CREATE INDEX hydro_run_last_used ON hydro_run(last_used);
)sql";

// Version 2: result blobs (motion results, statistics, polar grids, cached by the study
// pipeline) record the seconds their computation took, so that a reuse can say what it saved;
// rows of version 1 get 0 (unknown). An index on kind serves db info and per-kind lookups.
constexpr const char* kSchemaV2 = R"sql(
ALTER TABLE result_blob ADD COLUMN seconds REAL NOT NULL DEFAULT 0;
CREATE INDEX result_blob_kind ON result_blob(kind);
)sql";

} // namespace

const std::vector<Migration>& cacheMigrations()
{
    static const std::vector<Migration> m = {
        {0, "hydro runs, frequency rows, result blobs", [](Database& db) { db.exec(kSchemaV1); }},
        {1, "compute time of result blobs", [](Database& db) { db.exec(kSchemaV2); }},
    };
    return m;
}

namespace {

// The tables and columns check() expects (in order).
const std::map<std::string, std::vector<std::string>>& expectedColumns()
{
    static const std::map<std::string, std::vector<std::string>> c = {
        {"hydro_run",
         {"key", "description", "created", "last_used", "complete", "completed", "metadata",
          "run_data"}},
        {"hydro_frequency", {"run_key", "omega", "ok", "data", "created"}},
        {"result_blob", {"kind", "key", "data", "meta", "created", "last_used", "seconds"}},
        {"schema_version", {"version", "applied", "description"}},
    };
    return c;
}

std::string utcStamp()
{
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y%m%dT%H%M%SZ", &tm);
    return buf;
}

fs::path sidecar(const fs::path& p, const char* suffix)
{
    return fs::path(p.string() + suffix);
}

/// Moves a damaged cache file and its WAL/SHM side files aside; returns the new main path.
fs::path setAside(const fs::path& path)
{
    fs::path target = sidecar(path, (".corrupt-" + utcStamp()).c_str());
    for (int n = 2; fs::exists(target); ++n)
        target = sidecar(path, (".corrupt-" + utcStamp() + "-" + std::to_string(n)).c_str());
    std::error_code ec;
    fs::rename(path, target, ec);
    if (ec)
        throw FileError(path.string(), 0,
                        "the cache file is damaged and cannot be moved aside to " +
                            target.string() + ": " + ec.message(),
                        "delete it by hand or use another cache file (--cache FILE)");
    for (const char* s : {"-wal", "-shm"}) {
        if (fs::exists(sidecar(path, s))) {
            fs::rename(sidecar(path, s), sidecar(target, s), ec);
            if (ec) // a stale side file must not be replayed into the fresh database
                fs::remove(sidecar(path, s), ec);
        }
    }
    return target;
}

/// An exclusive advisory lock (flock) on a side file, held while alive; best effort (a file
/// system without locks just runs without it).
class FileLock {
public:
    explicit FileLock(const fs::path& path)
    {
        m_fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (m_fd >= 0)
            ::flock(m_fd, LOCK_EX);
    }
    ~FileLock()
    {
        if (m_fd >= 0)
            ::close(m_fd); // releases the lock
    }
    FileLock(const FileLock&) = delete;
    FileLock& operator=(const FileLock&) = delete;

private:
    int m_fd = -1;
};

/// Opens and validates; throws SqliteError (corruption or not) or returns the problems of
/// quick_check (non-empty: damaged).
std::vector<std::string> openAndValidate(const fs::path& path, const CacheOptions& options,
                                         Database& db)
{
    OpenOptions o;
    o.busyTimeout = options.busyTimeout;
    o.incrementalAutoVacuum = true; // prune()/clear() can shrink the file while others read
    db = Database::open(path, o);
    // Reading the schema touches the header and page 1: a file that is not a database fails
    // here with SQLITE_NOTADB.
    db.queryInt("SELECT count(*) FROM sqlite_master");
    if (options.quickCheckOnOpen)
        return db.integrityProblems(false);
    return {};
}

std::int64_t sumColumn(Database& db, const char* sql)
{
    return db.queryInt(sql).value_or(0);
}

HydroRunInfo readRunInfo(Statement& st)
{
    HydroRunInfo r;
    r.key = st.columnText(0);
    r.description = st.columnText(1);
    r.created = st.columnInt(2);
    r.lastUsed = st.columnInt(3);
    r.complete = st.columnInt(4) != 0;
    r.completed = st.columnInt(5);
    r.metadata = st.columnText(6);
    r.hasRunData = !st.isNull(7);
    r.nFrequencies = st.columnInt(8);
    r.bytes = st.columnInt(9) + st.columnInt(7);
    r.omegaMin = st.columnDouble(10);
    r.omegaMax = st.columnDouble(11);
    return r;
}

constexpr const char* kRunInfoSelect =
    "SELECT r.key, r.description, r.created, r.last_used, r.complete, r.completed, r.metadata, "
    "length(r.run_data), count(f.omega), coalesce(sum(length(f.data)), 0), "
    "coalesce(min(f.omega), 0), coalesce(max(f.omega), 0) "
    "FROM hydro_run r LEFT JOIN hydro_frequency f ON f.run_key = r.key ";

std::string shortKey(std::string_view key)
{
    return std::string(key.substr(0, 12));
}

void requireKey(std::string_view key, const char* what)
{
    DAVIT_REQUIRE(!key.empty(), std::string("empty ") + what + " key", {}, "a content hash",
                  "build the key with store::HashBuilder");
}

} // namespace

std::int64_t CacheInfo::payloadBytes() const
{
    std::int64_t total = hydroBytes;
    for (const auto& b : blobs)
        total += b.bytes;
    return total;
}

fs::path resolveCachePath(const std::optional<std::string>& cacheOption)
{
    if (cacheOption && !cacheOption->empty())
        return fs::path(*cacheOption);
    return defaultCachePath(); // $DAVIT_CACHE, then XDG
}

// ---- open -----------------------------------------------------------------------------------

Cache::Cache() = default;
Cache::Cache(Cache&&) noexcept = default;
Cache& Cache::operator=(Cache&&) noexcept = default;
Cache::~Cache() = default;

Database& Cache::database()
{
    return *m_db;
}

std::int64_t Cache::now() const
{
    if (m_now)
        return m_now();
    return std::chrono::duration_cast<std::chrono::seconds>(
               std::chrono::system_clock::now().time_since_epoch())
        .count();
}

Cache Cache::open(const fs::path& path, const CacheOptions& options)
{
    Cache cache;
    cache.m_path = path;
    cache.m_now = options.now;
    cache.m_db = std::make_unique<Database>();

    if (path.has_parent_path()) {
        std::error_code ec;
        fs::create_directories(path.parent_path(), ec);
        if (ec)
            throw FileError(path.parent_path().string(), 0,
                            "cannot create the cache folder: " + ec.message(),
                            "choose a writable location with --cache FILE or DAVIT_CACHE");
    }
    if (fs::exists(path) && !fs::is_regular_file(path))
        throw FileError(path.string(), 0, "the cache path is not a regular file",
                        "give a file name with --cache FILE");

    const auto validate = [&]() -> std::string {
        try {
            const auto problems = openAndValidate(path, options, *cache.m_db);
            return problems.empty() ? std::string() : "quick_check failed: " + problems.front();
        } catch (const SqliteError& e) {
            if (!e.isCorruption())
                throw;
            return e.sqliteMessage();
        }
    };
    if (const std::string damage = validate(); !damage.empty()) {
        cache.m_db->close();
        // Two processes may find the same damaged file: the lock and the second look make sure
        // only the first moves it, and nobody moves the fresh cache that the first created.
        const FileLock lock(sidecar(path, ".lock"));
        if (const std::string again = validate(); !again.empty()) {
            cache.m_db->close();
            const fs::path aside = setAside(path);
            cache.m_setAside = aside;
            logWarning("the cache " + path.string() + " is damaged (" + again + "); moved it to " +
                       aside.string() + " and created a fresh cache");
            OpenOptions o;
            o.busyTimeout = options.busyTimeout;
            o.incrementalAutoVacuum = true;
            *cache.m_db = Database::open(path, o);
        }
        migrate(*cache.m_db, cacheMigrations());
        return cache;
    }
    migrate(*cache.m_db, cacheMigrations());
    return cache;
}

// ---- hydro runs -----------------------------------------------------------------------------

void Cache::ensureRun(std::string_view key, std::string_view description)
{
    Statement st(*m_db, "INSERT INTO hydro_run (key, description, created, last_used) "
                        "VALUES (?1, ?2, ?3, ?3) ON CONFLICT(key) DO UPDATE SET last_used = ?3, "
                        "description = CASE WHEN ?2 = '' THEN description ELSE ?2 END");
    st.bind(1, key).bind(2, description).bind(3, now());
    st.exec();
}

void Cache::beginHydroRun(std::string_view key, std::string_view description)
{
    requireKey(key, "hydro run");
    Transaction tx(*m_db);
    ensureRun(key, description);
    tx.commit();
}

void Cache::storeHydroRunData(std::string_view key, const HydroDatabase& database)
{
    requireKey(key, "hydro run");
    const Bytes bytes = encodeHydroRunData(database);
    Transaction tx(*m_db);
    ensureRun(key, {});
    Statement st(*m_db, "UPDATE hydro_run SET run_data = ?2 WHERE key = ?1");
    st.bind(1, key).bindBlob(2, bytes);
    st.exec();
    tx.commit();
}

void Cache::storeHydroFrequency(std::string_view key, const HydroFrequencyResult& result)
{
    requireKey(key, "hydro run");
    DAVIT_REQUIRE(std::isfinite(result.omega) && result.omega > 0.0,
                  "a hydro frequency row needs a positive wave frequency",
                  std::to_string(result.omega) + " rad/s", "> 0 rad/s",
                  "store only solved frequencies");
    const Bytes bytes = encodeHydroFrequency(result);
    Transaction tx(*m_db);
    ensureRun(key, {});
    Statement st(*m_db, "INSERT OR REPLACE INTO hydro_frequency (run_key, omega, ok, data, "
                        "created) VALUES (?1, ?2, ?3, ?4, ?5)");
    st.bind(1, key).bind(2, result.omega).bind(3, result.ok ? 1 : 0).bindBlob(4, bytes);
    st.bind(5, now());
    st.exec();
    tx.commit();
}

void Cache::touchRun(std::string_view key)
{
    // Refreshing last_used is bookkeeping for prune(): skip it when it was refreshed within the
    // last minute, and never fail a load because another writer holds the lock.
    try {
        const std::int64_t t = now();
        Statement st(*m_db, "UPDATE hydro_run SET last_used = ?2 WHERE key = ?1 AND "
                            "last_used < ?2 - 60");
        st.bind(1, key).bind(2, t);
        st.exec();
    } catch (const SqliteError& e) {
        if (!e.isBusy())
            throw;
        logDebug(std::string("cache: last-used time not refreshed: ") + e.what());
    }
}

std::vector<HydroFrequencyResult> Cache::loadHydroFrequencies(std::string_view key,
                                                              const std::vector<double>& omegas,
                                                              double tolerance, bool includeFailed)
{
    DAVIT_REQUIRE(tolerance >= 0.0 && std::isfinite(tolerance),
                  "frequency tolerance must be finite and >= 0", std::to_string(tolerance),
                  ">= 0 rad/s", "pass e.g. 1e-9");
    std::vector<HydroFrequencyResult> out;
    {
        Transaction tx(*m_db, Transaction::Mode::Deferred); // one consistent snapshot
        Statement st(*m_db, "SELECT omega, ok, data FROM hydro_frequency WHERE run_key = ?1 "
                            "AND omega BETWEEN ?2 AND ?3 ORDER BY abs(omega - ?4) LIMIT 1");
        for (const double w : omegas) {
            st.reset();
            st.bind(1, key).bind(2, w - tolerance).bind(3, w + tolerance).bind(4, w);
            if (!st.step())
                continue;
            if (!includeFailed && st.columnInt(1) == 0)
                continue;
            out.push_back(
                decodeHydroFrequency(st.columnBlob(2), "hydro row ω = " + std::to_string(w) +
                                                           " rad/s of run " + shortKey(key)));
        }
        st.reset();
        tx.commit();
    }
    if (!out.empty())
        touchRun(key);
    return out;
}

std::vector<double> Cache::hydroFrequencyList(std::string_view key)
{
    Statement st(*m_db, "SELECT omega FROM hydro_frequency WHERE run_key = ?1 ORDER BY omega");
    st.bind(1, key);
    std::vector<double> w;
    while (st.step())
        w.push_back(st.columnDouble(0));
    return w;
}

void Cache::markHydroRunComplete(std::string_view key, std::string_view metadata)
{
    requireKey(key, "hydro run");
    Transaction tx(*m_db);
    ensureRun(key, {});
    Statement st(*m_db, "UPDATE hydro_run SET complete = 1, completed = ?2, metadata = ?3 "
                        "WHERE key = ?1");
    st.bind(1, key).bind(2, now()).bind(3, metadata);
    st.exec();
    tx.commit();
}

std::optional<HydroDatabase> Cache::loadHydroDatabase(std::string_view key)
{
    HydroDatabase db;
    {
        Transaction tx(*m_db, Transaction::Mode::Deferred);
        Statement run(*m_db, "SELECT run_data FROM hydro_run WHERE key = ?1");
        run.bind(1, key);
        if (!run.step() || run.isNull(0))
            return std::nullopt;
        decodeHydroRunData(run.columnBlob(0), "run data of " + shortKey(key), db);
        Statement st(*m_db,
                     "SELECT omega, data FROM hydro_frequency WHERE run_key = ?1 ORDER BY omega");
        st.bind(1, key);
        while (st.step())
            db.frequencies.push_back(decodeHydroFrequency(
                st.columnBlob(1), "hydro row ω = " + std::to_string(st.columnDouble(0)) +
                                      " rad/s of run " + shortKey(key)));
        run.reset();
        st.reset();
        tx.commit();
    }
    touchRun(key);
    return db;
}

std::optional<HydroRunInfo> Cache::hydroRun(std::string_view key)
{
    Statement st(*m_db, std::string(kRunInfoSelect) + "WHERE r.key = ?1 GROUP BY r.key");
    st.bind(1, key);
    if (!st.step())
        return std::nullopt;
    return readRunInfo(st);
}

std::vector<HydroRunInfo> Cache::hydroRuns()
{
    Statement st(*m_db,
                 std::string(kRunInfoSelect) + "GROUP BY r.key ORDER BY r.last_used DESC, r.key");
    std::vector<HydroRunInfo> runs;
    while (st.step())
        runs.push_back(readRunInfo(st));
    return runs;
}

std::string Cache::resolveHydroKey(std::string_view keyOrPrefix)
{
    if (keyOrPrefix == "latest") {
        auto k = m_db->queryText("SELECT key FROM hydro_run ORDER BY complete DESC, "
                                 "completed DESC, created DESC, rowid DESC LIMIT 1");
        if (!k)
            throw InputError("the cache " + m_path.string() + " holds no hydrodynamic run", {}, {},
                             "compute one first (davit-cli run or db build)");
        return *k;
    }
    DAVIT_REQUIRE(keyOrPrefix.size() >= 6, "a run key prefix is too short",
                  std::string(keyOrPrefix), ">= 6 characters",
                  "give more of the key (see davit-cli db info)");
    Statement st(*m_db, "SELECT key FROM hydro_run WHERE substr(key, 1, ?2) = ?1 LIMIT 2");
    st.bind(1, keyOrPrefix).bind(2, static_cast<std::int64_t>(keyOrPrefix.size()));
    std::vector<std::string> found;
    while (st.step())
        found.push_back(st.columnText(0));
    if (found.empty())
        throw InputError("no hydrodynamic run with this key in " + m_path.string(),
                         std::string(keyOrPrefix), {}, "list the runs with davit-cli db info");
    if (found.size() > 1)
        throw InputError("the key prefix matches several runs", std::string(keyOrPrefix), {},
                         "give more characters of the key");
    return found.front();
}

bool Cache::removeHydroRun(std::string_view key)
{
    Transaction tx(*m_db);
    Statement st(*m_db, "DELETE FROM hydro_run WHERE key = ?1"); // rows follow (CASCADE)
    st.bind(1, key);
    st.exec();
    const bool removed = m_db->changes() > 0;
    tx.commit();
    return removed;
}

// ---- blobs ----------------------------------------------------------------------------------

void Cache::storeBlob(std::string_view kind, std::string_view key, const Bytes& data,
                      std::string_view meta, double seconds)
{
    requireKey(key, "blob");
    DAVIT_REQUIRE(!kind.empty(), "empty blob kind", {}, "e.g. \"motion\", \"polar\"",
                  "name the kind of result");
    Transaction tx(*m_db);
    Statement st(*m_db, "INSERT INTO result_blob (kind, key, data, meta, created, last_used, "
                        "seconds) VALUES (?1, ?2, ?3, ?4, ?5, ?5, ?6) ON CONFLICT(kind, key) DO "
                        "UPDATE SET data = excluded.data, meta = excluded.meta, "
                        "last_used = excluded.last_used, seconds = excluded.seconds");
    st.bind(1, kind).bind(2, key).bindBlob(3, data).bind(4, meta).bind(5, now());
    st.bind(6, std::isfinite(seconds) && seconds > 0.0 ? seconds : 0.0);
    st.exec();
    tx.commit();
}

std::optional<BlobEntry> Cache::loadBlob(std::string_view kind, std::string_view key)
{
    BlobEntry e;
    {
        Statement st(*m_db, "SELECT data, meta, created, last_used, seconds FROM result_blob "
                            "WHERE kind = ?1 AND key = ?2");
        st.bind(1, kind).bind(2, key);
        if (!st.step())
            return std::nullopt;
        e.kind = std::string(kind);
        e.key = std::string(key);
        e.data = st.columnBlob(0);
        e.meta = st.columnText(1);
        e.created = st.columnInt(2);
        e.lastUsed = st.columnInt(3);
        e.seconds = st.columnDouble(4);
    }
    try {
        const std::int64_t t = now();
        Statement up(*m_db, "UPDATE result_blob SET last_used = ?3 WHERE kind = ?1 AND "
                            "key = ?2 AND last_used < ?3 - 60");
        up.bind(1, kind).bind(2, key).bind(3, t);
        up.exec();
        if (m_db->changes() > 0)
            e.lastUsed = t;
    } catch (const SqliteError& err) {
        if (!err.isBusy())
            throw;
    }
    return e;
}

bool Cache::removeBlob(std::string_view kind, std::string_view key)
{
    Transaction tx(*m_db);
    Statement st(*m_db, "DELETE FROM result_blob WHERE kind = ?1 AND key = ?2");
    st.bind(1, kind).bind(2, key);
    st.exec();
    const bool removed = m_db->changes() > 0;
    tx.commit();
    return removed;
}

// ---- maintenance ----------------------------------------------------------------------------

CacheInfo Cache::info()
{
    CacheInfo info;
    info.path = m_path;
    Transaction tx(*m_db, Transaction::Mode::Deferred);
    info.schemaVersion = schemaVersion(*m_db);
    info.hydroRuns = sumColumn(*m_db, "SELECT count(*) FROM hydro_run");
    info.hydroRunsComplete = sumColumn(*m_db, "SELECT count(*) FROM hydro_run WHERE complete");
    info.hydroFrequencies = sumColumn(*m_db, "SELECT count(*) FROM hydro_frequency");
    info.hydroBytes =
        sumColumn(*m_db, "SELECT coalesce(sum(length(data)), 0) FROM hydro_frequency") +
        sumColumn(*m_db, "SELECT coalesce(sum(length(run_data)), 0) FROM hydro_run");
    Statement st(*m_db, "SELECT kind, count(*), coalesce(sum(length(data)), 0) FROM result_blob "
                        "GROUP BY kind ORDER BY kind");
    while (st.step())
        info.blobs.push_back({st.columnText(0), st.columnInt(1), st.columnInt(2)});
    info.freeBytes =
        sumColumn(*m_db, "PRAGMA freelist_count") * sumColumn(*m_db, "PRAGMA page_size");
    st.reset();
    tx.commit();
    std::error_code ec;
    for (const auto& p : {m_path, sidecar(m_path, "-wal")}) {
        const auto size = fs::file_size(p, ec);
        if (!ec)
            info.fileBytes += static_cast<std::int64_t>(size);
    }
    return info;
}

void Cache::reclaimSpace()
{
    // Return free pages to the file system and fold the WAL back; both are best effort when
    // another process is reading.
    try {
        m_db->exec("PRAGMA incremental_vacuum");
        m_db->exec("PRAGMA wal_checkpoint(TRUNCATE)");
    } catch (const SqliteError& e) {
        if (!e.isBusy())
            throw;
        logInfo(std::string("cache: space not yet reclaimed (in use by another program): ") +
                e.what());
    }
}

PruneResult Cache::prune(const PruneOptions& options)
{
    if (options.maxAgeDays)
        DAVIT_REQUIRE(*options.maxAgeDays >= 0.0 && std::isfinite(*options.maxAgeDays),
                      "prune age must be finite and >= 0", std::to_string(*options.maxAgeDays),
                      ">= 0 days", "give e.g. --max-age-days 30");
    if (options.maxBytes)
        DAVIT_REQUIRE(*options.maxBytes >= 0, "prune size must be >= 0",
                      std::to_string(*options.maxBytes), ">= 0 bytes",
                      "give e.g. --max-size-mb 500");
    PruneResult result;
    {
        Transaction tx(*m_db);
        // Entries with their payload size, least recently used first.
        struct Entry {
            bool hydro;
            std::string kind, key;
            std::int64_t lastUsed, bytes;
        };
        std::vector<Entry> entries;
        {
            Statement st(*m_db, "SELECT r.key, r.last_used, coalesce(length(r.run_data), 0) + "
                                "coalesce((SELECT sum(length(f.data)) FROM hydro_frequency f "
                                "WHERE f.run_key = r.key), 0) FROM hydro_run r");
            while (st.step())
                entries.push_back({true, {}, st.columnText(0), st.columnInt(1), st.columnInt(2)});
            Statement sb(*m_db, "SELECT kind, key, last_used, length(data) FROM result_blob");
            while (sb.step())
                entries.push_back(
                    {false, sb.columnText(0), sb.columnText(1), sb.columnInt(2), sb.columnInt(3)});
        }
        std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
            return a.lastUsed != b.lastUsed ? a.lastUsed < b.lastUsed : a.key < b.key;
        });
        std::int64_t total = 0;
        for (const auto& e : entries)
            total += e.bytes;
        const std::int64_t cutoff =
            options.maxAgeDays
                ? now() - static_cast<std::int64_t>(std::llround(*options.maxAgeDays * 86400.0))
                : std::numeric_limits<std::int64_t>::min();
        Statement delRun(*m_db, "DELETE FROM hydro_run WHERE key = ?1");
        Statement delBlob(*m_db, "DELETE FROM result_blob WHERE kind = ?1 AND key = ?2");
        for (const auto& e : entries) {
            const bool tooOld = e.lastUsed < cutoff;
            const bool tooBig = options.maxBytes && total > *options.maxBytes;
            if (!tooOld && !tooBig)
                continue;
            if (e.hydro) {
                delRun.reset();
                delRun.bind(1, e.key).exec();
                ++result.hydroRunsRemoved;
            } else {
                delBlob.reset();
                delBlob.bind(1, e.kind).bind(2, e.key).exec();
                ++result.blobsRemoved;
            }
            total -= e.bytes;
            result.bytesRemoved += e.bytes;
        }
        tx.commit();
    }
    if (result.hydroRunsRemoved + result.blobsRemoved > 0)
        reclaimSpace();
    return result;
}

CheckReport Cache::check()
{
    CheckReport report;
    for (auto& p : m_db->integrityProblems(true))
        report.problems.push_back("integrity_check: " + p);
    {
        Statement fk(*m_db, "PRAGMA foreign_key_check");
        while (fk.step())
            report.problems.push_back("foreign_key_check: table " + fk.columnText(0) + " row " +
                                      std::to_string(fk.columnInt(1)) + " refers to a missing " +
                                      fk.columnText(2) + " row");
    }
    const int version = schemaVersion(*m_db);
    if (version != kCacheSchemaVersion)
        report.problems.push_back("schema version is " + std::to_string(version) + ", expected " +
                                  std::to_string(kCacheSchemaVersion));
    for (const auto& [table, columns] : expectedColumns()) {
        Statement st(*m_db, "SELECT name FROM pragma_table_info(?1) ORDER BY cid");
        st.bind(1, table);
        std::vector<std::string> found;
        while (st.step())
            found.push_back(st.columnText(0));
        if (found.empty())
            report.problems.push_back("table " + table + " is missing");
        else if (found != columns)
            report.problems.push_back("table " + table + " does not have the expected columns");
    }
    // Every frequency row must decode (a row written by a damaged disk or a foreign program).
    if (report.ok()) {
        Statement st(*m_db, "SELECT run_key, omega, data FROM hydro_frequency");
        while (st.step()) {
            try {
                decodeHydroFrequency(st.columnBlob(2),
                                     "hydro row ω = " + std::to_string(st.columnDouble(1)) +
                                         " of run " + shortKey(st.columnText(0)));
            } catch (const Error& e) {
                report.problems.push_back(e.what());
            }
        }
    }
    return report;
}

void Cache::clear()
{
    {
        Transaction tx(*m_db);
        m_db->exec("DELETE FROM hydro_frequency; DELETE FROM hydro_run; DELETE FROM result_blob;");
        tx.commit();
    }
    reclaimSpace();
}

} // namespace davit::store
