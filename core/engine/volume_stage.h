#pragma once
// The volume phase (thesis §4.5): given the voxels an object owns in a slab
// after priority, produce each voxel's material mixture. Constant materials
// are the simplest stage; fablets plug in through the same interface.
#include <cstdint>
#include <span>
#include <string>

#include "core/common/cancel.h"
#include "core/engine/mixture.h"
#include "core/engine/slab.h"
#include "core/tessellate/surface_phase.h"

namespace openfab::engine {

struct VolumeBatch {
  const SlabInfo& slab;
  std::span<const VoxelSpan> spans;  // voxels owned by this object
  // A stage that works in several steps (kernel dispatches) checks this
  // between them, so that a cancel (the Studio moving on) waits for one
  // step, not the whole slab.
  const CancelToken* cancel = nullptr;
};

class VolumeStage {
 public:
  virtual ~VolumeStage() = default;
  // Most materials this stage puts in one voxel (sizes the mixture grid).
  virtual int maxMaterials() const = 0;
  // Bit s - 1 for each printer slot s this stage may put in a voxel; every
  // slot unless the stage says otherwise (see MixtureGrid::possibleSlots).
  virtual std::uint64_t possibleSlots() const { return ~std::uint64_t(0); }
  // Writes the mixture of every voxel in batch.spans into `out`. Called
  // from the engine thread; a stage parallelises internally.
  virtual void evaluate(const VolumeBatch& batch, MixtureGrid& out) = 0;
  // Memory the stage holds for the whole render (kernel buffers, nearest-
  // surface structures), for the engine's memory ledger.
  virtual std::size_t bytes() const { return 0; }
  // Starts whatever must happen before the first evaluate() and can run
  // beside the work before it (a fablet: the driver's compile of its
  // kernel); evaluate() waits for it.
  virtual void compileAhead() {}
  // The object's surface phase when its fablet displaces the surface: one
  // binding gives the engine both of a fablet's phases.
  virtual tessellate::SurfacePhase* surfacePhase() { return nullptr; }
};

// Every voxel gets one material.
class ConstantMaterialStage final : public VolumeStage {
 public:
  explicit ConstantMaterialStage(MaterialSlot slot) : slot_(slot) {}
  int maxMaterials() const override { return 1; }
  std::uint64_t possibleSlots() const override { return slotBit(slot_); }
  void evaluate(const VolumeBatch& batch, MixtureGrid& out) override;

 private:
  MaterialSlot slot_;
};

}  // namespace openfab::engine
