#include "widgets/vtk/vtk_opengl_widget.h"

#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLFramebufferObject>
#include <QPainter>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <memory>

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>

namespace rivage {

struct VtkOpenGLWidget::Impl {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  vtkNew<vtkCallbackCommand> callback;
  vtkNew<vtkCallbackCommand> render_callback;
  // Made on the first render (a QGuiApplication must exist, and a size be known).
  std::unique_ptr<QOffscreenSurface> surface;
  std::unique_ptr<QOpenGLContext> context;
  std::unique_ptr<QOpenGLFramebufferObject> target;
  bool initialized = false;
  bool failed = false;  // no usable OpenGL: said once, not retried
};

namespace {

QSurfaceFormat VtkFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setDepthBufferSize(8);
  format.setStencilBufferSize(0);
  format.setSamples(0);
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  return format;
}

}  // namespace

void VtkOpenGLWidget::SetDefaultSurfaceFormat() { QSurfaceFormat::setDefaultFormat(VtkFormat()); }

VtkOpenGLWidget::VtkOpenGLWidget(QWidget* parent) : QWidget(parent), impl_(new Impl) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setAttribute(Qt::WA_OpaquePaintEvent);  // every paint covers the whole widget
  impl_->window->AddRenderer(impl_->renderer);
  impl_->window->SetReadyForRendering(false);
  impl_->window->SetOwnContext(false);
  impl_->interactor->SetRenderWindow(impl_->window);
  impl_->interactor->EnableRenderOff();  // Qt decides when to paint
  impl_->interactor->SetInteractorStyle(impl_->style);

  impl_->callback->SetClientData(this);
  impl_->callback->SetCallback([](vtkObject* caller, unsigned long id, void* client, void* data) {
    static_cast<VtkOpenGLWidget*>(client)->OnVtkEvent(caller, id, data);
  });
  impl_->window->AddObserver(vtkCommand::WindowMakeCurrentEvent, impl_->callback);
  impl_->window->AddObserver(vtkCommand::WindowIsCurrentEvent, impl_->callback);

  // The interactor moved the camera (drag, wheel): render at the next paint.
  impl_->render_callback->SetClientData(this);
  impl_->render_callback->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<VtkOpenGLWidget*>(client)->renderLater();
  });
  impl_->interactor->AddObserver(vtkCommand::RenderEvent, impl_->render_callback);
}

VtkOpenGLWidget::~VtkOpenGLWidget() {
  if (impl_->context && impl_->context->makeCurrent(impl_->surface.get())) {
    if (impl_->initialized) impl_->window->Finalize();
    impl_->target.reset();
    impl_->context->doneCurrent();
  }
  impl_->window->SetReadyForRendering(false);
  delete impl_;
}

vtkRenderer* VtkOpenGLWidget::renderer() const { return impl_->renderer; }
vtkGenericOpenGLRenderWindow* VtkOpenGLWidget::renderWindow() const { return impl_->window; }

void VtkOpenGLWidget::OnVtkEvent(vtkObject*, unsigned long event_id, void* call_data) {
  switch (event_id) {
    case vtkCommand::WindowMakeCurrentEvent:
      if (impl_->context) impl_->context->makeCurrent(impl_->surface.get());
      break;
    case vtkCommand::WindowIsCurrentEvent: {
      bool& current = *static_cast<bool*>(call_data);
      current = impl_->context && QOpenGLContext::currentContext() == impl_->context.get();
      break;
    }
    default:
      break;
  }
}

void VtkOpenGLWidget::renderLater() {
  if (in_render_) return;  // VTK's own requests while it renders
  render_requested_ = true;
  update();
}

void VtkOpenGLWidget::resizeGL(int, int) {}

void VtkOpenGLWidget::paintOverlay(QPainter&) {}

void VtkOpenGLWidget::resizeEvent(QResizeEvent*) {
  const qreal dpr = devicePixelRatioF();
  resizeGL(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
}

std::vector<unsigned long long> VtkOpenGLWidget::SceneStamp() const {
  // What the image depends on: the size, the renderer (background, props added or removed),
  // the camera and every prop's redraw time (its own, its property's, its mapper's and data's).
  std::vector<unsigned long long> stamp = {
      static_cast<unsigned long long>(width()), static_cast<unsigned long long>(height()),
      impl_->renderer->GetMTime(), impl_->renderer->GetActiveCamera()->GetMTime()};
  vtkPropCollection* props = impl_->renderer->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it)) {
    stamp.push_back(reinterpret_cast<unsigned long long>(prop));
    stamp.push_back(prop->GetRedrawMTime());
    stamp.push_back(static_cast<unsigned long long>(prop->GetVisibility()));
  }
  return stamp;
}

