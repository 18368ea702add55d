#pragma once

#include <QElapsedTimer>
#include <QImage>
#include <QWidget>
#include <optional>
#include <vector>

#include "core/labels/label.h"

class QLabel;
class QPushButton;

namespace rivage {

class ImageCanvas;

// Feature correspondences (paper §2): the person clicks a point in image A, then the same
// physical point in image B, as many as they like per pair (Backspace drops the last one),
// then saves them (Enter) or marks the pair failed (no point can be matched). The time from
// showing the pair to saving is reported with the label; the study truncates interrupted ones.
class CorrespondencePanel : public QWidget {
  Q_OBJECT

 public:
  explicit CorrespondencePanel(QWidget* parent = nullptr);

  // The pair's two original images (a message instead when null); drops unsaved clicks.
  void setImages(const QImage& a, const QImage& b, const QString& a_label, const QString& b_label);
  ImageCanvas* a() const { return a_; }
  ImageCanvas* b() const { return b_; }
  const std::vector<labels::PointMatch>& matches() const { return matches_; }
  bool pending() const { return pending_.has_value(); }
  // A click in image a (then b), in image pixels: what a mouse click on the views does.
  void clickA(QPointF p);
  void clickB(QPointF p);
  void save();
  void markFailed();
  void setWritable(bool writable);
  QString statusText() const;

 signals:
  // `points` empty and failed true for a failed pair; image sizes of the points.
  void labelled(const std::vector<labels::PointMatch>& points, bool failed, QSize a_size,
                QSize b_size, double seconds);

 protected:
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void Show();

  ImageCanvas* a_;
  ImageCanvas* b_;
  QLabel* status_;
  QPushButton* save_;
  QPushButton* failed_;
  std::vector<labels::PointMatch> matches_;
  std::optional<QPointF> pending_;
  QElapsedTimer shown_;
  bool writable_ = true;
};

}  // namespace rivage
