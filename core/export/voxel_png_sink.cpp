#include "core/export/voxel_png_sink.h"

namespace openfab::exporter {

namespace {
output::PngStackOptions stackOptions(const ExportTarget& target, int digits) {
  output::PngStackOptions o;
  o.directory = target.dir;
  o.digits = digits;
  o.resume = target.resume;
  o.renderKey = target.renderKey;
  return o;
}
}  // namespace

VoxelPngSink::VoxelPngSink(ExportTarget target, int digits)
    : target_(std::move(target)), stack_(stackOptions(target_, digits)) {}

void VoxelPngSink::finish(const output::RenderStats& stats) {
  stack_.finish(stats);
  manifest_ = describeFile(target_.dir, stack_.manifestFile());
}

nlohmann::json VoxelPngSink::report() const {
  // The per-slice files and checksums are in the stack's own manifest.
  nlohmann::json r = {{"format", "voxel-png"}};
  if (manifest_) r["manifest"] = toJson(*manifest_);
  return r;
}

}  // namespace openfab::exporter
