#pragma once
// Feeds one stream of slabs to several sinks, so a single render writes
// every format a printer profile asks for. Each sink only receives the
// layers it still needs: after --resume the sinks may have stopped at
// different layers, and the render restarts at the earliest of them.
#include <chrono>
#include <vector>

#include "core/output/slice_sink.h"

namespace openfab::exporter {

class FanOutSink final : public output::SliceSink {
 public:
  explicit FanOutSink(std::vector<output::SliceSink*> sinks);

  void begin(const output::PrintInfo& info) override;
  // The earliest layer any sink needs; -1 if one needs the whole print.
  int resumeFromLayer() override;
  void consume(std::span<const output::Slice> slices) override;
  void finish(const output::RenderStats& stats) override;

  // Seconds each sink spent in begin/consume/finish (manifest timings).
  const std::vector<double>& sinkSeconds() const { return seconds_; }

 private:
  template <typename Call>
  void timed(std::size_t i, Call&& call);

  std::vector<output::SliceSink*> sinks_;
  int firstLayer_ = 0;
  std::vector<int> firstNeeded_;  // per sink: first layer it has not written
  std::vector<double> seconds_;
};

}  // namespace openfab::exporter
