#pragma once

#include <QWidget>

class QCustomPlot;
class QCPBars;
class QCPGraph;

namespace rivage {

class SurveyModel;
class TimeCursor;

// SLAM quality, as the paper's Fig. 7: mean reprojection error before and after optimisation
// for every survey that has SLAM results (bars by survey), and the current survey's
// per-frame errors over time.
class SlamPlot : public QWidget {
  Q_OBJECT

 public:
  SlamPlot(SurveyModel* model, TimeCursor* cursor, QWidget* parent = nullptr);
  QCustomPlot* surveysPlot() const { return surveys_plot_; }
  QCustomPlot* framesPlot() const { return frames_plot_; }
  // Surveys shown in the bars (for tests).
  int surveyCount() const;

 private slots:
  void rebuild();
  void rebuildFrames();

 private:
  SurveyModel* model_;
  TimeCursor* cursor_;
  QCustomPlot* surveys_plot_;
  QCustomPlot* frames_plot_;
  QCPBars* before_;
  QCPBars* after_;
  int shown_survey_ = -2;
};

}  // namespace rivage
