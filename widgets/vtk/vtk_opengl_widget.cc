#include "widgets/vtk/vtk_opengl_widget.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

namespace rivage {

struct VtkOpenGLWidget::Impl {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  vtkNew<vtkCallbackCommand> callback;
  vtkNew<vtkCallbackCommand> render_callback;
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

VtkOpenGLWidget::VtkOpenGLWidget(QWidget* parent) : QOpenGLWidget(parent), impl_(new Impl) {
  setFormat(VtkFormat());
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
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
  impl_->window->AddObserver(vtkCommand::WindowFrameEvent, impl_->callback);

  impl_->render_callback->SetClientData(this);
  impl_->render_callback->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<VtkOpenGLWidget*>(client)->update();
  });
  impl_->interactor->AddObserver(vtkCommand::RenderEvent, impl_->render_callback);
}

VtkOpenGLWidget::~VtkOpenGLWidget() {
  FinalizeVtk();
  // The base destructor destroys the context, which signals aboutToBeDestroyed again.
  if (context() != nullptr) disconnect(context(), nullptr, this, nullptr);
  delete impl_;
  impl_ = nullptr;
}

vtkRenderer* VtkOpenGLWidget::renderer() const { return impl_->renderer; }
vtkGenericOpenGLRenderWindow* VtkOpenGLWidget::renderWindow() const { return impl_->window; }

void VtkOpenGLWidget::OnVtkEvent(vtkObject*, unsigned long event_id, void* call_data) {
  switch (event_id) {
    case vtkCommand::WindowMakeCurrentEvent:
      // Not QOpenGLWidget::makeCurrent(): that rebinds Qt's framebuffer behind VTK's cached
      // state and the view comes out black.
      if (context() != nullptr) context()->makeCurrent(context()->surface());
      break;
    case vtkCommand::WindowIsCurrentEvent: {
      bool& current = *static_cast<bool*>(call_data);
      current = context() != nullptr && QOpenGLContext::currentContext() == context();
      break;
    }
    case vtkCommand::WindowFrameEvent:
      if (!in_paint_) update();
      break;
    default:
      break;
  }
}

void VtkOpenGLWidget::initializeGL() {
  const qreal dpr = devicePixelRatioF();
  impl_->window->SetReadyForRendering(true);
  impl_->window->SetFrameBlitModeToNoBlit();
  impl_->window->SetSize(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
  impl_->window->InitializeFromCurrentContext();
  impl_->interactor->Initialize();
  connect(
      context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] { FinalizeVtk(); },
      Qt::DirectConnection);
}

void VtkOpenGLWidget::FinalizeVtk() {
  if (impl_ == nullptr || context() == nullptr || !impl_->window->GetReadyForRendering()) return;
  context()->makeCurrent(context()->surface());
  impl_->window->Finalize();
  impl_->window->SetReadyForRendering(false);
}

void VtkOpenGLWidget::resizeGL(int w, int h) {
  const qreal dpr = devicePixelRatioF();
  const int pw = static_cast<int>(w * dpr), ph = static_cast<int>(h * dpr);
  impl_->interactor->SetSize(pw, ph);
  impl_->interactor->UpdateSize(pw, ph);
  impl_->window->SetSize(pw, ph);
}

void VtkOpenGLWidget::paintGL() {
  if (!impl_->window->GetReadyForRendering()) return;
  in_paint_ = true;
  impl_->window->Render();
  context()->makeCurrent(context()->surface());
  QOpenGLExtraFunctions* gl = context()->extraFunctions();
  gl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  const qreal dpr = devicePixelRatioF();
  const int pw = static_cast<int>(width() * dpr), ph = static_cast<int>(height() * dpr);
  impl_->window->BlitDisplayFramebuffer(0, 0, 0, pw, ph, 0, 0, pw, ph, GL_COLOR_BUFFER_BIT,
                                        GL_NEAREST);
  // Mesa otherwise leaves a translucent alpha channel.
  gl->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  gl->glClearColor(0, 0, 0, 1);
  gl->glClear(GL_COLOR_BUFFER_BIT);
  gl->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  in_paint_ = false;
  ++frames_rendered_;
  emit frameRendered();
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
