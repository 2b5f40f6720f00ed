#include "core/material/property_field.h"

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace openfab::material {

double PropertyField::hardShare(const glm::dvec3& p) const {
  double sum = 0;
  for (const ControlFeature& f : features) sum += f.influence(p);
  return std::clamp(sum, 0.0, 1.0);  // h(x) of the paper
}

double PropertyField::value(const glm::dvec3& p) const {
  const double m = hardShare(p);
  return m * hard + (1 - m) * soft;
}

void PropertyField::sample(const SampleGrid& grid, std::span<double> out) const {
  const std::size_t rows = std::size_t(grid.ny) * grid.nz;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rows), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t row = r.begin(); row != r.end(); ++row) {
      const int j = int(row % grid.ny), k = int(row / grid.ny);
      for (int i = 0; i < grid.nx; ++i)
        out[row * grid.nx + i] = value(grid.origin + glm::dvec3(i, j, k) * grid.spacing);
    }
  });
}

}  // namespace openfab::material
