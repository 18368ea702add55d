#pragma once

#include <QObject>

namespace rivage {

// The one owner of "the current frame" (PlotJuggler's tracker): the map, timeline, viewers
// and plots read it and follow its signal; none keeps a current frame of its own.
class TimeCursor : public QObject {
  Q_OBJECT

 public:
  explicit TimeCursor(QObject* parent = nullptr) : QObject(parent) {}

  int survey() const { return survey_; }
  int frame() const { return frame_; }
  // The registered pair shown by the comparison viewers: a comparison id of the project and
  // the pair's index in it (from 0); 0 / -1 when none.
  qint64 comparison() const { return comparison_; }
  int pair() const { return pair_; }

 public slots:
  // Emits changed() only when something changed. Negative values mean "none".
  void setCurrent(int survey, int frame);
  void setFrame(int frame) { setCurrent(survey_, frame); }
  void setSurvey(int survey) { setCurrent(survey, survey == survey_ ? frame_ : 0); }
  // Emits pairChanged() only when something changed.
  void setPair(qint64 comparison, int pair);

 signals:
  void changed(int survey, int frame);
  void pairChanged(qint64 comparison, int pair);

 private:
  int survey_ = -1;
  int frame_ = -1;
  qint64 comparison_ = 0;
  int pair_ = -1;
};

}  // namespace rivage
