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

// An annotation as the undo stack keeps it (label_actions.change).
nlohmann::json AnnotationJson(const changes::Annotation& a) {
  nlohmann::json place = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) {
    place.push_back(std::isfinite(a.place[i]) ? nlohmann::json(a.place[i]) : nlohmann::json());
  }
  return {{"id", a.id},
          {"comparison", a.comparison},
          {"pair", a.pair},
          {"image", std::string(1, a.image)},
          {"polygon", changes::PolygonToText(a.polygon)},
          {"image_size", {a.image_width, a.image_height}},
          {"category", a.category},
          {"note", a.note},
          {"severity", a.severity},
          {"place", place},
          {"survey", a.survey},
          {"frame_seq", a.frame_seq},
          {"candidate", a.candidate},
          {"author", a.author},
          {"created_at", a.created_at}};
}

changes::Annotation AnnotationFromJson(const nlohmann::json& j) {
  changes::Annotation a;
  a.id = j.at("id").get<int64_t>();
  a.comparison = j.at("comparison").get<int64_t>();
  a.pair = j.at("pair").get<int>();
  const std::string image = j.at("image").get<std::string>();
  a.image = image.empty() ? 'a' : image[0];
  a.polygon = changes::ParsePolygon(j.at("polygon").get<std::string>());
  a.image_width = j.at("image_size").at(0).get<int>();
  a.image_height = j.at("image_size").at(1).get<int>();
  a.category = j.at("category").get<std::string>();
  a.note = j.at("note").get<std::string>();
  a.severity = j.at("severity").get<int>();
  for (int i = 0; i < 3; ++i) {
    const nlohmann::json& v = j.at("place").at(i);
    a.place[i] = v.is_null() ? NAN : v.get<double>();
  }
  a.survey = j.at("survey").get<std::string>();
  a.frame_seq = j.at("frame_seq").get<int64_t>();
  a.candidate = j.at("candidate").get<int64_t>();
  a.author = j.at("author").get<std::string>();
  a.created_at = j.at("created_at").get<std::string>();
  return a;
}

nlohmann::json OptionalAnnotationJson(const std::optional<changes::Annotation>& a) {
  return a ? AnnotationJson(*a) : nlohmann::json();
}

std::optional<changes::Annotation> OptionalAnnotationFromJson(const nlohmann::json& j) {
  if (j.is_null()) return std::nullopt;
  return AnnotationFromJson(j);
}

// What an action changes besides its label: "" when nothing.
std::string ChangeJson(const LabelAction& a) {
  if (!a.annotation && !a.candidate && a.author.empty()) return "";
  nlohmann::json j = nlohmann::json::object();
  if (a.annotation) {
    j["annotation"] = {{"before", OptionalAnnotationJson(a.annotation->before)},
                       {"after", OptionalAnnotationJson(a.annotation->after)}};
  }
  if (a.candidate) {
    j["candidate"] = {{"id", a.candidate->candidate},
                      {"before", a.candidate->before},
                      {"after", a.candidate->after}};
  }
  if (!a.author.empty()) j["author"] = a.author;
  return j.dump();
}

void ChangeFromJson(const std::string& text, const std::string& where, LabelAction* a) {
  if (text.empty()) return;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (j.contains("annotation")) {
      a->annotation = AnnotationChange{OptionalAnnotationFromJson(j["annotation"].at("before")),
                                       OptionalAnnotationFromJson(j["annotation"].at("after"))};
    }
    if (j.contains("candidate")) {
      const nlohmann::json& c = j["candidate"];
      a->candidate = CandidateChange{c.at("id").get<int64_t>(), c.at("before").get<std::string>(),
                                     c.at("after").get<std::string>()};
    }
    if (j.contains("author")) a->author = j["author"].get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw Error(where + ": change is not readable: " + e.what());
  }
}

}  // namespace

