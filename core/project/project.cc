#include "core/project/project.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <mutex>

#include "core/project/sqlite.h"
#include "core/util/error.h"
#include "core/util/file.h"

namespace rivage::project {
namespace {

constexpr const char* kCacheSuffix = "-cache";
constexpr const char* kLockName = "writer.lock";

std::string NowIso() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

uint32_t BigEndian32(const unsigned char* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
}

// The checks of CheckFileHeader on the file's first bytes (up to 100) and its size.
// `wal_pending`: a non-empty write-ahead log lies beside it, which SQLite replays, so the
// file's size proves nothing then.
void CheckHeader(const std::string& name, const unsigned char* bytes, size_t available,
                 uintmax_t size, bool wal_pending) {
  if (size == 0) throw Error(name + ": empty file, not a Rivage project");
  static const char kMagic[] = "SQLite format 3";  // and its terminating NUL
  if (available < 100 || std::memcmp(bytes, kMagic, sizeof(kMagic)) != 0)
    throw Error(name + ": not a Rivage project (not an SQLite database, or its header is damaged)");
  uint32_t page_size = (uint32_t{bytes[16]} << 8) | bytes[17];
  if (page_size == 1) page_size = 65536;
  if (page_size < 512 || (page_size & (page_size - 1)) != 0)
    throw Error(name + ": the file is damaged (page size " + std::to_string(page_size) + ")");
  if (wal_pending) return;
  if (size % page_size != 0)
    throw Error(name + ": truncated or damaged (" + std::to_string(size) +
                " bytes, not a whole number of " + std::to_string(page_size) + "-byte pages)");
  const uint32_t change_counter = BigEndian32(bytes + 24);
  const uint32_t pages = BigEndian32(bytes + 28);
  const uint32_t valid_for = BigEndian32(bytes + 92);
  if (pages != 0 && valid_for == change_counter && uintmax_t{pages} * page_size > size)
    throw Error(name + ": truncated (" + std::to_string(size) + " bytes; its header says " +
                std::to_string(uintmax_t{pages} * page_size) + ")");
}

// What SQLite would only find at the first query, with a message a person can act on: a
// missing, empty, foreign or cut-off file. Reads, never writes.
void CheckFileHeader(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw Error(path + ": no such project file");
  if (!std::filesystem::is_regular_file(status)) throw Error(path + ": not a file");
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw Error(path + ": cannot read: " + ec.message());
  if (size == 0) throw Error(path + ": empty file, not a Rivage project");
  unsigned char header[100] = {};
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read the file");
  in.read(reinterpret_cast<char*>(header), sizeof(header));
  const std::string wal = path + "-wal";
  const bool wal_pending = FileExists(wal) && std::filesystem::file_size(wal, ec) > 0 && !ec;
  CheckHeader(path, header, static_cast<size_t>(in.gcount()), size, wal_pending);
}

int ReadSchemaVersion(sql::Database& db, const std::string& module) {
  if (!db.TableExists("rivage_schema")) return 0;
  sql::Statement s = db.Prepare("SELECT version FROM rivage_schema WHERE module = ?");
  s.Bind(1, module);
  return s.Step() ? static_cast<int>(s.Int(0)) : 0;
}

// Refuses what this build must not touch; reads only.
void ValidateContents(sql::Database& db) {
  const int64_t app_id = db.QueryInt("PRAGMA application_id").value_or(0);
  const bool has_schema = db.TableExists("rivage_schema");
  if (app_id != kApplicationId || !has_schema)
    throw Error(db.path() + ": not a Rivage project (an SQLite database without Rivage's tables)");
  const int version = ReadSchemaVersion(db, "core");
  const int latest = CoreSchema().latest();
  if (version > latest)
    throw Error(db.path() + ": written by a newer version of Rivage (core schema version " +
                std::to_string(version) + "; this build reads up to " + std::to_string(latest) +
                "): open it with that version");
  if (version < 1) throw Error(db.path() + ": not a Rivage project (no core schema version)");
  sql::Statement check = db.Prepare("PRAGMA quick_check(5)");
  std::string problems;
  while (check.Step()) {
    const std::string row = check.Text(0);
    if (row == "ok") break;
    problems += (problems.empty() ? "" : "; ") + row;
  }
  if (!problems.empty()) throw Error(db.path() + ": the file is damaged: " + problems);
}

// The single-writer lock: an flock on a file in the cache folder, which the system releases
// when the process ends however it ends. Returns the descriptor, or -1 with `holder` set to
// what the lock file says about the process that holds it.
int TryLockWriter(const std::string& cache_dir, std::string* holder) {
  const std::string lock_path = JoinPath(cache_dir, kLockName);
  const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(lock_path + ": cannot create the project's lock file");
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    char buffer[64] = {};
    const ssize_t n = ::pread(fd, buffer, sizeof(buffer) - 1, 0);
    *holder = n > 0 ? std::string(buffer, static_cast<size_t>(n)) : std::string("?");
    while (!holder->empty() && (holder->back() == '\n' || holder->back() == ' '))
      holder->pop_back();
    ::close(fd);
    return -1;
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) == 0) (void)!::pwrite(fd, pid.data(), pid.size(), 0);
  return fd;
}

