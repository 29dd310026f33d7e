#include "vtk_view.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkOpenGLState.h>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include "fabric_scene.hpp"

namespace soilfabric::ui {

struct VtkView::Vtk {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  vtkNew<vtkCallbackCommand> make_current, is_current, supports_gl, frame, render_request;
  render::FabricScene scene;
  bool painting = false;
};

void VtkView::setDefaultSurfaceFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setSamples(0);
  QSurfaceFormat::setDefaultFormat(format);
}

VtkView::VtkView(QWidget* parent) : QOpenGLWidget(parent), vtk_(std::make_unique<Vtk>()) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(200, 200);
  vtk_->window->SetReadyForRendering(false);
  vtk_->window->SetFrameBlitModeToNoBlit();
  vtk_->window->SetMultiSamples(0);
  vtk_->interactor->SetRenderWindow(vtk_->window);
  vtk_->interactor->SetInteractorStyle(vtk_->style);
  // The interactor asks for a render after each camera move: turn that into a repaint.
  vtk_->interactor->EnableRenderOff();
  vtk_->render_request->SetClientData(this);
  vtk_->render_request->SetCallback(
      [](vtkObject*, unsigned long, void* self, void*) { static_cast<VtkView*>(self)->update(); });
  vtk_->interactor->AddObserver(vtkCommand::RenderEvent, vtk_->render_request);

  // Make VTK use this widget's context: QOpenGLContext::makeCurrent, not the widget's
  // makeCurrent (which would rebind the widget's framebuffer behind VTK's state cache).
  vtk_->make_current->SetClientData(this);
  vtk_->make_current->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    auto* view = static_cast<VtkView*>(self);
    if (view->context()) view->context()->makeCurrent(view->context()->surface());
  });
  vtk_->is_current->SetClientData(this);
  vtk_->is_current->SetCallback([](vtkObject*, unsigned long, void* self, void* answer) {
    auto* view = static_cast<VtkView*>(self);
    *static_cast<bool*>(answer) =
        view->context() != nullptr && QOpenGLContext::currentContext() == view->context();
  });
  vtk_->supports_gl->SetCallback(
      [](vtkObject*, unsigned long, void*, void* answer) { *static_cast<int*>(answer) = 1; });
  vtk_->frame->SetClientData(this);
  vtk_->frame->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    auto* view = static_cast<VtkView*>(self);
    if (!view->vtk_->painting) view->update();
  });
  vtk_->window->AddObserver(vtkCommand::WindowMakeCurrentEvent, vtk_->make_current);
  vtk_->window->AddObserver(vtkCommand::WindowIsCurrentEvent, vtk_->is_current);
  vtk_->window->AddObserver(vtkCommand::WindowSupportsOpenGLEvent, vtk_->supports_gl);
  vtk_->window->AddObserver(vtkCommand::WindowFrameEvent, vtk_->frame);
  vtk_->scene.addTo(vtk_->window);
}

VtkView::~VtkView() {
  // The context outlives this destructor (QOpenGLWidget's own runs later): release VTK's
  // resources now and stop the context from calling back into a half-destroyed view.
  if (context()) {
    disconnect(context_destroyed_);
    makeCurrent();
    vtk_->window->Finalize();
    doneCurrent();
  }
}

void VtkView::showFrame(std::shared_ptr<const Frame> frame, const render::RenderOptions& options) {
  frame_ = std::move(frame);
  options_ = options;
  if (frame_) vtk_->scene.show(frame_, options_);
  update();
}

void VtkView::setOptions(const render::RenderOptions& options) {
  options_ = options;
  if (frame_) vtk_->scene.show(frame_, options_);
  update();
}

void VtkView::setCameraPreset(render::CameraPreset preset) {
  options_.camera = {};
  options_.camera.preset = preset;
  vtk_->scene.applyCamera(options_.camera);
  update();
}

render::FabricScene& VtkView::scene() { return vtk_->scene; }

void VtkView::initializeGL() {
  vtk_->window->SetOwnContext(false);
  vtk_->window->SetReadyForRendering(true);
  vtk_->window->OpenGLInitContext();
  context_destroyed_ = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
    makeCurrent();
    vtk_->window->Finalize();
    doneCurrent();
  });
}

