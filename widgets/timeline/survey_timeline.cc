#include "widgets/timeline/survey_timeline.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <cmath>

#include "widgets/common/survey_model.h"
#include "widgets/common/time_cursor.h"

namespace rivage {

SurveyTimeline::SurveyTimeline(SurveyModel* model, TimeCursor* cursor, QWidget* parent)
    : QWidget(parent),
      model_(model),
      cursor_(cursor),
      survey_box_(new QComboBox(this)),
      slider_(new QSlider(Qt::Horizontal, this)),
      label_(new QLabel(this)) {
  auto* layout = new QHBoxLayout(this);
  layout->addWidget(new QLabel(tr("Survey:"), this));
  layout->addWidget(survey_box_);
  layout->addWidget(slider_, 1);
  layout->addWidget(label_);
  label_->setMinimumWidth(260);
  survey_box_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  survey_box_->setToolTip(tr("Survey shown in the viewers and plots"));
  slider_->setToolTip(tr("Current frame (arrow keys step one frame)"));
  connect(survey_box_, &QComboBox::currentIndexChanged, this, [this](int index) {
    if (!updating_) cursor_->setSurvey(index);
  });
  connect(slider_, &QSlider::valueChanged, this, [this](int value) {
    if (!updating_) cursor_->setFrame(value);
  });
  connect(model_, &SurveyModel::surveysChanged, this, &SurveyTimeline::rebuild);
  connect(cursor_, &TimeCursor::changed, this, &SurveyTimeline::follow);
  rebuild();
}

void SurveyTimeline::rebuild() {
  updating_ = true;
  survey_box_->clear();
  for (int i = 0; i < model_->count(); ++i) {
    const Survey& s = model_->survey(i);
    const QString date = s.date ? QString::fromStdString(s.date->ToIso()) : tr("undated");
    survey_box_->addItem(QStringLiteral("%1 (%2)").arg(QString::fromStdString(s.id), date));
  }
  updating_ = false;
  follow();
}

QString SurveyTimeline::frameText() const { return label_->text(); }

void SurveyTimeline::follow() {
  updating_ = true;
  const int s = cursor_->survey(), f = cursor_->frame();
  if (s >= 0 && s < model_->count()) {
    const Survey& survey = model_->survey(s);
    survey_box_->setCurrentIndex(s);
    slider_->setRange(0, std::max(0, static_cast<int>(survey.frames.size()) - 1));
    slider_->setValue(std::max(0, f));
    if (f >= 0 && f < static_cast<int>(survey.frames.size())) {
      const Frame& frame = survey.frames[f];
      label_->setText(tr("Frame %1/%2 · image %3 · t+%4 s")
                          .arg(f + 1)
                          .arg(survey.frames.size())
                          .arg(frame.seq)
                          .arg(frame.t - survey.frames.front().t, 0, 'f', 1));
    }
  } else {
    slider_->setRange(0, 0);
    label_->setText(tr("No survey"));
  }
  updating_ = false;
}

}  // namespace rivage
