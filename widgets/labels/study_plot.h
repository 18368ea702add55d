#pragma once

#include <QWidget>
#include <vector>

class QCustomPlot;

namespace rivage {

// The labelling study's histograms (paper §2): how far the clicked correspondences move
// between the two images (pixels) and how long each correspondence label took (seconds,
// labels over the truncation left out and counted).
class StudyPlot : public QWidget {
  Q_OBJECT

 public:
  explicit StudyPlot(QWidget* parent = nullptr);
  void setData(const std::vector<double>& displacements_px, const std::vector<double>& seconds,
               int interrupted);
  QCustomPlot* displacementPlot() const { return displacement_; }
  QCustomPlot* timePlot() const { return time_; }
  // Counts per bin of the last setData (for tests).
  const std::vector<double>& displacementCounts() const { return displacement_counts_; }
  const std::vector<double>& timeCounts() const { return time_counts_; }

 private:
  QCustomPlot* displacement_;
  QCustomPlot* time_;
  std::vector<double> displacement_counts_, time_counts_;
};

}  // namespace rivage
