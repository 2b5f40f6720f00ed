#pragma once
// Everything `openfab export` (and the Studio's one-click export) writes for
// a printer profile, as one SliceSink for the engine: the formats the
// profile names, each in its own folder under the output folder, plus
// export-manifest.json (profile, voxel counts, files with checksums,
// timings) written last, so a folder without it is an unfinished export.
#include <memory>
#include <optional>

#include "core/export/fanout_sink.h"
#include "core/export/printer_profile.h"
#include "core/export/support_map_sink.h"
#include "core/export/voxel_count_sink.h"

namespace openfab::exporter {

struct PrinterExportOptions {
  std::filesystem::path outputDir;
  bool resume = false;
  std::string renderKey;  // see ExportTarget
  std::optional<SupportHeightMap> supportHeightMap;  // from the support stage, if any
};

class PrinterExport final : public output::SliceSink {
 public:
  PrinterExport(PrinterProfile profile, PrinterExportOptions options);
  ~PrinterExport() override;

  void begin(const output::PrintInfo& info) override;
  int resumeFromLayer() override { return fanOut_->resumeFromLayer(); }
  void consume(std::span<const output::Slice> slices) override { fanOut_->consume(slices); }
  void finish(const output::RenderStats& stats) override;

  std::filesystem::path manifestFile() const { return options_.outputDir / "export-manifest.json"; }
  // Folder of a format's files (e.g. "meshes", "mask-projection").
  std::filesystem::path formatFolder(const std::string& format) const { return options_.outputDir / format; }

 private:
  PrinterProfile profile_;
  PrinterExportOptions options_;
  output::PrintInfo info_;
  std::vector<std::unique_ptr<ExportSink>> sinks_;
  VoxelCountSink* counts_ = nullptr;
  std::unique_ptr<FanOutSink> fanOut_;
};

}  // namespace openfab::exporter