void ApplyConnectionSettings(sql::Database& db) {
  db.Exec("PRAGMA foreign_keys = ON");
  if (db.read_only()) return;
  // WAL: readers never block the writer nor wait for it. FULL: a commit is on disk before
  // the call returns (what is acknowledged survives a power cut too, not only a kill).
  const std::string mode = [&] {
    sql::Statement s = db.Prepare("PRAGMA journal_mode = WAL");
    return s.Step() ? s.Text(0) : std::string();
  }();
  if (mode != "wal") throw Error(db.path() + ": cannot switch to WAL mode (got '" + mode + "')");
  db.Exec("PRAGMA synchronous = FULL");
}

void ApplyMigrations(sql::Database& db, const SchemaModule& module) {
  module.Check();
  const int current = ReadSchemaVersion(db, module.name);
  if (current > module.latest())
    throw Error(db.path() + ": written by a newer version of Rivage ('" + module.name +
                "' schema version " + std::to_string(current) + "; this build knows up to " +
                std::to_string(module.latest()) + ")");
  if (current == module.latest()) return;
  if (db.read_only())
    throw Error(db.path() + ": opened read-only, so '" + module.name +
                "' cannot be migrated from version " + std::to_string(current) + " to " +
                std::to_string(module.latest()));
  for (const Migration& m : module.migrations) {
    if (m.version <= current) continue;
    sql::Transaction transaction(&db);
    try {
      db.Exec(m.sql);
    } catch (const Error& e) {
      throw Error(std::string(e.what()) + " (migration '" + module.name + "' " +
                  std::to_string(m.version) + ": " + m.description + ")");
    }
    sql::Statement s = db.Prepare(
        "INSERT INTO rivage_schema(module, version, updated_at) VALUES(?, ?, ?) "
        "ON CONFLICT(module) DO UPDATE SET version = excluded.version, "
        "updated_at = excluded.updated_at");
    s.Bind(1, module.name).Bind(2, m.version).Bind(3, NowIso()).Run();
    transaction.Commit();
  }
}

}  // namespace

const char* QualityName(Quality quality) {
  switch (quality) {
    case Quality::kPrecise:
      return "precise";
    case Quality::kCoarse:
      return "coarse";
    case Quality::kMisaligned:
      return "misaligned";
  }
  return "misaligned";
}

std::optional<Quality> QualityFromName(std::string_view name) {
  for (Quality q : {Quality::kPrecise, Quality::kCoarse, Quality::kMisaligned})
    if (name == QualityName(q)) return q;
  return std::nullopt;
}

const char* ComparisonStatusName(ComparisonStatus status) {
  switch (status) {
    case ComparisonStatus::kRunning:
      return "running";
    case ComparisonStatus::kDone:
      return "done";
    case ComparisonStatus::kFailed:
      return "failed";
    case ComparisonStatus::kCancelled:
      return "cancelled";
  }
  return "running";
}

namespace {

ComparisonStatus StatusFromName(const std::string& name) {
  for (ComparisonStatus s : {ComparisonStatus::kRunning, ComparisonStatus::kDone,
                             ComparisonStatus::kFailed, ComparisonStatus::kCancelled})
    if (name == ComparisonStatusName(s)) return s;
  return ComparisonStatus::kFailed;
}

}  // namespace

struct Project::State {
  std::string path;
  bool read_only = false;
  std::string notice;
  int lock_fd = -1;
  bool in_memory = false;  // OpenBytes: no file, no cache folder, no lock
  std::unique_ptr<sql::Database> db;
  std::recursive_mutex mutex;

  ~State() {
    db.reset();  // closes (and checkpoints) before the lock goes
    if (lock_fd >= 0) ::close(lock_fd);
  }

