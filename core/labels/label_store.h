#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/changes/annotation.h"
#include "core/changes/change_candidates.h"
#include "core/labels/label.h"
#include "core/labels/label_journal.h"

namespace rivage::project {
class Project;
struct SchemaModule;
}  // namespace rivage::project

namespace rivage::labels {

// The "labels" schema module of the project file (docs/project-file.md): labels (the whole
// history), label_actions and label_stacks (the undo stacks, persisted), label_log (every
// do, undo and redo), annotations (deleted ones kept, marked), change_categories (user-added)
// and change_candidates. Version 2 made the per-comparison quality stacks of version 1 the
// window's one stack (kWindowStack).
const project::SchemaModule& LabelsSchema();

// Labels, the undo stacks, annotations and change candidates of a project. Every method that
// writes is one transaction (joining the caller's inside Project::Write); an id returned
// means the row is committed. Migrates the project's "labels" module when opened read-write;
// on a read-only project whose file has no labels tables yet, reads return nothing.
class LabelStore : public LabelJournal {
 public:
  explicit LabelStore(project::Project* project);

  // Validates the label (ValidateLabel; the pair must exist in the comparison, whose surveys
  // and frames fill a_survey, a_seq, b_survey, b_seq when empty), stamps created_at when
  // empty, stores it; returns its id. Throws rivage::Error naming what is wrong.
  int64_t AddLabel(Label label);
  // Every label, in id order (comparison 0: all).
  std::vector<Label> Labels(int64_t comparison = 0) override;
  int64_t CountLabels();

  // --- Undo stacks (one per name, e.g. kWindowStack; LabelJournal) ---
  LabelAction PushAction(const std::string& stack, LabelAction action) override;
  LabelAction UndoAction(const std::string& stack, int position,
                         const std::string& author = {}) override;
  LabelAction RedoAction(const std::string& stack, int position,
                         const std::string& author = {}) override;
  PersistedStack LoadStack(const std::string& stack) override;
  // Every do, undo and redo of the stacks, oldest first.
  struct LogEntry {
    int64_t id = 0;
    std::string stack;
    int position = 0;
    std::string op;  // do, undo, redo
    std::string text, author, at;
  };
  std::vector<LogEntry> ActionLog();

  // --- Annotations ---
  // Validates (ValidateAnnotation; the category must be a default one or added with
  // AddCategory, or `add_category`), stamps created_at; returns the id.
  int64_t AddAnnotation(changes::Annotation annotation, bool add_category = true);
  // The annotations not deleted (comparison 0: all), and one of them by id.
  std::vector<changes::Annotation> Annotations(int64_t comparison = 0);
  std::optional<changes::Annotation> FindAnnotation(int64_t id);
  int64_t CountAnnotations();
  void AddCategory(const std::string& name);
  std::vector<std::string> Categories();  // the defaults, then the user's

  // --- Change candidates of a comparison (a re-run replaces them) ---
  void StoreCandidates(int64_t comparison, const std::vector<changes::ChangeCandidate>& candidates);
  std::vector<changes::ChangeCandidate> Candidates(int64_t comparison);
  std::optional<changes::ChangeCandidate> FindCandidate(int64_t candidate);
  bool HasCandidates(int64_t comparison);
  // status: accepted or rejected (or open again).
  void SetCandidateStatus(int64_t candidate, const std::string& status);

 private:
  bool HasTables();
  Label Store(Label label);
  void Insert(changes::Annotation* annotation, bool add_category);
  // Applies the action's after (forward) or before states, inside the caller's Write.
  void Apply(LabelAction* action, bool forward, bool replay, const std::string& author);
  void Log(const std::string& stack, const LabelAction& action, const char* op,
           const std::string& author);
  std::vector<changes::Annotation> ReadAnnotations(const std::string& where, int64_t value);
  LabelAction Replay(const std::string& stack, int position, bool redo, const std::string& author);
  project::Project* project_;
};

}  // namespace rivage::labels
