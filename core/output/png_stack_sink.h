#pragma once
// The first output backend: one RGB PNG per layer, written as soon as its
// slab is done, plus manifest.json when the print is complete.
//
// Files appear atomically (temporary name, then rename). A journal of
// completed slices lets --resume continue after the last slice whose file
// is present with the checksum the journal recorded; manifest.json is only
// written at the very end, so a folder without it is an unfinished render.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/output/png_encode.h"
#include "core/output/slice_sink.h"

namespace openfab::output {

struct PngStackOptions {
  std::filesystem::path directory;
  int digits = 5;          // <stem>_00001.png
  int compression = 1;     // zlib level of the support map (slices: slot_png.h)
  bool resume = false;
  // Identifies the render configuration; a journal written under another
  // key is not resumed from.
  std::string renderKey;
};

class PngStackSink final : public SliceSink {
 public:
  explicit PngStackSink(PngStackOptions options);

  void begin(const PrintInfo& info) override;
  int resumeFromLayer() override { return resumeLayer_; }
  void consume(std::span<const Slice> slices) override;
  void finish(const RenderStats& stats) override;

  std::filesystem::path sliceFile(int layer) const;
  std::filesystem::path manifestFile() const { return options_.directory / "manifest.json"; }
  std::filesystem::path supportMapFile() const { return options_.directory / (info_.jobName + "_support.png"); }
  std::filesystem::path journalFile() const { return options_.directory / ".openfab-journal.jsonl"; }

 private:
  struct Done {
    int layer;
    std::string crc;
    std::vector<std::int64_t> counts;  // per palette slot
  };
  void removeStaleOutputs() const;
  void writeSupportMap();
  void readJournal();
  std::string journalHeader() const;

  PngStackOptions options_;
  PrintInfo info_;
  std::vector<std::array<std::uint8_t, 3>> palette_;  // slot -> RGB
  std::vector<Done> done_;
  int resumeLayer_ = -1;
  std::string supportCrc_;
};

}  // namespace openfab::output