  // Runs `fn` inside a write transaction (joining the caller's, inside Project::Write).
  template <typename F>
  auto Write(F&& fn) {
    if (read_only) throw Error(path + ": opened read-only; cannot write");
    if (db->InTransaction()) return fn();
    sql::Transaction transaction(db.get());
    if constexpr (std::is_void_v<decltype(fn())>) {
      fn();
      transaction.Commit();
    } else {
      auto result = fn();
      transaction.Commit();
      return result;
    }
  }
};

Project::Project(std::unique_ptr<State> state) : state_(std::move(state)) {}
Project::Project(Project&&) noexcept = default;
Project& Project::operator=(Project&&) noexcept = default;
Project::~Project() = default;

Project Project::Create(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) throw Error(path + ": already exists");
  // Built under a temporary name and renamed: a project file is whole or absent.
  const std::string temp = path + ".creating-" + std::to_string(::getpid());
  try {
    {
      sql::Database db(temp, sql::Database::Access::kReadWriteCreate);
      ApplyConnectionSettings(db);
      sql::Transaction transaction(&db);
      db.Exec("PRAGMA application_id = " + std::to_string(kApplicationId));
      db.Exec(
          "CREATE TABLE rivage_schema(module TEXT PRIMARY KEY, version INTEGER NOT NULL, "
          "updated_at TEXT NOT NULL)");
      transaction.Commit();
      ApplyMigrations(db, CoreSchema());
      db.Exec("PRAGMA journal_mode = DELETE");  // one file to rename
    }
    std::filesystem::rename(temp, path);
  } catch (...) {
    std::filesystem::remove(temp, ec);
    std::filesystem::remove(temp + "-wal", ec);
    std::filesystem::remove(temp + "-shm", ec);
    throw;
  }
  return Open(path, OpenMode::kReadWrite);
}

Project Project::OpenOrCreate(const std::string& path) {
  std::error_code ec;
  return std::filesystem::exists(path, ec) ? Open(path, OpenMode::kReadWrite) : Create(path);
}

Project Project::Open(const std::string& path, OpenMode mode) {
  CheckFileHeader(path);
  auto state = std::make_unique<State>();
  state->path = path;
  {
    // Validated through a read-only connection first, so a file this build refuses is
    // never written to (not even by SQLite's WAL recovery).
    sql::Database probe(path, sql::Database::Access::kReadOnly);
    ValidateContents(probe);
  }
  state->read_only = mode == OpenMode::kReadOnly;
  if (!state->read_only) {
    const std::string cache = path + kCacheSuffix;
    CreateDirectories(cache);
    std::string holder;
    state->lock_fd = TryLockWriter(cache, &holder);
    if (state->lock_fd < 0) {
      const std::string message =
          path + ": open for writing in another process (pid " + holder + ")";
      if (mode == OpenMode::kReadWrite)
        throw Error(message + "; close it there first, or open the project read-only");
      state->read_only = true;
      state->notice = message + "; opened read-only";
    }
  }
  state->db =
      std::make_unique<sql::Database>(path, state->read_only ? sql::Database::Access::kReadOnly
                                                             : sql::Database::Access::kReadWrite);
  ApplyConnectionSettings(*state->db);
  if (!state->read_only) ApplyMigrations(*state->db, CoreSchema());
  return Project(std::move(state));
}

Project Project::OpenBytes(std::string_view bytes, const std::string& name, OpenMode mode) {
  CheckHeader(name, reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(),
              bytes.size(), false);
  auto state = std::make_unique<State>();
  state->path = name;
  state->read_only = mode == OpenMode::kReadOnly;
  state->in_memory = true;
  state->db = std::make_unique<sql::Database>(sql::Database::FromBytes(
      bytes, name,
      state->read_only ? sql::Database::Access::kReadOnly : sql::Database::Access::kReadWrite));
  // Open validates through a read-only probe so that a refused file is never written; a
  // private copy cannot be harmed, so its own connection is validated (before any migration).
  ValidateContents(*state->db);
  state->db->Exec("PRAGMA foreign_keys = ON");
  if (!state->read_only) ApplyMigrations(*state->db, CoreSchema());
  return Project(std::move(state));
}

const std::string& Project::path() const { return state_->path; }
std::string Project::cache_dir() const {
  if (state_->in_memory) throw Error(state_->path + ": held in memory, it has no cache folder");
  return state_->path + kCacheSuffix;
}
std::string Project::CachePath(const std::string& relative) const {
  return JoinPath(cache_dir(), relative);
}
bool Project::read_only() const { return state_->read_only; }
const std::string& Project::notice() const { return state_->notice; }

