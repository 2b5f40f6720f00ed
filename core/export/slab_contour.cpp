#include "core/export/slab_contour.h"

#include <cmath>
#include <cstring>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDiscreteFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

namespace openfab::exporter {

std::vector<MaterialSurfacePiece> contourSlots(const SlotLayers& input,
                                               std::span<const std::uint8_t> materials) {
  std::vector<MaterialSurfacePiece> pieces(materials.size());
  if (materials.empty() || input.layers.size() < 2) return pieces;

  // One void voxel of padding around x and y closes the surfaces at the
  // slice border; z needs none because the caller supplies void layers
  // below the first and above the last layer of the print.
  const int px = input.width + 2, py = input.height + 2, pz = int(input.layers.size());
  vtkNew<vtkUnsignedCharArray> labels;
  labels->SetNumberOfValues(vtkIdType(px) * py * pz);
  std::uint8_t* dst = labels->GetPointer(0);
  std::memset(dst, 0, std::size_t(px) * py * pz);
  for (int z = 0; z < pz; ++z)
    for (int y = 0; y < input.height; ++y)
      std::memcpy(dst + (std::size_t(z) * py + y + 1) * px + 1,
                  input.layers[z].data() + std::size_t(y) * input.width,
                  std::size_t(input.width));

  vtkNew<vtkImageData> image;
  image->SetDimensions(px, py, pz);
  image->SetOrigin(-1.0, -1.0, input.firstLayer);
  image->GetPointData()->SetScalars(labels);

  vtkNew<vtkDiscreteFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOn();  // each output point carries its material label
  for (std::size_t i = 0; i < materials.size(); ++i) contour->SetValue(int(i), materials[i]);
  contour->Update();

  vtkPolyData* surface = contour->GetOutput();
  vtkPoints* points = surface->GetPoints();
  vtkDataArray* pointLabels = surface->GetPointData()->GetScalars();
  if (!points || !pointLabels) return pieces;

  int pieceOfLabel[256];
  std::fill(std::begin(pieceOfLabel), std::end(pieceOfLabel), -1);
  for (std::size_t i = 0; i < materials.size(); ++i) pieceOfLabel[materials[i]] = int(i);

  // Regions share no points in discrete flying edges, so each output point
  // belongs to exactly one material; renumber per material.
  const vtkIdType pointCount = points->GetNumberOfPoints();
  std::vector<std::uint32_t> localIndex(pointCount);
  std::vector<int> pieceOfPoint(pointCount);
  for (vtkIdType p = 0; p < pointCount; ++p) {
    double xyz[3];
    points->GetPoint(p, xyz);
    const int piece = pieceOfLabel[int(pointLabels->GetTuple1(p)) & 255];
    pieceOfPoint[p] = piece;
    if (piece < 0) continue;
    auto& out = pieces[piece].points;
    localIndex[p] = std::uint32_t(out.size());
    out.push_back({std::int32_t(std::lround(2 * xyz[0])), std::int32_t(std::lround(2 * xyz[1])),
                   std::int32_t(std::lround(2 * xyz[2]))});
  }

  vtkCellArray* polys = surface->GetPolys();
  vtkIdType cellSize = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(cellSize, ids);) {
    if (cellSize != 3 || pieceOfPoint[ids[0]] < 0) continue;
    // VTK winds label surfaces counter-clockwise seen from outside, the
    // orientation STL and 3MF require (tests check the signed volume).
    pieces[pieceOfPoint[ids[0]]].triangles.push_back(
        {localIndex[ids[0]], localIndex[ids[1]], localIndex[ids[2]]});
  }
  return pieces;
}

}  // namespace openfab::exporter
