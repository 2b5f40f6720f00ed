#pragma once
// Stacks of mask images: for every layer, one PNG per channel (a material,
// or a vat holding several), white where the channel's material is. Used
// for the voxel-print one-bit masks (one pixel per voxel) and for
// mask-projection printers (8-bit, each voxel an n x n pixel block placed
// on the projector's display). Layers are encoded in parallel and written
// atomically as their slab arrives; a journal line per slab makes the stack
// resumable.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "core/export/export_sink.h"
#include "core/export/layer_journal.h"

namespace openfab::exporter {

struct MaskChannel {
  std::string name;               // also the channel's folder name
  std::array<bool, 256> slots{};  // palette slots that are "on" in this mask
};

struct MaskStackOptions {
  std::string format;     // manifest name, e.g. "material-masks"
  std::vector<MaskChannel> channels;
  int bitDepth = 1;       // 1 or 8 (0 / 255)
  int blockPixels = 1;    // pixels per voxel along x and y
  int canvasWidth = 0;    // 0: the slice's width * blockPixels
  int canvasHeight = 0;
  // File name of a layer's mask inside the channel folder.
  std::function<std::string(const std::string& jobName, int layer)> fileName;
};

class MaskStackSink final : public ExportSink {
 public:
  MaskStackSink(ExportTarget target, MaskStackOptions options);

  void begin(const output::PrintInfo& info) override;
  int resumeFromLayer() override;
  void consume(std::span<const output::Slice> slices) override;
  void finish(const output::RenderStats& stats) override;
  nlohmann::json report() const override;

  // The folder of a channel's masks, and voxels counted per channel.
  std::filesystem::path channelFolder(std::size_t channel) const;
  const std::vector<std::int64_t>& voxelCounts() const { return counts_; }
  const MaskStackOptions& options() const { return options_; }
  int canvasWidth() const { return canvasWidth_; }
  int canvasHeight() const { return canvasHeight_; }

 private:
  void verifyJournaledFiles();
  void encodeLayer(const output::Slice& slice, std::size_t channel, nlohmann::json& fileEntry,
                   std::int64_t& count) const;

  ExportTarget target_;
  MaskStackOptions options_;
  output::PrintInfo info_;
  LayerJournal journal_;
  int canvasWidth_ = 0, canvasHeight_ = 0, offsetX_ = 0, offsetY_ = 0;
  std::vector<std::int64_t> counts_;  // per channel
};

// Channels of a print: one per palette slot that has a material (support
// included), named after the material.
std::vector<MaskChannel> materialChannels(const world::Printer& printer);
// A single channel that is on for every material: a single-vat printer.
MaskChannel allMaterialsChannel(const world::Printer& printer, const std::string& name);

}  // namespace openfab::exporter