int Project::SchemaVersion(const std::string& module) const {
  std::lock_guard<std::recursive_mutex> lock(state_->mutex);
  return ReadSchemaVersion(*state_->db, module);
}

void Project::Migrate(const SchemaModule& module) {
  std::lock_guard<std::recursive_mutex> lock(state_->mutex);
  ApplyMigrations(*state_->db, module);
}

void Project::Write(const std::function<void(sql::Database& db)>& write) {
  std::lock_guard<std::recursive_mutex> lock(state_->mutex);
  state_->Write([&] { write(*state_->db); });
}

void Project::Read(const std::function<void()>& read) {
  std::lock_guard<std::recursive_mutex> lock(state_->mutex);
  sql::Database& db = *state_->db;
  if (db.InTransaction()) return read();
  db.Exec("BEGIN");
  try {
    read();
  } catch (...) {
    db.Exec("ROLLBACK");
    throw;
  }
  db.Exec("COMMIT");
}

sql::Database& Project::db() { return *state_->db; }

std::string Project::CheckIntegrity() {
  std::lock_guard<std::recursive_mutex> lock(state_->mutex);
  sql::Statement s = state_->db->Prepare("PRAGMA integrity_check");
  std::string out;
  while (s.Step()) out += (out.empty() ? "" : "; ") + s.Text(0);
  return out;
}

// ---------------------------------------------------------------- surveys

namespace {

constexpr const char* kSurveyColumns =
    "id, root, date, source, rows, frames, rejected, images_found, images_missing, flagged, "
    "warnings, errors, report_json, imported_at";

SurveyRecord ReadSurvey(const sql::Statement& s) {
  SurveyRecord r;
  r.id = s.Text(0);
  r.root = s.Text(1);
  r.date = s.Text(2);
  r.source = s.Text(3);
  r.rows = static_cast<int>(s.Int(4));
  r.frames = static_cast<int>(s.Int(5));
  r.rejected = static_cast<int>(s.Int(6));
  r.images_found = static_cast<int>(s.Int(7));
  r.images_missing = static_cast<int>(s.Int(8));
  r.flagged = static_cast<int>(s.Int(9));
  r.warnings = static_cast<int>(s.Int(10));
  r.errors = static_cast<int>(s.Int(11));
  r.report_json = s.Text(12);
  r.imported_at = s.Text(13);
  return r;
}

}  // namespace

void Project::StoreSurvey(const SurveyRecord& r) {
  std::lock_guard<std::recursive_mutex> lock(state_->mutex);
  RIVAGE_CHECK(!r.id.empty(), path() + ": a survey needs an id");
  state_->Write([&] {
    sql::Statement s = state_->db->Prepare(
        std::string("INSERT INTO surveys(") + kSurveyColumns +
        ") VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) ON CONFLICT(id) DO UPDATE SET "
        "root = excluded.root, date = excluded.date, source = excluded.source, "
        "rows = excluded.rows, frames = excluded.frames, rejected = excluded.rejected, "
        "images_found = excluded.images_found, images_missing = excluded.images_missing, "
        "flagged = excluded.flagged, warnings = excluded.warnings, errors = excluded.errors, "
        "report_json = excluded.report_json, imported_at = excluded.imported_at");
    s.Bind(1, r.id).Bind(2, r.root).Bind(3, r.date).Bind(4, r.source).Bind(5, r.rows);
    s.Bind(6, r.frames).Bind(7, r.rejected).Bind(8, r.images_found).Bind(9, r.images_missing);
    s.Bind(10, r.flagged).Bind(11, r.warnings).Bind(12, r.errors);
    s.Bind(13, r.report_json.empty() ? std::string("{}") : r.report_json);
    s.Bind(14, r.imported_at.empty() ? NowIso() : r.imported_at);
    s.Run();
  });
}

std::vector<SurveyRecord> Project::Surveys() {
  std::lock_guard<std::recursive_mutex> lock(state_->mutex);
  sql::Statement s = state_->db->Prepare(std::string("SELECT ") + kSurveyColumns +
                                         " FROM surveys ORDER BY date = '', date, id");
  std::vector<SurveyRecord> out;
  while (s.Step()) out.push_back(ReadSurvey(s));
  return out;
}

std::optional<SurveyRecord> Project::FindSurvey(const std::string& id) {
  std::lock_guard<std::recursive_mutex> lock(state_->mutex);
  sql::Statement s =
      state_->db->Prepare(std::string("SELECT ") + kSurveyColumns + " FROM surveys WHERE id = ?");
  s.Bind(1, id);
  if (!s.Step()) return std::nullopt;
  return ReadSurvey(s);
}

