#pragma once
// A 2D image of one layer, one pixel per voxel, shown with VTK: left or
// middle drag pans, wheel and right drag zoom, 'r' refits. The dithered
// slice and the support map are both drawn by this view. Hovering reports
// the voxel under the pointer so the window can show what it holds.
#include <cstdint>
#include <vector>

#include <vtkSmartPointer.h>

#include "ui/vtk/vtk_view_widget.h"

class vtkImageActor;
class vtkImageData;

namespace openfab::ui {

class SliceImageView : public VtkViewWidget {
  Q_OBJECT

 public:
  explicit SliceImageView(QWidget* parent = nullptr);

  // `rgb` holds width*height*3 bytes, row 0 at minimum y. The camera is
  // refitted when the image size changes, so zoom and pan survive refreshes.
  void setImage(int width, int height, const std::vector<std::uint8_t>& rgb);
  void fitToView();

 Q_SIGNALS:
  void voxelHovered(int x, int y);
  void hoverLeft();

 protected:
  void mouseMoveEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  vtkSmartPointer<vtkImageData> image_;
  vtkSmartPointer<vtkImageActor> actor_;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace openfab::ui
