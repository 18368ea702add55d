#pragma once

#include <QObject>
#include <QString>
#include <optional>

#include "core/labels/label_journal.h"

class QUndoStack;

namespace rivage {

class LabelCommand;

// The window's one undo stack of labelling actions (issue 12), persisted in the project as
// labels::kWindowStack: one QUndoCommand per action, whatever the tool (a quality label, an
// annotation drawn, edited or deleted, a suggestion accepted or rejected, a coarse-truth
// label, a correspondence label), so Ctrl+Z undoes the last action made. Each push, undo and
// redo is committed through the journal before it returns (undo is an edit too: killing the
// window after an undo loses nothing), and the stack is rebuilt from the journal when a
// project is opened, redo included.
class LabelUndo : public QObject {
  Q_OBJECT

 public:
  explicit LabelUndo(QObject* parent = nullptr);
  ~LabelUndo() override;

  QUndoStack* stack() const { return stack_; }
  // Rebuilds the stack from `journal`'s kWindowStack, writing nothing; null empties it.
  // `author` is who undoes and redoes (the label history and the log say so).
  void setJournal(labels::LabelJournal* journal, const QString& author);
  labels::LabelJournal* journal() const { return journal_; }

  // Stores the action (at the stack's index: the redo tail is dropped) and pushes its
  // command. Returns it as stored (a drawn annotation's id filled in); nullopt when it was
  // refused, the reason in *error (or failed() when error is null).
  std::optional<labels::LabelAction> push(labels::LabelAction action, QString* error = nullptr);

 signals:
  // An action was applied: pushed (replayed false), undone (replayed and undone) or redone.
  void applied(const labels::LabelAction& action, bool replayed, bool undone);
  // An undo or redo could not be stored (the message says why).
  void failed(const QString& message);

 private:
  friend class LabelCommand;
  void Replay(int position, bool redo);

  labels::LabelJournal* journal_ = nullptr;
  QString author_;
  QUndoStack* stack_;
  bool restoring_ = false;  // commands write nothing while the stack is rebuilt
};

}  // namespace rivage