// ---------------------------------------------------------------- alignments, view sets

int64_t Project::StoreAlignment(const AlignmentRecord& r) {
  std::lock_guard<std::recursive_mutex> lock(state_->mutex);
  return state_->Write([&]() -> int64_t {
    sql::Database& db = *state_->db;
    sql::Statement find = db.Prepare(
        "SELECT id FROM alignments WHERE a = ? AND b = ? AND method = ? AND options_key = ?");
    find.Bind(1, r.a).Bind(2, r.b).Bind(3, r.method).Bind(4, r.options_key);
    int64_t id = 0;
    if (find.Step()) {
      id = find.Int(0);
      sql::Statement update =
          db.Prepare("UPDATE alignments SET time_s = ?, created_at = ? WHERE id = ?");
      update.Bind(1, r.time_s).Bind(2, NowIso()).Bind(3, id).Run();
      db.Prepare("DELETE FROM alignment_matches WHERE alignment = ?").Bind(1, id).Run();
    } else {
      sql::Statement insert = db.Prepare(
          "INSERT INTO alignments(a, b, method, options_key, time_s, created_at) "
          "VALUES(?, ?, ?, ?, ?, ?)");
      insert.Bind(1, r.a).Bind(2, r.b).Bind(3, r.method).Bind(4, r.options_key);
      insert.Bind(5, r.time_s).Bind(6, NowIso()).Run();
      id = db.LastInsertRowId();
    }
    sql::Statement match = db.Prepare(
        "INSERT INTO alignment_matches(alignment, a_seq, b_seq, score) VALUES(?, ?, ?, ?)");
    for (const align::FrameMatch& m : r.matches) {
      match.Bind(1, id).Bind(2, int64_t{m.a_seq}).Bind(3, int64_t{m.b_seq}).Bind(4, m.score);
      match.Run();
      match.Reset();
    }
    return id;
  });
}

namespace {

std::optional<AlignmentRecord> ReadAlignment(sql::Database& db, sql::Statement& s) {
  if (!s.Step()) return std::nullopt;
  AlignmentRecord r;
  r.id = s.Int(0);
  r.a = s.Text(1);
  r.b = s.Text(2);
  r.method = s.Text(3);
  r.options_key = s.Text(4);
  r.time_s = s.Double(5);
  r.created_at = s.Text(6);
  sql::Statement m = db.Prepare(
      "SELECT a_seq, b_seq, score FROM alignment_matches WHERE alignment = ? ORDER BY a_seq");
  m.Bind(1, r.id);
  while (m.Step()) r.matches.push_back({m.Int(0), m.Int(1), m.Double(2)});
  return r;
}

constexpr const char* kAlignmentSelect =
    "SELECT id, a, b, method, options_key, time_s, created_at FROM alignments ";

}  // namespace

std::optional<AlignmentRecord> Project::FindAlignment(int64_t id) {
  std::lock_guard<std::recursive_mutex> lock(state_->mutex);
  sql::Statement s = state_->db->Prepare(std::string(kAlignmentSelect) + "WHERE id = ?");
  s.Bind(1, id);
  return ReadAlignment(*state_->db, s);
}

std::optional<AlignmentRecord> Project::FindAlignment(const std::string& a, const std::string& b,
                                                      const std::string& method,
                                                      const std::string& options_key) {
  std::lock_guard<std::recursive_mutex> lock(state_->mutex);
  sql::Statement s = state_->db->Prepare(
      std::string(kAlignmentSelect) + "WHERE a = ? AND b = ? AND method = ? AND options_key = ?");
  s.Bind(1, a).Bind(2, b).Bind(3, method).Bind(4, options_key);
  return ReadAlignment(*state_->db, s);
}

