#pragma once
// The volume phase of a fablet (thesis §4.5): for every voxel an object owns
// after priority, the fablet's @Volume kernel returns a material
// composition, which becomes the voxel's mixture (normalised to fill the
// voxel; empty means void).
//
// Per batch of the engine the stage
//   1. lists the voxels chunk by chunk (the kernel's buffers hold a fixed
//      number of voxels, so memory does not grow with the print),
//   2. fills each voxel's nearest record when the fablet uses distance() or
//      @nearest varyings: exact, from the base mesh (nearest_cells.h) or,
//      when the fablet displaces the surface, from its micro geometry
//      (displaced_nearest.h), a group of 2^15 voxels at a time so that what
//      the nearest caches must hold at once stays bounded; only voxels
//      within the fablet's distance band get exact answers; @nearest
//      surface outputs come from running @Surface at each voxel's nearest
//      base point (nearest_attributes.h),
//   3. runs the kernel on the device (a GPU, or lavapipe on the CPU),
//   4. copies the compositions into the slab's mixture grid.
// Voxels are processed in span order and every step is a pure function of
// the voxel, so the result is the same whatever the thread count.
#include <memory>
#include <vector>

#include "core/engine/volume_stage.h"
#include "core/fablet/fablet_surface_phase.h"
#include "core/fablet/kernel.h"
#include "core/fablet/nearest_attributes.h"
#include "core/fablet/nearest_index.h"
#include "core/fablet/nearest_surface.h"
#include "core/voxel/voxel_frame.h"

namespace openfab::fablet {

// What the volume kernel reads of the nearest surface point.
struct NearestUse {
  bool distance = false;  // distance()
  bool queries = false;   // distance() or @nearest varyings
  // What the fablet's result needs of distances (openfl/distance_band.h):
  // voxels beyond the band get one distance beyond it instead of an exact
  // query, and for a step result voxels within its first step the first
  // point found that near.
  Exactness exactness;
};

class FabletVolumeStage final : public engine::VolumeStage {
 public:
  // `composition` is the slot of each amount the kernel writes per voxel
  // (openfl::abi::compositionWords), `mixtureCapacity` the most of them one
  // voxel may hold. `attributes` is null when the fablet reads no @nearest
  // varying.
  // `displacement` is the fablet's surface phase when it has @Surface.
  // `surface` is the base mesh for nearest queries; it is needed only when
  // the surface is not displaced.
  FabletVolumeStage(std::unique_ptr<Kernel> volume, int mixtureCapacity, std::vector<engine::MaterialSlot> composition,
                    NearestUse use, std::shared_ptr<const NearestSurface> surface,
                    std::shared_ptr<const NearestAttributes> attributes,
                    std::unique_ptr<FabletSurfacePhase> displacement, const voxel::VoxelFrame& frame);

  int maxMaterials() const override { return capacity_; }
  // The slots of its Material uniforms: materials reach a fablet no other way.
  std::uint64_t possibleSlots() const override { return slots_; }
  void evaluate(const engine::VolumeBatch& batch, engine::MixtureGrid& out) override;
  // Kernel buffers and the nearest-surface structures as they are now
  // (their caches grow while streaming, up to about two cell layers over
  // the object's footprint and a fixed cap of displaced patches).
  std::size_t bytes() const override;
  void compileAhead() override;
  tessellate::SurfacePhase* surfacePhase() override { return displacement_.get(); }
  const NearestUse& nearestUse() const { return use_; }

 private:
  struct Piece {
    std::size_t span;
    std::int32_t x0, x1;
    std::size_t first;  // index of its first voxel in the chunk
  };
  void runChunk(const engine::VolumeBatch& batch, const std::vector<Piece>& pieces, std::size_t voxels,
                engine::MixtureGrid& out);
  // The kernel's amounts of the chunk's pieces into their voxels of `out`.
  void readCompositions(const engine::VolumeBatch& batch, const std::vector<Piece>& pieces, engine::MixtureGrid& out);
  // Fills the piece's nearest records; with `bases`, also each voxel's
  // nearest base point (for @nearest surface outputs).
  void fillNearest(const engine::VolumeBatch& batch, const Piece& piece, tessellate::SurfacePoint* bases);

  std::unique_ptr<Kernel> kernel_;
  int capacity_;
  std::vector<engine::MaterialSlot> composition_;
  std::uint64_t slots_;  // slotBit of each of composition_
  NearestUse use_;
  std::shared_ptr<const NearestSurface> surface_;
  std::shared_ptr<const NearestAttributes> attributes_;
  std::unique_ptr<FabletSurfacePhase> displacement_;
  std::unique_ptr<NearestIndex> nearest_;  // when the fablet queries it
  // Exact queries go through rows downwards on every other call (evaluate).
  bool rowsDown_ = false;
  voxel::VoxelFrame frame_;
};

}  // namespace openfab::fablet
