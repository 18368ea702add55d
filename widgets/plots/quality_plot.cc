#include "widgets/plots/quality_plot.h"

#include <qcustomplot.h>
#include <QVBoxLayout>
#include <algorithm>
#include <numeric>

#include "widgets/plots/plot_export.h"

namespace rivage {

QualityPlot::QualityPlot(QWidget* parent) : QWidget(parent), plot_(new QCustomPlot(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(plot_);
  const QString names[3] = {tr("Precise"), tr("Coarse"), tr("Misaligned")};
  const QColor colors[3] = {QColor(40, 170, 80), QColor(240, 170, 30), QColor(210, 50, 50)};
  const QCPScatterStyle::ScatterShape shapes[3] = {
      QCPScatterStyle::ssDisc, QCPScatterStyle::ssSquare, QCPScatterStyle::ssTriangle};
  for (int k = 0; k < 3; ++k) {
    graphs_[k] = plot_->addGraph();
    graphs_[k]->setName(names[k]);
    graphs_[k]->setPen(QPen(colors[k], 1.5));
    graphs_[k]->setScatterStyle(QCPScatterStyle(shapes[k], colors[k], colors[k], 8));
  }
  plot_->xAxis->setLabel(tr("Weeks between the surveys"));
  plot_->yAxis->setLabel(tr("Share of pairs (%)"));
  plot_->legend->setVisible(true);
  plot_->plotLayout()->insertRow(0);
  plot_->plotLayout()->addElement(
      0, 0, new QCPTextElement(plot_, tr("Registration quality against time apart")));
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  AddExportMenu(plot_);
  setComparisons({});
}

int QualityPlot::pointCount() const { return graphs_[0]->data()->size(); }

void QualityPlot::setComparisons(const std::vector<ComparisonQuality>& comparisons) {
  std::vector<size_t> order(comparisons.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t i, size_t j) {
    return comparisons[i].weeks_apart < comparisons[j].weeks_apart;
  });
  QVector<double> x, y[3];
  double max_weeks = 1.0;
  for (size_t i : order) {
    const ComparisonQuality& c = comparisons[i];
    const int total = c.precise + c.coarse + c.misaligned;
    if (total == 0) continue;  // nothing registered yet: no share to show
    x.push_back(c.weeks_apart);
    y[0].push_back(100.0 * c.precise / total);
    y[1].push_back(100.0 * c.coarse / total);
    y[2].push_back(100.0 * c.misaligned / total);
    max_weeks = std::max(max_weeks, c.weeks_apart);
  }
  for (int k = 0; k < 3; ++k) graphs_[k]->setData(x, y[k], true);
  plot_->xAxis->setRange(0, max_weeks * 1.08 + 0.5);
  plot_->yAxis->setRange(0, 105);
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace rivage
