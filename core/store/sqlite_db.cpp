#include "store/sqlite_db.h"

#include <sqlite3.h>

#include <cctype>
#include <thread>

namespace davit::store {

namespace {

std::string codeName(int code)
{
    const char* s = sqlite3_errstr(code);
    return s ? s : "unknown";
}

/// "file:" URI of a path (RFC 3986 percent-encoding of everything but unreserved characters and
/// '/'), absolute so that it never starts with an authority ("file://host").
std::string fileUri(const std::filesystem::path& path, const char* query)
{
    static const char* hex = "0123456789ABCDEF";
    std::string uri = "file:";
    for (const unsigned char c : std::filesystem::absolute(path).lexically_normal().string()) {
        if (std::isalnum(c) || c == '/' || c == '-' || c == '.' || c == '_' || c == '~') {
            uri.push_back(static_cast<char>(c));
        } else {
            uri.push_back('%');
            uri.push_back(hex[c >> 4]);
            uri.push_back(hex[c & 15]);
        }
    }
    return uri + "?" + query;
}

std::string shortSql(std::string_view sql)
{
    constexpr std::size_t maxLen = 200;
    std::string s(sql.substr(0, maxLen));
    if (sql.size() > maxLen)
        s += "...";
    return s;
}

} // namespace

SqliteError::SqliteError(std::string problem, std::string sql, std::string sqliteMessage, int code,
                         std::string fix)
    : Error(problem + ": " + sqliteMessage + " [sqlite code " + std::to_string(code) + ", " +
                codeName(code) + (sql.empty() ? std::string() : "; SQL: " + shortSql(sql)) + "]",
            {}, {}, fix),
      m_sql(std::move(sql)), m_sqliteMessage(std::move(sqliteMessage)), m_code(code)
{
}

bool SqliteError::isCorruption() const noexcept
{
    const int primary = m_code & 0xff;
    return primary == SQLITE_CORRUPT || primary == SQLITE_NOTADB;
}

bool SqliteError::isDamagedFile() const noexcept
{
    return isCorruption() || ((m_code & 0xff) == SQLITE_ERROR &&
                              m_sqliteMessage.find("unsupported file format") != std::string::npos);
}

bool SqliteError::isBusy() const noexcept
{
    const int primary = m_code & 0xff;
    return primary == SQLITE_BUSY || primary == SQLITE_LOCKED;
}

bool SqliteError::isReadOnlyFailure() const noexcept
{
    const int primary = m_code & 0xff;
    return primary == SQLITE_READONLY || primary == SQLITE_CANTOPEN || primary == SQLITE_PERM;
}

// ---- Statement ------------------------------------------------------------------------------

Statement::Statement(Database& db, std::string_view sql) : m_db(&db), m_sql(sql)
{
    if (!db.isOpen())
        throw InternalError("statement prepared on a closed database", m_sql);
    const int rc =
        sqlite3_prepare_v2(db.handle(), sql.data(), static_cast<int>(sql.size()), &m_stmt, nullptr);
    if (rc != SQLITE_OK) {
        m_stmt = nullptr;
        fail("cannot prepare a statement on " + db.path().string(), rc);
    }
}

Statement::~Statement()
{
    if (m_stmt)
        sqlite3_finalize(m_stmt);
}

Statement::Statement(Statement&& other) noexcept
    : m_db(other.m_db), m_stmt(other.m_stmt), m_sql(std::move(other.m_sql))
{
    other.m_stmt = nullptr;
}

Statement& Statement::operator=(Statement&& other) noexcept
{
    if (this != &other) {
        if (m_stmt)
            sqlite3_finalize(m_stmt);
        m_db = other.m_db;
        m_stmt = other.m_stmt;
        m_sql = std::move(other.m_sql);
        other.m_stmt = nullptr;
    }
    return *this;
}

void Statement::fail(const std::string& what, int rc) const
{
    throw SqliteError(what, m_sql, m_db ? m_db->errorMessage() : codeName(rc), rc);
}

Statement& Statement::bind(int index, std::int64_t value)
{
    if (const int rc = sqlite3_bind_int64(m_stmt, index, value); rc != SQLITE_OK)
        fail("cannot bind parameter " + std::to_string(index), rc);
    return *this;
}

Statement& Statement::bind(int index, double value)
{
    if (const int rc = sqlite3_bind_double(m_stmt, index, value); rc != SQLITE_OK)
        fail("cannot bind parameter " + std::to_string(index), rc);
    return *this;
}

Statement& Statement::bind(int index, std::string_view text)
{
    // An empty string_view may carry a null pointer, which sqlite would bind as NULL.
    if (const int rc = sqlite3_bind_text64(m_stmt, index, text.data() ? text.data() : "",
                                           text.size(), SQLITE_TRANSIENT, SQLITE_UTF8);
        rc != SQLITE_OK)
        fail("cannot bind parameter " + std::to_string(index), rc);
    return *this;
}

Statement& Statement::bindBlob(int index, const void* data, std::size_t size)
{
    // sqlite binds a null pointer as NULL; an empty blob must stay a (zero-length) blob.
    static const std::uint8_t empty = 0;
    if (const int rc =
            sqlite3_bind_blob64(m_stmt, index, size ? data : &empty, size, SQLITE_TRANSIENT);
        rc != SQLITE_OK)
        fail("cannot bind parameter " + std::to_string(index), rc);
    return *this;
}

Statement& Statement::bindNull(int index)
{
    if (const int rc = sqlite3_bind_null(m_stmt, index); rc != SQLITE_OK)
        fail("cannot bind parameter " + std::to_string(index), rc);
    return *this;
}

bool Statement::step()
{
    const int rc = sqlite3_step(m_stmt);
    if (rc == SQLITE_ROW)
        return true;
    if (rc == SQLITE_DONE)
        return false;
    const std::string message = m_db->errorMessage();
    sqlite3_reset(m_stmt);
    throw SqliteError("SQL statement failed on " + m_db->path().string(), m_sql, message, rc,
                      (rc & 0xff) == SQLITE_BUSY
                          ? "another program holds the cache locked; retry when it has finished"
                          : std::string());
}

void Statement::exec()
{
    while (step()) {
    }
    sqlite3_reset(m_stmt);
}

void Statement::reset()
{
    sqlite3_reset(m_stmt);
    sqlite3_clear_bindings(m_stmt);
}

int Statement::columnCount() const
{
    return sqlite3_column_count(m_stmt);
}
bool Statement::isNull(int column) const
{
    return sqlite3_column_type(m_stmt, column) == SQLITE_NULL;
}
std::int64_t Statement::columnInt(int column) const
{
    return sqlite3_column_int64(m_stmt, column);
}
double Statement::columnDouble(int column) const
{
    return sqlite3_column_double(m_stmt, column);
}

std::string Statement::columnText(int column) const
{
    const auto* p = sqlite3_column_text(m_stmt, column);
    const int n = sqlite3_column_bytes(m_stmt, column);
    return p ? std::string(reinterpret_cast<const char*>(p), static_cast<std::size_t>(n))
             : std::string();
}

std::vector<std::uint8_t> Statement::columnBlob(int column) const
{
    const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(m_stmt, column));
    const int n = sqlite3_column_bytes(m_stmt, column);
    return p ? std::vector<std::uint8_t>(p, p + n) : std::vector<std::uint8_t>();
}

