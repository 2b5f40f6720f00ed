#pragma once
// A material property field (paper §3.2, eq. 3-4): the share of the hard
// material is f(p) = h(sum_i g_i(u_i)) with h clamping to [0, 1], and the
// property is mapped linearly between the soft and the hard material's
// values (Young's modulus between E_soft and E_hard, or any other
// property). With no features the field is soft everywhere, as in the
// paper where the distribution is initialised to y_soft.
//
// Evaluation is pure and thread-safe, so a volume stage can call it for
// every voxel of a slab in parallel.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/material/control_feature.h"

namespace openfab::material {

// Voxel centres of a regular grid: centre (i,j,k) = origin + (i,j,k)*spacing.
struct SampleGrid {
  glm::dvec3 origin{0};
  glm::dvec3 spacing{1};
  int nx = 0, ny = 0, nz = 0;
  std::size_t count() const { return std::size_t(nx) * ny * nz; }
};

class PropertyField {
 public:
  std::string property = "youngs_modulus";  // what the values mean
  double soft = 0;                          // y_soft
  double hard = 1;                          // y_hard
  std::vector<ControlFeature> features;

  // m_{p,1}: the hard material's share at p, in [0, 1].
  double hardShare(const glm::dvec3& p) const;
  // m_{p,1} * y_hard + m_{p,2} * y_soft.
  double value(const glm::dvec3& p) const;
  // value() at every centre of `grid`, x fastest (out.size() == count()).
  void sample(const SampleGrid& grid, std::span<double> out) const;
};

}  // namespace openfab::material
