#pragma once
// VTK's image interactor style with the left button panning instead of
// changing window/level: slices hold palette colours, whose contrast must
// never be altered by a stray drag.
#include <vtkInteractorStyleImage.h>

namespace openfab::ui {

class PanZoomImageStyle : public vtkInteractorStyleImage {
 public:
  static PanZoomImageStyle* New();
  vtkTypeMacro(PanZoomImageStyle, vtkInteractorStyleImage)

  void OnLeftButtonDown() override;
  void OnLeftButtonUp() override;
  void OnChar() override;
};

}  // namespace openfab::ui
