#pragma once
// RenderStats as the JSON object every manifest carries.
#include <nlohmann/json.hpp>

#include "core/output/slice_sink.h"

namespace openfab::output {

// Timings and memory; the dither quality report has its own manifest key.
inline nlohmann::json toJson(const RenderStats& stats) {
  return {{"voxels", stats.voxelsProcessed},
          {"wall_seconds", stats.wallSeconds},
          {"first_slice_seconds", stats.firstSliceSeconds},
          {"peak_engine_bytes", stats.peakEngineBytes},
          {"peak_resident_bytes", stats.peakResidentBytes},
          {"threads", stats.threads},
          {"open_rows", stats.openRows},
          {"clamped_displacements", stats.clampedDisplacements}};
}

}  // namespace openfab::output
