#include "widgets/labels/correspondence_panel.h"

#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "widgets/viewers/image_canvas.h"

namespace rivage {

CorrespondencePanel::CorrespondencePanel(QWidget* parent) : QWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  auto* layout = new QVBoxLayout(this);
  auto* images = new QHBoxLayout;
  a_ = new ImageCanvas(this);
  b_ = new ImageCanvas(this);
  for (ImageCanvas* v : {a_, b_}) {
    v->setMinimumSize(200, 140);
    images->addWidget(v);
  }
  connect(a_, &ImageCanvas::clicked, this, &CorrespondencePanel::clickA);
  connect(b_, &ImageCanvas::clicked, this, &CorrespondencePanel::clickB);
  layout->addLayout(images, 1);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  layout->addWidget(status_);
  auto* buttons = new QHBoxLayout;
  save_ = new QPushButton(tr("Save matches (Enter)"), this);
  failed_ = new QPushButton(tr("Pair failed"), this);
  failed_->setToolTip(tr("No point of A can be found in B"));
  for (QPushButton* b : {save_, failed_}) {
    b->setFocusPolicy(Qt::NoFocus);
    buttons->addWidget(b);
  }
  connect(save_, &QPushButton::clicked, this, &CorrespondencePanel::save);
  connect(failed_, &QPushButton::clicked, this, &CorrespondencePanel::markFailed);
  layout->addLayout(buttons);
  Show();
}

void CorrespondencePanel::setImages(const QImage& a, const QImage& b, const QString& a_label,
                                    const QString& b_label) {
  a_->setImage(a, a_label);
  b_->setImage(b, b_label);
  matches_.clear();
  pending_.reset();
  shown_.restart();
  Show();
}

void CorrespondencePanel::clickA(QPointF p) {
  if (!writable_ || a_->imageSize().isEmpty()) return;
  pending_ = p;
  Show();
}

void CorrespondencePanel::clickB(QPointF p) {
  if (!writable_ || !pending_ || b_->imageSize().isEmpty()) return;
  matches_.push_back({pending_->x(), pending_->y(), p.x(), p.y()});
  pending_.reset();
  Show();
}

void CorrespondencePanel::save() {
  if (!writable_ || matches_.empty()) return;
  emit labelled(matches_, false, a_->imageSize(), b_->imageSize(), shown_.elapsed() / 1000.0);
  matches_.clear();
  pending_.reset();
  shown_.restart();
  Show();
}

void CorrespondencePanel::markFailed() {
  if (!writable_) return;
  emit labelled({}, true, a_->imageSize(), b_->imageSize(), shown_.elapsed() / 1000.0);
  matches_.clear();
  pending_.reset();
  shown_.restart();
  Show();
}

void CorrespondencePanel::setWritable(bool writable) {
  writable_ = writable;
  save_->setEnabled(writable);
  failed_->setEnabled(writable);
}

QString CorrespondencePanel::statusText() const { return status_->text(); }

void CorrespondencePanel::Show() {
  std::vector<OverlayShape> on_a, on_b;
  const auto cross = [](QPointF p, const QString& text, QColor color) {
    OverlayShape s;
    s.polygon = QPolygonF(
        {p + QPointF(-6, 0), p + QPointF(6, 0), p, p + QPointF(0, -6), p + QPointF(0, 6)});
    s.closed = false;
    s.text = text;
    s.color = color;
    return s;
  };
  for (size_t i = 0; i < matches_.size(); ++i) {
    const QString n = QString::number(i + 1);
    on_a.push_back(cross({matches_[i].a_x, matches_[i].a_y}, n, QColor(0, 230, 120)));
    on_b.push_back(cross({matches_[i].b_x, matches_[i].b_y}, n, QColor(0, 230, 120)));
  }
  if (pending_) on_a.push_back(cross(*pending_, tr("?"), QColor(255, 220, 0)));
  a_->setShapes(on_a);
  b_->setShapes(on_b);
  status_->setText(pending_ ? tr("%n match(es); now click the same point in B", nullptr,
                                 static_cast<int>(matches_.size()))
                            : tr("%n match(es); click a point in A (Backspace: undo the last)",
                                 nullptr, static_cast<int>(matches_.size())));
}

void CorrespondencePanel::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter) {
    save();
  } else if (event->key() == Qt::Key_Backspace) {
    if (pending_)
      pending_.reset();
    else if (!matches_.empty())
      matches_.pop_back();
    Show();
  } else {
    QWidget::keyPressEvent(event);
  }
}

}  // namespace rivage
