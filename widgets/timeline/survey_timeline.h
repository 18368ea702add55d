#pragma once

#include <QWidget>

class QComboBox;
class QLabel;
class QSlider;

namespace rivage {

class SurveyModel;
class TimeCursor;

// Picks the survey (by date) and scrubs through its frames; drives the TimeCursor.
class SurveyTimeline : public QWidget {
  Q_OBJECT

 public:
  SurveyTimeline(SurveyModel* model, TimeCursor* cursor, QWidget* parent = nullptr);
  QSlider* slider() const { return slider_; }
  QComboBox* surveyBox() const { return survey_box_; }
  QString frameText() const;

 private slots:
  void rebuild();
  void follow();

 private:
  SurveyModel* model_;
  TimeCursor* cursor_;
  QComboBox* survey_box_;
  QSlider* slider_;
  QLabel* label_;
  bool updating_ = false;
};

}  // namespace rivage
