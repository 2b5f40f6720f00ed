openfab_add_gtest(test_dither SOURCES
  mixture_fixtures.cpp
  ditherer_test.cpp
  error_diffusion_test.cpp
  layer_wavefront_test.cpp
  blue_noise_test.cpp
  dither_quality_test.cpp
  material_channels_test.cpp
  tile_ditherer_test.cpp
  LIBS openfab_dither)
