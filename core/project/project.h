#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/project/records.h"
#include "core/project/schema.h"

namespace rivage::sql {
class Database;
}

namespace rivage::project {

enum class OpenMode {
  kReadWrite,            // the one writer; refused when another process writes
  kReadWriteOrReadOnly,  // falls back to read-only when another process writes (see notice())
  kReadOnly,             // viewers and `project info`: never writes, never waits for a writer
};

// A project file: one SQLite database (`P.rivage`, WAL journal) and a cache folder beside it
// (`P.rivage-cache/`) for bulky data (flows, warps, features) that the tables name by paths
// relative to it. Every write is one transaction, so a process killed at any moment leaves a
// file that opens and holds every committed result.
//
// One process writes at a time: a read-write Project holds an exclusive lock
// (`P.rivage-cache/writer.lock`, released by the system when the process dies, even by
// SIGKILL); readers never wait for it (WAL). A corrupt, truncated or newer file is refused with
// rivage::Error naming the file and what is wrong, and is never modified.
//
// Thread-safe: every method takes the project's lock, so the tasks of an engine may share one
// Project.
class Project {
 public:
  // Creates a new, empty project; throws rivage::Error when `path` exists.
  static Project Create(const std::string& path);
  static Project Open(const std::string& path, OpenMode mode = OpenMode::kReadWrite);
  // Opens `path` read-write, creating it when it does not exist.
  static Project OpenOrCreate(const std::string& path);
  // A project file's bytes, opened as Open opens the file (the same checks, and the migrations
  // for a writer) on a private in-memory copy named `name` in messages: writes change the copy
  // only, and there is no cache folder. For reading a project that is not on disk, and for the
  // project_opener fuzz target, which would otherwise spend its time in file system calls.
  static Project OpenBytes(std::string_view bytes, const std::string& name, OpenMode mode);

  Project(Project&&) noexcept;
  Project& operator=(Project&&) noexcept;
  ~Project();

  const std::string& path() const;
  // `path` + "-cache": where bulky files live. Exists for a writer; may be absent for a reader.
  std::string cache_dir() const;
  // The absolute path of a file named relative to the cache folder.
  std::string CachePath(const std::string& relative) const;
  bool read_only() const;
  // Why a kReadWriteOrReadOnly open fell back to read-only (empty otherwise).
  const std::string& notice() const;

  // A module's schema version in this file (0: the module has no tables here).
  int SchemaVersion(const std::string& module = "core") const;
  // Applies the module's migrations newer than the file's, each in one transaction. Throws
  // rivage::Error when the file holds a newer version of the module than `module` knows, or
  // (with pending migrations) when the project is read-only.
  void Migrate(const SchemaModule& module);

  // Runs `write` as one transaction (committed when it returns, rolled back when it throws).
  // Project's own store methods may be called inside it; they then join this transaction.
  void Write(const std::function<void(sql::Database& db)>& write);
  // Runs `read` inside one read transaction: every query it makes sees the same moment, even
  // while another process writes.
  void Read(const std::function<void()>& read);
  // The database for a module's own queries (labels, ...). Use Write() for writes.
  sql::Database& db();

  // "ok", or what SQLite's PRAGMA integrity_check reports.
  std::string CheckIntegrity();

  // --- Surveys (keyed by id; storing a known id replaces its record) ---
  void StoreSurvey(const SurveyRecord& survey);
  std::vector<SurveyRecord> Surveys();  // by date, then id
  std::optional<SurveyRecord> FindSurvey(const std::string& id);

  // --- Alignments and view sets (a re-store with the same identity replaces it, same id) ---
  int64_t StoreAlignment(const AlignmentRecord& alignment);  // returns its id
  std::optional<AlignmentRecord> FindAlignment(int64_t id);
  std::optional<AlignmentRecord> FindAlignment(const std::string& a, const std::string& b,
                                               const std::string& method,
                                               const std::string& options_key);
  int64_t StoreViewSet(const ViewSetRecord& viewset);
  std::optional<ViewSetRecord> FindViewSet(int64_t id);
  std::optional<ViewSetRecord> FindViewSet(const std::string& a, const std::string& b,
                                           const std::string& options_key);

  // --- Comparisons ---
  // The comparison of (a, b, method, options_key): the stored one when there is one (a re-run
  // resumes it), else a new one with status running. a and b must be stored surveys.
  ComparisonRecord FindOrCreateComparison(const std::string& a, const std::string& b,
                                          const std::string& method,
                                          const std::string& options_key);
  // Writes every field of `comparison` (found by its id; updated_at is set here).
  void UpdateComparison(const ComparisonRecord& comparison);
  std::optional<ComparisonRecord> FindComparison(int64_t id);
  // All comparisons, by id; with a (and b) given, only those of that reference (and target).
  std::vector<ComparisonRecord> Comparisons(const std::string& a = {}, const std::string& b = {});

  // --- Pairs ---
  // Stores the pair (comparison, index). Idempotent: returns false, writing nothing, when that
  // pair is stored with the same key; replaces it when its key differs.
  bool StorePair(const PairRecord& pair);
  // True when the pair is stored with this key (a resumed comparison skips it).
  bool HasPair(int64_t comparison, int index, const std::string& key);
  std::optional<PairRecord> FindPair(int64_t comparison, int index);
  std::vector<PairRecord> Pairs(int64_t comparison);  // by index
  // Over one comparison, or over every pair of the project when comparison is 0.
  QualityCounts CountQuality(int64_t comparison = 0);
  ProjectCounts Counts();

 private:
  struct State;
  explicit Project(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace rivage::project
