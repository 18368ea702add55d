#pragma once

#include <QMainWindow>
#include <QStringList>
#include <memory>
#include <vector>

class QDockWidget;
class QListWidget;
class QMenu;
class QCustomPlot;
class QTabWidget;

namespace rivage {

class ComparisonController;
class CostMatrixView;
class FlickerPanel;
class FrameView;
class JobsPanel;
class LabelController;
class ProjectTimeline;
class QualityPlot;
class SideBySideView;
class SurveyModel;
class SurveyPlot;
class SurveyTimeline;
class TaskManager;
class TimeCursor;
class ViewLink;
struct SurveySet;
namespace slam {
struct SlamMap;
}
class SlamPlot;
class TrajectoryMapView;
namespace project {
class Project;
}

// The workstation's window: the map in the middle and dockable panels (timeline, flicker,
// side by side, cost matrix, jobs, plots, frame, problems) around one TimeCursor. The dock
// layout is saved and restored (QSettings) and kept when another project opens.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens a project file (*.rivage), a survey folder or a folder of surveys in the
  // background; surveysOpened() tells the outcome. On failure the reason goes to the status
  // bar and the problems panel.
  void openPath(const QString& path);
  TaskManager* tasks() const { return tasks_; }

  TrajectoryMapView* mapView() const { return map_; }
  SurveyPlot* plot() const { return plot_; }
  SlamPlot* slamPlot() const { return slam_plot_; }
  SurveyTimeline* timeline() const { return timeline_; }
  ProjectTimeline* projectTimeline() const { return project_timeline_; }
  FrameView* frameView() const { return frame_view_; }
  FlickerPanel* flicker() const { return flicker_; }
  SideBySideView* sideBySide() const { return side_; }
  CostMatrixView* costMatrix() const { return matrix_; }
  QualityPlot* qualityPlot() const { return quality_; }
  JobsPanel* jobs() const { return jobs_; }
  ViewLink* viewLink() const { return link_; }
  ComparisonController* comparisons() const { return comparisons_; }
  // The labelling and annotation tools (the "labels" panel) on the project's writer.
  LabelController* labels() const { return labels_; }
  TimeCursor* cursor() const { return cursor_; }
  SurveyModel* model() const { return model_; }
  QListWidget* problems() const { return problems_; }
  // Every action with a shortcut (for the shortcuts dialog and help).
  QList<QAction*> shortcutActions() const { return shortcut_actions_; }

  // Names of the panels showPanel() knows: map timeline flicker side matrix jobs plots labels.
  static QStringList panelNames();
  // Shows and raises a panel; false for an unknown name.
  bool showPanel(const QString& name);

  // Shows the cost matrix of a `rivage-cli align --out DIR` folder (matrix.csv, path.csv) in
  // the matrix panel, read in the background; costMatrixOpened() tells the outcome.
  void openCostMatrix(const QString& dir);

  // Compares the target picked on the timeline onto the reference, in the background (engine
  // tasks in the jobs panel); comparisonFinished() tells the outcome.
  void startComparison();
  void cancelComparison();
  bool comparisonRunning() const;

 signals:
  void surveysOpened(bool ok);
  void costMatrixOpened(bool ok, const QString& error);
  void comparisonFinished(bool ok, bool cancelled, const QString& error);

 protected:
  void keyPressEvent(QKeyEvent* event) override;
  void closeEvent(QCloseEvent* event) override;

 private:
  QDockWidget* addPanel(const QString& name, const QString& title, QWidget* widget,
                        Qt::DockWidgetArea area);
  void buildMenus();
  QAction* addShortcutAction(QMenu* menu, const QString& name, const QString& text,
                             const QString& icon, const QKeySequence& key);
  void rebuildRecentMenu();
  void rememberRecent(const QString& path);
  void openDialog();
  void openProjectDialog();
  void showOpened(const QString& path, SurveySet set,
                  std::vector<std::unique_ptr<slam::SlamMap>> slam, const QStringList& problems,
                  std::shared_ptr<project::Project> project,
                  std::shared_ptr<project::Project> writer);
  void showOpenFailure(const QString& path, const QString& error);
  void showJob(qint64 id);

  struct CompareRun;
  // Cancels a running comparison and waits for its thread to end (at once when none runs).
  void stopComparison();
  SurveyModel* model_;
  TaskManager* tasks_;
  TimeCursor* cursor_;
  ViewLink* link_;
  TrajectoryMapView* map_;
  FrameView* frame_view_;
  SurveyPlot* plot_;
  SlamPlot* slam_plot_;
  QualityPlot* quality_;
  QTabWidget* plots_;
  SurveyTimeline* timeline_;
  ProjectTimeline* project_timeline_;
  FlickerPanel* flicker_;
  SideBySideView* side_;
  CostMatrixView* matrix_;
  JobsPanel* jobs_;
  QListWidget* problems_;
  ComparisonController* comparisons_;
  LabelController* labels_;
  QMenu* recent_menu_ = nullptr;
  QList<QAction*> shortcut_actions_;
  std::vector<std::pair<QString, QDockWidget*>> panels_;
  QByteArray default_layout_;
  std::shared_ptr<CompareRun> run_;
};

}  // namespace rivage
