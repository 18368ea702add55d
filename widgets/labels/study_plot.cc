#include "widgets/labels/study_plot.h"

#include <qcustomplot.h>

#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace rivage {
namespace {

// Bars of a histogram with `bins` bins from 0 to the largest value (rounded up).
std::vector<double> Fill(QCustomPlot* plot, const std::vector<double>& values, int bins,
                         const QString& x_label, const QString& title) {
  plot->clearPlottables();
  plot->plotLayout()->clear();
  plot->plotLayout()->addElement(0, 0, new QCPTextElement(plot, title));
  auto* rect = new QCPAxisRect(plot);
  plot->plotLayout()->addElement(1, 0, rect);
  const double top =
      values.empty() ? 1.0
                     : std::max(1.0, std::ceil(*std::max_element(values.begin(), values.end())));
  const double width = top / bins;
  std::vector<double> counts(bins, 0.0);
  for (double v : values) counts[std::min(bins - 1, static_cast<int>(v / width))] += 1;
  auto* bars = new QCPBars(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  QVector<double> keys, heights;
  for (int i = 0; i < bins; ++i) {
    keys << (i + 0.5) * width;
    heights << counts[i];
  }
  bars->setData(keys, heights);
  bars->setWidth(width * 0.9);
  bars->setBrush(QColor(70, 130, 200));
  rect->axis(QCPAxis::atBottom)->setLabel(x_label);
  rect->axis(QCPAxis::atLeft)->setLabel(StudyPlot::tr("labels"));
  rect->axis(QCPAxis::atBottom)->setRange(0, top);
  rect->axis(QCPAxis::atLeft)
      ->setRange(0, std::max(1.0, *std::max_element(counts.begin(), counts.end()) * 1.1));
  plot->replot();
  return counts;
}

}  // namespace

StudyPlot::StudyPlot(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  displacement_ = new QCustomPlot(this);
  time_ = new QCustomPlot(this);
  for (QCustomPlot* p : {displacement_, time_}) {
    p->setMinimumHeight(150);
    layout->addWidget(p);
  }
  setData({}, {}, 0);
}

void StudyPlot::setData(const std::vector<double>& displacements_px,
                        const std::vector<double>& seconds, int interrupted) {
  displacement_counts_ = Fill(displacement_, displacements_px, 20, tr("displacement (pixels)"),
                              tr("Clicked correspondences: %n point(s)", nullptr,
                                 static_cast<int>(displacements_px.size())));
  time_counts_ = Fill(
      time_, seconds, 18, tr("time per label (s)"),
      tr("Time per correspondence label: %n label(s)", nullptr, static_cast<int>(seconds.size())) +
          QStringLiteral(" · ") + tr("%n interrupted (over 3 min) left out", nullptr, interrupted));
}

}  // namespace rivage
