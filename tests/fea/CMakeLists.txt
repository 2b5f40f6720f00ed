openfab_add_gtest(test_fea SOURCES tensile_test_test.cpp LIBS openfab_fea)
