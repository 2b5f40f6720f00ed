# openfab_gpu_reference: CPU twins of the OpenFL standard library (noise,
# ramps, textures, feature fields). No Vulkan, so any module may use them.
add_library(openfab_gpu_reference STATIC
  reference/feature_field.cpp
  reference/noise.cpp
  reference/ramp.cpp
  reference/texture.cpp)
openfab_target_defaults(openfab_gpu_reference)
target_link_libraries(openfab_gpu_reference PUBLIC glm::glm openfab_common)

# openfab_gpu: the Vulkan 1.3 compute runtime and in-process GLSL compiler.
add_library(openfab_gpu STATIC
  buffer.cpp
  compute_pipeline.cpp
  device.cpp
  device_info.cpp
  dispatch_plan.cpp
  glsl_compiler.cpp
  gpu_error.cpp
  instance.cpp
  texture_pyramid.cpp)
openfab_target_defaults(openfab_gpu)
target_link_libraries(openfab_gpu
  PUBLIC Vulkan::Vulkan openfab_common openfab_gpu_reference
  PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
target_compile_definitions(openfab_gpu PRIVATE OPENFAB_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
