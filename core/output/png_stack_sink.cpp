#include "core/output/png_stack_sink.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>
#include <tbb/parallel_for.h>

#include "core/common/atomic_file.h"
#include "core/common/checksum.h"
#include "core/common/error.h"
#include "core/output/render_stats_json.h"
#include "core/output/slot_png.h"

namespace openfab::output {
namespace {

std::vector<std::uint8_t> readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

PngStackSink::PngStackSink(PngStackOptions options) : options_(std::move(options)) {}

std::filesystem::path PngStackSink::sliceFile(int layer) const {
  char number[32];
  std::snprintf(number, sizeof number, "%0*d", options_.digits, layer + 1);
  return options_.directory / (info_.jobName + "_" + number + ".png");
}

std::string PngStackSink::journalHeader() const {
  return nlohmann::json{{"openfab_journal", 1},
                        {"key", options_.renderKey},
                        {"job", info_.jobName},
                        {"width", info_.width},
                        {"height", info_.height},
                        {"layers", info_.layerCount},
                        {"first", info_.firstLayer},
                        {"last", info_.lastLayer}}
      .dump();
}

void PngStackSink::removeStaleOutputs() const {
  // Only files this sink would write: <job>_<digits>.png, the manifest and
  // the journal. Anything else in the folder is the user's and stays.
  const std::regex slice(info_.jobName + "_[0-9]+\\.png");
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(options_.directory, ec)) {
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, slice)) std::filesystem::remove(entry.path(), ec);
  }
  std::filesystem::remove(manifestFile(), ec);
  std::filesystem::remove(journalFile(), ec);
  std::filesystem::remove(supportMapFile(), ec);
}

void PngStackSink::readJournal() {
  std::ifstream in(journalFile());
  std::string line;
  if (!std::getline(in, line) || line != journalHeader()) return;  // another render's journal
  std::vector<Done> entries;
  while (std::getline(in, line)) {
    // A torn last line (crash mid-append) is simply not trusted.
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.contains("layer") || !j.contains("crc32") || !j.contains("counts")) continue;
    entries.push_back({j["layer"].get<int>(), j["crc32"].get<std::string>(), j["counts"].get<std::vector<std::int64_t>>()});
  }
  std::sort(entries.begin(), entries.end(), [](const Done& a, const Done& b) { return a.layer < b.layer; });
  int expect = info_.firstLayer;
  for (const Done& d : entries) {
    if (d.layer < expect) continue;
    if (d.layer != expect) break;
    const auto bytes = readFile(sliceFile(d.layer));
    if (bytes.empty() || crc32Hex(crc32Of(bytes)) != d.crc) break;
    done_.push_back(d);
    ++expect;
  }
  resumeLayer_ = expect;
}

void PngStackSink::begin(const PrintInfo& info) {
  info_ = info;
  if (info.width > kMaxPngDimension || info.height > kMaxPngDimension)
    throw InputError(options_.directory.string(), "slices of " + std::to_string(info.width) + " x " +
                                                      std::to_string(info.height) + " exceed the PNG limit of " +
                                                      std::to_string(kMaxPngDimension) + " pixels per side");
  std::error_code ec;
  std::filesystem::create_directories(options_.directory, ec);
  if (ec || !std::filesystem::is_directory(options_.directory))
    throw InputError(options_.directory.string(), "cannot create output folder: " + ec.message());

  palette_.assign(info.printer.materials.size() + 1, {0, 0, 0});
  for (std::size_t i = 0; i < info.printer.materials.size(); ++i) {
    const auto& c = info.printer.materials[i].color;
    // Black means "no material" in a slice, so a black material is written
    // as (1, 1, 1) to stay distinguishable.
    palette_[i + 1] = (c.r | c.g | c.b) ? std::array<std::uint8_t, 3>{c.r, c.g, c.b} : std::array<std::uint8_t, 3>{1, 1, 1};
  }

  done_.clear();
  resumeLayer_ = -1;
  if (options_.resume && std::filesystem::exists(journalFile())) readJournal();
  std::error_code removeEc;
  std::filesystem::remove(manifestFile(), removeEc);
  if (resumeLayer_ < 0) removeStaleOutputs();
  // Rewrite the journal with only the entries that were verified.
  std::string journal = journalHeader() + "\n";
  for (const Done& d : done_)
    journal += nlohmann::json{{"layer", d.layer}, {"crc32", d.crc}, {"counts", d.counts}}.dump() + "\n";
  writeFileAtomically(journalFile(), journal, Durable::no);
}

