#pragma once

#include <QApplication>
#include <QElapsedTimer>
#include <functional>

#include "tests/support/time_budget.h"
#include "widgets/vtk/vtk_opengl_widget.h"

namespace rivage::testing {

// One QApplication for the whole test binary, created with the surface format VTK needs.
// It is never destroyed: the test binary's static destructors (gtest's, Qt's global statics,
// QCustomPlot's) run in no defined order against ~QApplication's post routines, and
// workstation_test crashed there after every test had passed. The process exit frees it.
inline QApplication* App() {
  static QApplication* app = [] {
    VtkOpenGLWidget::SetDefaultSurfaceFormat();
    static int argc = 1;
    static char name[] = "rivage_test";
    static char* argv[] = {name, nullptr};
    return new QApplication(argc, argv);
  }();
  return app;
}

// Runs the event loop until `condition` holds or timeout_ms passed (kTimeBudgetScale times it
// under sanitizers); returns the condition.
inline bool WaitFor(const std::function<bool()>& condition, int timeout_ms = 10000) {
  QElapsedTimer timer;
  timer.start();
  while (!condition() && timer.elapsed() < qint64{timeout_ms} * kTimeBudgetScale)
    QApplication::processEvents(QEventLoop::AllEvents, 20);
  return condition();
}

}  // namespace rivage::testing
