#include "core/export/fanout_sink.h"

#include <algorithm>

namespace openfab::exporter {

FanOutSink::FanOutSink(std::vector<output::SliceSink*> sinks)
    : sinks_(std::move(sinks)), firstNeeded_(sinks_.size(), 0), seconds_(sinks_.size(), 0.0) {}

template <typename Call>
void FanOutSink::timed(std::size_t i, Call&& call) {
  const auto start = std::chrono::steady_clock::now();
  call(*sinks_[i]);
  seconds_[i] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void FanOutSink::begin(const output::PrintInfo& info) {
  firstLayer_ = info.firstLayer;
  for (std::size_t i = 0; i < sinks_.size(); ++i) {
    timed(i, [&](output::SliceSink& s) { s.begin(info); });
    const int resume = sinks_[i]->resumeFromLayer();
    firstNeeded_[i] = resume < 0 ? info.firstLayer : resume;
  }
}

int FanOutSink::resumeFromLayer() {
  if (sinks_.empty()) return -1;
  const int earliest = *std::min_element(firstNeeded_.begin(), firstNeeded_.end());
  return earliest == firstLayer_ ? -1 : earliest;
}

void FanOutSink::consume(std::span<const output::Slice> slices) {
  for (std::size_t i = 0; i < sinks_.size(); ++i) {
    // Slices are in increasing layer order: skip the prefix this sink has.
    auto first = std::find_if(slices.begin(), slices.end(),
                              [&](const output::Slice& s) { return s.layer >= firstNeeded_[i]; });
    if (first == slices.end()) continue;
    timed(i, [&](output::SliceSink& s) { s.consume(std::span<const output::Slice>(first, slices.end())); });
  }
}

void FanOutSink::finish(const output::RenderStats& stats) {
  for (std::size_t i = 0; i < sinks_.size(); ++i) timed(i, [&](output::SliceSink& s) { s.finish(stats); });
}

}  // namespace openfab::exporter
