#pragma once

#include <QWidget>
#include <utility>
#include <vector>

class QCustomPlot;
class QCPColorMap;
class QCPGraph;

namespace rivage {

// A coarse alignment's cost matrix (frames of A × frames of B) and its path, as the view
// shows it. Costs are row-major by frame of A; NaN where not computed.
struct CostMatrix {
  int a_frames = 0;
  int b_frames = 0;
  std::vector<float> cost;
  std::vector<std::pair<int, int>> path;  // (frame of A, frame of B), by frame of A
};

// The matrix as a heat map (QCustomPlot colour map; low cost dark) with the path drawn over
// it and the current pair marked. Clicking a cell asks for that frame pair. Exportable from its
// context menu.
class CostMatrixView : public QWidget {
  Q_OBJECT

 public:
  explicit CostMatrixView(QWidget* parent = nullptr);

  void setMatrix(const CostMatrix& matrix, const QString& a_name, const QString& b_name);
  // Marks the pair shown elsewhere (negative: none).
  void setCurrent(int a_frame, int b_frame);
  QCustomPlot* plot() const { return plot_; }
  // The cell under a widget point of the plot, or (-1, -1).
  std::pair<int, int> cellAt(QPoint plot_point) const;

 signals:
  void cellClicked(int a_frame, int b_frame);

 private:
  QCustomPlot* plot_;
  QCPColorMap* map_;
  QCPGraph* path_;
  QCPGraph* current_;
  int a_frames_ = 0;
  int b_frames_ = 0;
  QPoint press_at_;
};

}  // namespace rivage
