#pragma once

#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QSlider;
class QSpinBox;
class QToolButton;

namespace rivage {

class FlickerView;
class ViewLink;

// The flicker viewer with its controls: play/pause, period, mode (flicker, difference, blend,
// swipe), original or registered target, the blend/reveal slider, the zoom/pan lock, fit and
// 1:1, previous/next pair.
class FlickerPanel : public QWidget {
  Q_OBJECT

 public:
  FlickerPanel(ViewLink* link, QWidget* parent = nullptr);
  FlickerView* view() const { return view_; }
  bool registered() const;
  void setPairText(const QString& text);

 public slots:
  void setRegistered(bool registered);

 signals:
  void registeredChanged(bool registered);
  void nextRequested();
  void previousRequested();

 private:
  void syncSlider();

  FlickerView* view_;
  QToolButton* play_;
  QSpinBox* period_;
  QComboBox* mode_;
  QCheckBox* registered_;
  QSlider* slider_;
  QComboBox* lock_;
  QLabel* pair_;
};

}  // namespace rivage
