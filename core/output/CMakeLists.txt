add_library(openfab_output STATIC
  huffman_code.cpp
  png_encode.cpp
  png_stack_sink.cpp
  run_deflate.cpp
  slot_png.cpp)
openfab_target_defaults(openfab_output)
target_link_libraries(openfab_output
  PUBLIC openfab_common openfab_world
  PRIVATE PNG::PNG TBB::tbb nlohmann_json::nlohmann_json)
