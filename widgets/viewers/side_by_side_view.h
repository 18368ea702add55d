#pragma once

#include <QImage>
#include <QWidget>
#include <optional>

#include <opencv2/core/mat.hpp>

class QLabel;

namespace rivage {

class ImageCanvas;
class ViewLink;

// The reference image A beside the target B with a crosshair linked through the registration
// flow: the point under the cursor in A is marked at its match A + flow in B, and a point of
// B at the pixel of A that lands nearest to it. The flow may be computed at another size than
// the images are shown (registration at 320x240 of 704x480 frames): points are scaled.
class SideBySideView : public QWidget {
  Q_OBJECT

 public:
  explicit SideBySideView(QWidget* parent = nullptr);

  // GUI thread. `flow` is CV_32FC2 from A to B, or empty (no crosshair link).
  void setPair(const QImage& a, const QImage& b, const cv::Mat& flow, const QString& a_label,
               const QString& b_label);
  void setMessage(const QString& message);
  // Links both sides' zoom/pan to the window's lock.
  void addTo(ViewLink* link);

  ImageCanvas* a() const { return a_; }
  ImageCanvas* b() const { return b_; }
  // The match in B of point p of A (image pixel coordinates, pixel i spans [i, i+1)).
  std::optional<QPointF> matchInB(QPointF p) const;
  std::optional<QPointF> matchInA(QPointF q) const;

 signals:
  void nextRequested();
  void previousRequested();

 protected:
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void hoverA(QPointF p);
  void hoverB(QPointF q);

  ImageCanvas* a_;
  ImageCanvas* b_;
  QLabel* a_label_;
  QLabel* b_label_;
  QLabel* readout_;
  cv::Mat flow_;
};

}  // namespace rivage
