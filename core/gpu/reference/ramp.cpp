#include "core/gpu/reference/ramp.h"

#include <string>

#include "core/common/error.h"
#include "core/gpu/reference/math.h"

namespace openfab::gpu::reference {
namespace {

// Finds the stop `lo` at or below x and returns the weight of stop lo + 1,
// exactly as oflp_ramp_weight in the GLSL.
float rampWeight(float x, std::span<const float> positions, std::size_t valueCount,
                 RampInterpolation interpolation, int& lo) {
  if (positions.empty() || positions.size() > std::size_t(kRampMaxStops) || positions.size() != valueCount)
    throw InputError("ramp", "needs 1.." + std::to_string(kRampMaxStops) + " stops with one value each, got " +
                                 std::to_string(positions.size()) + " positions and " +
                                 std::to_string(valueCount) + " values");
  int n = int(positions.size());
  lo = 0;
  if (x <= positions[0]) return 0.0f;
  lo = n - 1;
  for (int i = 0; i + 1 < n; ++i) {
    if (x < positions[i + 1]) {
      lo = i;
      break;
    }
  }
  if (lo == n - 1 || interpolation == RampInterpolation::Step) return 0.0f;
  if (interpolation == RampInterpolation::Smooth) return rampSmooth(x, positions[lo], positions[lo + 1]);
  return rampLinear(x, positions[lo], positions[lo + 1]);
}

template <class T>
T sampleRamp(float x, std::span<const float> positions, std::span<const T> values,
             RampInterpolation interpolation) {
  int lo = 0;
  float w = rampWeight(x, positions, values.size(), interpolation, lo);
  return w == 0.0f ? values[lo] : glm::mix(values[lo], values[lo + 1], w);
}

}  // namespace

float rampLinear(float x, float edge0, float edge1) { return linearstep(edge0, edge1, x); }

float rampSmooth(float x, float edge0, float edge1) {
  float t = linearstep(edge0, edge1, x);
  return t * t * (3.0f - 2.0f * t);
}

float valueRamp(float x, std::span<const float> positions, std::span<const float> values,
                RampInterpolation interpolation) {
  return sampleRamp(x, positions, values, interpolation);
}

glm::vec4 colorRamp(float x, std::span<const float> positions, std::span<const glm::vec4> colors,
                    RampInterpolation interpolation) {
  return sampleRamp(x, positions, colors, interpolation);
}

}  // namespace openfab::gpu::reference
