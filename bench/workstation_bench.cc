// Next-pair latency of the workstation on a stored comparison, and the process's peak memory.
//   workstation_bench P.rivage A B [--pairs N]
// Opens the project in the real window (under Xvfb), steps through the comparison's pairs and
// prints a table: "not cached" with the image cache emptied before each step (decode of the
// reference JPEG, the warp PNG and the .flo on the cache's workers), "cached" when stepping
// back onto pairs already decoded. Run with nice on a shared machine.
#include <sys/resource.h>

#include <QApplication>
#include <QElapsedTimer>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "app/gui/comparison_controller.h"
#include "app/gui/main_window.h"
#include "widgets/map/trajectory_map_view.h"
#include "widgets/tasks/task_manager.h"
#include "widgets/viewers/image_cache.h"
#include "widgets/vtk/vtk_opengl_widget.h"

namespace {

double PeakRssMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

struct Stats {
  std::vector<double> ms;
  void Print(const char* name) {
    if (ms.empty()) return;
    std::sort(ms.begin(), ms.end());
    std::printf("| %-28s | %5zu | %8.1f | %8.1f | %8.1f |\n", name, ms.size(), ms[ms.size() / 2],
                ms[ms.size() * 9 / 10], ms.back());
  }
};

}  // namespace

int main(int argc, char** argv) {
  rivage::VtkOpenGLWidget::SetDefaultSurfaceFormat();
  QApplication app(argc, argv);
  if (argc < 4) {
    std::fprintf(stderr, "usage: workstation_bench P.rivage A B [--pairs N]\n");
    return 2;
  }
  int max_pairs = 40;
  if (argc >= 6 && QString(argv[4]) == "--pairs") max_pairs = std::atoi(argv[5]);
  QElapsedTimer open_timer;
  open_timer.start();
  rivage::MainWindow window;
  window.resize(1400, 900);
  window.show();
  window.openPath(QString::fromLocal8Bit(argv[1]));
  if (!window.tasks()->waitForIdle(120000)) return 3;
  const double open_ms = open_timer.elapsed();
  rivage::ComparisonController* c = window.comparisons();
  const auto wait_shown = [&] {
    while (!c->pairShown()) QApplication::processEvents(QEventLoop::AllEvents, 1);
  };
  const QString error = c->showComparison(argv[2], argv[3], 0);
  if (!error.isEmpty()) {
    std::fprintf(stderr, "workstation_bench: %s\n", qPrintable(error));
    return 2;
  }
  // The layout a user flickers in: the flicker viewer raised (opening raises the frame panel).
  window.showPanel(QStringLiteral("flicker"));
  wait_shown();
  const int pairs = std::min(c->pairCount(), max_pairs);
  Stats cold, warm, cold_set, warm_set;
  QElapsedTimer t;
  for (int k = 1; k < pairs; ++k) {
    c->cache()->clear();
    t.start();
    c->next();
    wait_shown();
    cold_set.ms.push_back(t.nsecsElapsed() / 1e6);
    QApplication::processEvents();  // the repaint of the window (map, plots, viewers)
    cold.ms.push_back(t.nsecsElapsed() / 1e6);
  }
  // Fill the cache: every pair decoded once (all fit in the cache's 256 MiB), then step back.
  for (int k = pairs - 1; k > 0; --k) {
    c->previous();
    wait_shown();
  }
  for (int k = 1; k < pairs; ++k) {
    c->next();
    wait_shown();
  }
  for (int k = pairs - 1; k > 0; --k) {
    t.start();
    c->previous();
    wait_shown();
    warm_set.ms.push_back(t.nsecsElapsed() / 1e6);
    QApplication::processEvents();
    warm.ms.push_back(t.nsecsElapsed() / 1e6);
  }
  std::printf("open: %.0f ms, %d pairs stepped\n\n", open_ms, pairs);
  std::printf("| %-28s | %5s | %8s | %8s | %8s |\n", "next pair", "steps", "median", "p90", "max");
  std::printf("|------------------------------|-------|----------|----------|----------|\n");
  cold_set.Print("not cached, in the viewers");
  cold.Print("not cached, window repainted");
  warm_set.Print("cached, in the viewers");
  warm.Print("cached, window repainted");
  std::printf("\nmap: %d paints, %d VTK renders in all\n", window.mapView()->framesRendered(),
              window.mapView()->vtkRenders());
  std::printf("peak RSS: %.0f MiB\n", PeakRssMiB());
  return 0;
}
