#include "core/export/support_map_sink.h"

#include "core/common/error.h"
#include "core/export/staged_file.h"
#include "core/image/image_file.h"

namespace openfab::exporter {

SupportMapSink::SupportMapSink(ExportTarget target, std::optional<SupportHeightMap> given)
    : AccumulatingSink(std::move(target), "support-map"), given_(std::move(given)) {}

void SupportMapSink::begin(const output::PrintInfo& info) {
  if (info.layerCount > 65535)
    throw InputError("support map of " + info.jobName,
                     std::to_string(info.layerCount) + " layers do not fit a 16-bit height map (at most 65535)");
  if (given_ && (given_->width != info.width || given_->height != info.height ||
                 given_->topLayer.size() != std::size_t(info.width) * info.height))
    throw InputError("support map of " + info.jobName, "the support stage's height map is " +
                                                           std::to_string(given_->width) + "x" +
                                                           std::to_string(given_->height) + ", the slices " +
                                                           std::to_string(info.width) + "x" +
                                                           std::to_string(info.height));
  supportSlot_ = 0;
  if (info.printer.supportMaterialId)
    for (std::size_t k = 0; k < info.printer.materials.size(); ++k)
      if (info.printer.materials[k].id == *info.printer.supportMaterialId) supportSlot_ = std::uint8_t(k + 1);
  AccumulatingSink::begin(info);
}

void SupportMapSink::accumulate(const output::Slice& slice) {
  const std::size_t columns = slice.slots.size();
  std::int64_t supportVoxels = 0;
  for (std::size_t c = 0; c < columns; ++c) {
    const std::uint8_t s = slice.slots[c];
    if (s == 0) continue;
    if (s == supportSlot_) {
      state_[c] |= kSupportBit;
      ++supportVoxels;
    } else {
      // Layers arrive bottom-up, so the latest model layer is the top.
      state_[c] = (state_[c] & kSupportBit) | (slice.layer + 1);
    }
  }
  state_[columns] += supportVoxels;
}

void SupportMapSink::finish(const output::RenderStats&) {
  const std::size_t columns = std::size_t(info_.width) * info_.height;
  std::vector<std::uint16_t> heights(columns);
  for (std::size_t c = 0; c < columns; ++c)
    heights[c] = given_ ? std::uint16_t(given_->topLayer[c] + 1) : std::uint16_t(state_[c] & 0xffffffff);

  const auto path = target_.dir / (info_.jobName + "_support_height.png");
  StagedFile staged(path);
  try {
    image::writeGray16Png(staged.tempPath(), info_.width, info_.height, heights);
  } catch (const image::ImageError& e) {
    throw InputError(path.string(), std::string("cannot write support height map: ") + e.what());
  }
  staged.commit();
  file_ = describeFile(target_.dir, path);
  removeWorkFiles();
}

nlohmann::json SupportMapSink::report() const {
  const std::size_t columns = std::size_t(info_.width) * info_.height;
  std::int64_t supportColumns = 0;
  for (std::size_t c = 0; c < columns; ++c) supportColumns += (state_[c] & kSupportBit) != 0;
  nlohmann::json r = {{"format", "support-map"},
                      {"heightMap", given_ ? "support stage" : "derived from slices"},
                      {"supportVoxels", state_[columns]},
                      {"supportColumns", supportColumns}};
  if (file_) r["files"] = nlohmann::json::array({toJson(*file_)});
  return r;
}

}  // namespace openfab::exporter
