#pragma once

#include <QImage>
#include <QWidget>

namespace rivage {

class ImageCache;
class SurveyModel;
class TimeCursor;

// Shows the current frame's image, or says why it cannot. Images are decoded on the cache's
// worker threads (never on the GUI thread), the next frames ahead, and only while shown.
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
  ImageCache* cache_;
  QString path_;  // the image shown or awaited
  QImage image_;
  QString status_;
  bool stale_ = false;  // the cursor moved while hidden
};

}  // namespace rivage
