// The window's menus, toolbar, shortcuts and recent projects.
#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QToolBar>

#include "app/gui/comparison_controller.h"
#include "app/gui/main_window.h"
#include "app/gui/shortcuts.h"
#include "widgets/map/trajectory_map_view.h"
#include "widgets/viewers/flicker_panel.h"
#include "widgets/viewers/flicker_view.h"

namespace rivage {
namespace {

constexpr int kMaxRecent = 8;

}  // namespace

QAction* MainWindow::addShortcutAction(QMenu* menu, const QString& name, const QString& text,
                                       const QString& icon, const QKeySequence& key) {
  QAction* action = menu->addAction(text);
  action->setObjectName(name);
  if (!icon.isEmpty()) action->setIcon(QIcon(QStringLiteral(":/icons/%1.svg").arg(icon)));
  SetDefaultShortcut(action, key);
  // Window-wide, so the keys work whichever panel has the focus.
  action->setShortcutContext(Qt::WindowShortcut);
  addAction(action);
  shortcut_actions_ << action;
  return action;
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open_project =
      addShortcutAction(file, QStringLiteral("open_project"), tr("Open &project…"),
                        QStringLiteral("project"), QKeySequence::Open);
  connect(open_project, &QAction::triggered, this, &MainWindow::openProjectDialog);
  QAction* open =
      addShortcutAction(file, QStringLiteral("open_folder"), tr("&Open survey folder…"),
                        QStringLiteral("open"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  connect(open, &QAction::triggered, this, &MainWindow::openDialog);
  file->addAction(tr("Open a &cost matrix (rivage-cli align --out DIR)…"), this, [this] {
    const QString dir =
        QFileDialog::getExistingDirectory(this, tr("Open the folder of an alignment"));
    if (!dir.isEmpty()) openCostMatrix(dir);
  });
  recent_menu_ = file->addMenu(tr("&Recent"));
  rebuildRecentMenu();
  file->addSeparator();
  QAction* quit =
      addShortcutAction(file, QStringLiteral("quit"), tr("&Quit"), {}, QKeySequence::Quit);
  connect(quit, &QAction::triggered, this, &QWidget::close);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  for (const auto& [name, dock] : panels_) view->addAction(dock->toggleViewAction());
  view->addSeparator();
  view->addAction(tr("&Reset map view"), this, [this] { map_->resetView(); });
  view->addAction(tr("Reset the panel &layout"), this, [this] { restoreState(default_layout_); });

  QMenu* compare = menuBar()->addMenu(tr("&Compare"));
  QAction* start = addShortcutAction(
      compare, QStringLiteral("start_comparison"), tr("&Start comparison of the picked surveys"),
      QStringLiteral("compare"), QKeySequence(Qt::CTRL | Qt::Key_Return));
  connect(start, &QAction::triggered, this, &MainWindow::startComparison);
  QAction* stop = addShortcutAction(compare, QStringLiteral("cancel_comparison"),
                                    tr("&Cancel the running comparison"), {},
                                    QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Return));
  connect(stop, &QAction::triggered, this, &MainWindow::cancelComparison);
  compare->addSeparator();
  QAction* previous =
      addShortcutAction(compare, QStringLiteral("previous_pair"), tr("&Previous pair"),
                        QStringLiteral("previous"), QKeySequence(Qt::Key_PageUp));
  connect(previous, &QAction::triggered, comparisons_, &ComparisonController::previous);
  QAction* next = addShortcutAction(compare, QStringLiteral("next_pair"), tr("&Next pair"),
                                    QStringLiteral("next"), QKeySequence(Qt::Key_PageDown));
  connect(next, &QAction::triggered, comparisons_, &ComparisonController::next);
  QAction* blink = addShortcutAction(compare, QStringLiteral("blink"), tr("&Blink / pause"),
                                     QStringLiteral("blink"), QKeySequence(Qt::CTRL | Qt::Key_B));
  connect(blink, &QAction::triggered, flicker_->view(), &FlickerView::togglePlaying);
  QAction* flip = addShortcutAction(compare, QStringLiteral("flip"), tr("&Flip"),
                                    QStringLiteral("flip"), QKeySequence(Qt::CTRL | Qt::Key_Space));
  connect(flip, &QAction::triggered, flicker_->view(), &FlickerView::flip);
  QAction* registered =
      addShortcutAction(compare, QStringLiteral("registered"), tr("&Registered / original target"),
                        {}, QKeySequence(Qt::CTRL | Qt::Key_T));
  connect(registered, &QAction::triggered, this,
          [this] { flicker_->setRegistered(!flicker_->registered()); });
  QAction* lapse = addShortcutAction(compare, QStringLiteral("time_lapse"),
                                     tr("&Time-lapse of this place (every comparison)"), {},
                                     QKeySequence(Qt::CTRL | Qt::Key_L));
  lapse->setCheckable(true);
  connect(lapse, &QAction::toggled, comparisons_, &ComparisonController::setTimeLapse);
  QAction* fit = addShortcutAction(compare, QStringLiteral("fit"), tr("F&it images"),
                                   QStringLiteral("fit"), QKeySequence(Qt::CTRL | Qt::Key_F));
  connect(fit, &QAction::triggered, flicker_->view(), &ImageCanvas::fitToWindow);
  QAction* actual = addShortcutAction(compare, QStringLiteral("actual_size"),
                                      tr("&Actual size (1:1)"), QStringLiteral("actual-size"),
                                      QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A));
  connect(actual, &QAction::triggered, flicker_->view(), &ImageCanvas::actualSize);

  QMenu* settings = menuBar()->addMenu(tr("&Settings"));
  settings->addAction(QIcon(QStringLiteral(":/icons/shortcuts.svg")), tr("&Keyboard shortcuts…"),
                      this, [this] { ShortcutsDialog(shortcut_actions_, this).exec(); });

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  QAction* keys = addShortcutAction(help, QStringLiteral("shortcuts_help"), tr("&Shortcuts help"),
                                    QStringLiteral("shortcuts"), QKeySequence::HelpContents);
  connect(keys, &QAction::triggered, this, [this] {
    QMessageBox box(this);
    box.setWindowTitle(tr("Shortcuts"));
    box.setTextFormat(Qt::RichText);
    box.setText(ShortcutsHelp(shortcut_actions_));
    box.exec();
  });
  help->addAction(tr("&About Rivage"), this, [this] {
    QMessageBox::about(this, tr("About Rivage"),
                       tr("Rivage aligns and registers repeated lakeshore surveys so that a person "
                          "can inspect changes (method of Griffith & Pradalier)."));
  });

  QToolBar* tools = addToolBar(tr("Main"));
  tools->setObjectName(QStringLiteral("main_toolbar"));
  for (QAction* a : {open_project, open, start, previous, next, blink, flip, fit, actual})
    tools->addAction(a);
  LoadShortcuts(shortcut_actions_);
}

void MainWindow::rebuildRecentMenu() {
  recent_menu_->clear();
  const QStringList recent = QSettings().value(QStringLiteral("recent")).toStringList();
  for (const QString& path : recent)
    recent_menu_->addAction(path, this, [this, path] { openPath(path); });
  recent_menu_->setEnabled(!recent.isEmpty());
}

void MainWindow::rememberRecent(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value(QStringLiteral("recent")).toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecent) recent.removeLast();
  settings.setValue(QStringLiteral("recent"), recent);
  rebuildRecentMenu();
}

void MainWindow::openDialog() {
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Open survey folder"));
  if (!dir.isEmpty()) openPath(dir);
}

void MainWindow::openProjectDialog() {
  const QString file =
      QFileDialog::getOpenFileName(this, tr("Open project"), {}, tr("Rivage projects (*.rivage)"));
  if (!file.isEmpty()) openPath(file);
}

}  // namespace rivage
