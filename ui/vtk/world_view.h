#pragma once
// The fab world in 3D: object meshes in their material colours, the
// printer's build volume as a box, and the layer being previewed as a
// translucent plane. Left drag rotates, middle drag pans, wheel zooms.
#include <array>
#include <span>
#include <vector>

#include <vtkSmartPointer.h>

#include "ui/vtk/scene_mesh.h"
#include "ui/vtk/vtk_view_widget.h"

class vtkActor;
class vtkOutlineSource;
class vtkPlaneSource;

namespace openfab::ui {

class WorldView : public VtkViewWidget {
  Q_OBJECT

 public:
  explicit WorldView(QWidget* parent = nullptr);

  void setBuildVolume(const std::array<double, 3>& sizeMm);
  // Replaces all meshes; the camera is reset only when `resetCamera`.
  void setMeshes(std::span<const SceneMesh> meshes, bool resetCamera);
  void setSliceHeight(double zMm);

 private:
  std::array<double, 3> buildVolumeMm_{200, 200, 200};
  vtkSmartPointer<vtkOutlineSource> outline_;
  vtkSmartPointer<vtkPlaneSource> slicePlane_;
  std::vector<vtkSmartPointer<vtkActor>> meshActors_;
  double sliceZ_ = 0;
};

}  // namespace openfab::ui
