# Digital material design (paper §4-7): N-level tile pattern libraries,
# tile dithering with Floyd-Steinberg and tensile error diffusion, mask
# images for mask-projection SL, the tensile-bar evaluation and its plots.
add_library(openfab_tiles STATIC
  tile_pattern.cpp
  tile_library.cpp
  tile_chooser.cpp
  tile_dither.cpp
  tensile_bar_evaluation.cpp
  mask_images.cpp
  line_plot.cpp)
openfab_target_defaults(openfab_tiles)
target_link_libraries(openfab_tiles
  PUBLIC openfab_common openfab_fea nlohmann_json::nlohmann_json
  PRIVATE openfab_world openfab_output openfab_image TBB::tbb)
