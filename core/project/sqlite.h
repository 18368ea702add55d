#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

// The one thin layer over SQLite's C API (everything else in core/ talks to the project
// through it, and never includes sqlite3.h). Every failure throws rivage::Error whose message
// names the database file and, for statements, the start of the SQL.
namespace rivage::sql {

class Statement;

class Database {
 public:
  enum class Access { kReadOnly, kReadWrite, kReadWriteCreate };
  // Opens `path`; nothing is read yet (SQLite reads lazily), so a file that is not a database
  // fails on the first statement, not here. busy_timeout_ms: how long a write waits for
  // another writer (readers never wait in WAL mode).
  Database(const std::string& path, Access access, int busy_timeout_ms = 5000);
  // A private in-memory copy of a database file's bytes (SQLite's deserialize), named `name`
  // in messages. kReadOnly refuses writes; otherwise writes change the copy only.
  static Database FromBytes(std::string_view bytes, const std::string& name, Access access);
  Database(Database&& other) noexcept;
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;
  Database& operator=(Database&&) = delete;

  const std::string& path() const { return path_; }
  bool read_only() const { return access_ == Access::kReadOnly; }

  // Runs one or more statements that return no rows.
  void Exec(std::string_view sql);
  Statement Prepare(std::string_view sql);
  // The single integer a query such as "PRAGMA user_version" returns (nullopt: no row).
  std::optional<int64_t> QueryInt(std::string_view sql);
  bool TableExists(const std::string& table);
  int64_t LastInsertRowId() const;
  int Changes() const;
  bool InTransaction() const;

  // For the layer's own error messages: "<path>: <sqlite message>".
  [[noreturn]] void Fail(int code, std::string_view context) const;
  sqlite3* handle() { return db_; }

 private:
  Database(std::string path, Access access, sqlite3* db);

  std::string path_;
  Access access_;
  sqlite3* db_ = nullptr;
};

// A prepared statement. Bind indices start at 1 (SQLite's convention), columns at 0.
class Statement {
 public:
  Statement(Database* db, std::string_view sql);
  ~Statement();
  Statement(Statement&& other) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& operator=(Statement&&) = delete;

  Statement& Bind(int index, int64_t value);
  Statement& Bind(int index, int value) { return Bind(index, static_cast<int64_t>(value)); }
  Statement& Bind(int index, double value);
  Statement& Bind(int index, std::string_view text);
  Statement& Bind(int index, const char* text) { return Bind(index, std::string_view(text)); }
  Statement& Bind(int index, const std::string& text) {
    return Bind(index, std::string_view(text));
  }
  Statement& BindNull(int index);
  template <typename T>
  Statement& Bind(int index, const std::optional<T>& value) {
    return value ? Bind(index, *value) : BindNull(index);
  }

  // Advances to the next row: true when there is one, false when done.
  bool Step();
  // Runs a statement that returns no row (throws when it returns one).
  void Run();
  void Reset();  // to run it again with new bindings

  bool IsNull(int column) const;
  int64_t Int(int column) const;
  double Double(int column) const;
  std::string Text(int column) const;
  std::optional<int64_t> OptionalInt(int column) const;
  std::optional<double> OptionalDouble(int column) const;

 private:
  Database* db_;
  sqlite3_stmt* stmt_ = nullptr;
  std::string sql_head_;  // for messages
};

// BEGIN IMMEDIATE ... COMMIT: one write transaction, rolled back when destroyed uncommitted
// (an exception left the scope). IMMEDIATE takes the write lock at once, so two writers
// queue on the busy timeout instead of failing half-way.
class Transaction {
 public:
  explicit Transaction(Database* db);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void Commit();

 private:
  Database* db_;
  bool done_ = false;
};

}  // namespace rivage::sql
