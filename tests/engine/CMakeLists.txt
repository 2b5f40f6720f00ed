openfab_add_gtest(test_engine
  SOURCES mixture_grid_test.cpp voxel_frame_test.cpp fixed_mesh_test.cpp voxel_volume_test.cpp shared_face_test.cpp priority_test.cpp memory_budget_test.cpp determinism_test.cpp support_test.cpp
  LIBS openfab_core)
