openfab_add_gtest(test_output SOURCES huffman_code_test.cpp run_deflate_test.cpp slot_png_test.cpp
  LIBS openfab_output PNG::PNG ZLIB::ZLIB)
