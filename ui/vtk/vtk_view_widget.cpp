#include "ui/vtk/vtk_view_widget.h"

#include <QEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorObserver.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

#include "ui/vtk/vtk_event_forwarder.h"

namespace openfab::ui {

VtkViewWidget::VtkViewWidget(QWidget* parent)
    : QOpenGLWidget(parent),
      renderWindow_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New()),
      interactor_(vtkSmartPointer<vtkGenericRenderWindowInteractor>::New()),
      renderer_(vtkSmartPointer<vtkRenderer>::New()) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(160, 120);

  renderWindow_->AddRenderer(renderer_);
  // Nothing may draw before initializeGL hands VTK the widget's context.
  renderWindow_->SetReadyForRendering(false);
  // paintGL blits VTK's frame into the widget's framebuffer itself; VTK's own
  // blit would target framebuffer 0, which a QOpenGLWidget does not use.
  renderWindow_->SetFrameBlitModeToNoBlit();
  renderWindow_->SetMultiSamples(0);

  interactor_->SetRenderWindow(renderWindow_);
  // The interactor asks for renders while the user drags; turning them into
  // update() keeps all VTK drawing inside paintGL, with the context current.
  interactor_->EnableRenderOff();

  auto forward = vtkSmartPointer<vtkCallbackCommand>::New();
  forward->SetClientData(this);
  forward->SetCallback([](vtkObject* caller, unsigned long id, void* client, void* data) {
    static_cast<VtkViewWidget*>(client)->onRenderWindowEvent(caller, id, data);
  });
  renderWindow_->AddObserver(vtkCommand::WindowMakeCurrentEvent, forward);
  renderWindow_->AddObserver(vtkCommand::WindowIsCurrentEvent, forward);
  renderWindow_->AddObserver(vtkCommand::WindowFrameEvent, forward);
  interactor_->AddObserver(vtkCommand::RenderEvent, forward);
}

VtkViewWidget::~VtkViewWidget() {
  // QOpenGLWidget's destructor destroys the context after our members are
  // gone; its aboutToBeDestroyed must not reach us then.
  if (context() != nullptr) disconnect(context(), nullptr, this, nullptr);
  if (glReady_) {
    makeCurrent();
    releaseGraphicsResources();
    doneCurrent();
  }
}

QSurfaceFormat VtkViewWidget::requiredFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setAlphaBufferSize(0);
  format.setSamples(0);
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  return format;
}

vtkRenderer* VtkViewWidget::renderer() const { return renderer_; }
vtkGenericOpenGLRenderWindow* VtkViewWidget::renderWindow() const { return renderWindow_; }
vtkGenericRenderWindowInteractor* VtkViewWidget::interactor() const { return interactor_; }

void VtkViewWidget::setInteractorStyle(vtkInteractorObserver* style) {
  interactor_->SetInteractorStyle(style);
}

void VtkViewWidget::initializeGL() {
  // The context is created (or re-created when the widget is re-parented):
  // VTK must forget resources of a previous context and learn this one.
  if (glReady_) releaseGraphicsResources();
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this,
          &VtkViewWidget::onContextAboutToBeDestroyed, Qt::UniqueConnection);
  renderWindow_->SetOwnContext(false);
  renderWindow_->SetForceMaximumHardwareLineWidth(1);
  renderWindow_->SetReadyForRendering(true);
  renderWindow_->SetMapped(true);
  renderWindow_->SetSize(deviceWidth(), deviceHeight());
  renderWindow_->OpenGLInitContext();
  renderWindow_->OpenGLInitState();
  glReady_ = true;
  interactor_->Initialize();
  interactor_->UpdateSize(deviceWidth(), deviceHeight());
}

void VtkViewWidget::resizeGL(int, int) {
  interactor_->UpdateSize(deviceWidth(), deviceHeight());
  renderWindow_->SetSize(deviceWidth(), deviceHeight());
}

void VtkViewWidget::paintGL() {
  if (!glReady_) return;
  inPaint_ = true;
  // Qt changed GL state behind VTK's cache since the last frame.
  vtkOpenGLState* state = renderWindow_->GetState();
  state->Reset();
  state->Push();
  renderWindow_->Render();
  state->Pop();

  QOpenGLExtraFunctions* gl = context()->extraFunctions();
  gl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  const GLenum target = GL_COLOR_ATTACHMENT0;
  gl->glDrawBuffers(1, &target);
  gl->glDisable(GL_SCISSOR_TEST);
  const int* frameSize = renderWindow_->GetRenderFramebuffer()->GetLastSize();
  renderWindow_->BlitDisplayFramebuffer(0, 0, 0, frameSize[0], frameSize[1], 0, 0, deviceWidth(),
                                        deviceHeight(), GL_COLOR_BUFFER_BIT, GL_NEAREST);
  // VTK leaves alpha 0 where only the background was drawn; Qt composes
  // the widget with alpha, so the background would show the window through.
  gl->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  gl->glClearColor(0, 0, 0, 1);
  gl->glClear(GL_COLOR_BUFFER_BIT);
  gl->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  inPaint_ = false;
}

bool VtkViewWidget::event(QEvent* event) {
  if (glReady_) forwardToInteractor(*event, *interactor_, devicePixelRatioF());
  return QOpenGLWidget::event(event);
}

void VtkViewWidget::onRenderWindowEvent(vtkObject*, unsigned long eventId, void* callData) {
  switch (eventId) {
    case vtkCommand::WindowMakeCurrentEvent:
      // QOpenGLWidget::makeCurrent also rebinds the widget's framebuffer,
      // which would silently redirect VTK's framebuffer setup (VTK caches
      // its bindings); only switch contexts when another one is current.
      if (QOpenGLContext::currentContext() != context()) makeCurrent();
      break;
    case vtkCommand::WindowIsCurrentEvent:
      *static_cast<bool*>(callData) = QOpenGLContext::currentContext() == context();
      break;
    case vtkCommand::WindowFrameEvent:
    case vtkCommand::RenderEvent:
      if (!inPaint_) update();
      break;
    default:
      break;
  }
}

void VtkViewWidget::onContextAboutToBeDestroyed() {
  makeCurrent();
  releaseGraphicsResources();
  doneCurrent();
}

void VtkViewWidget::releaseGraphicsResources() {
  renderWindow_->Finalize();
  renderWindow_->SetReadyForRendering(false);
  glReady_ = false;
}

int VtkViewWidget::deviceWidth() const { return int(width() * devicePixelRatioF()); }
int VtkViewWidget::deviceHeight() const { return int(height() * devicePixelRatioF()); }

}  // namespace openfab::ui
