#pragma once
// The preview's output sink: keeps the single layer the engine renders for
// the slice view instead of writing files.
#include "core/output/slice_sink.h"
#include "ui/preview/slice_result.h"

namespace openfab::ui {

class SliceCaptureSink final : public output::SliceSink {
 public:
  explicit SliceCaptureSink(SliceResult& result) : result_(result) {}
  void begin(const output::PrintInfo& info) override;
  void consume(std::span<const output::Slice> slices) override;
  void finish(const output::RenderStats& stats) override;

 private:
  SliceResult& result_;
};

}  // namespace openfab::ui
