#pragma once
// What the volume stage asks of a nearest-surface structure, whether the
// surface is an object's base mesh (nearest_cells.h) or its displaced
// micro geometry (displaced_nearest.h): make a chunk's voxels queryable,
// then query them in parallel.
#include <limits>
#include <span>

#include <glm/vec3.hpp>

#include "core/fablet/nearest_surface.h"

namespace openfab::fablet {

// How exact answers must be, for a fablet whose result is the same for
// every distance beyond a band, and (a step result) for every distance
// within its first step (openfl/distance_band.h): a voxel farther than
// `band` from the surface may get any point farther than `band`, and one
// nearer than `enough` any point nearer than `enough`.
struct Exactness {
  float band = std::numeric_limits<float>::infinity();
  float enough = 0;
};

class NearestIndex {
 public:
  virtual ~NearestIndex() = default;
  // Makes every voxel in `voxels` (build-volume indices) queryable. Calls
  // come bottom up over a render; one that goes lower (a new range of the
  // slice preview) costs rebuilding what the lower voxels need, nothing
  // else. Not thread-safe.
  virtual void prepare(std::span<const glm::ivec3> voxels) = 0;
  // The nearest surface points to the centres of the run of voxels from
  // `first` along +x, one per element of `out` (prepared before). Each is
  // a function of its voxel alone, however runs and chunks are cut.
  // Thread-safe between prepare() calls.
  virtual void queryRun(const glm::ivec3& first, std::span<NearestPoint> out) const = 0;
  NearestPoint query(const glm::ivec3& v) const {
    NearestPoint p;
    queryRun(v, {&p, 1});
    return p;
  }
  // Memory held now (cells, cached geometry).
  virtual std::size_t bytes() const = 0;
  // Whether the queries of one layer in [firstLayer, lastLayer] would
  // reach more geometry than the index caches, so that going through a
  // slab layer by layer would build the same geometry again for every
  // layer, and row by row through all its layers is the better order.
  // Answers change only the speed, never a query's result.
  virtual bool layerOutgrowsCache(std::int32_t firstLayer, std::int32_t lastLayer) const {
    (void)firstLayer, (void)lastLayer;
    return false;
  }
};

}  // namespace openfab::fablet
