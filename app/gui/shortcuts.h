#pragma once

#include <QDialog>
#include <QKeySequence>
#include <QList>

class QAction;
class QTableWidget;

namespace rivage {

// Configurable shortcuts: each action keeps its default (set with SetDefaultShortcut) and the
// user's choice lives in QSettings under shortcuts/<action objectName>. Defaults avoid bare
// digits, which need Shift on AZERTY keyboards (the lake is in Metz).
void SetDefaultShortcut(QAction* action, const QKeySequence& key);
QKeySequence DefaultShortcut(const QAction* action);
// Applies the saved shortcuts (or the defaults) to the actions.
void LoadShortcuts(const QList<QAction*>& actions);
// Saves `keys[i]` as the shortcut of `actions[i]` (a default is stored as no choice) and
// applies it.
void SaveShortcuts(const QList<QAction*>& actions, const QList<QKeySequence>& keys);

// Edits the shortcuts of the actions; saves them on OK.
class ShortcutsDialog : public QDialog {
  Q_OBJECT

 public:
  ShortcutsDialog(const QList<QAction*>& actions, QWidget* parent = nullptr);
  QTableWidget* table() const { return table_; }
  // Saves the edited shortcuts and applies them (what OK does).
  void save();

 private:
  QList<QAction*> actions_;
  QTableWidget* table_;
};

// The shortcuts help: every action with its shortcut, then the viewers' own keys (HTML).
QString ShortcutsHelp(const QList<QAction*>& actions);

}  // namespace rivage
