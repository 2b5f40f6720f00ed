#pragma once
// The voxel-print RGB slice stack is the lead's output::PngStackSink (one
// 8-bit RGB PNG per layer, black = void, a black material as (1,1,1), its
// own manifest and resume journal), configured from the printer profile;
// this adapter only adds the export manifest's report.
#include "core/export/export_sink.h"
#include "core/output/png_stack_sink.h"

namespace openfab::exporter {

class VoxelPngSink final : public ExportSink {
 public:
  VoxelPngSink(ExportTarget target, int digits);

  void begin(const output::PrintInfo& info) override { stack_.begin(info); }
  int resumeFromLayer() override { return stack_.resumeFromLayer(); }
  void consume(std::span<const output::Slice> slices) override { stack_.consume(slices); }
  void finish(const output::RenderStats& stats) override;
  nlohmann::json report() const override;

 private:
  ExportTarget target_;
  output::PngStackSink stack_;
  std::optional<WrittenFile> manifest_;
};

}  // namespace openfab::exporter
