#include "widgets/plots/cost_matrix_view.h"

#include <qcustomplot.h>
#include <QVBoxLayout>
#include <cmath>

#include "widgets/plots/lazy_replot.h"
#include "widgets/plots/plot_export.h"

namespace rivage {

CostMatrixView::CostMatrixView(QWidget* parent) : QWidget(parent), plot_(new QCustomPlot(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(plot_);
  map_ = new QCPColorMap(plot_->xAxis, plot_->yAxis);
  auto* scale = new QCPColorScale(plot_);
  plot_->plotLayout()->addElement(0, 1, scale);
  scale->setLabel(tr("Cost (low: same place)"));
  map_->setColorScale(scale);
  map_->setGradient(QCPColorGradient(QCPColorGradient::gpThermal));
  map_->setInterpolate(false);
  auto* margins = new QCPMarginGroup(plot_);
  plot_->axisRect()->setMarginGroup(QCP::msBottom | QCP::msTop, margins);
  scale->setMarginGroup(QCP::msBottom | QCP::msTop, margins);

  path_ = plot_->addGraph();
  path_->setName(tr("Alignment path"));
  path_->setLineStyle(QCPGraph::lsNone);
  path_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, QColor(0, 220, 255), 3));
  current_ = plot_->addGraph();
  current_->setName(tr("Current pair"));
  current_->setLineStyle(QCPGraph::lsNone);
  current_->setScatterStyle(
      QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(QColor(255, 255, 255), 2), Qt::NoBrush, 12));
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  AddExportMenu(plot_);

  connect(plot_, &QCustomPlot::mouseRelease, this, [this](QMouseEvent* event) {
    // A click, not the end of a drag.
    if (event->button() != Qt::LeftButton || (event->pos() - press_at_).manhattanLength() > 4)
      return;
    const auto [a, b] = cellAt(event->pos());
    if (a >= 0) emit cellClicked(a, b);
  });
  connect(plot_, &QCustomPlot::mousePress, this,
          [this](QMouseEvent* event) { press_at_ = event->pos(); });
}

void CostMatrixView::setMatrix(const CostMatrix& matrix, const QString& a_name,
                               const QString& b_name) {
  a_frames_ = matrix.a_frames;
  b_frames_ = matrix.b_frames;
  QCPColorMapData* data = map_->data();
  data->setSize(std::max(1, a_frames_), std::max(1, b_frames_));
  data->setRange(QCPRange(0, std::max(0, a_frames_ - 1)), QCPRange(0, std::max(0, b_frames_ - 1)));
  data->fill(qQNaN());
  if (matrix.cost.size() == static_cast<size_t>(a_frames_) * b_frames_)
    for (int a = 0; a < a_frames_; ++a)
      for (int b = 0; b < b_frames_; ++b) {
        const float c = matrix.cost[static_cast<size_t>(a) * b_frames_ + b];
        if (std::isfinite(c)) data->setCell(a, b, c);
      }
  map_->rescaleDataRange(true);
  QVector<double> xs, ys;
  for (const auto& [a, b] : matrix.path) {
    xs.push_back(a);
    ys.push_back(b);
  }
  path_->setData(xs, ys, true);
  plot_->xAxis->setLabel(tr("Frame of %1 (reference)").arg(a_name));
  plot_->yAxis->setLabel(tr("Frame of %1 (target)").arg(b_name));
  plot_->xAxis->setRange(-0.5, std::max(1, a_frames_) - 0.5);
  plot_->yAxis->setRange(-0.5, std::max(1, b_frames_) - 0.5);
  ReplotWhenShown(plot_);
}

void CostMatrixView::setCurrent(int a_frame, int b_frame) {
  if (a_frame < 0 || b_frame < 0)
    current_->data()->clear();
  else
    current_->setData({static_cast<double>(a_frame)}, {static_cast<double>(b_frame)});
  ReplotWhenShown(plot_);
}

std::pair<int, int> CostMatrixView::cellAt(QPoint plot_point) const {
  if (!plot_->axisRect()->rect().contains(plot_point)) return {-1, -1};
  const int a = static_cast<int>(std::lround(plot_->xAxis->pixelToCoord(plot_point.x())));
  const int b = static_cast<int>(std::lround(plot_->yAxis->pixelToCoord(plot_point.y())));
  if (a < 0 || b < 0 || a >= a_frames_ || b >= b_frames_) return {-1, -1};
  return {a, b};
}

}  // namespace rivage