std::size_t Statement::columnBytes(int column) const
{
    return static_cast<std::size_t>(sqlite3_column_bytes(m_stmt, column));
}

// ---- Database -------------------------------------------------------------------------------

Database Database::open(const std::filesystem::path& path, const OpenOptions& options)
{
    Database db;
    db.m_path = path;
    const bool readOnly = options.readOnly || options.immutable;
    int flags = SQLITE_OPEN_NOMUTEX;
    std::string name = path.string();
    if (readOnly) {
        flags |= SQLITE_OPEN_READONLY | SQLITE_OPEN_URI;
        name = fileUri(path, options.immutable ? "immutable=1" : "mode=ro");
    } else {
        flags |= SQLITE_OPEN_READWRITE | (options.create ? SQLITE_OPEN_CREATE : 0);
    }
    sqlite3* handle = nullptr;
    const int rc = sqlite3_open_v2(name.c_str(), &handle, flags, nullptr);
    if (rc != SQLITE_OK) {
        const std::string message = handle ? sqlite3_errmsg(handle) : codeName(rc);
        sqlite3_close_v2(handle);
        throw SqliteError("cannot open the database " + path.string(), {}, message, rc,
                          "check that the folder exists and is writable");
    }
    db.m_db = handle;
    // The unix VFS opens a file it may only read read-only without saying so; the first write
    // would fail. Say it now, so that the caller can choose a read-only connection.
    if (!readOnly && sqlite3_db_readonly(handle, "main") == 1)
        throw SqliteError("cannot open the database " + path.string() + " for writing", {},
                          "the file is read-only for this process", SQLITE_READONLY,
                          "open it read-only, or make it writable");
    sqlite3_extended_result_codes(handle, 0);
    sqlite3_busy_timeout(handle, static_cast<int>(options.busyTimeout.count()));
    // journal_mode needs a lock on a fresh file; the busy handler does not cover every path
    // of this pragma, so retry a few times before giving up.
    if (!readOnly) {
        // Takes effect only on a new (empty) file. On an existing one sqlite ignores the value
        // but still writes the header (a commit at every open): ask only when the file is empty.
        if (options.incrementalAutoVacuum && db.queryInt("PRAGMA page_count").value_or(0) == 0)
            db.exec("PRAGMA auto_vacuum = INCREMENTAL");
        for (int attempt = 0;; ++attempt) {
            try {
                const auto mode = db.queryText("PRAGMA journal_mode = WAL");
                if (mode && *mode != "wal")
                    throw SqliteError("cannot switch " + path.string() + " to WAL mode",
                                      "PRAGMA journal_mode = WAL", "journal mode is " + *mode,
                                      SQLITE_ERROR, "put the cache on a local file system");
                break;
            } catch (const SqliteError& e) {
                if (!e.isBusy() || attempt >= 50)
                    throw;
                std::this_thread::sleep_for(std::chrono::milliseconds(100));
            }
        }
        db.exec("PRAGMA synchronous = NORMAL");
    }
    db.exec("PRAGMA foreign_keys = ON");
    return db;
}