bool VtkOpenGLWidget::RenderScene() {
  if (impl_->failed) return false;
  const qreal dpr = devicePixelRatioF();
  const QSize size(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
  if (size.isEmpty()) return false;
  if (!impl_->context) {
    impl_->surface = std::make_unique<QOffscreenSurface>();
    impl_->surface->setFormat(VtkFormat());
    impl_->surface->create();
    impl_->context = std::make_unique<QOpenGLContext>();
    impl_->context->setFormat(VtkFormat());
    if (!impl_->surface->isValid() || !impl_->context->create()) {
      qWarning("rivage: no OpenGL %d.%d context for the VTK view", VtkFormat().majorVersion(),
               VtkFormat().minorVersion());
      impl_->failed = true;
      return false;
    }
  }
  if (!impl_->context->makeCurrent(impl_->surface.get())) return false;
  in_render_ = true;
  vtkGenericOpenGLRenderWindow* window = impl_->window;
  if (!impl_->target || impl_->target->size() != size) {
    impl_->target = std::make_unique<QOpenGLFramebufferObject>(size);
    window->SetSize(size.width(), size.height());
    impl_->interactor->SetSize(size.width(), size.height());
    impl_->interactor->UpdateSize(size.width(), size.height());
  }
  if (!impl_->initialized) {
    window->SetReadyForRendering(true);
    window->SetFrameBlitModeToNoBlit();
    window->InitializeFromCurrentContext();
    impl_->interactor->Initialize();
    impl_->initialized = true;
  }
  window->Render();
  impl_->context->makeCurrent(impl_->surface.get());
  QOpenGLExtraFunctions* gl = impl_->context->extraFunctions();
  gl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, impl_->target->handle());
  window->BlitDisplayFramebuffer(0, 0, 0, size.width(), size.height(), 0, 0, size.width(),
                                 size.height(), GL_COLOR_BUFFER_BIT, GL_NEAREST);
  // Mesa otherwise leaves a translucent alpha channel.
  gl->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  gl->glClearColor(0, 0, 0, 1);
  gl->glClear(GL_COLOR_BUFFER_BIT);
  gl->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  image_ = impl_->target->toImage();
  image_.setDevicePixelRatio(dpr);
  in_render_ = false;
  ++vtk_renders_;
  emit frameRendered();
  return true;
}

void VtkOpenGLWidget::paintEvent(QPaintEvent*) {
  if (isVisible()) {
    std::vector<unsigned long long> stamp = SceneStamp();
    if (render_requested_ || image_.isNull() || stamp != stamp_) {
      render_requested_ = false;
      if (RenderScene()) stamp_ = SceneStamp();  // after: rendering sets the clipping range
    }
  }
  QPainter painter(this);
  if (image_.isNull()) {
    painter.fillRect(rect(), QColor(20, 28, 40));
    return;
  }
  painter.drawImage(rect(), image_);
  paintOverlay(painter);
  ++frames_rendered_;
}

void VtkOpenGLWidget::ForwardMouse(QMouseEvent* event, unsigned long vtk_event) {
  const qreal dpr = devicePixelRatioF();
  const QPointF p = event->position();
  impl_->interactor->SetEventInformationFlipY(static_cast<int>(p.x() * dpr),
                                              static_cast<int>(p.y() * dpr),
                                              (event->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                              (event->modifiers() & Qt::ShiftModifier) ? 1 : 0, 0,
                                              event->type() == QEvent::MouseButtonDblClick ? 1 : 0);
  impl_->interactor->InvokeEvent(vtk_event, event);
}

void VtkOpenGLWidget::mousePressEvent(QMouseEvent* event) {
  switch (event->button()) {
    case Qt::LeftButton:
      ForwardMouse(event, vtkCommand::LeftButtonPressEvent);
      break;
    case Qt::MiddleButton:
      ForwardMouse(event, vtkCommand::MiddleButtonPressEvent);
      break;
    case Qt::RightButton:
      ForwardMouse(event, vtkCommand::RightButtonPressEvent);
      break;
    default:
      break;
  }
}

void VtkOpenGLWidget::mouseReleaseEvent(QMouseEvent* event) {
  switch (event->button()) {
    case Qt::LeftButton:
      ForwardMouse(event, vtkCommand::LeftButtonReleaseEvent);
      break;
    case Qt::MiddleButton:
      ForwardMouse(event, vtkCommand::MiddleButtonReleaseEvent);
      break;
    case Qt::RightButton:
      ForwardMouse(event, vtkCommand::RightButtonReleaseEvent);
      break;
    default:
      break;
  }
}

void VtkOpenGLWidget::mouseMoveEvent(QMouseEvent* event) {
  ForwardMouse(event, vtkCommand::MouseMoveEvent);
}

void VtkOpenGLWidget::wheelEvent(QWheelEvent* event) {
  const qreal dpr = devicePixelRatioF();
  const QPointF p = event->position();
  impl_->interactor->SetEventInformationFlipY(static_cast<int>(p.x() * dpr),
                                              static_cast<int>(p.y() * dpr), 0, 0);
  impl_->interactor->InvokeEvent(event->angleDelta().y() > 0 ? vtkCommand::MouseWheelForwardEvent
                                                             : vtkCommand::MouseWheelBackwardEvent,
                                 event);
}

}  // namespace rivage
