#include "core/labels/label_journal.h"

#include <algorithm>

#include "core/util/error.h"
#include "core/util/text.h"

namespace rivage::labels {

Label MemoryLabelJournal::Append(Label label) {
  ValidateLabel(label);
  label.id = static_cast<int64_t>(labels_.size()) + 1;
  if (label.created_at.empty()) label.created_at = NowIso8601();
  labels_.push_back(label);
  return label;
}

Label MemoryLabelJournal::PushAction(const std::string& stack, LabelAction action) {
  const Label stored = Append(action.after);
  PersistedStack& s = stacks_[stack];
  s.actions.resize(std::min<size_t>(s.actions.size(), action.position));
  s.actions.push_back(action);
  s.index = action.position + 1;
  return stored;
}

Label MemoryLabelJournal::Replay(const std::string& stack, int position, bool redo) {
  PersistedStack& s = stacks_[stack];
  if (position < 0 || position >= static_cast<int>(s.actions.size())) {
    throw Error(StringPrintf("undo stack '%s' has no action %d", stack.c_str(), position));
  }
  Label again = redo ? s.actions[position].after : s.actions[position].before;
  again.created_at.clear();
  const Label stored = Append(again);
  s.index = redo ? position + 1 : position;
  return stored;
}

Label MemoryLabelJournal::UndoAction(const std::string& stack, int position) {
  return Replay(stack, position, false);
}

Label MemoryLabelJournal::RedoAction(const std::string& stack, int position) {
  return Replay(stack, position, true);
}

PersistedStack MemoryLabelJournal::LoadStack(const std::string& stack) {
  const auto it = stacks_.find(stack);
  return it == stacks_.end() ? PersistedStack() : it->second;
}

std::vector<Label> MemoryLabelJournal::Labels(int64_t comparison) {
  std::vector<Label> out;
  for (const Label& l : labels_) {
    if (comparison == 0 || l.comparison == comparison) out.push_back(l);
  }
  return out;
}

}  // namespace rivage::labels
