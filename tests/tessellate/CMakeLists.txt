openfab_add_gtest(test_tessellate
  SOURCES micro_triangulation_test.cpp crack_free_test.cpp patch_path_test.cpp patterns_per_thread_test.cpp
    displacement_memo_test.cpp
  LIBS openfab_core)