int64_t Project::StoreViewSet(const ViewSetRecord& r) {
  std::lock_guard<std::recursive_mutex> lock(state_->mutex);
  return state_->Write([&]() -> int64_t {
    sql::Database& db = *state_->db;
    sql::Statement find =
        db.Prepare("SELECT id FROM viewsets WHERE a = ? AND b = ? AND options_key = ?");
    find.Bind(1, r.a).Bind(2, r.b).Bind(3, r.options_key);
    int64_t id = 0;
    if (find.Step()) {
      id = find.Int(0);
      sql::Statement update = db.Prepare(
          "UPDATE viewsets SET alignment = ?, candidates = ?, coverage = ?, time_s = ?, "
          "created_at = ? WHERE id = ?");
      update.Bind(1, r.alignment > 0 ? std::optional<int64_t>(r.alignment) : std::nullopt);
      update.Bind(2, r.candidates).Bind(3, r.coverage).Bind(4, r.time_s).Bind(5, NowIso());
      update.Bind(6, id).Run();
      db.Prepare("DELETE FROM viewset_pairs WHERE viewset = ?").Bind(1, id).Run();
    } else {
      sql::Statement insert = db.Prepare(
          "INSERT INTO viewsets(alignment, a, b, options_key, candidates, coverage, time_s, "
          "created_at) VALUES(?, ?, ?, ?, ?, ?, ?, ?)");
      insert.Bind(1, r.alignment > 0 ? std::optional<int64_t>(r.alignment) : std::nullopt);
      insert.Bind(2, r.a).Bind(3, r.b).Bind(4, r.options_key).Bind(5, r.candidates);
      insert.Bind(6, r.coverage).Bind(7, r.time_s).Bind(8, NowIso()).Run();
      id = db.LastInsertRowId();
    }
    sql::Statement pair =
        db.Prepare("INSERT INTO viewset_pairs(viewset, idx, a_seq, b_seq) VALUES(?, ?, ?, ?)");
    for (size_t i = 0; i < r.pairs.size(); ++i) {
      pair.Bind(1, id).Bind(2, static_cast<int64_t>(i));
      pair.Bind(3, int64_t{r.pairs[i].a_seq}).Bind(4, int64_t{r.pairs[i].b_seq}).Run();
      pair.Reset();
    }
    return id;
  });
}

namespace {

std::optional<ViewSetRecord> ReadViewSet(sql::Database& db, sql::Statement& s) {
  if (!s.Step()) return std::nullopt;
  ViewSetRecord r;
  r.id = s.Int(0);
  r.alignment = s.OptionalInt(1).value_or(0);
  r.a = s.Text(2);
  r.b = s.Text(3);
  r.options_key = s.Text(4);
  r.candidates = static_cast<int>(s.Int(5));
  r.coverage = s.Double(6);
  r.time_s = s.Double(7);
  r.created_at = s.Text(8);
  sql::Statement p =
      db.Prepare("SELECT a_seq, b_seq FROM viewset_pairs WHERE viewset = ? ORDER BY idx");
  p.Bind(1, r.id);
  while (p.Step()) r.pairs.push_back({p.Int(0), p.Int(1)});
  return r;
}

constexpr const char* kViewSetSelect =
    "SELECT id, alignment, a, b, options_key, candidates, coverage, time_s, created_at "
    "FROM viewsets ";

}  // namespace

std::optional<ViewSetRecord> Project::FindViewSet(int64_t id) {
  std::lock_guard<std::recursive_mutex> lock(state_->mutex);
  sql::Statement s = state_->db->Prepare(std::string(kViewSetSelect) + "WHERE id = ?");
  s.Bind(1, id);
  return ReadViewSet(*state_->db, s);
}

std::optional<ViewSetRecord> Project::FindViewSet(const std::string& a, const std::string& b,
                                                  const std::string& options_key) {
  std::lock_guard<std::recursive_mutex> lock(state_->mutex);
  sql::Statement s = state_->db->Prepare(std::string(kViewSetSelect) +
                                         "WHERE a = ? AND b = ? AND options_key = ?");
  s.Bind(1, a).Bind(2, b).Bind(3, options_key);
  return ReadViewSet(*state_->db, s);
}

// ---------------------------------------------------------------- comparisons

namespace {

constexpr const char* kComparisonSelect =
    "SELECT id, a, b, method, options_key, status, alignment, viewset, candidates, selected, "
    "registered, reused, coverage, time_s, error, created_at, updated_at FROM comparisons ";

ComparisonRecord ReadComparison(const sql::Statement& s) {
  ComparisonRecord r;
  r.id = s.Int(0);
  r.a = s.Text(1);
  r.b = s.Text(2);
  r.method = s.Text(3);
  r.options_key = s.Text(4);
  r.status = StatusFromName(s.Text(5));
  r.alignment = s.OptionalInt(6).value_or(0);
  r.viewset = s.OptionalInt(7).value_or(0);
  r.candidates = static_cast<int>(s.Int(8));
  r.selected = static_cast<int>(s.Int(9));
  r.registered = static_cast<int>(s.Int(10));
  r.reused = static_cast<int>(s.Int(11));
  r.coverage = s.Double(12);
  r.time_s = s.Double(13);
  r.error = s.Text(14);
  r.created_at = s.Text(15);
  r.updated_at = s.Text(16);
  return r;
}

}  // namespace

