#include "widgets/labels/coarse_truth_panel.h"

#include <QHBoxLayout>
#include <QImage>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>

#include "core/labels/coarse_truth.h"
#include "widgets/viewers/image_canvas.h"

namespace rivage {

CoarseTruthPanel::CoarseTruthPanel(QWidget* parent) : QWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  auto* layout = new QVBoxLayout(this);
  auto* images = new QHBoxLayout;
  reference_view_ = new ImageCanvas(this);
  target_view_ = new ImageCanvas(this);
  for (ImageCanvas* v : {reference_view_, target_view_}) {
    v->setMinimumSize(200, 140);
    v->setFocusPolicy(Qt::NoFocus);
    images->addWidget(v);
  }
  target_view_->installEventFilter(this);  // the wheel scrolls the target's frames
  layout->addLayout(images, 1);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  layout->addWidget(status_);
  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel(tr("Step (frames)"), this));
  step_ = new QSpinBox(this);
  step_->setRange(1, 1000);
  step_->setValue(10);
  row->addWidget(step_);
  auto* confirm_button = new QPushButton(tr("Confirm (Enter)"), this);
  confirm_button->setFocusPolicy(Qt::NoFocus);
  connect(confirm_button, &QPushButton::clicked, this, &CoarseTruthPanel::confirm);
  row->addWidget(confirm_button);
  count_ = new QLabel(this);
  row->addWidget(count_, 1);
  layout->addLayout(row);
  layout->addWidget(new QLabel(
      tr("Left/Right or the wheel over the target: scroll its frames (Shift: 10); Enter: "
         "confirm the match; Up/Down: another reference frame."),
      this));
  Show();
}

void CoarseTruthPanel::setSurveys(const Survey* reference, const Survey* target,
                                  int reference_frame) {
  reference_ = reference;
  target_ = target;
  reference_frame_ = -1;
  if (reference_ && target_ && !reference_->frames.empty() && !target_->frames.empty())
    setReferenceFrame(reference_frame);
  else
    Show();
}

void CoarseTruthPanel::setReferenceFrame(int frame) {
  if (!reference_ || !target_ || reference_->frames.empty()) return;
  reference_frame_ = std::clamp(frame, 0, static_cast<int>(reference_->frames.size()) - 1);
  start_frame_ =
      labels::CoarseStartFrame(*reference_, reference_->frames[reference_frame_], *target_);
  target_frame_ = start_frame_;
  shown_.restart();
  Show();
}

void CoarseTruthPanel::setTargetFrame(int frame) {
  if (!target_ || target_->frames.empty()) return;
  target_frame_ = std::clamp(frame, 0, static_cast<int>(target_->frames.size()) - 1);
  Show();
}

void CoarseTruthPanel::confirm() {
  if (!writable_ || reference_frame_ < 0 || target_frame_ < 0) return;
  emit confirmed(reference_frame_, target_frame_, start_frame_, shown_.elapsed() / 1000.0);
  setReferenceFrame(reference_frame_ + step_->value());
}

void CoarseTruthPanel::setWritable(bool writable) { writable_ = writable; }

void CoarseTruthPanel::setCount(int labels) {
  count_->setText(tr("%n coarse-truth label(s) for these surveys", nullptr, labels));
}

QString CoarseTruthPanel::statusText() const { return status_->text(); }

void CoarseTruthPanel::Show() {
  if (reference_frame_ < 0 || target_frame_ < 0) {
    reference_view_->setImage({}, tr("Show a comparison to label its coarse alignment"));
    target_view_->setImage({});
    status_->clear();
    return;
  }
  const Frame& a = reference_->frames[reference_frame_];
  const Frame& b = target_->frames[target_frame_];
  const QImage ia(QString::fromStdString(reference_->ImagePath(a)));
  const QImage ib(QString::fromStdString(target_->ImagePath(b)));
  reference_view_->setImage(ia, tr("no image for frame %1").arg(a.seq));
  target_view_->setImage(ib, tr("no image for frame %1").arg(b.seq));
  status_->setText(tr("%1 frame %2  ↔  %3 frame %4 (%5 from the GPS/compass start)")
                       .arg(QString::fromStdString(reference_->id))
                       .arg(a.seq)
                       .arg(QString::fromStdString(target_->id))
                       .arg(b.seq)
                       .arg(target_frame_ - start_frame_ >= 0
                                ? QStringLiteral("+%1").arg(target_frame_ - start_frame_)
                                : QString::number(target_frame_ - start_frame_)));
}

void CoarseTruthPanel::keyPressEvent(QKeyEvent* event) {
  const int step = event->modifiers() & Qt::ShiftModifier ? 10 : 1;
  switch (event->key()) {
    case Qt::Key_Right:
    case Qt::Key_Period:
      setTargetFrame(target_frame_ + step);
      break;
    case Qt::Key_Left:
    case Qt::Key_Comma:
      setTargetFrame(target_frame_ - step);
      break;
    case Qt::Key_Up:
      setReferenceFrame(reference_frame_ - step_->value());
      break;
    case Qt::Key_Down:
      setReferenceFrame(reference_frame_ + step_->value());
      break;
    case Qt::Key_Return:
    case Qt::Key_Enter:
      confirm();
      break;
    default:
      QWidget::keyPressEvent(event);
  }
}

bool CoarseTruthPanel::eventFilter(QObject* watched, QEvent* event) {
  if (watched == target_view_ && event->type() == QEvent::Wheel) {
    auto* wheel = static_cast<QWheelEvent*>(event);
    const int notches = wheel->angleDelta().y() / 120;
    const int step = wheel->modifiers() & Qt::ShiftModifier ? 10 : 1;
    if (notches != 0) setTargetFrame(target_frame_ - notches * step);  // down: later frames
    return true;
  }
  return QWidget::eventFilter(watched, event);
}

}  // namespace rivage
