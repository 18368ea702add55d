#pragma once

#include <QWidget>

class QCustomPlot;
class QCPItemStraightLine;

namespace rivage {

class SurveyModel;
class TimeCursor;

// The current survey's boat heading and camera pan over time (degrees against seconds since
// the survey's start), with a vertical line at the current frame. Clicking moves the cursor.
class SurveyPlot : public QWidget {
  Q_OBJECT

 public:
  SurveyPlot(SurveyModel* model, TimeCursor* cursor, QWidget* parent = nullptr);

  QCustomPlot* plot() const { return plot_; }
  // Points in the heading graph (for tests).
  int headingPointCount() const;

 private slots:
  void rebuild();
  void updateCursor();

 private:
  void onClick(double t);

  SurveyModel* model_;
  TimeCursor* cursor_;
  QCustomPlot* plot_;
  QCPItemStraightLine* cursor_line_;
  int shown_survey_ = -2;
};

}  // namespace rivage
