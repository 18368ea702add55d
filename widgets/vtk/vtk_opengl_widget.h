#pragma once

#include <QImage>
#include <QWidget>
#include <vector>

class QPainter;
class vtkGenericOpenGLRenderWindow;
class vtkRenderer;
class vtkObject;

namespace rivage {

// Shows a VTK scene in a Qt6 window. Debian's QVTKOpenGLNativeWidget is built for Qt5, so this
// re-implements VTK's adapter scheme (docs/architecture.md, "VTK in a Qt6 window"): VTK renders
// into a QOpenGLContext of its own on an offscreen surface, its framebuffer is blitted into a
// framebuffer object read back as an image, and this plain raster widget paints that image.
// Not a QOpenGLWidget: one of those in a window makes Qt compose the whole window through
// OpenGL at every repaint of any of its widgets (in software OpenGL, ~100 ms per repaint of a
// 1400 × 900 window). VTK renders only when its scene changed (a prop, its data or property,
// the camera, the size: VTK's modification times say so) or renderLater() asks; any other
// repaint draws the last image. Call SetDefaultSurfaceFormat() before creating QApplication.
class VtkOpenGLWidget : public QWidget {
  Q_OBJECT

 public:
  explicit VtkOpenGLWidget(QWidget* parent = nullptr);
  ~VtkOpenGLWidget() override;

  static void SetDefaultSurfaceFormat();

  vtkRenderer* renderer() const;
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  // Paints that showed VTK's image (for tests and screenshots: > 0 once the scene is drawn).
  int framesRendered() const { return frames_rendered_; }
  // VTK renders so far (each a change of the scene).
  int vtkRenders() const { return vtk_renders_; }

 signals:
  // After each VTK render.
  void frameRendered();

 protected:
  // Renders at the next paint even if VTK's modification times show no change.
  void renderLater();
  // The size changed to w × h device pixels (before the next render).
  virtual void resizeGL(int w, int h);
  // Drawn over VTK's image at every paint (cheap marks that move often: no VTK render).
  virtual void paintOverlay(QPainter& painter);
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  struct Impl;
  void OnVtkEvent(vtkObject* caller, unsigned long event_id, void* call_data);
  // Renders the scene into image_; false without OpenGL.
  bool RenderScene();
  std::vector<unsigned long long> SceneStamp() const;
  void ForwardMouse(QMouseEvent* event, unsigned long vtk_event);

  Impl* impl_;
  QImage image_;
  std::vector<unsigned long long> stamp_;  // the scene image_ shows
  bool render_requested_ = true;
  bool in_render_ = false;
  int frames_rendered_ = 0;
  int vtk_renders_ = 0;
};

}  // namespace rivage
