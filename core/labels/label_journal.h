#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/changes/annotation.h"
#include "core/labels/label.h"

namespace rivage::labels {

// The name of the workstation's one undo stack in the project (every labelling action of the
// window, in the order they were made, whatever the tool).
inline constexpr const char* kWindowStack = "labels";

// An annotation before and after an action; nullopt: absent (not drawn yet, or deleted).
// Drawn: nullopt → A; edited: A → A'; deleted: A → nullopt.
struct AnnotationChange {
  std::optional<changes::Annotation> before, after;
};

// A suggested change candidate's status before and after an action (open, accepted,
// rejected).
struct CandidateChange {
  int64_t candidate = 0;
  std::string before, after;
};

// One undoable labelling action, as the GUI's QUndoStack holds it. It changes any of: a
// label (`after` stored, `before` stored again on undo; value kLabelCleared when the target
// had none; no label when after.value is empty), an annotation, a candidate's status. A
// suggestion accepted is an annotation drawn and its candidate accepted, in one action.
struct LabelAction {
  int position = 0;  // index in its stack, from 0
  std::string text;  // for the Undo menu
  Label before, after;
  std::optional<AnnotationChange> annotation;
  std::optional<CandidateChange> candidate;
  std::string author;  // who made it, for the log (the label's own author when empty)

  bool HasLabel() const { return !after.value.empty(); }
};

// A label action for `after`, with `before` the latest label of its target in `history`
// (stored again on undo), or `after` cleared when it has none.
LabelAction LabelActionFor(const std::vector<Label>& history, Label after, std::string text);

struct PersistedStack {
  std::vector<LabelAction> actions;  // by position
  int index = 0;                     // QUndoStack::index(): the actions before it are done
};

// Where labels and undo stacks are kept: the project file (LabelStore) or memory (tests).
// Every call that stores is committed when it returns, the action's changes and the stack
// in one transaction. Undo and redo of a label store a new label (the action's `before`, or
// its `after` again): the label history is only ever appended to; an annotation undone is
// marked deleted, never erased, and every do, undo and redo is logged (who, when, what).
class LabelJournal {
 public:
  virtual ~LabelJournal() = default;
  // Applies the action (stores action.after, draws/edits/deletes the annotation, sets the
  // candidate's status) and stores it at its position, dropping the actions after it (as
  // QUndoStack does); the stack's index becomes position + 1. Returns the action as stored
  // (a drawn annotation's id filled in).
  virtual LabelAction PushAction(const std::string& stack, LabelAction action) = 0;
  // Applies the action's `before` states; the index becomes position. `author` (when not
  // empty) is who undid it: the label stored again and the log say so. Returns the action.
  virtual LabelAction UndoAction(const std::string& stack, int position,
                                 const std::string& author = {}) = 0;
  // Applies the action's `after` states again; the index becomes position + 1.
  virtual LabelAction RedoAction(const std::string& stack, int position,
                                 const std::string& author = {}) = 0;
  virtual PersistedStack LoadStack(const std::string& stack) = 0;
  // Every label of a comparison (0: all), in id order.
  virtual std::vector<Label> Labels(int64_t comparison = 0) = 0;
};

// The same in memory, for tests and tools (ids from 1, created_at stamped). Labels only:
// an action with an annotation or a candidate is refused.
class MemoryLabelJournal : public LabelJournal {
 public:
  LabelAction PushAction(const std::string& stack, LabelAction action) override;
  LabelAction UndoAction(const std::string& stack, int position,
                         const std::string& author = {}) override;
  LabelAction RedoAction(const std::string& stack, int position,
                         const std::string& author = {}) override;
  PersistedStack LoadStack(const std::string& stack) override;
  std::vector<Label> Labels(int64_t comparison = 0) override;

 private:
  Label Append(Label label);
  LabelAction Replay(const std::string& stack, int position, bool redo, const std::string& author);
  std::vector<Label> labels_;
  std::map<std::string, PersistedStack> stacks_;
};

}  // namespace rivage::labels