const project::SchemaModule& LabelsSchema() {
  static const project::SchemaModule kLabels{
      "labels",
      {{1, "labels, undo stacks, annotations, categories, change candidates", R"sql(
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
)sql"},
       {2, "one undo stack for every labelling action, annotations deleted by mark, the log",
        R"sql(
ALTER TABLE annotations ADD COLUMN deleted INTEGER NOT NULL DEFAULT 0;
ALTER TABLE label_actions ADD COLUMN change TEXT NOT NULL DEFAULT '';
CREATE TABLE label_log(
  id INTEGER PRIMARY KEY,
  stack TEXT NOT NULL,
  position INTEGER NOT NULL,
  op TEXT NOT NULL CHECK(op IN ('do', 'undo', 'redo')),
  text TEXT NOT NULL,
  author TEXT NOT NULL,
  at TEXT NOT NULL);
-- Version 1 kept one quality stack per comparison: their done actions become the window's
-- one stack (comparison by comparison, each in its order); what was undone is dropped.
INSERT INTO label_actions(stack, position, text, before, after)
  SELECT 'labels', row_number() OVER (ORDER BY CAST(substr(a.stack, 9) AS INTEGER), a.position) - 1,
         a.text, a.before, a.after
  FROM label_actions a JOIN label_stacks s ON s.stack = a.stack
  WHERE a.stack LIKE 'quality:%' AND a.position < s.idx;
INSERT INTO label_stacks(stack, idx)
  SELECT 'labels', count(*) FROM label_actions WHERE stack = 'labels' HAVING count(*) > 0;
DELETE FROM label_actions WHERE stack LIKE 'quality:%';
DELETE FROM label_stacks WHERE stack LIKE 'quality:%';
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

void LabelStore::Apply(LabelAction* action, bool forward, bool replay, const std::string& author) {
  if (action->HasLabel()) {
    Label l = forward ? action->after : action->before;
    l.id = 0;
    // A replay is a new entry of the history: now, by whoever replays it.
    if (replay) l.created_at.clear();
    if (!author.empty()) l.author = author;
    Store(l);
  }
  if (action->annotation) {
    std::optional<changes::Annotation>& target =
        forward ? action->annotation->after : action->annotation->before;
    const std::optional<changes::Annotation>& other =
        forward ? action->annotation->before : action->annotation->after;
    if (target && target->id == 0) {
      Insert(&*target, true);
    } else {
      const int64_t id = target ? target->id : other ? other->id : 0;
      project_->Write([&](sql::Database& db) {
        if (target) {
          changes::ValidateAnnotation(*target);
          AddCategory(target->category);
          db.Prepare(
                "UPDATE annotations SET polygon = ?, category = ?, note = ?, severity = ?, "
                "deleted = 0 WHERE id = ?")
              .Bind(1, changes::PolygonToText(target->polygon))
              .Bind(2, target->category)
              .Bind(3, target->note)
              .Bind(4, target->severity)
              .Bind(5, id)
              .Run();
        } else {
          db.Prepare("UPDATE annotations SET deleted = 1 WHERE id = ?").Bind(1, id).Run();
        }
        if (db.Changes() == 0)
          throw Error(StringPrintf("no annotation %lld", static_cast<long long>(id)));
      });
    }
  }
  if (action->candidate) {
    SetCandidateStatus(action->candidate->candidate,
                       forward ? action->candidate->after : action->candidate->before);
  }
}

void LabelStore::Log(const std::string& stack, const LabelAction& action, const char* op,
                     const std::string& author) {
  std::string who = author.empty() ? action.author : author;
  if (who.empty()) who = action.after.author;
  if (who.empty() && action.annotation) {
    const auto& a = action.annotation->after ? action.annotation->after : action.annotation->before;
    if (a) who = a->author;
  }
  project_->Write([&](sql::Database& db) {
    db.Prepare(
          "INSERT INTO label_log(stack, position, op, text, author, at) VALUES(?, ?, ?, ?, ?, ?)")
        .Bind(1, stack)
        .Bind(2, action.position)
        .Bind(3, op)
        .Bind(4, action.text)
        .Bind(5, who)
        .Bind(6, NowIso8601())
        .Run();
  });
}

LabelAction LabelStore::PushAction(const std::string& stack, LabelAction action) {
  if (!action.HasLabel() && !action.annotation && !action.candidate) {
    throw Error("undo stack '" + stack +
                "': an action must change a label, an annotation or a candidate");
  }
  project_->Write([&](sql::Database& db) {
    Apply(&action, true, false, {});
    action.after.id = 0;
    action.before.id = 0;
    db.Prepare("DELETE FROM label_actions WHERE stack = ? AND position >= ?")
        .Bind(1, stack)
        .Bind(2, action.position)
        .Run();
    db.Prepare(
          "INSERT INTO label_actions(stack, position, text, before, after, change) "
          "VALUES(?, ?, ?, ?, ?, ?)")
        .Bind(1, stack)
        .Bind(2, action.position)
        .Bind(3, action.text)
        .Bind(4, action.HasLabel() ? ActionLabelJson(action.before) : std::string())
        .Bind(5, action.HasLabel() ? ActionLabelJson(action.after) : std::string())
        .Bind(6, ChangeJson(action))
        .Run();
    db.Prepare("INSERT OR REPLACE INTO label_stacks(stack, idx) VALUES(?, ?)")
        .Bind(1, stack)
        .Bind(2, action.position + 1)
        .Run();
    Log(stack, action, "do", {});
  });
  return action;
}

namespace {

// `change`: whether the file has label_actions.change (version 2).
LabelAction ReadAction(sql::Database& db, const std::string& stack, int position, bool change) {
  sql::Statement s =
      db.Prepare(std::string("SELECT text, before, after, ") + (change ? "change" : "''") +
                 " FROM label_actions WHERE stack = ? AND position = ?");
  s.Bind(1, stack).Bind(2, position);
  if (!s.Step()) {
    throw Error(StringPrintf("undo stack '%s' has no action %d", stack.c_str(), position));
  }
  const std::string where = StringPrintf("label_actions (%s, %d)", stack.c_str(), position);
  LabelAction a;
  a.position = position;
  a.text = s.Text(0);
  if (!s.Text(2).empty()) {
    a.before = ActionLabelFromJson(s.Text(1), where);
    a.after = ActionLabelFromJson(s.Text(2), where);
  }
  ChangeFromJson(s.Text(3), where, &a);
  return a;
}

}  // namespace

LabelAction LabelStore::Replay(const std::string& stack, int position, bool redo,
                               const std::string& author) {
  LabelAction a;
  project_->Write([&](sql::Database& db) {
    a = ReadAction(db, stack, position, true);
    Apply(&a, redo, true, author);
    db.Prepare("INSERT OR REPLACE INTO label_stacks(stack, idx) VALUES(?, ?)")
        .Bind(1, stack)
        .Bind(2, redo ? position + 1 : position)
        .Run();
    Log(stack, a, redo ? "redo" : "undo", author);
  });
  return a;
}

LabelAction LabelStore::UndoAction(const std::string& stack, int position,
                                   const std::string& author) {
  return Replay(stack, position, false, author);
}

LabelAction LabelStore::RedoAction(const std::string& stack, int position,
                                   const std::string& author) {
  return Replay(stack, position, true, author);
}

std::vector<LabelStore::LogEntry> LabelStore::ActionLog() {
  std::vector<LogEntry> out;
  if (project_->SchemaVersion("labels") < 2) return out;
  project_->Read([&] {
    sql::Statement s = project_->db().Prepare(
        "SELECT id, stack, position, op, text, author, at FROM label_log ORDER BY id");
    while (s.Step()) {
      out.push_back({s.Int(0), s.Text(1), static_cast<int>(s.Int(2)), s.Text(3), s.Text(4),
                     s.Text(5), s.Text(6)});
    }
  });
  return out;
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
    const bool change = project_->SchemaVersion("labels") >= 2;
    for (int p : positions) out.actions.push_back(ReadAction(db, stack, p, change));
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
  Insert(&a, add_category);
  return a.id;
}

void LabelStore::Insert(changes::Annotation* annotation, bool add_category) {
  changes::Annotation& a = *annotation;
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
}

std::vector<changes::Annotation> LabelStore::Annotations(int64_t comparison) {
  return ReadAnnotations(comparison > 0 ? "comparison = ?" : "", comparison);
}

std::optional<changes::Annotation> LabelStore::FindAnnotation(int64_t id) {
  const std::vector<changes::Annotation> found = ReadAnnotations("id = ?", id);
  if (found.empty()) return std::nullopt;
  return found[0];
}

std::vector<changes::Annotation> LabelStore::ReadAnnotations(const std::string& where,
                                                             int64_t value) {
  std::vector<changes::Annotation> out;
  if (!HasTables()) return out;
  // Under the project's lock: the connection may be shared with an engine's threads.
  project_->Read([&] {
    sql::Statement s = project_->db().Prepare(
        std::string(
            "SELECT id, comparison, pair, image, polygon, image_width, image_height, category, "
            "note, severity, x, y, z, survey, frame_seq, candidate, author, created_at "
            "FROM annotations WHERE ") +
        (project_->SchemaVersion("labels") >= 2 ? "deleted = 0" : "1") +
        (where.empty() ? "" : " AND " + where) + " ORDER BY id");
    if (!where.empty()) s.Bind(1, value);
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
  project_->Read([&] {
    n = project_->db()
            .QueryInt(project_->SchemaVersion("labels") >= 2
                          ? "SELECT count(*) FROM annotations WHERE deleted = 0"
                          : "SELECT count(*) FROM annotations")
            .value_or(0);
  });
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

std::optional<changes::ChangeCandidate> LabelStore::FindCandidate(int64_t candidate) {
  std::optional<changes::ChangeCandidate> found;
  int64_t comparison = 0;
  if (!HasTables()) return found;
  project_->Read([&] {
    sql::Statement s =
        project_->db().Prepare("SELECT comparison FROM change_candidates WHERE id = ?");
    s.Bind(1, candidate);
    if (s.Step()) comparison = s.Int(0);
  });
  if (comparison == 0) return found;
  for (const changes::ChangeCandidate& c : Candidates(comparison))
    if (c.id == candidate) found = c;
  return found;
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
