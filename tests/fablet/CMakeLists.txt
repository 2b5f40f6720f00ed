# The fablet runtime on lavapipe (or the device $OPENFAB_TEST_DEVICE names):
# nearest-surface queries against brute force, fablets as volume stages
# against C++ references, and whole renders of the fablet samples.
openfab_add_gtest(test_fablet
  SOURCES nearest_surface_test.cpp fablet_stage_test.cpp fablet_render_test.cpp displacement_test.cpp
    displaced_nearest_test.cpp patch_geometry_test.cpp gallery_test.cpp distance_band_render_test.cpp
  LIBS openfab_core openfab_fablet embree TBB::tbb)
