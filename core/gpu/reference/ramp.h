#pragma once
// C++ reference of shaders/openfl/ramp.glsl: two-edge ramps and N-stop
// value / colour ramps.
#include <span>

#include <glm/glm.hpp>

namespace openfab::gpu::reference {

inline constexpr int kRampMaxStops = 16;

// Values match the GLSL OFL_RAMP_* constants.
enum class RampInterpolation : int { Step = 0, Linear = 1, Smooth = 2 };

float rampLinear(float x, float edge0, float edge1);
float rampSmooth(float x, float edge0, float edge1);

// `positions` ascending, 1..kRampMaxStops stops (InputError otherwise), the
// same count as `values` / `colors`. Outside the stops the end values hold.
float valueRamp(float x, std::span<const float> positions, std::span<const float> values,
                RampInterpolation interpolation);
glm::vec4 colorRamp(float x, std::span<const float> positions, std::span<const glm::vec4> colors,
                    RampInterpolation interpolation);

}  // namespace openfab::gpu::reference
