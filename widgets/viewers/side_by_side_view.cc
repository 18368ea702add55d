#include "widgets/viewers/side_by_side_view.h"

#include <QGridLayout>
#include <QKeyEvent>
#include <QLabel>

#include "core/flow/flow_lookup.h"
#include "widgets/viewers/image_canvas.h"
#include "widgets/viewers/view_link.h"

namespace rivage {
namespace {

// Image coordinates (pixel i spans [i, i+1)) to the flow's grid (pixel centres at integers)
// and back.
cv::Point2f ToFlow(QPointF p, QSize image, const cv::Mat& flow) {
  return {static_cast<float>(p.x() * flow.cols / image.width() - 0.5),
          static_cast<float>(p.y() * flow.rows / image.height() - 0.5)};
}

QPointF FromFlow(cv::Point2f p, QSize image, const cv::Mat& flow) {
  return {(p.x + 0.5) * image.width() / flow.cols, (p.y + 0.5) * image.height() / flow.rows};
}

}  // namespace

SideBySideView::SideBySideView(QWidget* parent)
    : QWidget(parent),
      a_(new ImageCanvas(this)),
      b_(new ImageCanvas(this)),
      a_label_(new QLabel(this)),
      b_label_(new QLabel(this)),
      readout_(new QLabel(this)) {
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(2, 2, 2, 2);
  grid->addWidget(a_label_, 0, 0);
  grid->addWidget(b_label_, 0, 1);
  grid->addWidget(a_, 1, 0);
  grid->addWidget(b_, 1, 1);
  grid->addWidget(readout_, 2, 0, 1, 2);
  grid->setRowStretch(1, 1);
  readout_->setText(tr("Move the mouse over either image: its match is marked in the other"));
  connect(a_, &ImageCanvas::hovered, this, &SideBySideView::hoverA);
  connect(b_, &ImageCanvas::hovered, this, &SideBySideView::hoverB);
  for (ImageCanvas* c : {a_, b_}) {
    connect(c, &ImageCanvas::left, this, [this] {
      a_->setMarker(std::nullopt);
      b_->setMarker(std::nullopt);
    });
  }
  setFocusPolicy(Qt::StrongFocus);
}

void SideBySideView::setPair(const QImage& a, const QImage& b, const cv::Mat& flow,
                             const QString& a_label, const QString& b_label) {
  a_->setImage(a);
  b_->setImage(b);
  flow_ = flow;
  a_label_->setText(a_label);
  b_label_->setText(b_label);
  a_->setMarker(std::nullopt);
  b_->setMarker(std::nullopt);
}

void SideBySideView::setMessage(const QString& message) {
  a_->setMessage(message);
  b_->setMessage(message);
}

void SideBySideView::addTo(ViewLink* link) {
  link->add(a_);
  link->add(b_);
}

std::optional<QPointF> SideBySideView::matchInB(QPointF p) const {
  if (flow_.empty() || a_->imageSize().isEmpty() || b_->imageSize().isEmpty()) return std::nullopt;
  const auto q = flow::FlowForward(flow_, ToFlow(p, a_->imageSize(), flow_));
  if (!q) return std::nullopt;
  return FromFlow(*q, b_->imageSize(), flow_);
}

std::optional<QPointF> SideBySideView::matchInA(QPointF q) const {
  if (flow_.empty() || a_->imageSize().isEmpty() || b_->imageSize().isEmpty()) return std::nullopt;
  const auto p = flow::FlowBackward(flow_, ToFlow(q, b_->imageSize(), flow_));
  if (!p) return std::nullopt;
  return FromFlow(*p, a_->imageSize(), flow_);
}

void SideBySideView::hoverA(QPointF p) {
  const auto q = matchInB(p);
  a_->setMarker(p);
  b_->setMarker(q);
  readout_->setText(q ? tr("A (%1, %2) → B (%3, %4)")
                            .arg(p.x(), 0, 'f', 1)
                            .arg(p.y(), 0, 'f', 1)
                            .arg(q->x(), 0, 'f', 1)
                            .arg(q->y(), 0, 'f', 1)
                      : tr("A (%1, %2): no match").arg(p.x(), 0, 'f', 1).arg(p.y(), 0, 'f', 1));
}

void SideBySideView::hoverB(QPointF q) {
  const auto p = matchInA(q);
  b_->setMarker(q);
  a_->setMarker(p);
  readout_->setText(p ? tr("B (%1, %2) ← A (%3, %4)")
                            .arg(q.x(), 0, 'f', 1)
                            .arg(q.y(), 0, 'f', 1)
                            .arg(p->x(), 0, 'f', 1)
                            .arg(p->y(), 0, 'f', 1)
                      : tr("B (%1, %2): no match").arg(q.x(), 0, 'f', 1).arg(q.y(), 0, 'f', 1));
}

void SideBySideView::keyPressEvent(QKeyEvent* event) {
  const int step = PairStepOfKey(event->key());
  if (step > 0)
    emit nextRequested();
  else if (step < 0)
    emit previousRequested();
  else
    QWidget::keyPressEvent(event);
}

}  // namespace rivage
