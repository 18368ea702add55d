#include "core/labels/label_store.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/labels/label_io.h"
#include "core/project/project.h"
#include "core/project/schema.h"
#include "core/project/sqlite.h"
#include "core/util/error.h"
#include "core/util/text.h"

namespace rivage::labels {
namespace {

constexpr const char* kLabelColumns =
    "id, kind, comparison, pair, a_survey, a_seq, b_survey, b_seq, value, points, a_width, "
    "a_height, b_width, b_height, start_b_seq, seconds, author, created_at";

Label LabelFromRow(const sql::Statement& s) {
  Label l;
  l.id = s.Int(0);
  const auto kind = ParseLabelKind(s.Text(1));
  if (!kind)
    throw Error("labels table: label " + std::to_string(l.id) + " has kind '" + s.Text(1) + "'");
  l.kind = *kind;
  l.comparison = s.Int(2);
  l.pair = static_cast<int>(s.Int(3));
  l.a_survey = s.Text(4);
  l.a_seq = s.Int(5);
  l.b_survey = s.Text(6);
  l.b_seq = s.Int(7);
  l.value = s.Text(8);
  l.points = PointsFromText(s.Text(9), "labels table: label " + std::to_string(l.id));
  l.a_width = static_cast<int>(s.Int(10));
  l.a_height = static_cast<int>(s.Int(11));
  l.b_width = static_cast<int>(s.Int(12));
  l.b_height = static_cast<int>(s.Int(13));
  l.start_b_seq = s.Int(14);
  l.seconds = s.Double(15);
  l.author = s.Text(16);
  l.created_at = s.Text(17);
  return l;
}

// The label of an action, as JSON for label_actions (the same fields as labels.json).
std::string ActionLabelJson(const Label& l) { return LabelsToJson({l}); }
Label ActionLabelFromJson(const std::string& text, const std::string& where) {
  const std::vector<Label> labels = LabelsFromJson(text, where);
  if (labels.size() != 1) throw Error(where + ": expected one label");
  return labels[0];
}

double OrNan(const sql::Statement& s, int column) {
  return s.IsNull(column) ? NAN : s.Double(column);
}

}  // namespace

const project::SchemaModule& LabelsSchema() {
  static const project::SchemaModule kLabels{
      "labels", {{1, "labels, undo stacks, annotations, categories, change candidates", R"sql(
CREATE TABLE labels(
  id INTEGER PRIMARY KEY,
  kind TEXT NOT NULL CHECK(kind IN ('quality', 'coarse_truth', 'correspondence')),
  comparison INTEGER NOT NULL,
  pair INTEGER NOT NULL,
  a_survey TEXT NOT NULL,
  a_seq INTEGER NOT NULL,
  b_survey TEXT NOT NULL,
  b_seq INTEGER NOT NULL,
  value TEXT NOT NULL,
  points TEXT NOT NULL,
  a_width INTEGER NOT NULL,
  a_height INTEGER NOT NULL,
  b_width INTEGER NOT NULL,
  b_height INTEGER NOT NULL,
  start_b_seq INTEGER NOT NULL,
  seconds REAL NOT NULL,
  author TEXT NOT NULL,
  created_at TEXT NOT NULL);
CREATE INDEX labels_by_comparison ON labels(comparison, pair);
CREATE TABLE label_actions(
  stack TEXT NOT NULL,
  position INTEGER NOT NULL,
  text TEXT NOT NULL,
  before TEXT NOT NULL,
  after TEXT NOT NULL,
  PRIMARY KEY(stack, position)) WITHOUT ROWID;
CREATE TABLE label_stacks(
  stack TEXT PRIMARY KEY,
  idx INTEGER NOT NULL) WITHOUT ROWID;
CREATE TABLE change_categories(
  name TEXT PRIMARY KEY,
  created_at TEXT NOT NULL) WITHOUT ROWID;
CREATE TABLE annotations(
  id INTEGER PRIMARY KEY,
  comparison INTEGER NOT NULL,
  pair INTEGER NOT NULL,
  image TEXT NOT NULL CHECK(image IN ('a', 'b')),
  polygon TEXT NOT NULL,
  image_width INTEGER NOT NULL,
  image_height INTEGER NOT NULL,
  category TEXT NOT NULL,
  note TEXT NOT NULL,
  severity INTEGER NOT NULL CHECK(severity BETWEEN 1 AND 3),
  x REAL, y REAL, z REAL,
  survey TEXT NOT NULL,
  frame_seq INTEGER NOT NULL,
  candidate INTEGER NOT NULL,
  author TEXT NOT NULL,
  created_at TEXT NOT NULL);
CREATE INDEX annotations_by_comparison ON annotations(comparison, pair);
CREATE TABLE change_candidates(
  id INTEGER PRIMARY KEY,
  comparison INTEGER NOT NULL,
  pair INTEGER NOT NULL,
  image TEXT NOT NULL,
  x INTEGER NOT NULL, y INTEGER NOT NULL, w INTEGER NOT NULL, h INTEGER NOT NULL,
  score REAL NOT NULL,
  cells INTEGER NOT NULL,
  px REAL, py REAL, pz REAL,
  status TEXT NOT NULL CHECK(status IN ('open', 'accepted', 'rejected')));
CREATE INDEX candidates_by_comparison ON change_candidates(comparison, score);
)sql"}}};
  return kLabels;
}

LabelStore::LabelStore(project::Project* project) : project_(project) {
  if (!project_->read_only()) project_->Migrate(LabelsSchema());
  // A file written by a newer Rivage is refused by Migrate; read-only, say so here.
  if (project_->SchemaVersion("labels") > LabelsSchema().latest()) {
    throw Error(project_->path() + ": its labels tables are version " +
                std::to_string(project_->SchemaVersion("labels")) + ", newer than this Rivage (" +
                std::to_string(LabelsSchema().latest()) + ")");
  }
}

bool LabelStore::HasTables() { return project_->SchemaVersion("labels") > 0; }

Label LabelStore::Store(Label l) {
  if (l.kind != LabelKind::kCoarseTruth || l.comparison > 0) {
    const auto comparison = project_->FindComparison(l.comparison);
    if (!comparison)
      throw Error(
          StringPrintf("comparison %lld does not exist", static_cast<long long>(l.comparison)));
    if (l.pair >= 0 || l.kind != LabelKind::kCoarseTruth) {
      const auto pair = project_->FindPair(l.comparison, l.pair);
      if (!pair) {
        throw Error(StringPrintf("comparison %lld has no pair %d (%zu pairs)",
                                 static_cast<long long>(l.comparison), l.pair,
                                 project_->Pairs(l.comparison).size()));
      }
      if (l.a_seq < 0) l.a_seq = pair->a_seq;
      if (l.b_seq < 0 && l.kind != LabelKind::kCoarseTruth) l.b_seq = pair->b_seq;
    }
    if (l.a_survey.empty()) l.a_survey = comparison->a;
    if (l.b_survey.empty()) l.b_survey = comparison->b;
  }
  ValidateLabel(l);
  if (l.created_at.empty()) l.created_at = NowIso8601();
  project_->Write([&](sql::Database& db) {
    db.Prepare(std::string("INSERT INTO labels(") + (kLabelColumns + 4) +
               ") VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
        .Bind(1, LabelKindName(l.kind))
        .Bind(2, l.comparison)
        .Bind(3, l.pair)
        .Bind(4, l.a_survey)
        .Bind(5, static_cast<int64_t>(l.a_seq))
        .Bind(6, l.b_survey)
        .Bind(7, static_cast<int64_t>(l.b_seq))
        .Bind(8, l.value)
        .Bind(9, PointsToText(l.points))
        .Bind(10, l.a_width)
        .Bind(11, l.a_height)
        .Bind(12, l.b_width)
        .Bind(13, l.b_height)
        .Bind(14, static_cast<int64_t>(l.start_b_seq))
        .Bind(15, l.seconds)
        .Bind(16, l.author)
        .Bind(17, l.created_at)
        .Run();
    l.id = db.LastInsertRowId();
  });
  return l;
}

int64_t LabelStore::AddLabel(Label label) {
  label.id = 0;
  return Store(std::move(label)).id;
}

std::vector<Label> LabelStore::Labels(int64_t comparison) {
  std::vector<Label> out;
  if (!HasTables()) return out;
  // Under the project's lock: the connection may be shared with an engine's threads.
  project_->Read([&] {
    sql::Statement s =
        project_->db().Prepare(std::string("SELECT ") + kLabelColumns + " FROM labels" +
                               (comparison > 0 ? " WHERE comparison = ?" : "") + " ORDER BY id");
    if (comparison > 0) s.Bind(1, comparison);
    while (s.Step()) out.push_back(LabelFromRow(s));
  });
  return out;
}

int64_t LabelStore::CountLabels() {
  if (!HasTables()) return 0;
  int64_t n = 0;
  project_->Read([&] { n = project_->db().QueryInt("SELECT count(*) FROM labels").value_or(0); });
  return n;
}

Label LabelStore::PushAction(const std::string& stack, LabelAction action) {
  Label stored;
  project_->Write([&](sql::Database& db) {
    stored = Store(action.after);
    action.after.id = 0;
    action.before.id = 0;
    db.Prepare("DELETE FROM label_actions WHERE stack = ? AND position >= ?")
        .Bind(1, stack)
        .Bind(2, action.position)
        .Run();
    db.Prepare(
          "INSERT INTO label_actions(stack, position, text, before, after) VALUES(?, ?, ?, ?, ?)")
        .Bind(1, stack)
        .Bind(2, action.position)
        .Bind(3, action.text)
        .Bind(4, ActionLabelJson(action.before))
        .Bind(5, ActionLabelJson(action.after))
        .Run();
    db.Prepare("INSERT OR REPLACE INTO label_stacks(stack, idx) VALUES(?, ?)")
        .Bind(1, stack)
        .Bind(2, action.position + 1)
        .Run();
  });
  return stored;
}

namespace {

LabelAction ReadAction(sql::Database& db, const std::string& stack, int position) {
  sql::Statement s =
      db.Prepare("SELECT text, before, after FROM label_actions WHERE stack = ? AND position = ?");
  s.Bind(1, stack).Bind(2, position);
  if (!s.Step()) {
    throw Error(StringPrintf("undo stack '%s' has no action %d", stack.c_str(), position));
  }
  const std::string where = StringPrintf("label_actions (%s, %d)", stack.c_str(), position);
  LabelAction a;
  a.position = position;
  a.text = s.Text(0);
  a.before = ActionLabelFromJson(s.Text(1), where);
  a.after = ActionLabelFromJson(s.Text(2), where);
  return a;
}

}  // namespace

Label LabelStore::Replay(const std::string& stack, int position, bool redo) {
  Label stored;
  project_->Write([&](sql::Database& db) {
    const LabelAction a = ReadAction(db, stack, position);
    Label again = redo ? a.after : a.before;
    again.created_at.clear();
    stored = Store(again);
    db.Prepare("INSERT OR REPLACE INTO label_stacks(stack, idx) VALUES(?, ?)")
        .Bind(1, stack)
        .Bind(2, redo ? position + 1 : position)
        .Run();
  });
  return stored;
}

Label LabelStore::UndoAction(const std::string& stack, int position) {
  return Replay(stack, position, false);
}

Label LabelStore::RedoAction(const std::string& stack, int position) {
  return Replay(stack, position, true);
}

PersistedStack LabelStore::LoadStack(const std::string& stack) {
  PersistedStack out;
  if (!HasTables()) return out;
  // Under the project's lock: the connection may be shared with an engine's threads.
  project_->Read([&] {
    sql::Database& db = project_->db();
    sql::Statement s =
        db.Prepare("SELECT position FROM label_actions WHERE stack = ? ORDER BY position");
    s.Bind(1, stack);
    std::vector<int> positions;
    while (s.Step()) positions.push_back(static_cast<int>(s.Int(0)));
    for (int p : positions) out.actions.push_back(ReadAction(db, stack, p));
    sql::Statement i = db.Prepare("SELECT idx FROM label_stacks WHERE stack = ?");
    i.Bind(1, stack);
    out.index = i.Step() ? static_cast<int>(i.Int(0)) : 0;
    out.index = std::clamp(out.index, 0, static_cast<int>(out.actions.size()));
  });
  return out;
}

void LabelStore::AddCategory(const std::string& name) {
  if (!changes::IsValidCategoryName(name)) {
    throw Error("category '" + name + "' is not a name of lower-case letters, digits and _");
  }
  const auto& defaults = changes::DefaultChangeCategories();
  if (std::find(defaults.begin(), defaults.end(), name) != defaults.end()) return;
  project_->Write([&](sql::Database& db) {
    db.Prepare("INSERT OR IGNORE INTO change_categories(name, created_at) VALUES(?, ?)")
        .Bind(1, name)
        .Bind(2, NowIso8601())
        .Run();
  });
}

std::vector<std::string> LabelStore::Categories() {
  std::vector<std::string> out = changes::DefaultChangeCategories();
  if (!HasTables()) return out;
  // Under the project's lock: the connection may be shared with an engine's threads.
  project_->Read([&] {
    sql::Statement s =
        project_->db().Prepare("SELECT name FROM change_categories ORDER BY created_at, name");
    while (s.Step()) out.push_back(s.Text(0));
  });
  return out;
}

int64_t LabelStore::AddAnnotation(changes::Annotation a, bool add_category) {
  changes::ValidateAnnotation(a);
  const auto comparison = project_->FindComparison(a.comparison);
  if (!comparison)
    throw Error(
        StringPrintf("comparison %lld does not exist", static_cast<long long>(a.comparison)));
  const auto pair = project_->FindPair(a.comparison, a.pair);
  if (!pair) {
    throw Error(StringPrintf("comparison %lld has no pair %d", static_cast<long long>(a.comparison),
                             a.pair));
  }
  if (a.survey.empty()) a.survey = a.image == 'a' ? comparison->a : comparison->b;
  if (a.frame_seq < 0) a.frame_seq = a.image == 'a' ? pair->a_seq : pair->b_seq;
  const std::vector<std::string> known = Categories();
  if (std::find(known.begin(), known.end(), a.category) == known.end()) {
    if (!add_category) throw Error("category '" + a.category + "' is not known (add it first)");
  }
  if (a.created_at.empty()) a.created_at = NowIso8601();
  project_->Write([&](sql::Database& db) {
    if (add_category) AddCategory(a.category);
    sql::Statement s = db.Prepare(
        "INSERT INTO annotations(comparison, pair, image, polygon, image_width, image_height, "
        "category, note, severity, x, y, z, survey, frame_seq, candidate, author, created_at) "
        "VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    s.Bind(1, a.comparison)
        .Bind(2, a.pair)
        .Bind(3, std::string(1, a.image))
        .Bind(4, changes::PolygonToText(a.polygon))
        .Bind(5, a.image_width)
        .Bind(6, a.image_height)
        .Bind(7, a.category)
        .Bind(8, a.note)
        .Bind(9, a.severity);
    for (int i = 0; i < 3; ++i) {
      if (std::isfinite(a.place[i])) {
        s.Bind(10 + i, a.place[i]);
      } else {
        s.BindNull(10 + i);
      }
    }
    s.Bind(13, a.survey)
        .Bind(14, static_cast<int64_t>(a.frame_seq))
        .Bind(15, a.candidate)
        .Bind(16, a.author)
        .Bind(17, a.created_at)
        .Run();
    a.id = db.LastInsertRowId();
    if (a.candidate > 0) {
      db.Prepare("UPDATE change_candidates SET status = 'accepted' WHERE id = ?")
          .Bind(1, a.candidate)
          .Run();
    }
  });
  return a.id;
}

std::vector<changes::Annotation> LabelStore::Annotations(int64_t comparison) {
  std::vector<changes::Annotation> out;
  if (!HasTables()) return out;
  // Under the project's lock: the connection may be shared with an engine's threads.
  project_->Read([&] {
    sql::Statement s = project_->db().Prepare(
        std::string(
            "SELECT id, comparison, pair, image, polygon, image_width, image_height, category, "
            "note, severity, x, y, z, survey, frame_seq, candidate, author, created_at "
            "FROM annotations") +
        (comparison > 0 ? " WHERE comparison = ?" : "") + " ORDER BY id");
    if (comparison > 0) s.Bind(1, comparison);
    while (s.Step()) {
      changes::Annotation a;
      a.id = s.Int(0);
      a.comparison = s.Int(1);
      a.pair = static_cast<int>(s.Int(2));
      a.image = s.Text(3).empty() ? 'a' : s.Text(3)[0];
      a.polygon = changes::ParsePolygon(s.Text(4));
      a.image_width = static_cast<int>(s.Int(5));
      a.image_height = static_cast<int>(s.Int(6));
      a.category = s.Text(7);
      a.note = s.Text(8);
      a.severity = static_cast<int>(s.Int(9));
      a.place = {OrNan(s, 10), OrNan(s, 11), OrNan(s, 12)};
      a.survey = s.Text(13);
      a.frame_seq = s.Int(14);
      a.candidate = s.Int(15);
      a.author = s.Text(16);
      a.created_at = s.Text(17);
      out.push_back(std::move(a));
    }
  });
  return out;
}

int64_t LabelStore::CountAnnotations() {
  if (!HasTables()) return 0;
  int64_t n = 0;
  project_->Read(
      [&] { n = project_->db().QueryInt("SELECT count(*) FROM annotations").value_or(0); });
  return n;
}

void LabelStore::StoreCandidates(int64_t comparison,
                                 const std::vector<changes::ChangeCandidate>& candidates) {
  project_->Write([&](sql::Database& db) {
    db.Prepare("DELETE FROM change_candidates WHERE comparison = ? AND status = 'open'")
        .Bind(1, comparison)
        .Run();
    sql::Statement s = db.Prepare(
        "INSERT INTO change_candidates(comparison, pair, image, x, y, w, h, score, cells, px, py, "
        "pz, status) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, 'open')");
    for (const changes::ChangeCandidate& c : candidates) {
      s.Reset();
      s.Bind(1, comparison)
          .Bind(2, c.pair)
          .Bind(3, std::string(1, c.image))
          .Bind(4, c.bbox.x)
          .Bind(5, c.bbox.y)
          .Bind(6, c.bbox.width)
          .Bind(7, c.bbox.height)
          .Bind(8, c.score)
          .Bind(9, c.cells);
      for (int i = 0; i < 3; ++i) {
        if (std::isfinite(c.place[i])) {
          s.Bind(10 + i, c.place[i]);
        } else {
          s.BindNull(10 + i);
        }
      }
      s.Run();
    }
  });
}

std::vector<changes::ChangeCandidate> LabelStore::Candidates(int64_t comparison) {
  std::vector<changes::ChangeCandidate> out;
  if (!HasTables()) return out;
  // Under the project's lock: the connection may be shared with an engine's threads.
  project_->Read([&] {
    sql::Statement s = project_->db().Prepare(
        "SELECT id, pair, image, x, y, w, h, score, cells, px, py, pz, status FROM "
        "change_candidates "
        "WHERE comparison = ? ORDER BY score DESC, id");
    s.Bind(1, comparison);
    while (s.Step()) {
      changes::ChangeCandidate c;
      c.id = s.Int(0);
      c.pair = static_cast<int>(s.Int(1));
      c.image = s.Text(2).empty() ? 'a' : s.Text(2)[0];
      c.bbox = cv::Rect(static_cast<int>(s.Int(3)), static_cast<int>(s.Int(4)),
                        static_cast<int>(s.Int(5)), static_cast<int>(s.Int(6)));
      c.score = s.Double(7);
      c.cells = static_cast<int>(s.Int(8));
      c.place = {OrNan(s, 9), OrNan(s, 10), OrNan(s, 11)};
      c.status = s.Text(12);
      out.push_back(c);
    }
  });
  return out;
}

bool LabelStore::HasCandidates(int64_t comparison) {
  if (!HasTables()) return false;
  bool found = false;
  project_->Read([&] {
    sql::Statement s =
        project_->db().Prepare("SELECT 1 FROM change_candidates WHERE comparison = ? LIMIT 1");
    s.Bind(1, comparison);
    found = s.Step();
  });
  return found;
}

void LabelStore::SetCandidateStatus(int64_t candidate, const std::string& status) {
  if (status != "open" && status != "accepted" && status != "rejected") {
    throw Error("candidate status '" + status + "' is not open, accepted or rejected");
  }
  project_->Write([&](sql::Database& db) {
    db.Prepare("UPDATE change_candidates SET status = ? WHERE id = ?")
        .Bind(1, status)
        .Bind(2, candidate)
        .Run();
    if (db.Changes() == 0)
      throw Error(StringPrintf("no change candidate %lld", static_cast<long long>(candidate)));
  });
}

}  // namespace rivage::labels
