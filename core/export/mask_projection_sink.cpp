#include "core/export/mask_projection_sink.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "core/common/atomic_file.h"
#include "core/export/sl1_package.h"
#include "core/output/png_encode.h"

namespace openfab::exporter {

constexpr int kThumbnailSide = 400;

MaskProjectionSink::MaskProjectionSink(ExportTarget target, MaskProjection projection, bool singleVat)
    : target_(std::move(target)), projection_(projection), singleVat_(singleVat) {}

std::string MaskProjectionSink::layerName(const std::string& jobName, int layer) {
  char number[16];
  std::snprintf(number, sizeof number, "%05d", layer);
  return jobName + number + ".png";
}

void MaskProjectionSink::begin(const output::PrintInfo& info) {
  info_ = info;
  MaskStackOptions options;
  options.format = "mask-projection";
  options.channels = singleVat_ ? std::vector<MaskChannel>{allMaterialsChannel(info.printer, "resin")}
                                : materialChannels(info.printer);
  options.bitDepth = 8;
  options.blockPixels = projection_.blockPixels;
  options.canvasWidth = projection_.displayWidth;
  options.canvasHeight = projection_.displayHeight;
  options.fileName = &MaskProjectionSink::layerName;
  masks_ = std::make_unique<MaskStackSink>(target_, options);
  masks_->begin(info);
  const std::size_t columns = std::size_t(info.width) * info.height;
  footprint_.assign(options.channels.size(), std::vector<std::uint8_t>(columns, 0));
  if (masks_->resumeFromLayer() >= 0) {
    for (std::size_t c = 0; c < footprint_.size(); ++c) {
      const auto saved = readFootprint(footprintFile(c));
      if (saved.size() == columns) footprint_[c] = saved;
    }
  }
  packages_.clear();
}

std::filesystem::path MaskProjectionSink::footprintFile(std::size_t channel) const {
  return target_.dir / (".openfab-footprint-" + std::to_string(channel));
}

std::vector<std::uint8_t> MaskProjectionSink::readFootprint(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void MaskProjectionSink::consume(std::span<const output::Slice> slices) {
  const auto& channels = masks_->options().channels;
  for (const auto& s : slices)
    for (std::size_t c = 0; c < channels.size(); ++c)
      for (std::size_t v = 0; v < s.slots.size(); ++v) footprint_[c][v] |= channels[c].slots[s.slots[v]];
  // Saved before the masks journal the slab: if we crash in between, the
  // slab is rendered again and OR-ed in again, which changes nothing.
  for (std::size_t c = 0; c < channels.size(); ++c)
    writeFileAtomically(footprintFile(c), std::span<const std::uint8_t>(footprint_[c]), Durable::no);
  masks_->consume(slices);
}

std::vector<std::uint8_t> MaskProjectionSink::thumbnail(std::size_t channel) const {
  // Nearest-neighbour top view, fitted into the square with its aspect.
  const double scale = std::min(double(kThumbnailSide) / info_.width, double(kThumbnailSide) / info_.height);
  const int w = std::max(1, int(info_.width * scale)), h = std::max(1, int(info_.height * scale));
  output::PngFormat format{kThumbnailSide, kThumbnailSide, 1, 8, 6};
  const int ox = (kThumbnailSide - w) / 2, oy = (kThumbnailSide - h) / 2;
  return output::encodePng(format, [&](int row, std::uint8_t* out) {
    std::fill(out, out + kThumbnailSide, 0);
    const int y = row - oy;
    if (y < 0 || y >= h) return;
    const int sy = std::min(info_.height - 1, int(y / scale));
    for (int x = 0; x < w; ++x) {
      const int sx = std::min(info_.width - 1, int(x / scale));
      out[ox + x] = footprint_[channel][std::size_t(sy) * info_.width + sx] ? 255 : 0;
    }
  });
}

void MaskProjectionSink::finish(const output::RenderStats& stats) {
  masks_->finish(stats);
  const auto& channels = masks_->options().channels;
  const double pixelXmm = info_.printer.voxelSizeMm(0) / projection_.blockPixels;
  const double pixelYmm = info_.printer.voxelSizeMm(1) / projection_.blockPixels;
  const double voxelMm3 = info_.printer.voxelSizeMm(0) * info_.printer.voxelSizeMm(1) * info_.printer.voxelSizeMm(2);
  packages_.clear();
  for (std::size_t c = 0; c < channels.size(); ++c) {
    Sl1Settings settings;
    settings.jobName = info_.jobName;
    settings.printerName = info_.printer.name;
    settings.materialName = channels[c].name;
    settings.layerHeightMm = info_.printer.layerThicknessMm;
    settings.layerCount = info_.lastLayer - info_.firstLayer + 1;
    settings.exposureSeconds = projection_.exposure.layerSeconds;
    settings.firstExposureSeconds = projection_.exposure.bottomLayerSeconds;
    settings.fadeLayers = projection_.exposure.bottomLayers;
    settings.displayPixelsX = masks_->canvasWidth();
    settings.displayPixelsY = masks_->canvasHeight();
    settings.displayWidthMm = masks_->canvasWidth() * pixelXmm;
    settings.displayHeightMm = masks_->canvasHeight() * pixelYmm;
    settings.usedMaterialMl = double(masks_->voxelCounts()[c]) * voxelMm3 / 1000.0;

    Sl1Contents contents;
    contents.configIni = sl1ConfigIni(settings);
    for (int layer = info_.firstLayer; layer <= info_.lastLayer; ++layer)
      contents.layerFiles.push_back(masks_->channelFolder(c) / layerName(info_.jobName, layer));
    contents.thumbnailPng = thumbnail(c);
    const auto path = target_.dir / (info_.jobName + "_" + channels[c].name + ".sl1");
    writeSl1Package(path, contents);
    packages_.push_back(describeFile(target_.dir, path));
  }
  std::error_code ec;
  for (std::size_t c = 0; c < channels.size(); ++c) std::filesystem::remove(footprintFile(c), ec);
}

nlohmann::json MaskProjectionSink::report() const {
  nlohmann::json r = masks_->report();
  nlohmann::json packages = nlohmann::json::array();
  for (const auto& p : packages_) packages.push_back(toJson(p));
  r["packages"] = packages;
  return r;
}

}  // namespace openfab::exporter
