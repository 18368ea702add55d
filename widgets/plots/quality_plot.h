#pragma once

#include <QString>
#include <QWidget>
#include <vector>

class QCustomPlot;
class QCPGraph;

namespace rivage {

// One comparison's pair qualities, for the paper's Figs. 16–17.
struct ComparisonQuality {
  QString label;  // "140106 → 140314"
  double weeks_apart = 0.0;
  int precise = 0;
  int coarse = 0;
  int misaligned = 0;
};

// Shares of precise / coarse / misaligned pairs per comparison against the weeks between the
// two surveys (Figs. 16–17): how registration degrades with the season. Exportable from its
// context menu.
class QualityPlot : public QWidget {
  Q_OBJECT

 public:
  explicit QualityPlot(QWidget* parent = nullptr);
  void setComparisons(const std::vector<ComparisonQuality>& comparisons);
  QCustomPlot* plot() const { return plot_; }
  // Points per class (precise, coarse, misaligned), for tests.
  int pointCount() const;

 private:
  QCustomPlot* plot_;
  QCPGraph* graphs_[3];
};

}  // namespace rivage
