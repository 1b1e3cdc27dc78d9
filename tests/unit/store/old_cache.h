#pragma once
// Caches as older Davit versions wrote them, for the migration and crash tests: the schema is
// built with a prefix of cacheMigrations() and the rows are inserted with that version's
// columns (no checksums before version 3).

#include "store/cache.h"
#include "store/sqlite_db.h"
#include "synthetic_hydro.h"

#include <filesystem>
#include <string>
#include <vector>

namespace davit::storetest {

/// A schema-2 cache at `file` (created) holding run `key` with run data, the frequency rows
/// `omegas` (syntheticFrequency of `run`), one motion blob per row (motionKey, motionBlob) and
/// the polar blob (polarKey, polarBlob) when `withPolar`. The run is not complete. The
/// connection is closed at return, so the file holds everything (no -wal file).
inline void writeSchema2Cache(const std::filesystem::path& file, const std::string& key,
                              const HydroDatabase& run, const std::vector<double>& omegas,
                              bool withPolar)
{
    using namespace davit::store;
    Database db = Database::open(file);
    const std::vector<Migration> v2(cacheMigrations().begin(), cacheMigrations().begin() + 2);
    migrate(db, v2);
    Statement r(db, "INSERT INTO hydro_run (key, description, created, last_used, run_data) "
                    "VALUES (?1, 'old run', 100, 100, ?2)");
    r.bind(1, key).bindBlob(2, encodeHydroRunData(run)).exec();
    Statement f(db, "INSERT INTO hydro_frequency VALUES (?1, ?2, 1, ?3, 100)");
    Statement b(db, "INSERT INTO result_blob VALUES ('motion', ?1, ?2, 'old', 100, 100, 1.5)");
    for (std::size_t i = 0; i < omegas.size(); ++i) {
        f.reset();
        f.bind(1, key)
            .bind(2, omegas[i])
            .bindBlob(3, encodeHydroFrequency(syntheticFrequency(run, omegas[i])))
            .exec();
        b.reset();
        b.bind(1, motionKey(key, i)).bindBlob(2, motionBlob(omegas[i])).exec();
    }
    if (withPolar) {
        Statement p(db, "INSERT INTO result_blob VALUES ('polar', ?1, ?2, 'old', 100, 100, 2.5)");
        p.bind(1, polarKey(key)).bindBlob(2, polarBlob()).exec();
    }
}

} // namespace davit::storetest
