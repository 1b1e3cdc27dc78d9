// Opening the cache: the schema and its migrations, damaged files set aside, read-only use.
#include "store/cache.h"

#include "base/error.h"
#include "base/log.h"
#include "store/cache_rows.h"
#include "store/sqlite_db.h"

#include <cerrno>
#include <cstring>
#include <ctime>
#include <system_error>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace davit::store {

namespace fs = std::filesystem;
using detail::sidecar;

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

// Version 3: a checksum of every payload (cache_rows.h). The empty default never matches a
// digest, so a row without a computed checksum counts as damaged.
constexpr const char* kSchemaV3 = R"sql(
ALTER TABLE hydro_run ADD COLUMN run_data_checksum BLOB;
ALTER TABLE hydro_frequency ADD COLUMN checksum BLOB NOT NULL DEFAULT x'';
ALTER TABLE result_blob ADD COLUMN checksum BLOB NOT NULL DEFAULT x'';
)sql";

std::vector<std::int64_t> rowids(Database& db, const char* sql)
{
    std::vector<std::int64_t> ids;
    Statement st(db, sql);
    while (st.step())
        ids.push_back(st.columnInt(0));
    return ids;
}

/// Checksums of the rows of an older file, from their bytes as they are, for the rows that
/// decode; the others keep the empty checksum (damaged). Rows are visited by rowid from a list
/// taken first, so that the updates never disturb a running scan.
void addChecksums(Database& db)
{
    db.exec(kSchemaV3);
    // Each row is rewritten once (sqlite rewrites a whole row to set a column): a pause at the
    // first open, measured in docs/validation.md (Cache integrity).
    logInfo("migrating the cache " + db.path().string() +
            " to schema 3: computing the checksum of every entry (once)");
    std::int64_t bad = 0;
    {
        Statement get(db, "SELECT run_key, omega, ok, data FROM hydro_frequency WHERE rowid = ?1");
        Statement put(db, "UPDATE hydro_frequency SET checksum = ?2 WHERE rowid = ?1");
        for (const std::int64_t id : rowids(db, "SELECT rowid FROM hydro_frequency")) {
            get.reset();
            if (!get.bind(1, id).step())
                continue;
            const std::string key = get.columnText(0);
            const double omega = get.columnDouble(1);
            const bool ok = get.columnInt(2) != 0;
            const Bytes data = get.columnBlob(3);
            get.reset();
            try {
                detail::decodeFrequencyRow(data, omega, ok, detail::frequencyRowName(key, omega));
            } catch (const InputError&) {
                ++bad;
                continue;
            }
            put.reset();
            put.bind(1, id).bindBlob(2, detail::frequencyChecksum(key, omega, ok, data)).exec();
        }
    }
    {
        Statement get(db, "SELECT key, run_data FROM hydro_run WHERE rowid = ?1");
        Statement put(db, "UPDATE hydro_run SET run_data_checksum = ?2 WHERE rowid = ?1");
        for (const std::int64_t id :
             rowids(db, "SELECT rowid FROM hydro_run WHERE run_data IS NOT NULL")) {
            get.reset();
            if (!get.bind(1, id).step())
                continue;
            const std::string key = get.columnText(0);
            const Bytes data = get.columnBlob(1);
            get.reset();
            try {
                detail::validateRunDataPayload(data, detail::runDataName(key));
            } catch (const InputError&) {
                ++bad;
                continue;
            }
            put.reset();
            put.bind(1, id).bindBlob(2, detail::runDataChecksum(key, data)).exec();
        }
    }
    {
        Statement get(db, "SELECT kind, key, data FROM result_blob WHERE rowid = ?1");
        Statement put(db, "UPDATE result_blob SET checksum = ?2 WHERE rowid = ?1");
        for (const std::int64_t id : rowids(db, "SELECT rowid FROM result_blob")) {
            get.reset();
            if (!get.bind(1, id).step())
                continue;
            const std::string kind = get.columnText(0), key = get.columnText(1);
            const Bytes data = get.columnBlob(2);
            get.reset();
            try {
                detail::validateBlobPayload(kind, data, detail::blobName(kind, key));
            } catch (const InputError&) {
                ++bad;
                continue;
            }
            put.reset();
            put.bind(1, id).bindBlob(2, detail::blobChecksum(kind, key, data)).exec();
        }
    }
    if (bad > 0)
        logWarning("the cache " + db.path().string() + ": " + std::to_string(bad) +
                   " entries written by an older Davit do not decode; they count as damaged "
                   "and are recomputed when needed ('davit-cli db check' lists them)");
}

} // namespace

const std::vector<Migration>& cacheMigrations()
{
    static const std::vector<Migration> m = {
        {0, "hydro runs, frequency rows, result blobs", [](Database& db) { db.exec(kSchemaV1); }},
        {1, "compute time of result blobs", [](Database& db) { db.exec(kSchemaV2); }},
        {2, "checksums of every payload", addChecksums},
    };
    return m;
}

