#pragma once
// The results cache and hydrodynamic database: one SQLite file holding panel solutions (one row
// per wave frequency), motion results and polar grids, keyed by content hashes
// (store/content_hash.h) of everything they depend on.
//
// Safety contract:
//  - every store* call is one IMMEDIATE transaction: a frequency row, a blob or the run data is
//    either committed whole or absent, whatever happens to the process (SIGKILL included);
//  - every payload (frequency row, run data, result blob) is stored with a SHA-256 checksum of
//    its bytes and of the columns that identify it (run key and ω; kind and key); every load
//    verifies it. A payload that fails (damaged on disk, or not decodable) is treated as absent:
//    a warning names the row once per Cache object, the caller recomputes it, and the next
//    store of the same row replaces it. check() verifies every payload;
//  - a hydro run is "complete" only after markHydroRunComplete(), called at the end of a run;
//  - open() of a file that is not a database, whose header sqlite cannot use ("unsupported file
//    format") or whose quick_check fails moves it (and its -wal/-shm files) aside to
//    "<name>.corrupt-<UTC timestamp>", logs a warning naming both paths and creates a fresh
//    cache; it never crashes;
//  - a cache this process cannot write (CacheOptions::readOnly; a file it may not write; a
//    read-only file system; a folder where the -wal/-shm files cannot be created) is opened
//    read-only: nothing is migrated or written, hits are served, store* calls and last-used
//    updates are skipped (one warning, at the first skipped store, says that results are
//    computed but not stored), and the maintenance calls (remove*, prune, clear) throw
//    FileError. A read-only cache of an older schema serves no hits (its rows have no checksums)
//    and check() reports its version; a damaged read-only cache cannot be set aside: open()
//    throws FileError;
//  - several processes (GUI + CLI) may use one file at once: WAL mode, writers queue for up to
//    the busy timeout (10 s).
// One Cache object per thread (the connection is not shared between threads).
//
// Location: resolveCachePath(): --cache FILE, else $DAVIT_CACHE, else the XDG cache folder
// (base/paths.h defaultCachePath()).
//
// Units: ω in rad/s; timestamps in seconds since 1970-01-01 UTC; sizes in bytes.

#include "hydro/hydro_result.h"
#include "ops/polar_grid.h"
#include "store/serialize.h"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace davit::store {

class Database;
class Statement;
struct Migration;

/// Current schema version of the cache file (see cacheMigrations()).
///   1: hydro_run, hydro_frequency, result_blob;
///   2: result_blob.seconds (compute time of the entry) and an index on result_blob.kind;
///   3: checksums: hydro_frequency.checksum, hydro_run.run_data_checksum, result_blob.checksum
///      (computed at migration for the rows of older files that decode; a row that does not
///      keeps an empty checksum and counts as damaged).
/// An older file is migrated in place at open (rows kept); a newer one is refused untouched.
inline constexpr int kCacheSchemaVersion = 3;

/// The schema steps, from an empty file (0) to kCacheSchemaVersion (tests build old files with
/// a prefix of this list).
const std::vector<Migration>& cacheMigrations();

struct CacheOptions {
    std::chrono::milliseconds busyTimeout{10000};
    /// Run PRAGMA quick_check at open (cost ~ reading the file once). Off: only the header is
    /// validated.
    bool quickCheckOnOpen = true;
    /// Clock in seconds since the epoch (tests inject one); empty = system clock.
    std::function<std::int64_t()> now;
    /// Open read-only (see the safety contract): e.g. to inspect a cache without changing it.
    /// A cache that cannot be written is opened read-only without this option too.
    bool readOnly = false;
};

struct HydroRunInfo {
    std::string key;
    std::string description;
    std::string metadata; ///< set by markHydroRunComplete (free text, e.g. JSON)
    bool complete = false;
    std::int64_t created = 0, lastUsed = 0, completed = 0;
    std::int64_t nFrequencies = 0;
    std::int64_t bytes = 0; ///< payload bytes (frequency rows + run data)
    double omegaMin = 0.0, omegaMax = 0.0;
    bool hasRunData = false;
};

