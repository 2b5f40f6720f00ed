#pragma once
// A printable object made ready for streaming (thesis §6.1 "Bounds" and
// "Z-sort shapes"): its triangles transformed into printer space, snapped
// to the voxel lattice and sorted by first layer, its voxel bounds, its
// priority and its volume stage.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/common/cancel.h"
#include "core/engine/displaced_surface.h"
#include "core/engine/volume_stage.h"
#include "core/voxel/fixed_triangle.h"
#include "core/world/fab_world.h"

namespace openfab::engine {

struct VoxelBounds {
  std::int32_t colLo = 0, colHi = 0;      // [lo, hi) voxel columns (x)
  std::int32_t rowLo = 0, rowHi = 0;      // [lo, hi) voxel rows (y)
  std::int32_t layerLo = 0, layerHi = 0;  // [lo, hi) layers (z)
  bool empty() const { return colLo >= colHi || rowLo >= rowHi || layerLo >= layerHi; }
};

struct PlacedObject {
  std::string name;
  int objectIndex = 0;  // into FabWorld::objects
  int priority = 0;
  std::vector<voxel::FixedTriangle> triangles;  // sorted by firstLayer; empty when displaced
  geometry::Box3 box;    // mm: of the mesh, or of what the displaced surface can reach (placeObjects)
  VoxelBounds bounds;    // the voxels of the build volume within `box`
  std::unique_ptr<VolumeStage> stage;
  // Set when the stage's surface phase displaces the surface: the micro
  // triangles are then made slab by slab instead of `triangles`.
  std::unique_ptr<DisplacedSurface> displaced;
  std::size_t bytes() const { return triangles.capacity() * sizeof(voxel::FixedTriangle); }
  // Sets `box` and the voxels of the build volume within it.
  void setBounds(const geometry::Box3& box, const voxel::VoxelFrame& frame, const world::Printer& printer);
};

// Makes the volume stage of one part of an object; `materialId` is the
// part's constant material when it has one. The default factory handles
// constant materials; the fablet runtime supplies its own. placeObjects
// calls it from several threads at once, for different parts.
using StageFactory =
    std::function<std::unique_ptr<VolumeStage>(const world::FabWorld&, const world::Object&, std::optional<int> materialId)>;
std::unique_ptr<VolumeStage> makeConstantStage(const world::FabWorld&, const world::Object&, std::optional<int> materialId);

// Places every object of the world, in priority order: higher priority
// first, then declaration order (an earlier object wins a tie). An object
// whose 3MF shape carries base materials and that has a material_map
// becomes one part per base material, each voxelized as its own solid.
// `cancel` is polled while displaced surfaces are measured.
std::vector<PlacedObject> placeObjects(const world::FabWorld& world, const voxel::VoxelFrame& frame,
                                       const StageFactory& stages, const CancelToken* cancel = nullptr);

voxel::VoxelFrame frameOf(const world::Printer& printer);

}  // namespace openfab::engine
