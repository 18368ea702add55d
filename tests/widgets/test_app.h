#pragma once

#include <QApplication>
#include <memory>

#include "widgets/vtk/vtk_opengl_widget.h"

namespace rivage::testing {

// One QApplication for the whole test binary, created with the surface format VTK needs.
inline QApplication* App() {
  static std::unique_ptr<QApplication> app = [] {
    VtkOpenGLWidget::SetDefaultSurfaceFormat();
    static int argc = 1;
    static char name[] = "widgets_test";
    static char* argv[] = {name, nullptr};
    return std::make_unique<QApplication>(argc, argv);
  }();
  return app.get();
}

}  // namespace rivage::testing
