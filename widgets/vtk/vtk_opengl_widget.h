#pragma once

#include <QOpenGLWidget>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkRenderer;
class vtkObject;

namespace rivage {

// Hosts a VTK render window in a Qt6 QOpenGLWidget. Debian's QVTKOpenGLNativeWidget is built
// for Qt5, so this re-implements the scheme of VTK's own adapter (see
// docs/architecture.md, "VTK in Qt6"): VTK renders into Qt's context, then its framebuffer is
// blitted into the widget's. Call SetDefaultSurfaceFormat() before creating QApplication.
class VtkOpenGLWidget : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit VtkOpenGLWidget(QWidget* parent = nullptr);
  ~VtkOpenGLWidget() override;

  static void SetDefaultSurfaceFormat();

  vtkRenderer* renderer() const;
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  // Number of completed paintGL() calls that rendered VTK content (for tests and screenshots).
  int framesRendered() const { return frames_rendered_; }

 signals:
  void frameRendered();

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  struct Impl;
  void OnVtkEvent(vtkObject* caller, unsigned long event_id, void* call_data);
  void FinalizeVtk();
  void ForwardMouse(QMouseEvent* event, unsigned long vtk_event);

  Impl* impl_;
  bool in_paint_ = false;
  int frames_rendered_ = 0;
};

}  // namespace rivage
