#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/labels/label.h"

namespace rivage::labels {

// One undoable labelling action, as the GUI's QUndoStack holds it: the label it made and the
// one it replaced (value kLabelCleared when the target had none).
struct LabelAction {
  int position = 0;  // index in its stack, from 0
  std::string text;  // for the Undo menu
  Label before, after;
};

struct PersistedStack {
  std::vector<LabelAction> actions;  // by position
  int index = 0;                     // QUndoStack::index(): the actions before it are done
};

// Where labels and undo stacks are kept: the project file (LabelStore) or memory (tests).
// Every call that stores is committed when it returns. Undo and redo store a new label (the
// action's `before`, or its `after` again): the history is only ever appended to.
class LabelJournal {
 public:
  virtual ~LabelJournal() = default;
  // Stores action.after as a label and the action at its position, dropping the actions after
  // it (as QUndoStack does); the stack's index becomes position + 1. Returns the stored label.
  virtual Label PushAction(const std::string& stack, LabelAction action) = 0;
  // Stores the action's `before` again; the index becomes position.
  virtual Label UndoAction(const std::string& stack, int position) = 0;
  // Stores the action's `after` again; the index becomes position + 1.
  virtual Label RedoAction(const std::string& stack, int position) = 0;
  virtual PersistedStack LoadStack(const std::string& stack) = 0;
  // Every label of a comparison (0: all), in id order.
  virtual std::vector<Label> Labels(int64_t comparison = 0) = 0;
};

// The same in memory, for tests and tools (ids from 1, created_at stamped).
class MemoryLabelJournal : public LabelJournal {
 public:
  Label PushAction(const std::string& stack, LabelAction action) override;
  Label UndoAction(const std::string& stack, int position) override;
  Label RedoAction(const std::string& stack, int position) override;
  PersistedStack LoadStack(const std::string& stack) override;
  std::vector<Label> Labels(int64_t comparison = 0) override;

 private:
  Label Append(Label label);
  Label Replay(const std::string& stack, int position, bool redo);
  std::vector<Label> labels_;
  std::map<std::string, PersistedStack> stacks_;
};

}  // namespace rivage::labels
