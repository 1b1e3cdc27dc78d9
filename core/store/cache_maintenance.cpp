// Maintenance of the cache: info, prune, check, clear.
#include "store/cache.h"

#include "base/error.h"
#include "base/log.h"
#include "store/cache_rows.h"
#include "store/sqlite_db.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace davit::store {

namespace fs = std::filesystem;
using detail::sidecar;

namespace {

// The tables and columns check() expects (in order).
const std::map<std::string, std::vector<std::string>>& expectedColumns()
{
    static const std::map<std::string, std::vector<std::string>> c = {
        {"hydro_run",
         {"key", "description", "created", "last_used", "complete", "completed", "metadata",
          "run_data", "run_data_checksum"}},
        {"hydro_frequency", {"run_key", "omega", "ok", "data", "created", "checksum"}},
        {"result_blob",
         {"kind", "key", "data", "meta", "created", "last_used", "seconds", "checksum"}},
        {"schema_version", {"version", "applied", "description"}},
    };
    return c;
}

std::int64_t sumColumn(Database& db, const char* sql)
{
    return db.queryInt(sql).value_or(0);
}

void addDamaged(CheckReport& report, const std::string& row, const std::string& why)
{
    report.problems.push_back(row + " is damaged: " + why);
    ++report.damagedEntries;
}

/// Every payload's checksum and decoding, one problem line per damaged payload. Rows are
/// streamed (one in memory at a time).
void checkPayloads(Database& db, CheckReport& report)
{
    {
        Statement st(db, "SELECT run_key, omega, ok, data, checksum FROM hydro_frequency "
                         "ORDER BY run_key, omega");
        while (st.step()) {
            const std::string key = st.columnText(0);
            const double omega = st.columnDouble(1);
            const bool ok = st.columnInt(2) != 0;
            const Bytes data = st.columnBlob(3);
            const std::string name = detail::frequencyRowName(key, omega);
            if (st.columnBlob(4) != detail::frequencyChecksum(key, omega, ok, data)) {
                addDamaged(report, name, "checksum mismatch");
                continue;
            }
            try {
                detail::decodeFrequencyRow(data, omega, ok, name);
            } catch (const Error& e) {
                addDamaged(report, name, e.what());
            }
        }
    }
    {
        Statement st(db, "SELECT key, run_data, run_data_checksum FROM hydro_run WHERE run_data "
                         "IS NOT NULL ORDER BY key");
        while (st.step()) {
            const std::string key = st.columnText(0);
            const Bytes data = st.columnBlob(1);
            const std::string name = detail::runDataName(key);
            if (st.columnBlob(2) != detail::runDataChecksum(key, data)) {
                addDamaged(report, name, "checksum mismatch");
                continue;
            }
            try {
                detail::validateRunDataPayload(data, name);
            } catch (const Error& e) {
                addDamaged(report, name, e.what());
            }
        }
    }
    Statement st(db, "SELECT kind, key, data, checksum FROM result_blob ORDER BY kind, key");
    while (st.step()) {
        const std::string kind = st.columnText(0), key = st.columnText(1);
        const Bytes data = st.columnBlob(2);
        const std::string name = detail::blobName(kind, key);
        if (st.columnBlob(3) != detail::blobChecksum(kind, key, data)) {
            addDamaged(report, name, "checksum mismatch");
            continue;
        }
        try {
            detail::validateBlobPayload(kind, data, name);
        } catch (const Error& e) {
            addDamaged(report, name, e.what());
        }
    }
}

} // namespace

// ---- maintenance ----------------------------------------------------------------------------

CacheInfo Cache::info()
{
    CacheInfo info;
    info.path = m_path;
    Transaction tx(*m_db, Transaction::Mode::Deferred);
    info.schemaVersion = schemaVersion(*m_db);
    if (info.schemaVersion == 0) { // an empty read-only file: no tables yet
        tx.commit();
        return info;
    }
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
    requireWritable("prune");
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
    if (report.ok())
        checkPayloads(*m_db, report);
    return report;
}

void Cache::clear()
{
    requireWritable("clear");
    {
        Transaction tx(*m_db);
        m_db->exec("DELETE FROM hydro_frequency; DELETE FROM hydro_run; DELETE FROM result_blob;");
        tx.commit();
    }
    reclaimSpace();
}

} // namespace davit::store
