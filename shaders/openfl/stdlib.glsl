// OpenFL standard library: everything a generated fablet shader may call.
// API reference: shaders/README.md. Textures need a storage buffer binding,
// so texture.glsl is only pulled in when the includer names one.
#ifndef OFL_STDLIB_GLSL
#define OFL_STDLIB_GLSL

#include "math.glsl"
#include "hash.glsl"
#include "noise.glsl"
#include "ramp.glsl"
#include "mixture.glsl"
#include "feature_field.glsl"
#ifdef OFL_TEXTURE_BINDING
#include "texture.glsl"
#endif

#endif
