#include "core/labels/label_journal.h"

#include <algorithm>

#include "core/util/error.h"
#include "core/util/text.h"

namespace rivage::labels {

LabelAction LabelActionFor(const std::vector<Label>& history, Label after, std::string text) {
  LabelAction action;
  action.text = std::move(text);
  action.before = after;
  action.before.value = kLabelCleared;
  action.before.points.clear();
  action.before.seconds = 0;
  const LabelKey key = KeyOf(after);
  // The latest of the target counts, cleared or not (LatestLabels leaves cleared ones out).
  int64_t latest = -1;
  for (const Label& l : history) {
    if (KeyOf(l) == key && l.id > latest) {
      action.before = l;
      latest = l.id;
    }
  }
  action.before.id = 0;
  action.before.created_at.clear();
  action.after = std::move(after);
  action.after.id = 0;
  return action;
}

Label MemoryLabelJournal::Append(Label label) {
  ValidateLabel(label);
  label.id = static_cast<int64_t>(labels_.size()) + 1;
  if (label.created_at.empty()) label.created_at = NowIso8601();
  labels_.push_back(label);
  return label;
}

LabelAction MemoryLabelJournal::PushAction(const std::string& stack, LabelAction action) {
  if (action.annotation || action.candidate) {
    throw Error("the memory journal keeps labels only (no annotation or candidate)");
  }
  if (action.HasLabel()) Append(action.after);
  PersistedStack& s = stacks_[stack];
  s.actions.resize(std::min<size_t>(s.actions.size(), action.position));
  s.actions.push_back(action);
  s.index = action.position + 1;
  return action;
}

LabelAction MemoryLabelJournal::Replay(const std::string& stack, int position, bool redo,
                                       const std::string& author) {
  PersistedStack& s = stacks_[stack];
  if (position < 0 || position >= static_cast<int>(s.actions.size())) {
    throw Error(StringPrintf("undo stack '%s' has no action %d", stack.c_str(), position));
  }
  const LabelAction& action = s.actions[position];
  if (action.HasLabel()) {
    Label again = redo ? action.after : action.before;
    again.created_at.clear();
    if (!author.empty()) again.author = author;
    Append(again);
  }
  s.index = redo ? position + 1 : position;
  return action;
}

LabelAction MemoryLabelJournal::UndoAction(const std::string& stack, int position,
                                           const std::string& author) {
  return Replay(stack, position, false, author);
}

LabelAction MemoryLabelJournal::RedoAction(const std::string& stack, int position,
                                           const std::string& author) {
  return Replay(stack, position, true, author);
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