namespace {

std::string utcStamp()
{
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y%m%dT%H%M%SZ", &tm);
    return buf;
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

/// Opens (read-write, or read-only as `o` says) and validates: the first read of the schema
/// touches the header and page 1, so a file that is not a database fails here; then
/// quick_check. Throws SqliteError or returns the problems of quick_check (non-empty: damaged).
std::vector<std::string> openAndValidate(const fs::path& path, const CacheOptions& options,
                                         const OpenOptions& o, Database& db)
{
    db = Database::open(path, o);
    db.queryInt("SELECT count(*) FROM sqlite_master");
    if (options.quickCheckOnOpen)
        return db.integrityProblems(false);
    return {};
}

OpenOptions writableOptions(const CacheOptions& options)
{
    OpenOptions o;
    o.busyTimeout = options.busyTimeout;
    o.incrementalAutoVacuum = true; // prune()/clear() can shrink the file while others read
    return o;
}

/// Why this process cannot write an existing cache file, or "" when it may (access(2): the
/// real user's permissions, and EROFS for a read-only file system even for root).
std::string whyNotWritable(const fs::path& path, const CacheOptions& options)
{
    if (options.readOnly)
        return "it was opened read-only";
    if (!fs::exists(path) || ::access(path.c_str(), W_OK) == 0)
        return {};
    if (errno == EROFS)
        return "it is on a read-only file system";
    return std::string("this user may not write it: ") + std::strerror(errno);
}

/// Why a read-write open failed with a read-only failure (SqliteError::isReadOnlyFailure).
std::string whyNotWritable(const fs::path& path, const SqliteError& e)
{
    const fs::path folder = fs::absolute(path).parent_path();
    if (::access(folder.c_str(), W_OK) != 0)
        return "its folder " + folder.string() + " is not writable (" + std::strerror(errno) +
               "), so its -wal and -shm files cannot be created";
    return "sqlite cannot write it: " + e.sqliteMessage();
}

bool hasWriteAheadLog(const fs::path& path)
{
    std::error_code ec;
    const auto size = fs::file_size(sidecar(path, "-wal"), ec);
    return !ec && size > 0;
}

} // namespace

Cache Cache::open(const fs::path& path, const CacheOptions& options)
{
    Cache cache;
    cache.m_path = path;
    cache.m_now = options.now;
    cache.m_db = std::make_unique<Database>();

    if (path.has_parent_path() && !fs::exists(path.parent_path())) {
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

    std::string reason = whyNotWritable(path, options);
    if (reason.empty()) {
        try {
            cache.openWritable(options);
            return cache;
        } catch (const SqliteError& e) {
            if (!e.isReadOnlyFailure())
                throw;
            cache.m_db->close();
            reason = whyNotWritable(path, e);
        }
    }
    cache.openReadOnly(options, reason);
    return cache;
}

void Cache::openWritable(const CacheOptions& options)
{
    const OpenOptions o = writableOptions(options);
    const auto validate = [&]() -> std::string {
        try {
            const auto problems = openAndValidate(m_path, options, o, *m_db);
            return problems.empty() ? std::string() : "quick_check failed: " + problems.front();
        } catch (const SqliteError& e) {
            if (!e.isDamagedFile())
                throw;
            return e.sqliteMessage();
        }
    };
    if (const std::string damage = validate(); !damage.empty()) {
        m_db->close();
        // Two processes may find the same damaged file: the lock and the second look make sure
        // only the first moves it, and nobody moves the fresh cache that the first created.
        const FileLock lock(sidecar(m_path, ".lock"));
        if (const std::string again = validate(); !again.empty()) {
            m_db->close();
            const fs::path aside = setAside(m_path);
            m_setAside = aside;
            m_setAsideReason = again;
            logWarning("the cache " + m_path.string() + " is damaged (" + again +
                       "); moved it to " + aside.string() + " and created a fresh cache");
            *m_db = Database::open(m_path, o);
        }
    }
    migrate(*m_db, cacheMigrations());
}

void Cache::openReadOnly(const CacheOptions& options, std::string reason)
{
    m_readOnly = true;
    m_readOnlyReason = std::move(reason);
    if (!fs::exists(m_path))
        throw FileError(m_path.string(), 0,
                        "the cache file does not exist and cannot be created: " + m_readOnlyReason,
                        "choose a writable location with --cache FILE or DAVIT_CACHE");
    OpenOptions o;
    o.busyTimeout = options.busyTimeout;
    o.readOnly = true;
    std::vector<std::string> problems;
    std::string damage;
    try {
        try {
            problems = openAndValidate(m_path, options, o, *m_db);
        } catch (const SqliteError& e) {
            // A WAL-mode file needs its -shm file: where that cannot be created and there is no
            // write-ahead log, nobody is writing the file and it can be read as it is.
            if (!e.isReadOnlyFailure() || hasWriteAheadLog(m_path))
                throw;
            m_db->close();
            o.immutable = true;
            problems = openAndValidate(m_path, options, o, *m_db);
        }
    } catch (const SqliteError& e) {
        if (e.isReadOnlyFailure())
            throw FileError(
                m_path.string(), 0,
                "the read-only cache (" + m_readOnlyReason +
                    ") has a write-ahead log that sqlite cannot read here: " + e.sqliteMessage(),
                "open it once where it can be written (the log is then folded into "
                "the file), or copy the file and its -wal file to a writable folder");
        if (!e.isDamagedFile())
            throw;
        damage = e.sqliteMessage();
    }
    if (!problems.empty())
        damage = "quick_check failed: " + problems.front();
    if (!damage.empty())
        throw FileError(m_path.string(), 0,
                        "the cache is damaged (" + damage +
                            ") and cannot be moved aside: " + m_readOnlyReason,
                        "use another cache file (--cache FILE), or delete this one where it "
                        "can be written");
    const int version = schemaVersion(*m_db);
    if (version > kCacheSchemaVersion)
        throw InputError("the cache " + m_path.string() +
                             " was written by a newer Davit (schema version " +
                             std::to_string(version) + ")",
                         std::to_string(version), "<= " + std::to_string(kCacheSchemaVersion),
                         "use a newer Davit, or another cache file (--cache FILE)");
    if (version < kCacheSchemaVersion) {
        m_usable = false;
        logWarning("the cache " + m_path.string() + " has schema version " +
                   std::to_string(version) + " (this Davit uses " +
                   std::to_string(kCacheSchemaVersion) + ") and is read-only (" + m_readOnlyReason +
                   "): it cannot be migrated, so none of its entries is used");
    }
}

} // namespace davit::store
