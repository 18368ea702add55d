#include "core/project/sqlite.h"

#include <sqlite3.h>

#include <cstring>
#include <utility>

#include "core/util/error.h"

namespace rivage::sql {
namespace {

std::string Head(std::string_view sql) {
  std::string head(sql.substr(0, 60));
  for (char& c : head)
    if (c == '\n') c = ' ';
  return sql.size() > 60 ? head + "..." : head;
}

}  // namespace

Database::Database(const std::string& path, Access access, int busy_timeout_ms)
    : path_(path), access_(access) {
  int flags = SQLITE_OPEN_NOMUTEX;
  switch (access) {
    case Access::kReadOnly:
      flags |= SQLITE_OPEN_READONLY;
      break;
    case Access::kReadWrite:
      flags |= SQLITE_OPEN_READWRITE;
      break;
    case Access::kReadWriteCreate:
      flags |= SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
      break;
  }
  const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw Error(path + ": cannot open: " + message);
  }
  sqlite3_extended_result_codes(db_, 1);
  sqlite3_busy_timeout(db_, busy_timeout_ms);
}

Database::Database(std::string path, Access access, sqlite3* db)
    : path_(std::move(path)), access_(access), db_(db) {}

Database::Database(Database&& other) noexcept
    : path_(std::move(other.path_)), access_(other.access_), db_(other.db_) {
  other.db_ = nullptr;
}

Database Database::FromBytes(std::string_view bytes, const std::string& name, Access access) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(":memory:", &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_NOMUTEX, nullptr) !=
      SQLITE_OK) {
    sqlite3_close(db);
    throw Error(name + ": cannot open an in-memory database");
  }
  Database result(name, access, db);
  sqlite3_extended_result_codes(db, 1);
  // SQLite owns (and may grow) the copy; it frees it with the connection.
  auto* copy = static_cast<unsigned char*>(sqlite3_malloc64(bytes.size() > 0 ? bytes.size() : 1));
  if (copy == nullptr) throw Error(name + ": out of memory");
  if (!bytes.empty()) std::memcpy(copy, bytes.data(), bytes.size());
  // A file last written in WAL mode says so in its header (read and write versions 2); memory
  // has no WAL, and SQLite refuses to open such bytes, so the copy says rollback journal (1),
  // which is what the file is without a -wal file beside it.
  if (bytes.size() >= 20 && copy[18] == 2 && copy[19] == 2) copy[18] = copy[19] = 1;
  unsigned flags = SQLITE_DESERIALIZE_FREEONCLOSE;
  flags |=
      access == Access::kReadOnly ? SQLITE_DESERIALIZE_READONLY : SQLITE_DESERIALIZE_RESIZEABLE;
  const int rc = sqlite3_deserialize(db, "main", copy, static_cast<sqlite3_int64>(bytes.size()),
                                     static_cast<sqlite3_int64>(bytes.size()), flags);
  if (rc != SQLITE_OK) result.Fail(rc, "loading the bytes");
  return result;
}

Database::~Database() {
  // Unfinalised statements would keep the handle open; all are RAII, so close_v2 suffices.
  sqlite3_close_v2(db_);
}

void Database::Fail(int code, std::string_view context) const {
  std::string message = path_ + ": ";
  const int primary = code & 0xff;
  if (primary == SQLITE_NOTADB) {
    message += "not a Rivage project (not an SQLite database, or its header is damaged)";
  } else if (primary == SQLITE_CORRUPT) {
    message += "the file is damaged (" + std::string(sqlite3_errmsg(db_)) + ")";
  } else if (primary == SQLITE_BUSY) {
    message += "locked by another process (" + std::string(sqlite3_errmsg(db_)) + ")";
  } else {
    message += db_ != nullptr ? sqlite3_errmsg(db_) : sqlite3_errstr(code);
  }
  if (!context.empty()) message += " [" + std::string(context) + "]";
  throw Error(message);
}