ComparisonRecord Project::FindOrCreateComparison(const std::string& a, const std::string& b,
                                                 const std::string& method,
                                                 const std::string& options_key) {
  std::lock_guard<std::recursive_mutex> lock(state_->mutex);
  return state_->Write([&] {
    sql::Database& db = *state_->db;
    sql::Statement find = db.Prepare(std::string(kComparisonSelect) +
                                     "WHERE a = ? AND b = ? AND method = ? AND options_key = ?");
    find.Bind(1, a).Bind(2, b).Bind(3, method).Bind(4, options_key);
    if (find.Step()) return ReadComparison(find);
    for (const std::string& id : {a, b}) {
      sql::Statement survey = db.Prepare("SELECT 1 FROM surveys WHERE id = ?");
      survey.Bind(1, id);
      if (!survey.Step()) throw Error(path() + ": no survey '" + id + "' in this project");
    }
    const std::string now = NowIso();
    sql::Statement insert = db.Prepare(
        "INSERT INTO comparisons(a, b, method, options_key, status, created_at, updated_at) "
        "VALUES(?, ?, ?, ?, 'running', ?, ?)");
    insert.Bind(1, a).Bind(2, b).Bind(3, method).Bind(4, options_key).Bind(5, now).Bind(6, now);
    insert.Run();
    ComparisonRecord r;
    r.id = db.LastInsertRowId();
    r.a = a;
    r.b = b;
    r.method = method;
    r.options_key = options_key;
    r.created_at = r.updated_at = now;
    return r;
  });
}

void Project::UpdateComparison(const ComparisonRecord& r) {
  std::lock_guard<std::recursive_mutex> lock(state_->mutex);
  state_->Write([&] {
    sql::Statement s = state_->db->Prepare(
        "UPDATE comparisons SET status = ?, alignment = ?, viewset = ?, candidates = ?, "
        "selected = ?, registered = ?, reused = ?, coverage = ?, time_s = ?, error = ?, "
        "updated_at = ? WHERE id = ?");
    s.Bind(1, ComparisonStatusName(r.status));
    s.Bind(2, r.alignment > 0 ? std::optional<int64_t>(r.alignment) : std::nullopt);
    s.Bind(3, r.viewset > 0 ? std::optional<int64_t>(r.viewset) : std::nullopt);
    s.Bind(4, r.candidates).Bind(5, r.selected).Bind(6, r.registered).Bind(7, r.reused);
    s.Bind(8, r.coverage).Bind(9, r.time_s).Bind(10, r.error).Bind(11, NowIso()).Bind(12, r.id);
    s.Run();
    if (state_->db->Changes() != 1)
      throw Error(path() + ": no comparison " + std::to_string(r.id) + " to update");
  });
}

std::optional<ComparisonRecord> Project::FindComparison(int64_t id) {
  std::lock_guard<std::recursive_mutex> lock(state_->mutex);
  sql::Statement s = state_->db->Prepare(std::string(kComparisonSelect) + "WHERE id = ?");
  s.Bind(1, id);
  if (!s.Step()) return std::nullopt;
  return ReadComparison(s);
}

std::vector<ComparisonRecord> Project::Comparisons(const std::string& a, const std::string& b) {
  std::lock_guard<std::recursive_mutex> lock(state_->mutex);
  sql::Statement s = state_->db->Prepare(std::string(kComparisonSelect) +
                                         "WHERE (?1 = '' OR a = ?1) AND (?2 = '' OR b = ?2) "
                                         "ORDER BY id");
  s.Bind(1, a).Bind(2, b);
  std::vector<ComparisonRecord> out;
  while (s.Step()) out.push_back(ReadComparison(s));
  return out;
}

// ---------------------------------------------------------------- pairs

namespace {

constexpr const char* kPairSelect =
    "SELECT comparison, idx, a_seq, b_seq, flow, warp, consistency, energy, consistent_fraction, "
    "quality, key, time_s, created_at FROM pairs ";

PairRecord ReadPair(const sql::Statement& s) {
  PairRecord r;
  r.comparison = s.Int(0);
  r.index = static_cast<int>(s.Int(1));
  r.a_seq = s.Int(2);
  r.b_seq = s.Int(3);
  r.flow = s.Text(4);
  r.warp = s.Text(5);
  r.consistency = s.Text(6);
  r.energy = s.Double(7);
  r.consistent_fraction = s.Double(8);
  r.quality = QualityFromName(s.Text(9)).value_or(Quality::kMisaligned);
  r.key = s.Text(10);
  r.time_s = s.Double(11);
  r.created_at = s.Text(12);
  return r;
}

}  // namespace

