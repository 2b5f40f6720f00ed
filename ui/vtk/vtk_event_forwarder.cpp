#include "ui/vtk/vtk_event_forwarder.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>
#include <vtkCommand.h>
#include <vtkRenderWindowInteractor.h>

namespace openfab::ui {
namespace {

void setPointer(vtkRenderWindowInteractor& interactor, QPointF position,
                Qt::KeyboardModifiers modifiers, double dpr, int repeat = 0) {
  interactor.SetEventInformationFlipY(int(position.x() * dpr), int(position.y() * dpr),
                                      (modifiers & Qt::ControlModifier) ? 1 : 0,
                                      (modifiers & Qt::ShiftModifier) ? 1 : 0, 0, repeat);
  interactor.SetAltKey((modifiers & Qt::AltModifier) ? 1 : 0);
}

unsigned long buttonEvent(Qt::MouseButton button, bool press) {
  switch (button) {
    case Qt::LeftButton:
      return press ? vtkCommand::LeftButtonPressEvent : vtkCommand::LeftButtonReleaseEvent;
    case Qt::MiddleButton:
      return press ? vtkCommand::MiddleButtonPressEvent : vtkCommand::MiddleButtonReleaseEvent;
    case Qt::RightButton:
      return press ? vtkCommand::RightButtonPressEvent : vtkCommand::RightButtonReleaseEvent;
    default:
      return vtkCommand::NoEvent;
  }
}

void forwardMouse(QMouseEvent& e, vtkRenderWindowInteractor& interactor, double dpr) {
  const bool isDouble = e.type() == QEvent::MouseButtonDblClick;
  setPointer(interactor, e.position(), e.modifiers(), dpr, isDouble ? 1 : 0);
  unsigned long id = vtkCommand::MouseMoveEvent;
  if (e.type() != QEvent::MouseMove) {
    id = buttonEvent(e.button(), e.type() != QEvent::MouseButtonRelease);
    if (id == vtkCommand::NoEvent) return;
  }
  interactor.InvokeEvent(id, &e);
}

void forwardWheel(QWheelEvent& e, vtkRenderWindowInteractor& interactor, double dpr) {
  const int delta = e.angleDelta().y();
  if (delta == 0) return;
  setPointer(interactor, e.position(), e.modifiers(), dpr);
  interactor.InvokeEvent(delta > 0 ? vtkCommand::MouseWheelForwardEvent
                                   : vtkCommand::MouseWheelBackwardEvent,
                         &e);
}

void forwardKey(QKeyEvent& e, vtkRenderWindowInteractor& interactor) {
  const QByteArray text = e.text().toLatin1();
  const char ascii = text.isEmpty() ? 0 : text[0];
  interactor.SetKeyEventInformation((e.modifiers() & Qt::ControlModifier) ? 1 : 0,
                                    (e.modifiers() & Qt::ShiftModifier) ? 1 : 0, ascii,
                                    e.count(), text.isEmpty() ? nullptr : text.constData());
  if (e.type() == QEvent::KeyPress) {
    interactor.InvokeEvent(vtkCommand::KeyPressEvent, &e);
    if (ascii != 0) interactor.InvokeEvent(vtkCommand::CharEvent, &e);
  } else {
    interactor.InvokeEvent(vtkCommand::KeyReleaseEvent, &e);
  }
}

}  // namespace

void forwardToInteractor(QEvent& event, vtkRenderWindowInteractor& interactor,
                         double devicePixelRatio) {
  switch (event.type()) {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseButtonDblClick:
    case QEvent::MouseMove:
      forwardMouse(static_cast<QMouseEvent&>(event), interactor, devicePixelRatio);
      break;
    case QEvent::Wheel:
      forwardWheel(static_cast<QWheelEvent&>(event), interactor, devicePixelRatio);
      break;
    case QEvent::KeyPress:
    case QEvent::KeyRelease:
      forwardKey(static_cast<QKeyEvent&>(event), interactor);
      break;
    case QEvent::Enter:
      interactor.InvokeEvent(vtkCommand::EnterEvent, &event);
      break;
    case QEvent::Leave:
      interactor.InvokeEvent(vtkCommand::LeaveEvent, &event);
      break;
    default:
      break;
  }
}

}  // namespace openfab::ui