Database::~Database()
{
    close();
}

Database::Database(Database&& other) noexcept : m_db(other.m_db), m_path(std::move(other.m_path))
{
    other.m_db = nullptr;
}

Database& Database::operator=(Database&& other) noexcept
{
    if (this != &other) {
        close();
        m_db = other.m_db;
        m_path = std::move(other.m_path);
        other.m_db = nullptr;
    }
    return *this;
}

void Database::close() noexcept
{
    if (m_db) {
        sqlite3_close_v2(m_db);
        m_db = nullptr;
    }
}

void Database::exec(std::string_view sql)
{
    if (!m_db)
        throw InternalError("SQL run on a closed database", std::string(sql));
    const std::string s(sql);
    char* err = nullptr;
    const int rc = sqlite3_exec(m_db, s.c_str(), nullptr, nullptr, &err);
    if (rc != SQLITE_OK) {
        const std::string message = err ? err : errorMessage();
        sqlite3_free(err);
        throw SqliteError("SQL failed on " + m_path.string(), s, message, rc);
    }
}

std::optional<std::int64_t> Database::queryInt(std::string_view sql)
{
    Statement st(*this, sql);
    if (!st.step() || st.isNull(0))
        return std::nullopt;
    return st.columnInt(0);
}

std::optional<std::string> Database::queryText(std::string_view sql)
{
    Statement st(*this, sql);
    if (!st.step() || st.isNull(0))
        return std::nullopt;
    return st.columnText(0);
}

std::int64_t Database::lastInsertRowId() const
{
    return sqlite3_last_insert_rowid(m_db);
}
int Database::changes() const
{
    return sqlite3_changes(m_db);
}

bool Database::isReadOnly() const
{
    return m_db && sqlite3_db_readonly(m_db, "main") == 1;
}

std::string Database::errorMessage() const
{
    return m_db ? sqlite3_errmsg(m_db) : std::string("database is closed");
}

std::vector<std::string> Database::integrityProblems(bool full)
{
    Statement st(*this, full ? "PRAGMA integrity_check" : "PRAGMA quick_check");
    std::vector<std::string> problems;
    while (st.step()) {
        std::string line = st.columnText(0);
        if (line != "ok")
            problems.push_back(std::move(line));
    }
    return problems;
}

// ---- Transaction ----------------------------------------------------------------------------

Transaction::Transaction(Database& db, Mode mode) : m_db(db)
{
    m_db.exec(mode == Mode::Immediate ? "BEGIN IMMEDIATE" : "BEGIN DEFERRED");
    m_open = true;
}

Transaction::~Transaction()
{
    rollback();
}

void Transaction::commit()
{
    if (!m_open)
        throw InternalError("commit of a transaction that is not open");
    m_db.exec("COMMIT");
    m_open = false;
}

void Transaction::rollback() noexcept
{
    if (!m_open)
        return;
    m_open = false;
    // ROLLBACK can fail only when sqlite already rolled back (e.g. after SQLITE_FULL); the
    // connection is then out of the transaction either way.
    sqlite3_exec(m_db.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

// ---- schema versions ------------------------------------------------------------------------

int schemaVersion(Database& db)
{
    const auto hasTable = db.queryInt(
        "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'schema_version'");
    if (!hasTable || *hasTable == 0)
        return 0;
    return static_cast<int>(db.queryInt("SELECT max(version) FROM schema_version").value_or(0));
}

int migrate(Database& db, const std::vector<Migration>& migrations)
{
    for (std::size_t i = 0; i < migrations.size(); ++i)
        if (migrations[i].from != static_cast<int>(i) || !migrations[i].apply)
            throw InternalError("schema migrations are not numbered 0, 1, 2, ...",
                                std::to_string(migrations[i].from), std::to_string(i));
    const int target = static_cast<int>(migrations.size());
    int applied = 0;
    for (;;) {
        // The version is read inside the write transaction: two processes opening a fresh
        // cache at once apply each step exactly once.
        Transaction tx(db);
        const int version = schemaVersion(db);
        if (version > target)
            throw InputError("the cache " + db.path().string() +
                                 " was written by a newer Davit (schema version " +
                                 std::to_string(version) + ")",
                             std::to_string(version), "<= " + std::to_string(target),
                             "use a newer Davit, or another cache file (--cache FILE)");
        if (version == target) {
            tx.commit();
            return applied;
        }
        migrations[static_cast<std::size_t>(version)].apply(db);
        db.exec("CREATE TABLE IF NOT EXISTS schema_version (version INTEGER NOT NULL, "
                "applied INTEGER NOT NULL, description TEXT NOT NULL)");
        Statement st(db, "INSERT INTO schema_version (version, applied, description) "
                         "VALUES (?1, strftime('%s','now'), ?2)");
        st.bind(1, version + 1).bind(2, migrations[static_cast<std::size_t>(version)].description);
        st.exec();
        tx.commit();
        ++applied;
    }
}

} // namespace davit::store
