#pragma once
// A block of hexahedral elements, one per voxel, each with its own Young's
// modulus (0 = void: the element is absent). Element e = (k*ny + j)*nx + i;
// node n = (k*(ny+1) + j)*(nx+1) + i, so element (i,j,k) spans nodes
// (i..i+1, j..j+1, k..k+1).
#include <cstddef>
#include <vector>

namespace openfab::fea {

struct ElasticGrid {
  int nx = 0, ny = 0, nz = 0;            // elements per axis
  double h[3] = {1e-3, 1e-3, 1e-3};      // element edge lengths in metres
  double poisson = 0.3;                  // one Poisson ratio for all materials
  std::vector<double> modulus;           // Young's modulus per element, Pa

  ElasticGrid() = default;
  ElasticGrid(int nx_, int ny_, int nz_, double edge, double fill = 0)
      : nx(nx_), ny(ny_), nz(nz_), h{edge, edge, edge},
        modulus(std::size_t(nx_) * ny_ * nz_, fill) {}

  std::size_t elementCount() const { return std::size_t(nx) * ny * nz; }
  std::size_t nodeCount() const { return std::size_t(nx + 1) * (ny + 1) * (nz + 1); }
  std::size_t element(int i, int j, int k) const { return (std::size_t(k) * ny + j) * nx + i; }
  std::size_t node(int i, int j, int k) const {
    return (std::size_t(k) * (ny + 1) + j) * (nx + 1) + i;
  }
  int elementsAlong(int axis) const { return axis == 0 ? nx : axis == 1 ? ny : nz; }
};

}  // namespace openfab::fea