struct BlobEntry {
    std::string kind, key;
    Bytes data;
    std::string meta;
    std::int64_t created = 0, lastUsed = 0;
    double seconds = 0.0; ///< what computing the entry took (0: unknown)
};

struct BlobKindStats {
    std::string kind;
    std::int64_t count = 0;
    std::int64_t bytes = 0;
};

struct CacheInfo {
    std::filesystem::path path;
    int schemaVersion = 0;
    std::int64_t fileBytes = 0; ///< main file + WAL on disk
    std::int64_t freeBytes = 0; ///< pages on the free list
    std::int64_t hydroRuns = 0, hydroRunsComplete = 0, hydroFrequencies = 0;
    std::int64_t hydroBytes = 0;
    std::vector<BlobKindStats> blobs; ///< per kind, sorted by kind
    std::int64_t payloadBytes() const;
};

struct PruneOptions {
    std::optional<double> maxAgeDays;     ///< drop entries not used for longer than this
    std::optional<std::int64_t> maxBytes; ///< then drop least-recently-used until payload fits
};

struct PruneResult {
    std::int64_t hydroRunsRemoved = 0, blobsRemoved = 0, bytesRemoved = 0;
};

struct CheckReport {
    std::vector<std::string> problems; ///< empty: the cache is sound
    /// How many payloads failed their checksum or did not decode (each is also a problem line).
    std::int64_t damagedEntries = 0;
    bool ok() const { return problems.empty(); }
};

class Cache {
public:
    /// Opens or creates the cache file (creating its folders). See the safety contract above.
    /// Throws FileError when the folder cannot be created, when a missing file cannot be created
    /// or a damaged one cannot be set aside (read-only); InputError when the file was written
    /// by a newer Davit; SqliteError when the file stays locked beyond the busy timeout.
    static Cache open(const std::filesystem::path& path, const CacheOptions& options = {});

    Cache(Cache&&) noexcept;
    Cache& operator=(Cache&&) noexcept;
    ~Cache();

    const std::filesystem::path& path() const { return m_path; }
    /// Where open() moved a damaged file, if it did, and what was wrong with it.
    const std::optional<std::filesystem::path>& setAsidePath() const { return m_setAside; }
    const std::string& setAsideReason() const { return m_setAsideReason; }
    /// True when the cache is used read-only (see the safety contract), and why
    /// (e.g. "it is on a read-only file system"; empty when writable).
    bool isReadOnly() const { return m_readOnly; }
    const std::string& readOnlyReason() const { return m_readOnlyReason; }

    // ---- panel solutions (hydro runs) ----
    /// Creates the run if it is new (not complete) and refreshes its last-used time; an existing
    /// run keeps its rows and its completion state. The store* and mark* calls do nothing on a
    /// read-only cache.
    void beginHydroRun(std::string_view key, std::string_view description);
    /// Stores the run-level data of `database` (bodies, headings, ρ, g, depth, lids, field
    /// points, A(0), A(∞), checks); its `frequencies` are ignored. Creates the run if needed.
    void storeHydroRunData(std::string_view key, const HydroDatabase& database);
    /// One frequency row, committed whole in its own transaction (replaces a row of the same ω).
    /// Creates the run if needed. Throws InputError for ω <= 0 or not finite, and for a solved
    /// row (ok) whose matrices do not have the shapes of hydro_result.h or are not finite.
    void storeHydroFrequency(std::string_view key, const HydroFrequencyResult& result);
    /// The rows of `omegas` that are stored (each within |Δω| <= tolerance), in the order of
    /// `omegas`; missing and damaged ones are absent. Failed rows (ok = false) are returned only
    /// when includeFailed, so that a caller can retry them.
    std::vector<HydroFrequencyResult> loadHydroFrequencies(std::string_view key,
                                                           const std::vector<double>& omegas,
                                                           double tolerance = 1e-9,
                                                           bool includeFailed = true);
    /// Every stored ω of the run, ascending.
    std::vector<double> hydroFrequencyList(std::string_view key);
    /// Marks the run complete (call at the very end of a run) with free-text metadata.
    void markHydroRunComplete(std::string_view key, std::string_view metadata);
    /// Run data and every stored frequency that is sound (ascending ω); nullopt when the run or
    /// its run data is absent or damaged.
    std::optional<HydroDatabase> loadHydroDatabase(std::string_view key);
    std::optional<HydroRunInfo> hydroRun(std::string_view key);
    /// Every run, most recently used first.
    std::vector<HydroRunInfo> hydroRuns();
    /// Resolves "latest" (the most recently completed run, else the most recently created),
    /// a full key or a unique prefix of at least 6 characters. Throws InputError otherwise.
    std::string resolveHydroKey(std::string_view keyOrPrefix);
    bool removeHydroRun(std::string_view key);

