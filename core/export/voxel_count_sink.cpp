#include "core/export/voxel_count_sink.h"

namespace openfab::exporter {

void VoxelCountSink::accumulate(const output::Slice& slice) {
  std::int64_t histogram[256] = {};
  for (std::uint8_t s : slice.slots) ++histogram[s];
  for (std::size_t k = 0; k < state_.size(); ++k) state_[k] += histogram[k];
}

nlohmann::json VoxelCountSink::report() const {
  nlohmann::json materials = nlohmann::json::array();
  for (std::size_t k = 1; k < state_.size(); ++k) {
    const auto& m = info_.printer.materials[k - 1];
    const bool support = info_.printer.supportMaterialId && m.id == *info_.printer.supportMaterialId;
    materials.push_back({{"slot", k},
                         {"id", m.id},
                         {"name", m.name},
                         {"rgb", {m.color.r, m.color.g, m.color.b}},
                         {"support", support},
                         {"voxels", state_[k]}});
  }
  return {{"voidVoxels", state_.empty() ? 0 : state_[0]}, {"materials", materials}};
}

}  // namespace openfab::exporter
