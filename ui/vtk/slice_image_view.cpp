#include "ui/vtk/slice_image_view.h"

#include <cmath>
#include <cstring>

#include <QMouseEvent>
#include <vtkCamera.h>
#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkImageMapper3D.h>
#include <vtkImageProperty.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include "ui/vtk/pan_zoom_image_style.h"

namespace openfab::ui {

SliceImageView::SliceImageView(QWidget* parent)
    : VtkViewWidget(parent),
      image_(vtkSmartPointer<vtkImageData>::New()),
      actor_(vtkSmartPointer<vtkImageActor>::New()) {
  auto style = vtkSmartPointer<PanZoomImageStyle>::New();
  style->SetInteractionModeToImage2D();
  setInteractorStyle(style);
  // Lighter than the void colour, so the edge of the print window shows.
  renderer()->SetBackground(0.30, 0.31, 0.34);
  renderer()->GetActiveCamera()->ParallelProjectionOn();
  // Voxels must stay crisp squares at any zoom: no interpolation.
  actor_->InterpolateOff();
  actor_->GetProperty()->SetInterpolationTypeToNearest();
  actor_->GetMapper()->SetInputData(image_);
  actor_->VisibilityOff();
  renderer()->AddActor(actor_);
}

void SliceImageView::setImage(int width, int height, const std::vector<std::uint8_t>& rgb) {
  const bool resized = width != width_ || height != height_;
  width_ = width;
  height_ = height;
  if (resized) {
    image_->SetDimensions(width, height, 1);
    image_->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  }
  auto* scalars = vtkUnsignedCharArray::SafeDownCast(image_->GetPointData()->GetScalars());
  std::memcpy(scalars->GetPointer(0), rgb.data(),
              std::min(rgb.size(), std::size_t(width) * height * 3));
  scalars->Modified();
  image_->Modified();
  actor_->SetVisibility(width > 0 && height > 0);
  if (resized) fitToView();
  requestRender();
}

void SliceImageView::fitToView() {
  vtkCamera* camera = renderer()->GetActiveCamera();
  const double cx = (width_ - 1) / 2.0, cy = (height_ - 1) / 2.0;
  camera->SetFocalPoint(cx, cy, 0);
  camera->SetPosition(cx, cy, std::max(width_, height_) + 10.0);
  camera->SetViewUp(0, 1, 0);
  renderer()->ResetCamera();
  // ResetCamera frames the bounding sphere; a box fit wastes less space.
  const double aspect = height() > 0 ? double(width()) / height() : 1.0;
  camera->SetParallelScale(0.52 * std::max<double>(height_, width_ / aspect));
  requestRender();
}

void SliceImageView::mouseMoveEvent(QMouseEvent* event) {
  VtkViewWidget::mouseMoveEvent(event);
  if (width_ == 0) return;
  const double dpr = devicePixelRatioF();
  renderer()->SetDisplayPoint(event->position().x() * dpr,
                              (height() - event->position().y()) * dpr, 0);
  renderer()->DisplayToWorld();
  const double* world = renderer()->GetWorldPoint();
  const double w = world[3] != 0 ? world[3] : 1.0;
  // Pixel i covers [i - 0.5, i + 0.5) in image coordinates.
  const int x = int(std::floor(world[0] / w + 0.5));
  const int y = int(std::floor(world[1] / w + 0.5));
  if (x >= 0 && y >= 0 && x < width_ && y < height_)
    Q_EMIT voxelHovered(x, y);
  else
    Q_EMIT hoverLeft();
}

void SliceImageView::leaveEvent(QEvent* event) {
  VtkViewWidget::leaveEvent(event);
  Q_EMIT hoverLeft();
}

}  // namespace openfab::ui
