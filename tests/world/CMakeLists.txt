openfab_add_gtest(test_world SOURCES world_file_test.cpp mesh_reader_test.cpp LIBS openfab_core)
