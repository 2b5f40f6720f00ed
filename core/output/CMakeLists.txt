add_library(openfab_output STATIC
  png_encode.cpp
  png_stack_sink.cpp)
openfab_target_defaults(openfab_output)
target_link_libraries(openfab_output
  PUBLIC openfab_common openfab_world
  PRIVATE PNG::PNG TBB::tbb nlohmann_json::nlohmann_json)
