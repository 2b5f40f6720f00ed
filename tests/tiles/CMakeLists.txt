openfab_add_gtest(test_tiles SOURCES tile_pattern_test.cpp tile_library_test.cpp tile_dither_test.cpp
  mask_images_test.cpp tile_print_test.cpp
  LIBS openfab_tiles openfab_material openfab_engine OpenImageIO::OpenImageIO)