    // ---- generic result blobs (motion results, polar grids, ...) ----
    /// Stores (or replaces) one blob in its own transaction. kind: e.g. "motion", "polar".
    /// seconds: what computing the result took (reported when it is reused; 0: unknown).
    /// The bytes are not decoded here: a blob of a kind listed below (kBlobMotion, ...) that
    /// does not decode is reported by check(), and its reader (the pipeline) recomputes it.
    void storeBlob(std::string_view kind, std::string_view key, const Bytes& data,
                   std::string_view meta = {}, double seconds = 0.0);
    /// The blob, refreshing its last-used time; nullopt when absent or damaged.
    std::optional<BlobEntry> loadBlob(std::string_view kind, std::string_view key);
    bool removeBlob(std::string_view kind, std::string_view key);

    // ---- maintenance ----
    CacheInfo info();
    PruneResult prune(const PruneOptions& options);
    /// PRAGMA integrity_check, foreign_key_check, the schema version, the expected tables and
    /// columns, and every payload's checksum and decoding (one problem line per damaged
    /// payload, naming it). Works on a read-only cache.
    CheckReport check();
    /// Removes every entry (the file stays, emptied).
    void clear();

    /// The underlying connection (tests, advanced maintenance).
    Database& database();

private:
    Cache();
    std::int64_t now() const;
    void touchRun(std::string_view key);
    void ensureRun(std::string_view key, std::string_view description);
    void reclaimSpace();
    /// The frequency row under the cursor (columns omega, ok, data, checksum), or nullopt (and
    /// a warning) when it is damaged.
    std::optional<HydroFrequencyResult> readFrequencyRow(Statement& st, std::string_view key);
    void openWritable(const CacheOptions& options);
    void openReadOnly(const CacheOptions& options, std::string reason);
    /// True (and one warning) when a store must be skipped because the cache is read-only.
    bool skipStore();
    /// Throws FileError for a maintenance call on a read-only cache.
    void requireWritable(const char* what) const;
    /// Logs (once per row name) that a payload is damaged and is treated as absent.
    void reportDamaged(const std::string& row, const std::string& why);
    /// False for a read-only cache whose schema is not the current one: it serves no rows.
    bool usable() const { return m_usable; }

    std::unique_ptr<Database> m_db;
    std::filesystem::path m_path;
    std::optional<std::filesystem::path> m_setAside;
    std::string m_setAsideReason;
    std::function<std::int64_t()> m_now;
    bool m_readOnly = false;
    bool m_usable = true;
    bool m_warnedReadOnly = false;
    std::string m_readOnlyReason;
    std::set<std::string> m_warnedDamaged;
};

/// --cache FILE if given, else $DAVIT_CACHE, else the XDG default (base/paths.h).
std::filesystem::path resolveCachePath(const std::optional<std::string>& cacheOption);

/// Blob kinds used by Davit (a blob's kind is free text; these are the conventional ones).
/// motion: MotionCells of one configuration (encodeMotionCells); statistics: LarStatistics
/// (encodeLarStatistics); polar: the polar grids of a run (encodePolarGrids).
inline constexpr std::string_view kBlobMotion = "motion";
inline constexpr std::string_view kBlobStatistics = "statistics";
inline constexpr std::string_view kBlobPolar = "polar";

} // namespace davit::store
