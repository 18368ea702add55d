#pragma once

#include <QMainWindow>

class QListWidget;

namespace rivage {

class FrameView;
class SurveyModel;
class SurveyPlot;
class SurveyTimeline;
class TimeCursor;
class TrajectoryMapView;

// The workstation's window: map, frame viewer, plot and timeline around one TimeCursor.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);

  // Opens a survey folder or a folder of surveys. On failure shows the reason in the status
  // bar and the problems panel and returns false.
  bool openPath(const QString& path);

  TrajectoryMapView* mapView() const { return map_; }
  SurveyPlot* plot() const { return plot_; }
  SurveyTimeline* timeline() const { return timeline_; }
  FrameView* frameView() const { return frame_view_; }
  TimeCursor* cursor() const { return cursor_; }
  SurveyModel* model() const { return model_; }
  QListWidget* problems() const { return problems_; }

 protected:
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void buildMenus();
  void openDialog();

  SurveyModel* model_;
  TimeCursor* cursor_;
  TrajectoryMapView* map_;
  FrameView* frame_view_;
  SurveyPlot* plot_;
  SurveyTimeline* timeline_;
  QListWidget* problems_;
};

}  // namespace rivage
