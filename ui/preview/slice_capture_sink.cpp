#include "ui/preview/slice_capture_sink.h"

namespace openfab::ui {

void SliceCaptureSink::begin(const output::PrintInfo& info) {
  result_.layerCount = info.layerCount;
  result_.width = info.width;
  result_.height = info.height;
  result_.originColumn = info.originVoxel[0];
  result_.originRow = info.originVoxel[1];
  result_.printer = info.printer;
}

void SliceCaptureSink::consume(std::span<const output::Slice> slices) {
  for (const output::Slice& slice : slices)
    if (slice.layer == result_.layer) result_.slots.assign(slice.slots.begin(), slice.slots.end());
}

void SliceCaptureSink::finish(const output::RenderStats& stats) { result_.seconds = stats.wallSeconds; }

}  // namespace openfab::ui
