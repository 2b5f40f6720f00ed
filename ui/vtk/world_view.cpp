#include "ui/vtk/world_view.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOutlineSource.h>
#include <vtkPlaneSource.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkCamera.h>

namespace openfab::ui {
namespace {

vtkSmartPointer<vtkPolyData> toPolyData(const SceneMesh& mesh) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  const vtkIdType vertexCount = vtkIdType(mesh.positions.size() / 3);
  points->SetNumberOfPoints(vertexCount);
  for (vtkIdType v = 0; v < vertexCount; ++v)
    points->SetPoint(v, mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->AllocateExact(vtkIdType(mesh.triangles.size() / 3), vtkIdType(mesh.triangles.size()));
  for (std::size_t t = 0; t + 2 < mesh.triangles.size(); t += 3) {
    const vtkIdType ids[3] = {mesh.triangles[t], mesh.triangles[t + 1], mesh.triangles[t + 2]};
    cells->InsertNextCell(3, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(cells);
  return poly;
}

vtkSmartPointer<vtkActor> actorFor(vtkAlgorithmOutput* port) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(port);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

}  // namespace

WorldView::WorldView(QWidget* parent)
    : VtkViewWidget(parent),
      outline_(vtkSmartPointer<vtkOutlineSource>::New()),
      slicePlane_(vtkSmartPointer<vtkPlaneSource>::New()) {
  setInteractorStyle(vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New());
  renderer()->SetBackground(0.16, 0.17, 0.20);
  renderer()->SetBackground2(0.33, 0.35, 0.40);
  renderer()->GradientBackgroundOn();

  auto box = actorFor(outline_->GetOutputPort());
  box->GetProperty()->SetColor(0.85, 0.85, 0.90);
  box->GetProperty()->SetLineWidth(1.5);
  box->PickableOff();
  renderer()->AddActor(box);

  auto plane = actorFor(slicePlane_->GetOutputPort());
  plane->GetProperty()->SetColor(0.25, 0.65, 1.0);
  plane->GetProperty()->SetOpacity(0.35);
  plane->GetProperty()->LightingOff();
  plane->PickableOff();
  renderer()->AddActor(plane);

  setBuildVolume(buildVolumeMm_);
  renderer()->GetActiveCamera()->SetViewUp(0, 0, 1);
  renderer()->GetActiveCamera()->SetPosition(1.6, -1.2, 1.1);
  renderer()->GetActiveCamera()->SetFocalPoint(0, 0, 0);
  renderer()->ResetCamera();
}

void WorldView::setBuildVolume(const std::array<double, 3>& sizeMm) {
  buildVolumeMm_ = sizeMm;
  outline_->SetBounds(0, sizeMm[0], 0, sizeMm[1], 0, sizeMm[2]);
  setSliceHeight(sliceZ_);
}

void WorldView::setMeshes(std::span<const SceneMesh> meshes, bool resetCamera) {
  for (auto& actor : meshActors_) renderer()->RemoveActor(actor);
  meshActors_.clear();
  for (const SceneMesh& mesh : meshes) {
    // Smooth normals make scanned meshes readable; feature angle keeps CAD
    // edges sharp.
    auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
    normals->SetInputData(toPolyData(mesh));
    normals->SetFeatureAngle(40);
    auto actor = actorFor(normals->GetOutputPort());
    actor->GetProperty()->SetColor(mesh.rgb[0] / 255.0, mesh.rgb[1] / 255.0, mesh.rgb[2] / 255.0);
    actor->GetProperty()->SetSpecular(0.2);
    renderer()->AddActor(actor);
    meshActors_.push_back(actor);
  }
  if (resetCamera) renderer()->ResetCamera();
  requestRender();
}

void WorldView::setSliceHeight(double zMm) {
  sliceZ_ = zMm;
  slicePlane_->SetOrigin(0, 0, zMm);
  slicePlane_->SetPoint1(buildVolumeMm_[0], 0, zMm);
  slicePlane_->SetPoint2(0, buildVolumeMm_[1], zMm);
  requestRender();
}

}  // namespace openfab::ui
