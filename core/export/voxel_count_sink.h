#pragma once
// Counts the voxels of each palette slot over the whole print, resumably:
// the figures the export manifest states and the validation tests check
// against the decoded images.
#include "core/export/accumulating_sink.h"

namespace openfab::exporter {

class VoxelCountSink final : public AccumulatingSink {
 public:
  explicit VoxelCountSink(ExportTarget target) : AccumulatingSink(std::move(target), "voxel-counts") {}
  void finish(const output::RenderStats&) override { removeWorkFiles(); }
  nlohmann::json report() const override;

 private:
  std::size_t stateSize(const output::PrintInfo& info) const override { return info.printer.materials.size() + 1; }
  void accumulate(const output::Slice& slice) override;
};

}  // namespace openfab::exporter
