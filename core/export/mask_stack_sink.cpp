#include "core/export/mask_stack_sink.h"

#include <tbb/parallel_for.h>

#include "core/common/atomic_file.h"
#include "core/common/checksum.h"
#include "core/common/error.h"
#include "core/export/export_limits.h"
#include "core/export/file_names.h"
#include "core/output/png_encode.h"

namespace openfab::exporter {

std::vector<MaskChannel> materialChannels(const world::Printer& printer) {
  std::vector<MaskChannel> channels;
  for (std::size_t k = 0; k < printer.materials.size(); ++k) {
    MaskChannel c;
    c.name = materialTag(int(k + 1), printer.materials[k].name);
    c.slots[k + 1] = true;
    channels.push_back(c);
  }
  return channels;
}

MaskChannel allMaterialsChannel(const world::Printer& printer, const std::string& name) {
  MaskChannel c;
  c.name = name;
  for (std::size_t k = 0; k < printer.materials.size(); ++k) c.slots[k + 1] = true;
  return c;
}

MaskStackSink::MaskStackSink(ExportTarget target, MaskStackOptions options)
    : target_(std::move(target)), options_(std::move(options)) {}

std::filesystem::path MaskStackSink::channelFolder(std::size_t channel) const {
  return target_.dir / options_.channels[channel].name;
}

void MaskStackSink::begin(const output::PrintInfo& info) {
  info_ = info;
  const std::int64_t printWidth = std::int64_t(info.width) * options_.blockPixels;
  const std::int64_t printHeight = std::int64_t(info.height) * options_.blockPixels;
  canvasWidth_ = options_.canvasWidth > 0 ? options_.canvasWidth : int(std::min<std::int64_t>(printWidth, kMaxImageSide + 1));
  canvasHeight_ = options_.canvasHeight > 0 ? options_.canvasHeight : int(std::min<std::int64_t>(printHeight, kMaxImageSide + 1));
  checkImageSize(options_.format + " masks of " + info.jobName, printWidth, printHeight);
  if (printWidth > canvasWidth_ || printHeight > canvasHeight_)
    throw InputError(options_.format + ": printer '" + info.printer.name + "'.display",
                     "the print needs " + std::to_string(printWidth) + "x" + std::to_string(printHeight) +
                         " pixels but the display has " + std::to_string(canvasWidth_) + "x" +
                         std::to_string(canvasHeight_));
  // The print sits at the display centre, as vat printers expect.
  offsetX_ = int((canvasWidth_ - printWidth) / 2);
  offsetY_ = int((canvasHeight_ - printHeight) / 2);

  createOutputFolder(target_.dir);
  for (std::size_t c = 0; c < options_.channels.size(); ++c) createOutputFolder(channelFolder(c));
  journal_.open(target_.dir / (".openfab-" + options_.format + ".journal"), info, target_.renderKey,
                target_.resume);
  verifyJournaledFiles();
  counts_.assign(options_.channels.size(), 0);
  for (const auto& entry : journal_.entries())
    for (std::size_t c = 0; c < counts_.size(); ++c) counts_[c] += entry["counts"][c].get<std::int64_t>();
}

void MaskStackSink::verifyJournaledFiles() {
  // Masks are written without a disk flush each (it would dominate the
  // time), so after a crash a journaled file may be lost: resume only up to
  // the last slab whose files are all intact.
  std::size_t intact = 0;
  for (const auto& entry : journal_.entries()) {
    bool ok = true;
    for (const auto& f : entry["files"]) {
      std::error_code ec;
      const auto path = target_.dir / f[0].get<std::string>();
      ok = ok && std::filesystem::is_regular_file(path, ec) &&
           crc32Hex(describeFile(target_.dir, path).crc32) == f[2].get<std::string>();
    }
    if (!ok) break;
    ++intact;
  }
  journal_.keepFirst(intact);
}

int MaskStackSink::resumeFromLayer() { return journal_.entries().empty() ? -1 : journal_.nextLayer(); }

void MaskStackSink::encodeLayer(const output::Slice& slice, std::size_t channel, nlohmann::json& fileEntry,
                                std::int64_t& count) const {
  const auto& on = options_.channels[channel].slots;
  const int n = options_.blockPixels;
  const int printWidth = info_.width * n;
  std::int64_t voxels = 0;
  for (std::uint8_t s : slice.slots) voxels += on[s];
  count = voxels;

  output::PngFormat format{canvasWidth_, canvasHeight_, 1, options_.bitDepth};
  std::vector<std::uint8_t> wide(static_cast<std::size_t>(canvasWidth_));
  const auto bytes = output::encodePng(format, [&](int row, std::uint8_t* out) {
    std::fill(wide.begin(), wide.end(), 0);
    const int y = row - offsetY_;
    if (y >= 0 && y < info_.height * n) {
      const std::uint8_t* in = slice.slots.data() + std::size_t(y / n) * info_.width;
      for (int x = 0; x < printWidth; ++x) wide[offsetX_ + x] = on[in[x / n]] ? 255 : 0;
    }
    if (options_.bitDepth == 8) {
      std::copy(wide.begin(), wide.end(), out);
      return;
    }
    // One bit per pixel, most significant bit first (PNG's packing).
    std::fill(out, out + (canvasWidth_ + 7) / 8, 0);
    for (int x = 0; x < canvasWidth_; ++x)
      if (wide[x]) out[x >> 3] |= std::uint8_t(0x80 >> (x & 7));
  });
  const auto name = options_.fileName(info_.jobName, slice.layer);
  writeFileAtomically(channelFolder(channel) / name, bytes, Durable::no);
  fileEntry = {options_.channels[channel].name + "/" + name, bytes.size(), crc32Hex(crc32Of(bytes))};
}

void MaskStackSink::consume(std::span<const output::Slice> slices) {
  std::vector<const output::Slice*> todo;
  for (const auto& s : slices)
    if (s.layer >= journal_.nextLayer()) todo.push_back(&s);
  if (todo.empty()) return;
  const std::size_t channels = options_.channels.size();
  std::vector<nlohmann::json> files(todo.size() * channels);
  std::vector<std::int64_t> counts(todo.size() * channels);
  // Each (layer, channel) is an independent file; results land in fixed
  // slots, so the journal does not depend on thread timing.
  tbb::parallel_for(std::size_t(0), files.size(), [&](std::size_t i) {
    encodeLayer(*todo[i / channels], i % channels, files[i], counts[i]);
  });
  nlohmann::json slabCounts = nlohmann::json::array();
  for (std::size_t c = 0; c < channels; ++c) {
    std::int64_t sum = 0;
    for (std::size_t l = 0; l < todo.size(); ++l) sum += counts[l * channels + c];
    counts_[c] += sum;
    slabCounts.push_back(sum);
  }
  journal_.append({{"lastLayer", todo.back()->layer}, {"files", files}, {"counts", slabCounts}});
}

void MaskStackSink::finish(const output::RenderStats&) { journal_.remove(); }

nlohmann::json MaskStackSink::report() const {
  nlohmann::json files = nlohmann::json::array();
  for (const auto& entry : journal_.entries())
    for (const auto& f : entry["files"])
      files.push_back({{"name", f[0]}, {"bytes", f[1]}, {"crc32", f[2]}});
  nlohmann::json channels = nlohmann::json::array();
  for (std::size_t c = 0; c < options_.channels.size(); ++c)
    channels.push_back({{"name", options_.channels[c].name}, {"voxels", counts_[c]}});
  return {{"format", options_.format},
          {"bitDepth", options_.bitDepth},
          {"blockPixels", options_.blockPixels},
          {"canvas", {canvasWidth_, canvasHeight_}},
          {"channels", channels},
          {"files", files}};
}

}  // namespace openfab::exporter
