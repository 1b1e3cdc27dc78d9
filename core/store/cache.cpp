// The cache's entries: hydro runs and their frequency rows, result blobs. Opening, the schema
// and read-only use are in cache_open.cpp; info, prune, check and clear in cache_maintenance.cpp.
#include "store/cache.h"

#include "base/error.h"
#include "base/log.h"
#include "base/paths.h"
#include "store/cache_rows.h"
#include "store/sqlite_db.h"

#include <cmath>

namespace davit::store {

namespace fs = std::filesystem;
using detail::shortKey;

namespace {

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

bool Cache::skipStore()
{
    if (!m_readOnly)
        return false;
    if (!m_warnedReadOnly) {
        m_warnedReadOnly = true;
        logWarning("the cache " + m_path.string() + " is read-only (" + m_readOnlyReason +
                   "): results are computed but not stored");
    }
    return true;
}

void Cache::requireWritable(const char* what) const
{
    if (m_readOnly)
        throw FileError(m_path.string(), 0,
                        std::string("cannot ") + what + ": the cache is read-only (" +
                            m_readOnlyReason + ")",
                        "run it where the cache file and its folder can be written");
}

void Cache::reportDamaged(const std::string& row, const std::string& why)
{
    if (m_warnedDamaged.insert(row).second)
        logWarning("the cache " + m_path.string() + ": " + row + " is damaged (" + why +
                   "); it is treated as missing (recomputed, and replaced when stored)");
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
    if (skipStore())
        return;
    Transaction tx(*m_db);
    ensureRun(key, description);
    tx.commit();
}

void Cache::storeHydroRunData(std::string_view key, const HydroDatabase& database)
{
    requireKey(key, "hydro run");
    if (skipStore())
        return;
    const Bytes bytes = encodeHydroRunData(database);
    Transaction tx(*m_db);
    ensureRun(key, {});
    Statement st(*m_db,
                 "UPDATE hydro_run SET run_data = ?2, run_data_checksum = ?3 WHERE key = ?1");
    st.bind(1, key).bindBlob(2, bytes).bindBlob(3, detail::runDataChecksum(key, bytes));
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
    // A row the cache would refuse to read back (a solved row with NaN, inconsistent shapes)
    // is refused now, where the caller can see it.
    decodeHydroFrequency(bytes, detail::frequencyRowName(key, result.omega) + " to be stored");
    if (skipStore())
        return;
    Transaction tx(*m_db);
    ensureRun(key, {});
    Statement st(*m_db, "INSERT OR REPLACE INTO hydro_frequency (run_key, omega, ok, data, "
                        "created, checksum) VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
    st.bind(1, key).bind(2, result.omega).bind(3, result.ok ? 1 : 0).bindBlob(4, bytes);
    st.bind(5, now()).bindBlob(6, detail::frequencyChecksum(key, result.omega, result.ok, bytes));
    st.exec();
    tx.commit();
}

void Cache::touchRun(std::string_view key)
{
    // Refreshing last_used is bookkeeping for prune(): skip it when it was refreshed within the
    // last minute, and never fail a load because another writer holds the lock.
    if (m_readOnly)
        return;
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

std::optional<HydroFrequencyResult> Cache::readFrequencyRow(Statement& st, std::string_view key)
{
    // Columns: omega, ok, data, checksum.
    const double omega = st.columnDouble(0);
    const bool ok = st.columnInt(1) != 0;
    const Bytes data = st.columnBlob(2);
    const std::string name = detail::frequencyRowName(key, omega);
    if (st.columnBlob(3) != detail::frequencyChecksum(key, omega, ok, data)) {
        reportDamaged(name, "checksum mismatch");
        return std::nullopt;
    }
    try {
        return detail::decodeFrequencyRow(data, omega, ok, name);
    } catch (const InputError& e) {
        reportDamaged(name, e.what());
        return std::nullopt;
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
    if (!usable())
        return out;
    {
        Transaction tx(*m_db, Transaction::Mode::Deferred); // one consistent snapshot
        Statement st(*m_db, "SELECT omega, ok, data, checksum FROM hydro_frequency WHERE "
                            "run_key = ?1 AND omega BETWEEN ?2 AND ?3 ORDER BY abs(omega - ?4) "
                            "LIMIT 1");
        for (const double w : omegas) {
            st.reset();
            st.bind(1, key).bind(2, w - tolerance).bind(3, w + tolerance).bind(4, w);
            if (!st.step())
                continue;
            if (!includeFailed && st.columnInt(1) == 0)
                continue;
            if (auto f = readFrequencyRow(st, key))
                out.push_back(std::move(*f));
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
    std::vector<double> w;
    if (!usable())
        return w;
    Statement st(*m_db, "SELECT omega FROM hydro_frequency WHERE run_key = ?1 ORDER BY omega");
    st.bind(1, key);
    while (st.step())
        w.push_back(st.columnDouble(0));
    return w;
}

void Cache::markHydroRunComplete(std::string_view key, std::string_view metadata)
{
    requireKey(key, "hydro run");
    if (skipStore())
        return;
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
    if (!usable())
        return std::nullopt;
    HydroDatabase db;
    {
        Transaction tx(*m_db, Transaction::Mode::Deferred);
        Statement run(*m_db, "SELECT run_data, run_data_checksum FROM hydro_run WHERE key = ?1");
        run.bind(1, key);
        if (!run.step() || run.isNull(0))
            return std::nullopt;
        const Bytes data = run.columnBlob(0);
        const std::string name = detail::runDataName(key);
        if (run.columnBlob(1) != detail::runDataChecksum(key, data)) {
            reportDamaged(name, "checksum mismatch");
            return std::nullopt;
        }
        try {
            decodeHydroRunData(data, name, db);
        } catch (const InputError& e) {
            reportDamaged(name, e.what());
            return std::nullopt;
        }
        Statement st(*m_db, "SELECT omega, ok, data, checksum FROM hydro_frequency WHERE "
                            "run_key = ?1 ORDER BY omega");
        st.bind(1, key);
        while (st.step())
            if (auto f = readFrequencyRow(st, key))
                db.frequencies.push_back(std::move(*f));
        run.reset();
        st.reset();
        tx.commit();
    }
    touchRun(key);
    return db;
}

std::optional<HydroRunInfo> Cache::hydroRun(std::string_view key)
{
    if (!usable())
        return std::nullopt;
    Statement st(*m_db, std::string(kRunInfoSelect) + "WHERE r.key = ?1 GROUP BY r.key");
    st.bind(1, key);
    if (!st.step())
        return std::nullopt;
    return readRunInfo(st);
}

std::vector<HydroRunInfo> Cache::hydroRuns()
{
    std::vector<HydroRunInfo> runs;
    if (!usable())
        return runs;
    Statement st(*m_db,
                 std::string(kRunInfoSelect) + "GROUP BY r.key ORDER BY r.last_used DESC, r.key");
    while (st.step())
        runs.push_back(readRunInfo(st));
    return runs;
}

std::string Cache::resolveHydroKey(std::string_view keyOrPrefix)
{
    if (!usable())
        throw InputError("the cache " + m_path.string() + " cannot be used (" + m_readOnlyReason +
                             ", schema not current)",
                         {}, {}, "open it once where it can be written, so that it is migrated");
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
    requireWritable("remove a hydrodynamic run");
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
    if (skipStore())
        return;
    Transaction tx(*m_db);
    Statement st(*m_db, "INSERT INTO result_blob (kind, key, data, meta, created, last_used, "
                        "seconds, checksum) VALUES (?1, ?2, ?3, ?4, ?5, ?5, ?6, ?7) "
                        "ON CONFLICT(kind, key) DO UPDATE SET data = excluded.data, "
                        "meta = excluded.meta, last_used = excluded.last_used, "
                        "seconds = excluded.seconds, checksum = excluded.checksum");
    st.bind(1, kind).bind(2, key).bindBlob(3, data).bind(4, meta).bind(5, now());
    st.bind(6, std::isfinite(seconds) && seconds > 0.0 ? seconds : 0.0);
    st.bindBlob(7, detail::blobChecksum(kind, key, data));
    st.exec();
    tx.commit();
}

std::optional<BlobEntry> Cache::loadBlob(std::string_view kind, std::string_view key)
{
    if (!usable())
        return std::nullopt;
    BlobEntry e;
    {
        Statement st(*m_db, "SELECT data, meta, created, last_used, seconds, checksum FROM "
                            "result_blob WHERE kind = ?1 AND key = ?2");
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
        if (st.columnBlob(5) != detail::blobChecksum(kind, key, e.data)) {
            reportDamaged(detail::blobName(kind, key), "checksum mismatch");
            return std::nullopt;
        }
    }
    if (m_readOnly)
        return e;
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
    requireWritable("remove a result blob");
    Transaction tx(*m_db);
    Statement st(*m_db, "DELETE FROM result_blob WHERE kind = ?1 AND key = ?2");
    st.bind(1, kind).bind(2, key);
    st.exec();
    const bool removed = m_db->changes() > 0;
    tx.commit();
    return removed;
}

} // namespace davit::store
