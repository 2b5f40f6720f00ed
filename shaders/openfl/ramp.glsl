// OpenFL standard library: ramps. Two-edge ramps, and value / colour ramps
// with up to OFL_RAMP_MAX_STOPS stops (fixed-size arrays, because GLSL has
// no unsized array parameters; the compiler pads unused stops).
// Mirrored in C++ by core/gpu/reference/ramp.h.
#ifndef OFL_RAMP_GLSL
#define OFL_RAMP_GLSL

#include "math.glsl"

const int OFL_RAMP_MAX_STOPS = 16;
const int OFL_RAMP_STEP = 0;
const int OFL_RAMP_LINEAR = 1;
const int OFL_RAMP_SMOOTH = 2;

float ofl_ramp_linear(float x, float edge0, float edge1) { return ofl_linearstep(edge0, edge1, x); }

float ofl_ramp_smooth(float x, float edge0, float edge1) {
  float t = ofl_linearstep(edge0, edge1, x);
  return t * t * (3.0 - 2.0 * t);
}

// Finds the stop `lo` at or below x and returns the weight of stop lo + 1
// (0 outside the stops, so the end stops extend as constants).
float oflp_ramp_weight(float x, float positions[OFL_RAMP_MAX_STOPS], int count, int interpolation,
                       out int lo) {
  int n = clamp(count, 1, OFL_RAMP_MAX_STOPS);
  lo = 0;
  if (x <= positions[0]) return 0.0;
  lo = n - 1;
  for (int i = 0; i + 1 < n; ++i) {
    if (x < positions[i + 1]) {
      lo = i;
      break;
    }
  }
  if (lo == n - 1 || interpolation == OFL_RAMP_STEP) return 0.0;
  if (interpolation == OFL_RAMP_SMOOTH) return ofl_ramp_smooth(x, positions[lo], positions[lo + 1]);
  return ofl_ramp_linear(x, positions[lo], positions[lo + 1]);
}

float ofl_value_ramp(float x, float positions[OFL_RAMP_MAX_STOPS], float values[OFL_RAMP_MAX_STOPS],
                     int count, int interpolation) {
  int lo;
  float w = oflp_ramp_weight(x, positions, count, interpolation, lo);
  // Unused padding stops are never read, even with weight 0 (they may hold inf).
  return w == 0.0 ? values[lo] : mix(values[lo], values[lo + 1], w);
}

vec4 ofl_color_ramp(float x, float positions[OFL_RAMP_MAX_STOPS], vec4 colors[OFL_RAMP_MAX_STOPS],
                    int count, int interpolation) {
  int lo;
  float w = oflp_ramp_weight(x, positions, count, interpolation, lo);
  return w == 0.0 ? colors[lo] : mix(colors[lo], colors[lo + 1], w);
}

#endif
