#include "app/gui/shortcuts.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QKeySequenceEdit>
#include <QPushButton>
#include <QSettings>
#include <QTableWidget>
#include <QVBoxLayout>

namespace rivage {
namespace {

QString SettingsKey(const QAction* action) {
  return QStringLiteral("shortcuts/") + action->objectName();
}

QString PlainText(const QAction* action) {
  return QString(action->text()).remove(QLatin1Char('&'));
}

}  // namespace

void SetDefaultShortcut(QAction* action, const QKeySequence& key) {
  action->setProperty("rivage_default_shortcut", key);
  action->setShortcut(key);
}

QKeySequence DefaultShortcut(const QAction* action) {
  return action->property("rivage_default_shortcut").value<QKeySequence>();
}

void LoadShortcuts(const QList<QAction*>& actions) {
  QSettings settings;
  for (QAction* action : actions) {
    const QString key = SettingsKey(action);
    action->setShortcut(settings.contains(key) ? QKeySequence(settings.value(key).toString(),
                                                              QKeySequence::PortableText)
                                               : DefaultShortcut(action));
  }
}

ShortcutsDialog::ShortcutsDialog(const QList<QAction*>& actions, QWidget* parent)
    : QDialog(parent), actions_(actions), table_(new QTableWidget(this)) {
  setWindowTitle(tr("Keyboard shortcuts"));
  table_->setColumnCount(2);
  table_->setHorizontalHeaderLabels({tr("Action"), tr("Shortcut")});
  table_->setRowCount(actions_.size());
  for (int row = 0; row < actions_.size(); ++row) {
    auto* name = new QTableWidgetItem(PlainText(actions_[row]));
    name->setFlags(Qt::ItemIsEnabled);
    table_->setItem(row, 0, name);
    table_->setCellWidget(row, 1, new QKeySequenceEdit(actions_[row]->shortcut(), table_));
  }
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  auto* buttons = new QDialogButtonBox(
      QDialogButtonBox::Ok | QDialogButtonBox::Cancel | QDialogButtonBox::RestoreDefaults, this);
  connect(buttons, &QDialogButtonBox::accepted, this, [this] {
    save();
    accept();
  });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this, [this] {
    for (int row = 0; row < actions_.size(); ++row)
      static_cast<QKeySequenceEdit*>(table_->cellWidget(row, 1))
          ->setKeySequence(DefaultShortcut(actions_[row]));
  });
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(table_);
  layout->addWidget(buttons);
  resize(520, 560);
}

void SaveShortcuts(const QList<QAction*>& actions, const QList<QKeySequence>& keys) {
  QSettings settings;
  for (int i = 0; i < actions.size() && i < keys.size(); ++i) {
    if (keys[i] == DefaultShortcut(actions[i]))
      settings.remove(SettingsKey(actions[i]));
    else
      settings.setValue(SettingsKey(actions[i]), keys[i].toString(QKeySequence::PortableText));
    actions[i]->setShortcut(keys[i]);
  }
}

void ShortcutsDialog::save() {
  QList<QKeySequence> keys;
  for (int row = 0; row < actions_.size(); ++row)
    keys << static_cast<QKeySequenceEdit*>(table_->cellWidget(row, 1))->keySequence();
  SaveShortcuts(actions_, keys);
}

QString ShortcutsHelp(const QList<QAction*>& actions) {
  QString html = QStringLiteral("<table>");
  const auto row = [&html](const QString& key, const QString& what) {
    html += QStringLiteral("<tr><td><b>%1</b></td><td>&nbsp;&nbsp;%2</td></tr>")
                .arg(key.toHtmlEscaped(), what.toHtmlEscaped());
  };
  for (const QAction* action : actions)
    if (!action->shortcut().isEmpty())
      row(action->shortcut().toString(QKeySequence::NativeText), PlainText(action));
  html += QStringLiteral("<tr><td colspan=2><br><i>%1</i></td></tr>")
              .arg(ShortcutsDialog::tr("In the flicker and side-by-side viewers"));
  row(ShortcutsDialog::tr("Space"), ShortcutsDialog::tr("Flip to the other image (and pause)"));
  row(QStringLiteral("P"), ShortcutsDialog::tr("Blink / pause"));
  row(ShortcutsDialog::tr("Left, Right, Page Up, Page Down"),
      ShortcutsDialog::tr("Previous / next pair"));
  row(QStringLiteral("+  −  F  A"), ShortcutsDialog::tr("Zoom in, zoom out, fit, 1:1"));
  row(ShortcutsDialog::tr("Wheel, drag"), ShortcutsDialog::tr("Zoom about the cursor, pan"));
  html += QStringLiteral("<tr><td colspan=2><br><i>%1</i></td></tr>")
              .arg(ShortcutsDialog::tr("On the timeline"));
  row(ShortcutsDialog::tr("Click, Shift+click"),
      ShortcutsDialog::tr("Pick the reference, the target"));
  row(ShortcutsDialog::tr("Left, Right then R, T"), ShortcutsDialog::tr("Pick with the keyboard"));
  html += QStringLiteral("</table>");
  return html;
}

}  // namespace rivage