void VtkView::resizeGL(int w, int h) {
  const qreal ratio = devicePixelRatioF();
  const int pw = static_cast<int>(w * ratio), ph = static_cast<int>(h * ratio);
  vtk_->window->SetSize(pw, ph);
  vtk_->interactor->SetSize(pw, ph);
  vtk_->interactor->ConfigureEvent();
}

void VtkView::paintGL() {
  QElapsedTimer clock;
  clock.start();
  vtk_->painting = true;
  vtkOpenGLState* state = vtk_->window->GetState();
  state->Reset();
  state->Push();
  vtk_->window->Render();
  // Copy VTK's picture into the widget's framebuffer.
  const int w = vtk_->window->GetSize()[0], h = vtk_->window->GetSize()[1];
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  state->vtkglDrawBuffer(GL_COLOR_ATTACHMENT0);
  state->vtkglDisable(GL_SCISSOR_TEST);
  vtk_->window->BlitDisplayFramebuffer(0, 0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  // An opaque picture whatever VTK left in the alpha channel.
  state->vtkglColorMask(false, false, false, true);
  state->vtkglClearColor(0.0, 0.0, 0.0, 1.0);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  state->vtkglColorMask(true, true, true, true);
  state->Pop();
  vtk_->painting = false;
  ++frames_drawn_;
  last_paint_ms_ = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
}

void VtkView::forwardMouse(QMouseEvent* event, bool press, bool release) {
  const qreal ratio = devicePixelRatioF();
  const QPointF p = event->position() * ratio;
  vtkGenericRenderWindowInteractor* i = vtk_->interactor;
  i->SetEventInformationFlipY(static_cast<int>(p.x()), static_cast<int>(p.y()),
                              (event->modifiers() & Qt::ControlModifier) ? 1 : 0,
                              (event->modifiers() & Qt::ShiftModifier) ? 1 : 0);
  if (!press && !release) {
    i->InvokeEvent(vtkCommand::MouseMoveEvent);
    return;
  }
  unsigned long id = 0;
  switch (event->button()) {
    case Qt::LeftButton:
      id = press ? vtkCommand::LeftButtonPressEvent : vtkCommand::LeftButtonReleaseEvent;
      break;
    case Qt::MiddleButton:
      id = press ? vtkCommand::MiddleButtonPressEvent : vtkCommand::MiddleButtonReleaseEvent;
      break;
    case Qt::RightButton:
      id = press ? vtkCommand::RightButtonPressEvent : vtkCommand::RightButtonReleaseEvent;
      break;
    default:
      return;
  }
  i->InvokeEvent(id);
}

void VtkView::mousePressEvent(QMouseEvent* event) {
  press_position_ = event->position().toPoint();
  forwardMouse(event, true, false);
}

void VtkView::mouseReleaseEvent(QMouseEvent* event) {
  forwardMouse(event, false, true);
  // A click, not a drag: say which particle is under it.
  if (event->button() == Qt::LeftButton &&
      (event->position().toPoint() - press_position_).manhattanLength() <= 3) {
    if (const auto id = particleAt(event->position().toPoint())) emit particlePicked(*id);
  }
}

std::optional<std::int32_t> VtkView::particleAt(const QPoint& pos) {
  const qreal ratio = devicePixelRatioF();
  return vtk_->scene.pick(pos.x() * ratio, (height() - 1 - pos.y()) * ratio);
}
void VtkView::mouseMoveEvent(QMouseEvent* event) { forwardMouse(event, false, false); }

void VtkView::wheelEvent(QWheelEvent* event) {
  const qreal ratio = devicePixelRatioF();
  const QPointF p = event->position() * ratio;
  vtk_->interactor->SetEventInformationFlipY(static_cast<int>(p.x()), static_cast<int>(p.y()));
  vtk_->interactor->InvokeEvent(event->angleDelta().y() > 0 ? vtkCommand::MouseWheelForwardEvent
                                                            : vtkCommand::MouseWheelBackwardEvent);
}

}  // namespace soilfabric::ui
