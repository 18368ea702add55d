#include "widgets/plots/slam_plot.h"

#include <qcustomplot.h>
#include <QSharedPointer>
#include <QVBoxLayout>
#include <cmath>

#include "widgets/common/survey_model.h"
#include "widgets/common/time_cursor.h"

namespace rivage {

SlamPlot::SlamPlot(SurveyModel* model, TimeCursor* cursor, QWidget* parent)
    : QWidget(parent),
      model_(model),
      cursor_(cursor),
      surveys_plot_(new QCustomPlot(this)),
      frames_plot_(new QCustomPlot(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(surveys_plot_, 1);
  layout->addWidget(frames_plot_, 1);

  before_ = new QCPBars(surveys_plot_->xAxis, surveys_plot_->yAxis);
  after_ = new QCPBars(surveys_plot_->xAxis, surveys_plot_->yAxis);
  before_->setName(tr("Before optimisation"));
  after_->setName(tr("After optimisation"));
  before_->setBrush(QColor(230, 120, 60));
  after_->setBrush(QColor(60, 140, 220));
  before_->setWidth(0.38);
  after_->setWidth(0.38);
  surveys_plot_->yAxis->setLabel(tr("Mean reprojection error (px)"));
  surveys_plot_->legend->setVisible(true);
  surveys_plot_->plotLayout()->insertRow(0);
  surveys_plot_->plotLayout()->addElement(
      0, 0, new QCPTextElement(surveys_plot_, tr("SLAM accuracy per survey")));

  frames_plot_->addGraph();
  frames_plot_->addGraph();
  frames_plot_->graph(0)->setName(tr("Before"));
  frames_plot_->graph(0)->setPen(QPen(QColor(230, 120, 60), 1.5));
  frames_plot_->graph(1)->setName(tr("After"));
  frames_plot_->graph(1)->setPen(QPen(QColor(60, 140, 220), 1.5));
  frames_plot_->xAxis->setLabel(tr("Time since survey start (s)"));
  frames_plot_->yAxis->setLabel(tr("Reprojection error (px)"));
  frames_plot_->legend->setVisible(true);
  frames_plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);

  connect(model_, &SurveyModel::surveysChanged, this, &SlamPlot::rebuild);
  connect(cursor_, &TimeCursor::changed, this, [this](int survey, int) {
    if (survey != shown_survey_) rebuildFrames();
  });
  rebuild();
}

int SlamPlot::surveyCount() const { return before_->data()->size(); }

void SlamPlot::rebuild() {
  QVector<double> keys, before, after;
  QSharedPointer<QCPAxisTickerText> ticker(new QCPAxisTickerText);
  for (int s = 0; s < model_->count(); ++s) {
    const slam::SlamMap* slam = model_->slam(s);
    if (slam == nullptr) continue;
    const double key = keys.size();
    keys.push_back(key);
    before.push_back(slam->MeanReprojectionBefore());
    after.push_back(slam->MeanReprojectionAfter());
    ticker->addTick(key, QString::fromStdString(model_->survey(s).id));
  }
  QVector<double> before_keys, after_keys;
  for (double k : keys) {
    before_keys.push_back(k - 0.2);
    after_keys.push_back(k + 0.2);
  }
  before_->setData(before_keys, before, true);
  after_->setData(after_keys, after, true);
  surveys_plot_->xAxis->setTicker(ticker);
  surveys_plot_->xAxis->setRange(-0.7, std::max<double>(keys.size(), 1) - 0.3);
  surveys_plot_->yAxis->rescale();
  surveys_plot_->yAxis->setRangeLower(0);
  surveys_plot_->yAxis->setRangeUpper(std::max(1.0, surveys_plot_->yAxis->range().upper * 1.15));
  surveys_plot_->replot(QCustomPlot::rpQueuedReplot);
  rebuildFrames();
}

void SlamPlot::rebuildFrames() {
  const int s = cursor_->survey();
  shown_survey_ = s;
  QVector<double> t, before, after;
  const slam::SlamMap* slam = s >= 0 && s < model_->count() ? model_->slam(s) : nullptr;
  if (slam != nullptr && !slam->poses.empty()) {
    const double t0 = slam->poses.front().t;
    for (const slam::SlamPoseRow& p : slam->poses) {
      if (p.observations == 0 || !std::isfinite(p.reproj_before_px) ||
          !std::isfinite(p.reproj_after_px))
        continue;
      t.push_back(p.t - t0);
      before.push_back(p.reproj_before_px);
      after.push_back(p.reproj_after_px);
    }
  }
  frames_plot_->graph(0)->setData(t, before, true);
  frames_plot_->graph(1)->setData(t, after, true);
  frames_plot_->rescaleAxes();
  frames_plot_->yAxis->setRangeLower(0);
  frames_plot_->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace rivage
