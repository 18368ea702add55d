#pragma once

#include <QMainWindow>
#include <QStringList>
#include <memory>
#include <vector>

class QListWidget;
class QTabWidget;

namespace rivage {

class FrameView;
class SurveyModel;
class SurveyPlot;
class SurveyTimeline;
class TaskManager;
class TimeCursor;
struct SurveySet;
struct SlamMap;
class SlamPlot;
class TrajectoryMapView;

// The workstation's window: map, frame viewer, plot and timeline around one TimeCursor.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);

  // Opens a survey folder or a folder of surveys in the background; surveysOpened() tells
  // the outcome. On failure the reason goes to the status bar and the problems panel.
  void openPath(const QString& path);
  TaskManager* tasks() const { return tasks_; }

  TrajectoryMapView* mapView() const { return map_; }
  SurveyPlot* plot() const { return plot_; }
  SlamPlot* slamPlot() const { return slam_plot_; }
  SurveyTimeline* timeline() const { return timeline_; }
  FrameView* frameView() const { return frame_view_; }
  TimeCursor* cursor() const { return cursor_; }
  SurveyModel* model() const { return model_; }
  QListWidget* problems() const { return problems_; }

 signals:
  void surveysOpened(bool ok);

 protected:
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void buildMenus();
  void openDialog();
  void showOpened(const QString& path, SurveySet set, std::vector<std::unique_ptr<SlamMap>> slam,
                  const QStringList& slam_problems);
  void showOpenFailure(const QString& path, const QString& error);

  SurveyModel* model_;
  TaskManager* tasks_;
  TimeCursor* cursor_;
  TrajectoryMapView* map_;
  FrameView* frame_view_;
  SurveyPlot* plot_;
  SlamPlot* slam_plot_;
  QTabWidget* plots_;
  SurveyTimeline* timeline_;
  QListWidget* problems_;
};

}  // namespace rivage
