#include "widgets/plots/survey_plot.h"

#include <qcustomplot.h>
#include <QVBoxLayout>
#include <cmath>

#include "widgets/common/survey_model.h"
#include "widgets/common/survey_palette.h"
#include "widgets/common/time_cursor.h"
#include "widgets/plots/lazy_replot.h"

namespace rivage {

SurveyPlot::SurveyPlot(SurveyModel* model, TimeCursor* cursor, QWidget* parent)
    : QWidget(parent), model_(model), cursor_(cursor), plot_(new QCustomPlot(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(plot_);
  plot_->addGraph();
  plot_->addGraph();
  plot_->graph(0)->setName(tr("Boat heading (°)"));
  plot_->graph(1)->setName(tr("Camera pan (°)"));
  plot_->graph(1)->setPen(QPen(QColor(90, 90, 90), 1.5, Qt::DashLine));
  plot_->xAxis->setLabel(tr("Time since survey start (s)"));
  plot_->yAxis->setLabel(tr("Angle (°)"));
  plot_->legend->setVisible(true);
  plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
  QFont legend_font = font();
  legend_font.setPointSizeF(legend_font.pointSizeF() * 0.85);
  plot_->legend->setFont(legend_font);
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  cursor_line_ = new QCPItemStraightLine(plot_);
  cursor_line_->setPen(QPen(QColor(200, 30, 30), 1.5));
  connect(plot_, &QCustomPlot::mousePress, this, [this](QMouseEvent* e) {
    if (e->button() == Qt::LeftButton && (e->modifiers() & Qt::ControlModifier))
      onClick(plot_->xAxis->pixelToCoord(e->position().x()));
  });
  connect(plot_, &QCustomPlot::mouseDoubleClick, this,
          [this](QMouseEvent* e) { onClick(plot_->xAxis->pixelToCoord(e->position().x())); });
  connect(model_, &SurveyModel::surveysChanged, this, &SurveyPlot::rebuild);
  connect(cursor_, &TimeCursor::changed, this, &SurveyPlot::updateCursor);
  rebuild();
}

int SurveyPlot::headingPointCount() const { return plot_->graph(0)->dataCount(); }

void SurveyPlot::rebuild() {
  const int s = cursor_->survey();
  shown_survey_ = s;
  QVector<double> t, heading, pan;
  if (s >= 0 && s < model_->count()) {
    const Survey& survey = model_->survey(s);
    const double t0 = survey.frames.empty() ? 0.0 : survey.frames.front().t;
    double previous = 0.0, unwrapped = 0.0;
    for (size_t i = 0; i < survey.frames.size(); ++i) {
      const Frame& f = survey.frames[i];
      const double deg = f.theta * 180.0 / M_PI;
      // Unwrapped so a full lap reads as a ramp, not a saw.
      unwrapped = i == 0 ? deg : unwrapped + std::remainder(deg - previous, 360.0);
      previous = deg;
      t.push_back(f.t - t0);
      heading.push_back(unwrapped);
      pan.push_back(f.pan * 180.0 / M_PI);
    }
    plot_->graph(0)->setPen(QPen(SurveyColor(s).darker(120), 2.0));
    plot_->graph(0)->setName(
        tr("Boat heading (°), survey %1").arg(QString::fromStdString(survey.id)));
  }
  plot_->graph(0)->setData(t, heading, true);
  plot_->graph(1)->setData(t, pan, true);
  plot_->rescaleAxes();
  updateCursor();
}

void SurveyPlot::updateCursor() {
  const int s = cursor_->survey(), f = cursor_->frame();
  if (s != shown_survey_) {
    rebuild();
    return;
  }
  if (s >= 0 && s < model_->count() && f >= 0 &&
      f < static_cast<int>(model_->survey(s).frames.size())) {
    const Survey& survey = model_->survey(s);
    const double t = survey.frames[f].t - survey.frames.front().t;
    cursor_line_->point1->setCoords(t, 0);
    cursor_line_->point2->setCoords(t, 1);
    cursor_line_->setVisible(true);
  } else {
    cursor_line_->setVisible(false);
  }
  ReplotWhenShown(plot_);
}

void SurveyPlot::onClick(double t) {
  const int s = cursor_->survey();
  if (s < 0 || s >= model_->count()) return;
  const auto& frames = model_->survey(s).frames;
  if (frames.empty()) return;
  const double t0 = frames.front().t;
  int best = 0;
  for (int i = 1; i < static_cast<int>(frames.size()); ++i)
    if (std::abs(frames[i].t - t0 - t) < std::abs(frames[best].t - t0 - t)) best = i;
  cursor_->setFrame(best);
}

}  // namespace rivage
