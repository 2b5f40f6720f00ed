openfab_add_gtest(test_image SOURCES image_file_test.cpp LIBS openfab_core)