void Database::Exec(std::string_view sql) {
  const std::string text(sql);
  const int rc = sqlite3_exec(db_, text.c_str(), nullptr, nullptr, nullptr);
  if (rc != SQLITE_OK) Fail(rc, Head(sql));
}

Statement Database::Prepare(std::string_view sql) { return Statement(this, sql); }

std::optional<int64_t> Database::QueryInt(std::string_view sql) {
  Statement s(this, sql);
  if (!s.Step() || s.IsNull(0)) return std::nullopt;
  return s.Int(0);
}

bool Database::TableExists(const std::string& table) {
  Statement s(this, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?");
  s.Bind(1, table);
  return s.Step();
}

int64_t Database::LastInsertRowId() const { return sqlite3_last_insert_rowid(db_); }
int Database::Changes() const { return sqlite3_changes(db_); }
bool Database::InTransaction() const { return sqlite3_get_autocommit(db_) == 0; }

Statement::Statement(Database* db, std::string_view sql) : db_(db), sql_head_(Head(sql)) {
  const int rc =
      sqlite3_prepare_v2(db->handle(), sql.data(), static_cast<int>(sql.size()), &stmt_, nullptr);
  if (rc != SQLITE_OK) db_->Fail(rc, sql_head_);
}

Statement::~Statement() { sqlite3_finalize(stmt_); }

Statement::Statement(Statement&& other) noexcept
    : db_(other.db_), stmt_(other.stmt_), sql_head_(std::move(other.sql_head_)) {
  other.stmt_ = nullptr;
}

Statement& Statement::Bind(int index, int64_t value) {
  const int rc = sqlite3_bind_int64(stmt_, index, value);
  if (rc != SQLITE_OK) db_->Fail(rc, sql_head_);
  return *this;
}

Statement& Statement::Bind(int index, double value) {
  const int rc = sqlite3_bind_double(stmt_, index, value);
  if (rc != SQLITE_OK) db_->Fail(rc, sql_head_);
  return *this;
}

Statement& Statement::Bind(int index, std::string_view text) {
  const int rc =
      sqlite3_bind_text(stmt_, index, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
  if (rc != SQLITE_OK) db_->Fail(rc, sql_head_);
  return *this;
}

Statement& Statement::BindNull(int index) {
  const int rc = sqlite3_bind_null(stmt_, index);
  if (rc != SQLITE_OK) db_->Fail(rc, sql_head_);
  return *this;
}

bool Statement::Step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  sqlite3_reset(stmt_);
  db_->Fail(rc, sql_head_);
}

void Statement::Run() {
  if (Step()) throw Error(db_->path() + ": statement returned rows [" + sql_head_ + "]");
}

void Statement::Reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

bool Statement::IsNull(int column) const {
  return sqlite3_column_type(stmt_, column) == SQLITE_NULL;
}
int64_t Statement::Int(int column) const { return sqlite3_column_int64(stmt_, column); }
double Statement::Double(int column) const { return sqlite3_column_double(stmt_, column); }

std::string Statement::Text(int column) const {
  const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, column));
  return text != nullptr ? std::string(text, sqlite3_column_bytes(stmt_, column)) : std::string();
}

std::optional<int64_t> Statement::OptionalInt(int column) const {
  if (IsNull(column)) return std::nullopt;
  return Int(column);
}

std::optional<double> Statement::OptionalDouble(int column) const {
  if (IsNull(column)) return std::nullopt;
  return Double(column);
}

Transaction::Transaction(Database* db) : db_(db) { db_->Exec("BEGIN IMMEDIATE"); }

Transaction::~Transaction() {
  if (done_) return;
  // Never throws from a destructor: a failed rollback leaves SQLite to roll back on close.
  sqlite3_exec(db_->handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::Commit() {
  db_->Exec("COMMIT");
  done_ = true;
}

}  // namespace rivage::sql
