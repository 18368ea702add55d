#include "core/project/project.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include "core/project/sqlite.h"
#include "core/util/error.h"
#include "core/util/file.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_paths.h"
#include "tests/support/time_budget.h"

namespace rivage::project {
namespace {

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// The message of the rivage::Error that `fn` throws ("" when it throws none).
template <typename F>
std::string ErrorOf(F&& fn) {
  try {
    fn();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// A project whose core schema claims version 99, checkpointed into the one file.
void MakeNewerSchemaProject(const std::string& path) {
  { Project::Create(path); }
  sql::Database db(path, sql::Database::Access::kReadWrite);
  db.Exec("UPDATE rivage_schema SET version = 99 WHERE module = 'core'");
  db.Exec("PRAGMA journal_mode = DELETE");
}

SurveyRecord Survey(const std::string& id) {
  SurveyRecord s;
  s.id = id;
  s.root = "/data/" + id;
  s.date = "2014-" + id.substr(2, 2) + "-" + id.substr(4, 2);
  s.source = s.root + "/image_auxilliary.csv";
  s.rows = s.frames = 400;
  s.images_found = 400;
  return s;
}

PairRecord Pair(int64_t comparison, int index, Quality quality, const std::string& key = "k") {
  PairRecord p;
  p.comparison = comparison;
  p.index = index;
  p.a_seq = 10 * index;
  p.b_seq = 10 * index + 3;
  p.flow = "c" + std::to_string(comparison) + "/" + std::to_string(index) + ".flo";
  p.warp = "c" + std::to_string(comparison) + "/" + std::to_string(index) + "_warp.png";
  p.consistency = "c" + std::to_string(comparison) + "/" + std::to_string(index) + "_cons.png";
  p.energy = 1000.0 + index;
  p.consistent_fraction = 0.8;
  p.quality = quality;
  p.key = key;
  return p;
}

// A project with two surveys and one comparison of `pairs` pairs; returns its comparison id.
int64_t Populate(Project* project, int pairs) {
  project->StoreSurvey(Survey("140106"));
  project->StoreSurvey(Survey("140120"));
  const ComparisonRecord c = project->FindOrCreateComparison("140106", "140120", "slam", "opt1");
  project->Write([&](sql::Database&) {  // one transaction: one sync, not one per pair
    for (int k = 0; k < pairs; ++k) project->StorePair(Pair(c.id, k, static_cast<Quality>(k % 3)));
  });
  return c.id;
}

TEST(Project, CreatesAnEmptyProjectWithItsCacheFolder) {
  testing::TempDir dir;
  const std::string path = dir / "p.rivage";
  {
    Project project = Project::Create(path);
    EXPECT_EQ(project.SchemaVersion(), CoreSchema().latest());
    EXPECT_EQ(project.SchemaVersion("labels"), 0);
    EXPECT_FALSE(project.read_only());
    EXPECT_TRUE(IsDirectory(project.cache_dir()));
    EXPECT_EQ(project.cache_dir(), path + "-cache");
    EXPECT_EQ(project.CachePath("c1/0.flo"), path + "-cache/c1/0.flo");
    const ProjectCounts counts = project.Counts();
    EXPECT_EQ(counts.surveys, 0);
    EXPECT_EQ(counts.pairs, 0);
    EXPECT_EQ(project.CheckIntegrity(), "ok");
  }
  EXPECT_EQ(ErrorOf([&] { Project::Create(path); }), path + ": already exists");
  EXPECT_EQ(ErrorOf([&] { Project::Open(dir / "none.rivage"); }),
            dir / "none.rivage" + ": no such project file");
  // Nothing is left of the temporary file it was built in.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 2);  // p.rivage and p.rivage-cache
}

TEST(Project, StoresAndQueriesEveryRecord) {
  testing::TempDir dir;
  const std::string path = dir / "p.rivage";
  int64_t c = 0;
  {
    Project project = Project::Create(path);
    c = Populate(&project, 7);
    SurveyRecord updated = Survey("140106");
    updated.frames = 399;
    project.StoreSurvey(updated);

    AlignmentRecord alignment;
    alignment.a = "140106";
    alignment.b = "140120";
    alignment.method = "slam";
    alignment.options_key = "o";
    alignment.matches = {{1, 5, 0.5}, {2, 6, 0.25}, {3, 8, 0.125}};
    const int64_t id = project.StoreAlignment(alignment);
    alignment.matches.pop_back();
    EXPECT_EQ(project.StoreAlignment(alignment), id);  // same identity, replaced

    ViewSetRecord viewset;
    viewset.alignment = id;
    viewset.a = "140106";
    viewset.b = "140120";
    viewset.options_key = "v";
    viewset.candidates = 40;
    viewset.coverage = 0.9;
    viewset.pairs = {{1, 5}, {2, 6}};
    project.StoreViewSet(viewset);
  }
  Project project = Project::Open(path, OpenMode::kReadOnly);
  EXPECT_TRUE(project.read_only());
  const std::vector<SurveyRecord> surveys = project.Surveys();
  ASSERT_EQ(surveys.size(), 2u);
  EXPECT_EQ(surveys[0].id, "140106");
  EXPECT_EQ(surveys[0].frames, 399);
  EXPECT_EQ(surveys[1].root, "/data/140120");
  EXPECT_FALSE(project.FindSurvey("150101"));

  const auto alignment = project.FindAlignment("140106", "140120", "slam", "o");
  ASSERT_TRUE(alignment);
  ASSERT_EQ(alignment->matches.size(), 2u);
  EXPECT_EQ(alignment->matches[1].b_seq, 6);
  EXPECT_EQ(alignment->matches[1].score, 0.25);
  const auto viewset = project.FindViewSet("140106", "140120", "v");
  ASSERT_TRUE(viewset);
  EXPECT_EQ(viewset->alignment, alignment->id);
  EXPECT_EQ(viewset->candidates, 40);
  ASSERT_EQ(viewset->pairs.size(), 2u);
  EXPECT_EQ(viewset->pairs[1].b_seq, 6);

  const std::vector<ComparisonRecord> comparisons = project.Comparisons("140106");
  ASSERT_EQ(comparisons.size(), 1u);
  EXPECT_EQ(comparisons[0].id, c);
  EXPECT_EQ(comparisons[0].status, ComparisonStatus::kRunning);
  EXPECT_TRUE(project.Comparisons("140120").empty());
  const std::vector<PairRecord> pairs = project.Pairs(c);
  ASSERT_EQ(pairs.size(), 7u);
  EXPECT_EQ(pairs[4].index, 4);
  EXPECT_EQ(pairs[4].b_seq, 43);
  EXPECT_EQ(pairs[4].flow, "c1/4.flo");
  EXPECT_EQ(pairs[4].quality, Quality::kCoarse);
  const QualityCounts q = project.CountQuality(c);
  EXPECT_EQ(q.precise, 3);
  EXPECT_EQ(q.coarse, 2);
  EXPECT_EQ(q.misaligned, 2);
  const ProjectCounts counts = project.Counts();
  EXPECT_EQ(counts.surveys, 2);
  EXPECT_EQ(counts.alignments, 1);
  EXPECT_EQ(counts.viewsets, 1);
  EXPECT_EQ(counts.comparisons, 1);
  EXPECT_EQ(counts.pairs, 7);
  EXPECT_EQ(counts.quality.total(), 7);
  EXPECT_EQ(ErrorOf([&] { project.StoreSurvey(Survey("140203")); }),
            path + ": opened read-only; cannot write");
}

TEST(Project, ComparisonsAndPairsAreIdempotentForResuming) {
  testing::TempDir dir;
  Project project = Project::Create(dir / "p.rivage");
  const int64_t c = Populate(&project, 0);
  EXPECT_EQ(project.FindOrCreateComparison("140106", "140120", "slam", "opt1").id, c);
  EXPECT_NE(project.FindOrCreateComparison("140106", "140120", "slam", "opt2").id, c);
  EXPECT_EQ(ErrorOf([&] { project.FindOrCreateComparison("140106", "990101", "slam", "o"); }),
            dir / "p.rivage" + ": no survey '990101' in this project");

  EXPECT_TRUE(project.StorePair(Pair(c, 0, Quality::kPrecise, "key-a")));
  EXPECT_FALSE(project.StorePair(Pair(c, 0, Quality::kMisaligned, "key-a")));  // skipped
  EXPECT_EQ(project.FindPair(c, 0)->quality, Quality::kPrecise);
  EXPECT_TRUE(project.HasPair(c, 0, "key-a"));
  EXPECT_FALSE(project.HasPair(c, 0, "key-b"));
  EXPECT_TRUE(project.StorePair(Pair(c, 0, Quality::kCoarse, "key-b")));  // inputs changed
  EXPECT_EQ(project.FindPair(c, 0)->quality, Quality::kCoarse);
  EXPECT_EQ(project.Pairs(c).size(), 1u);
  EXPECT_EQ(ErrorOf([&] { project.StorePair(Pair(99, 0, Quality::kCoarse)); }),
            dir / "p.rivage" + ": no comparison 99 for pair 0");

  ComparisonRecord record = *project.FindComparison(c);
  record.status = ComparisonStatus::kDone;
  record.selected = record.registered = 1;
  record.coverage = 0.75;
  project.UpdateComparison(record);
  EXPECT_EQ(project.FindComparison(c)->status, ComparisonStatus::kDone);
  EXPECT_EQ(project.FindComparison(c)->coverage, 0.75);
}

TEST(Project, WriteIsOneTransaction) {
  testing::TempDir dir;
  Project project = Project::Create(dir / "p.rivage");
  const int64_t c = Populate(&project, 0);
  EXPECT_THROW(project.Write([&](sql::Database&) {
    project.StorePair(Pair(c, 0, Quality::kPrecise));
    project.StorePair(Pair(c, 1, Quality::kPrecise));
    throw Error("stop half-way");
  }),
               Error);
  EXPECT_EQ(project.Pairs(c).size(), 0u);  // rolled back together
  project.Write([&](sql::Database&) {
    project.StorePair(Pair(c, 0, Quality::kPrecise));
    project.StorePair(Pair(c, 1, Quality::kPrecise));
  });
  EXPECT_EQ(project.Pairs(c).size(), 2u);
}

TEST(Project, RefusesARandomFileWithoutTouchingIt) {
  testing::TempDir dir;
  const std::string path = dir / "bad.rivage";
  std::mt19937 random(7);
  std::string bytes(65536, '\0');
  for (char& b : bytes) b = static_cast<char>(random());
  WriteBytes(path, bytes);
  for (OpenMode mode : {OpenMode::kReadWrite, OpenMode::kReadOnly}) {
    EXPECT_EQ(ErrorOf([&] { Project::Open(path, mode); }),
              path + ": not a Rivage project (not an SQLite database, or its header is damaged)");
  }
  EXPECT_EQ(ReadBytes(path), bytes);
  EXPECT_FALSE(FileExists(path + "-wal"));
  WriteBytes(path, "");
  EXPECT_EQ(ErrorOf([&] { Project::Open(path); }), path + ": empty file, not a Rivage project");
  // An SQLite database that is not a project.
  const std::string other = dir / "other.db";
  { sql::Database(other, sql::Database::Access::kReadWriteCreate).Exec("CREATE TABLE t(x)"); }
  EXPECT_EQ(ErrorOf([&] { Project::Open(other); }),
            other + ": not a Rivage project (an SQLite database without Rivage's tables)");
}

TEST(Project, RefusesADamagedOrTruncatedFileWithoutTouchingIt) {
  testing::TempDir dir;
  const std::string path = dir / "p.rivage";
  {
    Project project = Project::Create(path);
    Populate(&project, 2000);  // many pages
  }                            // closed: checkpointed into the one file
  ASSERT_FALSE(FileExists(path + "-wal"));
  const std::string good = ReadBytes(path);
  ASSERT_GT(good.size(), 40000u);

  const std::string truncated = good.substr(0, good.size() / 2 / 4096 * 4096);
  WriteBytes(path, truncated);
  const std::string message = ErrorOf([&] { Project::Open(path); });
  EXPECT_EQ(message.rfind(path + ": truncated (", 0), 0u) << message;
  EXPECT_EQ(ReadBytes(path), truncated);

  WriteBytes(path, good.substr(0, good.size() - 100));
  EXPECT_EQ(ErrorOf([&] { Project::Open(path); }).rfind(path + ": truncated or damaged", 0), 0u);

  // Random bytes over the pages after the first: SQLite's own check finds the damage.
  std::string damaged = good;
  std::mt19937 random(3);
  for (size_t i = 8192; i < damaged.size(); ++i) damaged[i] = static_cast<char>(random());
  WriteBytes(path, damaged);
  const std::string damage = ErrorOf([&] { Project::Open(path, OpenMode::kReadOnly); });
  EXPECT_NE(damage, "");
  EXPECT_EQ(damage.rfind(path + ": ", 0), 0u) << damage;
  EXPECT_EQ(ReadBytes(path), damaged);
}

// OpenBytes opens a file's bytes as Open opens the file: the same records, the same refusals
// (messages naming the given name), writes that stay in memory.
TEST(Project, OpenBytesReadsAndRefusesAsOpenDoes) {
  testing::TempDir dir;
  const std::string path = dir / "p.rivage";
  int64_t c = 0;
  {
    Project project = Project::Create(path);
    c = Populate(&project, 30);
  }
  const std::string good = ReadBytes(path);
  {
    Project from_file = Project::Open(path, OpenMode::kReadOnly);
    Project from_bytes = Project::OpenBytes(good, "copy.rivage", OpenMode::kReadOnly);
    EXPECT_TRUE(from_bytes.read_only());
    EXPECT_EQ(from_bytes.path(), "copy.rivage");
    ASSERT_EQ(from_bytes.Surveys().size(), 2u);
    EXPECT_EQ(from_bytes.Surveys()[1].id, from_file.Surveys()[1].id);
    EXPECT_EQ(from_bytes.Pairs(c).size(), 30u);
    EXPECT_EQ(from_bytes.CountQuality(c).precise, from_file.CountQuality(c).precise);
    EXPECT_EQ(ErrorOf([&] { from_bytes.cache_dir(); }),
              "copy.rivage: held in memory, it has no cache folder");
  }
  {
    Project writer = Project::OpenBytes(good, "copy.rivage", OpenMode::kReadWrite);
    writer.StoreSurvey(Survey("140203"));
    EXPECT_EQ(writer.Surveys().size(), 3u);
    EXPECT_EQ(writer.CheckIntegrity(), "ok");
  }
  EXPECT_EQ(ReadBytes(path), good);  // the file is not the copy

  const std::string truncated = good.substr(0, good.size() - 100);
  EXPECT_EQ(ErrorOf([&] {
              Project::OpenBytes(truncated, "t.rivage", OpenMode::kReadOnly);
            }).rfind("t.rivage: truncated or damaged", 0),
            0u);
  EXPECT_EQ(ErrorOf([&] { Project::OpenBytes("", "e.rivage", OpenMode::kReadOnly); }),
            "e.rivage: empty file, not a Rivage project");
  EXPECT_EQ(ErrorOf([&] { Project::OpenBytes(std::string(4096, 'x'), "x", OpenMode::kReadWrite); }),
            "x: not a Rivage project (not an SQLite database, or its header is damaged)");
  const std::string newer_path = dir / "newer.rivage";
  MakeNewerSchemaProject(newer_path);
  EXPECT_EQ(ErrorOf([&] {
              Project::OpenBytes(ReadBytes(newer_path), "n.rivage", OpenMode::kReadWrite);
            }).rfind("n.rivage: written by a newer version of Rivage (core schema version 99", 0),
            0u);
}

// The fuzz target goes through OpenBytes: on every input of its corpus (real, damaged and
// found projects) the file opener and OpenBytes must succeed or fail alike, with the same
// message but for the name.
TEST(Project, OpenBytesAgreesWithOpenOnTheFuzzCorpus) {
  testing::TempDir dir;
  int compared = 0, opened = 0;
  for (const auto& entry : std::filesystem::directory_iterator(
           testing::SourceDir() + "/tests/fuzz/corpus/project_opener")) {
    const std::string bytes = ReadBytes(entry.path().string());
    const std::string path = dir / "p.rivage";
    std::filesystem::remove_all(path + "-cache");
    for (OpenMode mode : {OpenMode::kReadOnly, OpenMode::kReadWrite}) {
      WriteBytes(path, bytes);
      std::filesystem::remove(path + "-wal");
      std::string file_error = ErrorOf([&] { Project::Open(path, mode).Counts(); });
      std::string bytes_error = ErrorOf([&] { Project::OpenBytes(bytes, path, mode).Counts(); });
      EXPECT_EQ(bytes_error, file_error)
          << entry.path() << (mode == OpenMode::kReadOnly ? " read-only" : " writer");
      ++compared;
      opened += file_error.empty();
    }
  }
  EXPECT_GE(compared, 10);
  EXPECT_GE(opened, 2);  // the corpus holds real projects, not only broken ones
}

TEST(Project, RefusesANewerSchemaWithoutTouchingIt) {
  testing::TempDir dir;
  const std::string path = dir / "p.rivage";
  MakeNewerSchemaProject(path);
  const std::string before = ReadBytes(path);
  for (OpenMode mode : {OpenMode::kReadWrite, OpenMode::kReadOnly}) {
    EXPECT_EQ(ErrorOf([&] { Project::Open(path, mode); }),
              path +
                  ": written by a newer version of Rivage (core schema version 99; this build "
                  "reads up to " +
                  std::to_string(CoreSchema().latest()) + "): open it with that version");
  }
  EXPECT_EQ(ReadBytes(path), before);
}

TEST(Project, ModulesMigrateInOrderAndKeepTheirData) {
  testing::TempDir dir;
  const std::string path = dir / "p.rivage";
  SchemaModule v1{"notes",
                  {{1, "notes table", "CREATE TABLE notes(id INTEGER PRIMARY KEY, text TEXT)"}}};
  {
    Project project = Project::Create(path);
    project.Migrate(v1);
    project.Write([](sql::Database& db) { db.Exec("INSERT INTO notes(text) VALUES('kept')"); });
    EXPECT_EQ(project.SchemaVersion("notes"), 1);
  }
  SchemaModule v2 = v1;
  v2.migrations.push_back(
      {2, "note authors", "ALTER TABLE notes ADD COLUMN author TEXT DEFAULT 'me'"});
  {
    Project reader = Project::Open(path, OpenMode::kReadOnly);
    EXPECT_EQ(ErrorOf([&] { reader.Migrate(v2); }),
              path + ": opened read-only, so 'notes' cannot be migrated from version 1 to 2");
  }
  {
    Project project = Project::Open(path);
    project.Migrate(v2);
    EXPECT_EQ(project.SchemaVersion("notes"), 2);
    sql::Statement s = project.db().Prepare("SELECT text, author FROM notes");
    ASSERT_TRUE(s.Step());
    EXPECT_EQ(s.Text(0), "kept");
    EXPECT_EQ(s.Text(1), "me");
    project.Migrate(v2);  // nothing pending: a no-op
    EXPECT_EQ(project.SchemaVersion("notes"), 2);
  }
  // A build that only knows version 1 of the module refuses the file's version 2.
  Project project = Project::Open(path);
  EXPECT_EQ(ErrorOf([&] { project.Migrate(v1); }),
            path +
                ": written by a newer version of Rivage ('notes' schema version 2; this build "
                "knows up to 1)");
  SchemaModule gap{"gap", {{2, "no version 1", "SELECT 1"}}};
  EXPECT_EQ(ErrorOf([&] { project.Migrate(gap); }),
            "schema module 'gap': migration 1 has version 2 (versions must be 1, 2, ... in order)");
}

// A child process that holds the project open for writing until killed; returns its pid once
// the project is open.
pid_t HoldOpenForWriting(const std::string& path) {
  int ready[2];
  if (pipe(ready) != 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    close(ready[0]);
    try {
      Project project = Project::Open(path);
      (void)!write(ready[1], "x", 1);
      for (;;) pause();
    } catch (...) {
    }
    _exit(1);
  }
  close(ready[1]);
  char c = 0;
  const bool ok = read(ready[0], &c, 1) == 1;
  close(ready[0]);
  return ok ? pid : -1;
}

TEST(Project, DetectsASecondWriterProcess) {
  testing::TempDir dir;
  const std::string path = dir / "p.rivage";
  {
    Project created = Project::Create(path);
    Populate(&created, 3);
  }
  const pid_t writer = HoldOpenForWriting(path);
  ASSERT_GT(writer, 0);
  const std::string held =
      path + ": open for writing in another process (pid " + std::to_string(writer) + ")";
  EXPECT_EQ(ErrorOf([&] { Project::Open(path); }),
            held + "; close it there first, or open the project read-only");
  {
    Project fallback = Project::Open(path, OpenMode::kReadWriteOrReadOnly);
    EXPECT_TRUE(fallback.read_only());
    EXPECT_EQ(fallback.notice(), held + "; opened read-only");
    EXPECT_EQ(fallback.Counts().pairs, 3);
  }
  EXPECT_EQ(Project::Open(path, OpenMode::kReadOnly).Counts().pairs, 3);
  kill(writer, SIGKILL);
  waitpid(writer, nullptr, 0);
  Project project = Project::Open(path);  // the lock died with its process
  EXPECT_FALSE(project.read_only());
}

TEST(Project, KillDuringWritesLosesNothingCommitted) {
  testing::TempDir dir;
  const std::string path = dir / "p.rivage";
  int64_t c = 0;
  {
    Project project = Project::Create(path);
    c = Populate(&project, 0);
  }
  int acks[2];
  ASSERT_EQ(pipe(acks), 0);
  const pid_t child = fork();
  if (child == 0) {
    close(acks[0]);
    try {
      Project project = Project::Open(path);
      for (int k = 0;; ++k) {
        project.StorePair(Pair(c, k, Quality::kPrecise));  // committed when it returns
        if (write(acks[1], &k, sizeof(k)) != sizeof(k)) break;
      }
    } catch (...) {
    }
    _exit(1);
  }
  close(acks[1]);
  int last = -1, k = 0;
  while (last < 40 && read(acks[0], &k, sizeof(k)) == sizeof(k)) last = k;
  std::this_thread::sleep_for(std::chrono::milliseconds(37));  // kill mid-write
  while (read(acks[0], &k, sizeof(k)) == sizeof(k)) {
    last = k;
    if (last > 60) break;
  }
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  while (read(acks[0], &k, sizeof(k)) == sizeof(k)) last = k;  // acks still in the pipe
  close(acks[0]);
  ASSERT_GE(last, 40);
  Project project = Project::Open(path);
  EXPECT_EQ(project.CheckIntegrity(), "ok");
  const std::vector<PairRecord> pairs = project.Pairs(c);
  ASSERT_GE(static_cast<int>(pairs.size()), last + 1);
  for (int i = 0; i <= last; ++i) EXPECT_EQ(pairs[i].index, i);
}

TEST(Project, ReadersDoNotWaitForAWriter) {
  testing::TempDir dir;
  const std::string path = dir / "p.rivage";
  {
    Project created = Project::Create(path);
    Populate(&created, 5);
  }
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  if (child == 0) {
    close(ready[0]);
    try {
      Project project = Project::Open(path);
      project.Write([&](sql::Database&) {
        project.StorePair(Pair(1, 5, Quality::kPrecise));
        (void)!write(ready[1], "x", 1);
        for (;;) pause();  // holds the write transaction open
      });
    } catch (...) {
    }
    _exit(1);
  }
  close(ready[1]);
  char x = 0;
  ASSERT_EQ(read(ready[0], &x, 1), 1);
  const auto t0 = std::chrono::steady_clock::now();
  const ProjectCounts counts = Project::Open(path, OpenMode::kReadOnly).Counts();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, testing::TimeBudget(std::chrono::seconds(1)));
  EXPECT_EQ(counts.pairs, 5);  // the uncommitted pair is not seen
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  close(ready[0]);
}

}  // namespace
}  // namespace rivage::project
