#pragma once

#include <QImage>
#include <QWidget>

namespace rivage {

class SurveyModel;
class TimeCursor;

// Shows the current frame's image (loaded on demand, one at a time), or says why it cannot.
class FrameView : public QWidget {
  Q_OBJECT

 public:
  FrameView(SurveyModel* model, TimeCursor* cursor, QWidget* parent = nullptr);
  const QImage& image() const { return image_; }
  const QString& status() const { return status_; }
  QSize sizeHint() const override { return {352, 240}; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private slots:
  void load();

 private:
  SurveyModel* model_;
  TimeCursor* cursor_;
  QImage image_;
  QString status_;
  bool stale_ = false;  // the cursor moved while hidden
};

}  // namespace rivage
