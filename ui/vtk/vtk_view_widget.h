#pragma once
// VtkViewWidget: a VTK scene drawn inside a Qt6 QOpenGLWidget.
//
// Debian's VTK Qt module is built against Qt5, so Studio hosts VTK itself:
// a vtkGenericOpenGLRenderWindow renders with the widget's OpenGL context
// (VTK never creates a window or context of its own), VTK's offscreen frame
// is blitted into the widget's framebuffer in paintGL, and Qt's input
// events drive a vtkGenericRenderWindowInteractor. Every render goes through
// Qt's update()/paintGL, so VTK only ever draws while the context is current.
#include <QOpenGLWidget>
#include <QSurfaceFormat>
#include <vtkSmartPointer.h>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkInteractorObserver;
class vtkObject;
class vtkRenderer;

namespace openfab::ui {

class VtkViewWidget : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit VtkViewWidget(QWidget* parent = nullptr);
  ~VtkViewWidget() override;

  // The surface format VTK 9.1 needs (OpenGL 3.2 core, depth, no alpha
  // blending with the desktop). Call QSurfaceFormat::setDefaultFormat with
  // it before creating the QApplication.
  static QSurfaceFormat requiredFormat();

  vtkRenderer* renderer() const;
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  vtkGenericRenderWindowInteractor* interactor() const;
  void setInteractorStyle(vtkInteractorObserver* style);

  // Redraws the scene at the next paint (after the scene changed).
  void requestRender() { update(); }

 protected:
  void initializeGL() override;
  void resizeGL(int width, int height) override;
  void paintGL() override;
  bool event(QEvent* event) override;

 private Q_SLOTS:
  void onContextAboutToBeDestroyed();

 private:
  void onRenderWindowEvent(vtkObject* caller, unsigned long eventId, void* callData);
  void releaseGraphicsResources();
  int deviceWidth() const;
  int deviceHeight() const;

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> renderWindow_;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
  vtkSmartPointer<vtkRenderer> renderer_;
  bool glReady_ = false;
  bool inPaint_ = false;
};

}  // namespace openfab::ui
