#pragma once
// Packages for mask-projection (DLP / MSLA) vat printers, one per material
// vat: a folder of 8-bit grayscale layer masks at the display's resolution,
// each voxel an n x n pixel block (the paper's §6 blocks), and an SL1-style
// zip of the same layers with config.ini and a thumbnail. A single-vat
// printer gets one package in which every material cures.
#include <memory>

#include "core/export/mask_stack_sink.h"
#include "core/export/printer_profile.h"

namespace openfab::exporter {

class MaskProjectionSink final : public ExportSink {
 public:
  // `singleVat`: one package for all materials instead of one per material.
  MaskProjectionSink(ExportTarget target, MaskProjection projection, bool singleVat);

  void begin(const output::PrintInfo& info) override;
  int resumeFromLayer() override { return masks_->resumeFromLayer(); }
  void consume(std::span<const output::Slice> slices) override;
  void finish(const output::RenderStats& stats) override;
  nlohmann::json report() const override;

  // Layer mask names inside a package: <job>NNNNN.png, from 00000.
  static std::string layerName(const std::string& jobName, int layer);

 private:
  std::vector<std::uint8_t> thumbnail(std::size_t channel) const;
  std::filesystem::path footprintFile(std::size_t channel) const;
  static std::vector<std::uint8_t> readFootprint(const std::filesystem::path& path);

  ExportTarget target_;
  MaskProjection projection_;
  bool singleVat_;
  output::PrintInfo info_;
  std::unique_ptr<MaskStackSink> masks_;
  // Per channel, which voxel columns (1) hold material in any layer so far:
  // the thumbnail's top view. One slice of memory, not the print; saved per
  // slab so a resumed run's thumbnail still covers the whole print.
  std::vector<std::vector<std::uint8_t>> footprint_;
  std::vector<WrittenFile> packages_;
};

}  // namespace openfab::exporter
