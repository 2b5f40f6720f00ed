// OpenFL runtime convention for compute kernels run by core/gpu/device.h.
// The runtime sets the workgroup size through specialisation constant 0 and
// splits big dispatches into chunks under the device limits; per-element
// buffers are bound per chunk, so index them with ofl_dispatch_local() and
// use ofl_dispatch_element() for the element's global number.
// Kernels wanting more push constants define OFL_DISPATCH_PUSH_FIELDS
// (e.g. `float time; uint seed;`) before including this file.
#ifndef OFL_DISPATCH_GLSL
#define OFL_DISPATCH_GLSL

#ifndef OFL_DISPATCH_PUSH_FIELDS
#define OFL_DISPATCH_PUSH_FIELDS
#endif

layout(local_size_x_id = 0) in;

layout(push_constant) uniform OflDispatch {
  uint base;   // global index of this chunk's first element
  uint count;  // elements in this chunk
  OFL_DISPATCH_PUSH_FIELDS
} ofl_dispatch;

uint ofl_dispatch_local() { return gl_GlobalInvocationID.x; }
uint ofl_dispatch_element() { return ofl_dispatch.base + gl_GlobalInvocationID.x; }
// The last workgroup of a chunk may run past its end.
bool ofl_dispatch_active() { return gl_GlobalInvocationID.x < ofl_dispatch.count; }

#endif
