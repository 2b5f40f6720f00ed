#pragma once
// The support map (thesis §6.2, Fig. 6-2): for each voxel column, the
// highest layer holding model material; support goes under it. Written at
// the end as a 16-bit grayscale PNG height map (value = layer number from 1,
// 0 = empty column) plus the support figures in the manifest.
//
// The support stage may hand in the height map it rasterised; otherwise it
// is derived from the slices themselves.
#include <optional>

#include "core/export/accumulating_sink.h"

namespace openfab::exporter {

struct SupportHeightMap {
  int width = 0, height = 0;
  std::vector<std::int32_t> topLayer;  // per column, 0-based; -1 = no material
};

class SupportMapSink final : public AccumulatingSink {
 public:
  SupportMapSink(ExportTarget target, std::optional<SupportHeightMap> given = std::nullopt);
  void begin(const output::PrintInfo& info) override;
  void finish(const output::RenderStats& stats) override;
  nlohmann::json report() const override;

 private:
  // State: per column the top model layer + 1 (0 = none) in the low 32
  // bits and kSupportBit if the column holds support; then the number of
  // support voxels.
  static constexpr std::int64_t kSupportBit = std::int64_t(1) << 32;
  std::size_t stateSize(const output::PrintInfo& info) const override {
    return std::size_t(info.width) * info.height + 1;
  }
  void accumulate(const output::Slice& slice) override;

  std::optional<SupportHeightMap> given_;
  std::uint8_t supportSlot_ = 0;  // 0: the printer has no support material
  std::optional<WrittenFile> file_;
};

}  // namespace openfab::exporter
