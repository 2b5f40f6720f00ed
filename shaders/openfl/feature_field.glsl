// OpenFL standard library: feature fields of the digital-material-design
// paper (§3, eq. 3-4). A control feature (point, axis, plane, segment)
// attracts material 1: its influence g(d) is 1 in the core, falls to 0 over
// the boundary band by a transition function, and the influences of several
// features add up, regulated to [0, 1].
// Mirrored in C++ by core/gpu/reference/feature_field.h.
#ifndef OFL_FEATURE_FIELD_GLSL
#define OFL_FEATURE_FIELD_GLSL

const int OFL_FEATURE_POINT = 0;
const int OFL_FEATURE_AXIS = 1;
const int OFL_FEATURE_PLANE = 2;
const int OFL_FEATURE_SEGMENT = 3;
const int OFL_TRANSITION_LINEAR = 0;
const int OFL_TRANSITION_EXPONENTIAL = 1;
const int OFL_TRANSITION_SMOOTHSTEP = 2;
const int OFL_MAX_FEATURES = 16;
// Decay rate of the exponential transition over the boundary band: the
// paper leaves it open; 4 gives the fast-then-slow fall of its Figure 4.
const float OFLP_EXPONENTIAL_RATE = 4.0;

float ofl_distance_point(vec3 p, vec3 point) { return length(p - point); }

float ofl_distance_axis(vec3 p, vec3 origin, vec3 direction) {
  vec3 u = normalize(direction);
  vec3 d = p - origin;
  return length(d - dot(d, u) * u);
}

float ofl_distance_plane(vec3 p, vec3 origin, vec3 normal) {
  return abs(dot(p - origin, normalize(normal)));
}

float ofl_distance_segment(vec3 p, vec3 a, vec3 b) {
  vec3 ab = b - a;
  float len2 = dot(ab, ab);
  float t = len2 > 0.0 ? clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return length(p - (a + t * ab));
}

float ofl_feature_transition(float d, float coreRadius, float boundaryRadius, int transition) {
  if (d <= coreRadius) return 1.0;
  if (d >= coreRadius + boundaryRadius) return 0.0;
  float t = (d - coreRadius) / boundaryRadius;
  if (transition == OFL_TRANSITION_EXPONENTIAL) {
    float end = exp(-OFLP_EXPONENTIAL_RATE);
    return (exp(-OFLP_EXPONENTIAL_RATE * t) - end) / (1.0 - end);
  }
  if (transition == OFL_TRANSITION_SMOOTHSTEP) return 1.0 - t * t * (3.0 - 2.0 * t);
  return 1.0 - t;
}

struct OflFeature {
  int kind;
  vec3 a;
  vec3 b;
  float coreRadius;
  float boundaryRadius;
  int transition;
};

float ofl_feature_distance(OflFeature f, vec3 p) {
  if (f.kind == OFL_FEATURE_AXIS) return ofl_distance_axis(p, f.a, f.b);
  if (f.kind == OFL_FEATURE_PLANE) return ofl_distance_plane(p, f.a, f.b);
  if (f.kind == OFL_FEATURE_SEGMENT) return ofl_distance_segment(p, f.a, f.b);
  return ofl_distance_point(p, f.a);
}

float ofl_feature_influence(OflFeature f, vec3 p) {
  return ofl_feature_transition(ofl_feature_distance(f, p), f.coreRadius, f.boundaryRadius, f.transition);
}

// Paper eq. 4: f(u_p) = h(sum_i g(u_p,i)), h clamping to [0, 1].
float ofl_feature_composition(OflFeature features[OFL_MAX_FEATURES], int count, vec3 p) {
  float sum = 0.0;
  int n = clamp(count, 0, OFL_MAX_FEATURES);
  for (int i = 0; i < n; ++i) sum += ofl_feature_influence(features[i], p);
  return clamp(sum, 0.0, 1.0);
}

#endif
