openfab_add_gtest(test_common SOURCES atomic_file_test.cpp checksum_test.cpp LIBS openfab_common)
