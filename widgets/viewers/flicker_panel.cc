#include "widgets/viewers/flicker_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

#include "widgets/viewers/flicker_view.h"
#include "widgets/viewers/view_link.h"

namespace rivage {

FlickerPanel::FlickerPanel(ViewLink* link, QWidget* parent)
    : QWidget(parent),
      view_(new FlickerView(this)),
      play_(new QToolButton(this)),
      period_(new QSpinBox(this)),
      mode_(new QComboBox(this)),
      registered_(new QCheckBox(tr("Registered"), this)),
      slider_(new QSlider(Qt::Horizontal, this)),
      lock_(new QComboBox(this)),
      pair_(new QLabel(this)) {
  auto* bar = new QHBoxLayout;
  auto* previous = new QToolButton(this);
  auto* next = new QToolButton(this);
  previous->setArrowType(Qt::LeftArrow);
  next->setArrowType(Qt::RightArrow);
  previous->setToolTip(tr("Previous pair (Left, Page Up)"));
  next->setToolTip(tr("Next pair (Right, Page Down)"));
  play_->setCheckable(true);
  play_->setText(tr("Blink"));
  play_->setToolTip(tr("Blink the images (P); Space flips by hand"));
  period_->setRange(FlickerView::kMinPeriodMs, FlickerView::kMaxPeriodMs);
  period_->setSingleStep(50);
  period_->setValue(FlickerView::kDefaultPeriodMs);
  period_->setSuffix(tr(" ms"));
  period_->setToolTip(tr("Time each image stays on screen"));
  mode_->addItems({tr("Flicker"), tr("Difference"), tr("Blend"), tr("Swipe")});
  mode_->setToolTip(
      tr("Flicker: one image at a time · Difference: |A − B| · Blend: A and B "
         "mixed · Swipe: A left of the split, B right"));
  registered_->setChecked(true);
  registered_->setToolTip(tr("Show the target warped onto the reference (else the original)"));
  slider_->setRange(0, 100);
  slider_->setValue(50);
  slider_->setMinimumWidth(90);
  slider_->setToolTip(tr("Blend weight or reveal position"));
  lock_->addItems({tr("No lock"), tr("Lock zoom"), tr("Lock zoom + pan")});
  lock_->setCurrentIndex(static_cast<int>(link->mode()));
  lock_->setToolTip(tr("How the other views follow this one's zoom and pan"));
  auto* fit = new QToolButton(this);
  fit->setText(tr("Fit"));
  fit->setToolTip(tr("Fit the image in the view (F)"));
  auto* one = new QToolButton(this);
  one->setText(tr("1:1"));
  one->setToolTip(tr("One image pixel per screen pixel (A)"));
  for (QWidget* w : std::initializer_list<QWidget*>{previous, next, play_, period_, mode_,
                                                    registered_, slider_, lock_, fit, one})
    bar->addWidget(w);
  bar->addWidget(pair_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addLayout(bar);
  layout->addWidget(view_, 1);
  link->add(view_);

  connect(previous, &QToolButton::clicked, this, &FlickerPanel::previousRequested);
  connect(next, &QToolButton::clicked, this, &FlickerPanel::nextRequested);
  connect(view_, &FlickerView::previousRequested, this, &FlickerPanel::previousRequested);
  connect(view_, &FlickerView::nextRequested, this, &FlickerPanel::nextRequested);
  connect(play_, &QToolButton::toggled, view_, &FlickerView::setPlaying);
  connect(view_, &FlickerView::playingChanged, play_, &QToolButton::setChecked);
  connect(period_, &QSpinBox::valueChanged, view_, &FlickerView::setPeriodMs);
  connect(mode_, &QComboBox::currentIndexChanged, this, [this](int index) {
    view_->setMode(static_cast<FlickerView::Mode>(index));
    syncSlider();
  });
  connect(slider_, &QSlider::valueChanged, this, [this](int value) {
    if (view_->mode() == FlickerView::Mode::kSwipe)
      view_->setSwipe(value / 100.0);
    else
      view_->setBlend(value / 100.0);
  });
  connect(registered_, &QCheckBox::toggled, this, &FlickerPanel::registeredChanged);
  connect(lock_, &QComboBox::currentIndexChanged, link,
          [link](int index) { link->setMode(static_cast<LockMode>(index)); });
  connect(link, &ViewLink::modeChanged, lock_,
          [this](LockMode mode) { lock_->setCurrentIndex(static_cast<int>(mode)); });
  connect(fit, &QToolButton::clicked, view_, &FlickerView::fitToWindow);
  connect(one, &QToolButton::clicked, view_, &FlickerView::actualSize);
  syncSlider();
}

bool FlickerPanel::registered() const { return registered_->isChecked(); }

void FlickerPanel::setRegistered(bool registered) { registered_->setChecked(registered); }

void FlickerPanel::setPairText(const QString& text) { pair_->setText(text); }

void FlickerPanel::syncSlider() {
  const FlickerView::Mode mode = view_->mode();
  slider_->setEnabled(mode == FlickerView::Mode::kBlend || mode == FlickerView::Mode::kSwipe);
}

}  // namespace rivage
