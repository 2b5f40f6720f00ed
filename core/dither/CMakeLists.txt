# The dither stage (thesis §4.6, §6.1): threshold, Floyd-Steinberg per
# layer, 3D error diffusion, blue-noise ordered dithering, tile dithering,
# quality report.
add_library(openfab_dither STATIC
  ditherer.cpp
  material_channels.cpp
  error_cells.cpp
  layer_diffuser.cpp
  layer_wavefront.cpp
  error_diffusion_ditherer.cpp
  blue_noise_mask.cpp
  blue_noise_ditherer.cpp
  tile_ditherer.cpp
  dither_quality.cpp)
openfab_target_defaults(openfab_dither)
target_link_libraries(openfab_dither PUBLIC openfab_common openfab_engine openfab_tiles nlohmann_json::nlohmann_json
  PRIVATE TBB::tbb)
# The 3x3 sums of the 3D error plane are plain loops over whole rows of
# cells, which GCC vectorizes only at -O3 (plain x86-64 code still).
set_source_files_properties(error_cells.cpp PROPERTIES COMPILE_OPTIONS "-O3")
