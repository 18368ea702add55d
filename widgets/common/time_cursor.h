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

 public slots:
  // Emits changed() only when something changed. Negative values mean "none".
  void setCurrent(int survey, int frame);
  void setFrame(int frame) { setCurrent(survey_, frame); }
  void setSurvey(int survey) { setCurrent(survey, survey == survey_ ? frame_ : 0); }

 signals:
  void changed(int survey, int frame);

 private:
  int survey_ = -1;
  int frame_ = -1;
};

}  // namespace rivage
