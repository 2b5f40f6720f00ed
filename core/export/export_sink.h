#pragma once
// What every exporter shares: a SliceSink that writes into a folder of the
// export, can resume a previous run there, and reports what it wrote for
// the export manifest.
#include <cstdint>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "core/output/slice_sink.h"

namespace openfab::exporter {

// Where an exporter writes: `dir` is created if missing; file names start
// with `stem` (the job name). With `resume`, a previous run's completed
// layers found in `dir` are kept and not written again.
struct ExportTarget {
  std::filesystem::path dir;
  bool resume = false;
  // Identifies what is rendered (world, profile, options): a previous run
  // under another key is never resumed from.
  std::string renderKey;
};

// A file an exporter wrote, as listed in the manifest.
struct WrittenFile {
  std::string name;  // relative to the export folder
  std::uint64_t bytes = 0;
  std::uint32_t crc32 = 0;
};
nlohmann::json toJson(const WrittenFile& file);
// Size and CRC-32 of a file already on disk (read back in chunks).
WrittenFile describeFile(const std::filesystem::path& root, const std::filesystem::path& file);

class ExportSink : public output::SliceSink {
 public:
  // The sink's section of the manifest (format, files, counts); valid after
  // finish().
  virtual nlohmann::json report() const = 0;
};

// Creates `dir` (and parents); throws InputError naming it if impossible.
void createOutputFolder(const std::filesystem::path& dir);

}  // namespace openfab::exporter
