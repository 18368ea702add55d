#include "app/gui/label_undo.h"

#include <QUndoCommand>
#include <QUndoStack>

#include "core/util/error.h"

namespace rivage {

// One stored action. Its first redo() (on push) writes nothing: the action was stored before
// it was pushed, so that an action that cannot be stored never enters the stack.
class LabelCommand : public QUndoCommand {
 public:
  LabelCommand(LabelUndo* owner, int position, const QString& text)
      : QUndoCommand(text), owner_(owner), position_(position) {}

  void redo() override {
    if (skip_next_redo_) {
      skip_next_redo_ = false;
      return;
    }
    owner_->Replay(position_, true);
  }
  void undo() override { owner_->Replay(position_, false); }

 private:
  LabelUndo* owner_;
  int position_;
  bool skip_next_redo_ = true;
};

LabelUndo::LabelUndo(QObject* parent) : QObject(parent), stack_(new QUndoStack(this)) {}

LabelUndo::~LabelUndo() {
  // The commands must not write while the stack is destroyed.
  restoring_ = true;
}

void LabelUndo::setJournal(labels::LabelJournal* journal, const QString& author) {
  restoring_ = true;
  stack_->clear();
  journal_ = journal;
  author_ = author;
  if (journal_ != nullptr) {
    try {
      // Every action pushed without writing, then back to the saved index without writing.
      const labels::PersistedStack stack = journal_->LoadStack(labels::kWindowStack);
      for (const labels::LabelAction& action : stack.actions)
        stack_->push(new LabelCommand(this, action.position, QString::fromStdString(action.text)));
      stack_->setIndex(stack.index);
    } catch (const Error& e) {
      stack_->clear();
      restoring_ = false;
      emit failed(tr("The undo history could not be read: %1").arg(QString::fromUtf8(e.what())));
      return;
    }
  }
  stack_->setClean();
  restoring_ = false;
}

std::optional<labels::LabelAction> LabelUndo::push(labels::LabelAction action, QString* error) {
  if (journal_ == nullptr) {
    const QString message = tr("Open a project file for writing first");
    if (error)
      *error = message;
    else
      emit failed(message);
    return std::nullopt;
  }
  action.position = stack_->index();
  if (action.author.empty()) action.author = author_.toStdString();
  labels::LabelAction stored;
  try {
    stored = journal_->PushAction(labels::kWindowStack, std::move(action));
  } catch (const Error& e) {
    const QString message = QString::fromUtf8(e.what());
    if (error)
      *error = message;
    else
      emit failed(message);
    return std::nullopt;
  }
  stack_->push(new LabelCommand(this, stored.position, QString::fromStdString(stored.text)));
  emit applied(stored, false, false);
  return stored;
}

void LabelUndo::Replay(int position, bool redo) {
  if (restoring_ || journal_ == nullptr) return;
  const std::string author = author_.toStdString();
  try {
    const labels::LabelAction action =
        redo ? journal_->RedoAction(labels::kWindowStack, position, author)
             : journal_->UndoAction(labels::kWindowStack, position, author);
    emit applied(action, true, !redo);
  } catch (const Error& e) {
    emit failed(QString::fromUtf8(e.what()));
  }
}

}  // namespace rivage
