#include "ui/vtk/pan_zoom_image_style.h"

#include <vtkCallbackCommand.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

namespace openfab::ui {

vtkStandardNewMacro(PanZoomImageStyle);

void PanZoomImageStyle::OnLeftButtonDown() {
  const int* position = Interactor->GetEventPosition();
  FindPokedRenderer(position[0], position[1]);
  if (CurrentRenderer == nullptr) return;
  GrabFocus(EventCallbackCommand);
  StartPan();
}

void PanZoomImageStyle::OnLeftButtonUp() {
  if (State == VTKIS_PAN) {
    EndPan();
    if (Interactor) ReleaseFocus();
  }
}

void PanZoomImageStyle::OnChar() {
  // Only 'r' (refit) is meaningful here; VTK's other keys (wireframe, quit,
  // stereo) would break the view or the application.
  if (Interactor->GetKeyCode() == 'r' || Interactor->GetKeyCode() == 'R')
    vtkInteractorStyleImage::OnChar();
}

}  // namespace openfab::ui
