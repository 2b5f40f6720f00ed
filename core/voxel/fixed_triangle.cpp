#include "core/voxel/fixed_triangle.h"

#include <algorithm>
#include <utility>

namespace openfab::voxel {

std::optional<FixedTriangle> FixedTriangle::make(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                                                 const VoxelFrame& frame) {
  FixedTriangle t;
  const glm::dvec3* v[3] = {&a, &b, &c};
  for (int i = 0; i < 3; ++i) {
    t.x[i] = static_cast<std::int32_t>(frame.toFixed(v[i]->x, 0));
    t.y[i] = static_cast<std::int32_t>(frame.toFixed(v[i]->y, 1));
    t.z[i] = static_cast<std::int32_t>(frame.toFixed(v[i]->z, 2));
  }
  return fromSnapped(t);
}

std::optional<FixedTriangle> FixedTriangle::fromSnapped(FixedTriangle t) {
  const std::int64_t area2 = (std::int64_t(t.y[1]) - t.y[0]) * (std::int64_t(t.z[2]) - t.z[0]) -
                             (std::int64_t(t.z[1]) - t.z[0]) * (std::int64_t(t.y[2]) - t.y[0]);
  if (area2 == 0) return std::nullopt;
  if (area2 < 0) {
    std::swap(t.x[1], t.x[2]);
    std::swap(t.y[1], t.y[2]);
    std::swap(t.z[1], t.z[2]);
  }
  const std::int32_t zLo = std::min({t.z[0], t.z[1], t.z[2]});
  const std::int32_t zHi = std::max({t.z[0], t.z[1], t.z[2]});
  const std::int64_t first = firstCentreAtOrAbove(zLo);
  const std::int64_t last = lastCentreAtOrBelow(zHi);
  if (first > last) return std::nullopt;
  t.firstLayer = static_cast<std::int32_t>(first);
  t.lastLayer = static_cast<std::int32_t>(last);
  return t;
}

}  // namespace openfab::voxel