void PngStackSink::writeSupportMap() {
  supportCrc_.clear();
  if (info_.supportHeights.empty()) return;
  // 16-bit height map: the number of layers of material in each column's
  // shadow (top layer + 1), 0 where nothing is above the plate.
  PngFormat format{info_.width, info_.height, 1, 16, options_.compression};
  const auto bytes = encodePng(format, [&](int row, std::uint8_t* out) {
    const std::uint16_t* heights = info_.supportHeights.data() + std::size_t(row) * info_.width;
    for (int x = 0; x < info_.width; ++x) {
      const std::uint16_t v = heights[x];
      out[2 * x] = static_cast<std::uint8_t>(v >> 8);
      out[2 * x + 1] = static_cast<std::uint8_t>(v & 0xff);
    }
  });
  supportCrc_ = crc32Hex(crc32Of(bytes));
  writeFileAtomically(supportMapFile(), bytes, Durable::no);
}

void PngStackSink::consume(std::span<const Slice> slices) {
  std::vector<Done> results(slices.size());
  const std::size_t slots = palette_.size();
  tbb::parallel_for(std::size_t(0), slices.size(), [&](std::size_t i) {
    const Slice& s = slices[i];
    Done& d = results[i];
    d.layer = s.layer;
    d.counts.assign(slots, 0);
    const auto bytes = encodeSlotPng({info_.width, info_.height, s.slots}, palette_, d.counts);
    d.crc = crc32Hex(crc32Of(bytes));
    writeFileAtomically(sliceFile(s.layer), bytes, Durable::no);
  }, tbb::simple_partitioner());
  std::string lines;
  for (const Done& d : results) {
    lines += (lines.empty() ? "" : "\n") +
             nlohmann::json{{"layer", d.layer}, {"crc32", d.crc}, {"counts", d.counts}}.dump();
    done_.push_back(d);
  }
  if (!lines.empty()) appendLine(journalFile(), lines, Durable::no);
}

void PngStackSink::finish(const RenderStats& stats) {
  // Written last rather than first: at 12 inches its encoding would hold
  // up the first slice by a quarter of a second.
  writeSupportMap();
  nlohmann::json m;
  m["format"] = "openfab-png-stack";
  m["version"] = 1;
  m["job"] = info_.jobName;
  const auto& p = info_.printer;
  m["printer"] = {{"name", p.name},
                  {"resolution_dpi", {p.dpiX, p.dpiY}},
                  {"layer_thickness_mm", p.layerThicknessMm},
                  {"build_volume_mm", p.buildVolumeMm}};
  m["slice"] = {{"width", info_.width},
                {"height", info_.height},
                {"origin_voxel", {info_.originVoxel[0], info_.originVoxel[1], info_.originVoxel[2]}},
                {"voxel_size_mm", {p.voxelSizeMm(0), p.voxelSizeMm(1), p.voxelSizeMm(2)}},
                {"naming", info_.jobName + "_" + std::string(options_.digits, '#') + ".png, numbered from 1"}};
  m["layers"] = {{"count", info_.layerCount}, {"first", info_.firstLayer + 1}, {"last", info_.lastLayer + 1}};
  std::vector<std::int64_t> totals(palette_.size(), 0);
  nlohmann::json files = nlohmann::json::array();
  for (const Done& d : done_) {
    for (std::size_t s = 0; s < totals.size() && s < d.counts.size(); ++s) totals[s] += d.counts[s];
    files.push_back({{"name", sliceFile(d.layer).filename().string()}, {"layer", d.layer + 1}, {"crc32", d.crc}});
  }
  m["void_voxels"] = totals[0];
  for (std::size_t s = 1; s < palette_.size(); ++s) {
    const auto& mat = p.materials[s - 1];
    m["materials"].push_back({{"slot", s},
                              {"id", mat.id},
                              {"name", mat.name},
                              {"rgb", {palette_[s][0], palette_[s][1], palette_[s][2]}},
                              {"voxels", totals[s]}});
  }
  m["slice_count"] = done_.size();
  if (!supportCrc_.empty())
    m["support_map"] = {{"name", supportMapFile().filename().string()},
                        {"crc32", supportCrc_},
                        {"meaning", "16-bit gray: layers up to the highest populated voxel of each column"}};
  m["files"] = files;
  m["stats"] = toJson(stats);
  if (!stats.ditherQuality.is_null()) m["dither_quality"] = stats.ditherQuality;
  writeFileAtomically(manifestFile(), m.dump(2) + "\n", Durable::yes);
  std::error_code ec;
  std::filesystem::remove(journalFile(), ec);
}

}  // namespace openfab::output
