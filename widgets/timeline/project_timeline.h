#pragma once

#include <QDate>
#include <QString>
#include <QWidget>
#include <vector>

namespace rivage {

struct TimelineSurvey {
  QString id;  // YYMMDD
  QDate date;  // invalid when undated (drawn at the end)
};

// A comparison as the timeline shows it: its two surveys (indexes into the surveys) and the
// quality mix of its registered pairs.
struct TimelineComparison {
  qint64 id = 0;
  int a = -1;
  int b = -1;
  int precise = 0;
  int coarse = 0;
  int misaligned = 0;
  bool running = false;
};

// Every survey of the project on a date axis (the gaps between surveys in weeks), the picked
// reference (R) and target (T), and an arc per comparison with its quality mix (precise green,
// coarse amber, misaligned red). Click picks the reference, Shift+click or right-click the
// target; with the keyboard, Left/Right move the focus and R / T pick.
class ProjectTimeline : public QWidget {
  Q_OBJECT

 public:
  explicit ProjectTimeline(QWidget* parent = nullptr);

  void setSurveys(const std::vector<TimelineSurvey>& surveys);
  void setComparisons(const std::vector<TimelineComparison>& comparisons);
  int reference() const { return reference_; }
  int target() const { return target_; }
  int focused() const { return focused_; }
  // The survey drawn nearest to a widget point (within 12 px), or -1.
  int surveyAt(QPointF point) const;
  // Where survey i is drawn.
  QPointF surveyPoint(int i) const;

  QSize sizeHint() const override { return {800, 150}; }
  QSize minimumSizeHint() const override { return {300, 110}; }

 public slots:
  void setReference(int survey);
  void setTarget(int survey);

 signals:
  void referenceChanged(int survey);
  void targetChanged(int survey);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  double xOfDay(qint64 day) const;
  qint64 dayOf(int survey) const;

  std::vector<TimelineSurvey> surveys_;
  std::vector<TimelineComparison> comparisons_;
  qint64 first_day_ = 0;
  qint64 last_day_ = 1;
  int reference_ = -1;
  int target_ = -1;
  int focused_ = 0;
};

}  // namespace rivage
