# Pure tests of the runtime's arithmetic and the C++ reference: no Vulkan.
openfab_add_gtest(openfab_gpu_tests
  SOURCES dispatch_plan_test.cpp device_selection_test.cpp texture_pyramid_test.cpp
          noise_reference_test.cpp ramp_reference_test.cpp feature_field_reference_test.cpp
          texture_bounds_reference_test.cpp
  LIBS openfab_gpu)

# Tests that run kernels on a Vulkan device (lavapipe in CI; OPENFAB_TEST_DEVICE
# selects another, as --device would).
openfab_add_gtest(openfab_gpu_vulkan_tests
  SOURCES gpu_harness.cpp runtime_test.cpp stdlib_equivalence_test.cpp texture_equivalence_test.cpp
          mixture_test.cpp devices_command_test.cpp ${PROJECT_SOURCE_DIR}/app/openfab/devices_command.cpp
  LIBS openfab_gpu CLI11::CLI11)
