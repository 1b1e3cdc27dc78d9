#pragma once
// A small RAII layer over the sqlite3 C API (no Qt): Database, Statement, Transaction and a
// schema-version table with ordered migrations. sqlite3 itself is a PRIVATE dependency of
// davit_store: this header only forward-declares its handles.
//
// Database::open() sets WAL journal mode, foreign keys on, synchronous = NORMAL (in WAL mode a
// committed transaction survives a crash of the process; a power loss may lose the last ones but
// never corrupts the file) and a busy timeout (default 10 s) so that the GUI and a CLI run can
// share one file. Write transactions are BEGIN IMMEDIATE so that two writers queue on the busy
// handler instead of failing on a read-to-write lock upgrade.
//
// Errors: every failure throws SqliteError (a davit::Error) naming the SQL, the file and the
// sqlite message and code. Nothing is thrown from destructors.

#include "base/error.h"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace davit::store {

/// A failed sqlite call. code() is the sqlite primary result code (SQLITE_BUSY = 5,
/// SQLITE_CORRUPT = 11, SQLITE_NOTADB = 26, ...).
class SqliteError : public Error {
public:
    SqliteError(std::string problem, std::string sql, std::string sqliteMessage, int code,
                std::string fix = {});
    int code() const noexcept { return m_code; }
    const std::string& sql() const noexcept { return m_sql; }
    const std::string& sqliteMessage() const noexcept { return m_sqliteMessage; }
    /// True for SQLITE_CORRUPT and SQLITE_NOTADB: the file is damaged or not a database.
    bool isCorruption() const noexcept;
    /// isCorruption(), or a header sqlite cannot use (SQLITE_ERROR "unsupported file format",
    /// e.g. a damaged schema format number at offset 44 of the file).
    bool isDamagedFile() const noexcept;
    /// True for SQLITE_BUSY and SQLITE_LOCKED.
    bool isBusy() const noexcept;
    /// True for SQLITE_READONLY, SQLITE_CANTOPEN and SQLITE_PERM: the file (or its folder, where
    /// the -wal and -shm files live) cannot be written.
    bool isReadOnlyFailure() const noexcept;

private:
    std::string m_sql, m_sqliteMessage;
    int m_code = 0;
};

class Database;

/// A prepared statement. Bind indices start at 1 (sqlite convention), column indices at 0.
/// step() returns true while a row is available, false when done.
class Statement {
public:
    Statement(Database& db, std::string_view sql);
    ~Statement();
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;
    Statement(Statement&& other) noexcept;
    Statement& operator=(Statement&& other) noexcept;

    Statement& bind(int index, std::int64_t value);
    Statement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
    Statement& bind(int index, double value);
    Statement& bind(int index, std::string_view text);
    Statement& bind(int index, const char* text) { return bind(index, std::string_view(text)); }
    Statement& bind(int index, const std::string& text)
    {
        return bind(index, std::string_view(text));
    }
    Statement& bindBlob(int index, const void* data, std::size_t size);
    Statement& bindBlob(int index, const std::vector<std::uint8_t>& bytes)
    {
        return bindBlob(index, bytes.data(), bytes.size());
    }
    Statement& bindNull(int index);

    /// Advances; true when a row is available. Throws SqliteError on failure (the statement is
    /// reset first so that it releases its locks).
    bool step();
    /// step() for statements without result rows.
    void exec();
    /// Rewinds and clears the bindings.
    void reset();

    int columnCount() const;
    bool isNull(int column) const;
    std::int64_t columnInt(int column) const;
    double columnDouble(int column) const;
    std::string columnText(int column) const;
    std::vector<std::uint8_t> columnBlob(int column) const;
    std::size_t columnBytes(int column) const;

    const std::string& sql() const { return m_sql; }

private:
    [[noreturn]] void fail(const std::string& what, int rc) const;
    Database* m_db = nullptr;
    sqlite3_stmt* m_stmt = nullptr;
    std::string m_sql;
};

struct OpenOptions {
    std::chrono::milliseconds busyTimeout{10000};
    /// SQLITE_OPEN_READONLY: no PRAGMA that writes is run and the WAL mode is left as it is.
    bool readOnly = false;
    /// Read-only and "immutable" (sqlite URI parameter): no locks, no -wal/-shm files are
    /// opened or created. Only for a file nobody can change (a read-only file system) that has
    /// no write-ahead log: a WAL's committed transactions would be ignored.
    bool immutable = false;
    bool create = true; ///< create the file when missing (ignored when readOnly)
    /// A new file gets auto_vacuum = INCREMENTAL (free pages can be returned with
    /// PRAGMA incremental_vacuum, without the exclusive access VACUUM needs).
    bool incrementalAutoVacuum = false;
};

/// One connection. Not thread-safe: use one Database per thread.
class Database {
public:
    /// Opens (and by default creates) the file and applies the connection settings listed at the
    /// top of this header. Throws SqliteError; a read-write open of a file that the system lets
    /// this process only read (sqlite falls back to read-only by itself) throws SqliteError with
    /// code SQLITE_READONLY instead of returning a connection that fails at the first write.
    static Database open(const std::filesystem::path& path, const OpenOptions& options = {});

    Database() = default;
    ~Database();
    Database(const Database&) = delete;
    Database& operator=(const Database&) = delete;
    Database(Database&& other) noexcept;
    Database& operator=(Database&& other) noexcept;

    bool isOpen() const { return m_db != nullptr; }
    void close() noexcept;
    const std::filesystem::path& path() const { return m_path; }

    /// Runs one or more statements without results.
    void exec(std::string_view sql);
    Statement prepare(std::string_view sql) { return Statement(*this, sql); }
    /// First column of the first row of a query, or nullopt when there is no row.
    std::optional<std::int64_t> queryInt(std::string_view sql);
    std::optional<std::string> queryText(std::string_view sql);

    std::int64_t lastInsertRowId() const;
    int changes() const;
    /// "PRAGMA quick_check" (full = false) or "PRAGMA integrity_check": the problem lines, empty
    /// when the database is sound.
    std::vector<std::string> integrityProblems(bool full);

    sqlite3* handle() const { return m_db; }
    /// True when the connection cannot write the main database (opened read-only).
    bool isReadOnly() const;
    /// The connection's last error message.
    std::string errorMessage() const;

private:
    sqlite3* m_db = nullptr;
    std::filesystem::path m_path;
};

/// A transaction: BEGIN IMMEDIATE (or DEFERRED for readers) in the constructor; commit()
/// ends it; the destructor rolls back when commit() was not called (exception or early return).
class Transaction {
public:
    enum class Mode { Immediate, Deferred };
    explicit Transaction(Database& db, Mode mode = Mode::Immediate);
    ~Transaction();
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    void commit();
    void rollback() noexcept;

private:
    Database& m_db;
    bool m_open = false;
};

/// One step of the schema: migrates a database at version `from` to version `from + 1`.
struct Migration {
    int from = 0; ///< 0 = empty database
    std::string description;
    std::function<void(Database&)> apply;
};

/// The schema version recorded in table schema_version (0 when the table is absent).
int schemaVersion(Database& db);

/// Brings the database to the last version of `migrations` (which must be numbered 0, 1, 2, ...
/// consecutively), each step in its own IMMEDIATE transaction together with the version update,
/// so a crash leaves either the old or the new version. Returns the number of steps applied.
/// Throws InputError when the file's version is newer than the newest migration (written by a
/// newer Davit) and InternalError when the list is not consecutive.
int migrate(Database& db, const std::vector<Migration>& migrations);

} // namespace davit::store