bool Project::StorePair(const PairRecord& r) {
  std::lock_guard<std::recursive_mutex> lock(state_->mutex);
  RIVAGE_CHECK(r.index >= 0, path() + ": pair index " + std::to_string(r.index) + " < 0");
  return state_->Write([&] {
    if (HasPair(r.comparison, r.index, r.key)) return false;
    sql::Statement comparison = state_->db->Prepare("SELECT 1 FROM comparisons WHERE id = ?");
    comparison.Bind(1, r.comparison);
    if (!comparison.Step())
      throw Error(path() + ": no comparison " + std::to_string(r.comparison) + " for pair " +
                  std::to_string(r.index));
    sql::Statement s = state_->db->Prepare(
        "INSERT INTO pairs(comparison, idx, a_seq, b_seq, flow, warp, consistency, energy, "
        "consistent_fraction, quality, key, time_s, created_at) "
        "VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) ON CONFLICT(comparison, idx) DO UPDATE SET "
        "a_seq = excluded.a_seq, b_seq = excluded.b_seq, flow = excluded.flow, "
        "warp = excluded.warp, consistency = excluded.consistency, energy = excluded.energy, "
        "consistent_fraction = excluded.consistent_fraction, quality = excluded.quality, "
        "key = excluded.key, time_s = excluded.time_s, created_at = excluded.created_at");
    s.Bind(1, r.comparison).Bind(2, r.index).Bind(3, int64_t{r.a_seq}).Bind(4, int64_t{r.b_seq});
    s.Bind(5, r.flow).Bind(6, r.warp).Bind(7, r.consistency).Bind(8, r.energy);
    s.Bind(9, r.consistent_fraction).Bind(10, QualityName(r.quality)).Bind(11, r.key);
    s.Bind(12, r.time_s).Bind(13, r.created_at.empty() ? NowIso() : r.created_at).Run();
    return true;
  });
}

bool Project::HasPair(int64_t comparison, int index, const std::string& key) {
  std::lock_guard<std::recursive_mutex> lock(state_->mutex);
  sql::Statement s =
      state_->db->Prepare("SELECT 1 FROM pairs WHERE comparison = ? AND idx = ? AND key = ?");
  s.Bind(1, comparison).Bind(2, index).Bind(3, key);
  return s.Step();
}

std::optional<PairRecord> Project::FindPair(int64_t comparison, int index) {
  std::lock_guard<std::recursive_mutex> lock(state_->mutex);
  sql::Statement s =
      state_->db->Prepare(std::string(kPairSelect) + "WHERE comparison = ? AND idx = ?");
  s.Bind(1, comparison).Bind(2, index);
  if (!s.Step()) return std::nullopt;
  return ReadPair(s);
}

std::vector<PairRecord> Project::Pairs(int64_t comparison) {
  std::lock_guard<std::recursive_mutex> lock(state_->mutex);
  sql::Statement s =
      state_->db->Prepare(std::string(kPairSelect) + "WHERE comparison = ? ORDER BY idx");
  s.Bind(1, comparison);
  std::vector<PairRecord> out;
  while (s.Step()) out.push_back(ReadPair(s));
  return out;
}

QualityCounts Project::CountQuality(int64_t comparison) {
  std::lock_guard<std::recursive_mutex> lock(state_->mutex);
  sql::Statement s = state_->db->Prepare(
      "SELECT quality, count(*) FROM pairs WHERE ?1 = 0 OR comparison = ?1 GROUP BY quality");
  s.Bind(1, comparison);
  QualityCounts counts;
  while (s.Step()) {
    const int n = static_cast<int>(s.Int(1));
    switch (QualityFromName(s.Text(0)).value_or(Quality::kMisaligned)) {
      case Quality::kPrecise:
        counts.precise += n;
        break;
      case Quality::kCoarse:
        counts.coarse += n;
        break;
      case Quality::kMisaligned:
        counts.misaligned += n;
        break;
    }
  }
  return counts;
}

ProjectCounts Project::Counts() {
  ProjectCounts c;
  Read([&] {
    auto count = [&](const char* table) {
      return static_cast<int>(
          state_->db->QueryInt(std::string("SELECT count(*) FROM ") + table).value_or(0));
    };
    c.surveys = count("surveys");
    c.alignments = count("alignments");
    c.viewsets = count("viewsets");
    c.comparisons = count("comparisons");
    c.pairs = count("pairs");
    c.quality = CountQuality(0);
  });
  return c;
}

}  // namespace rivage::project
