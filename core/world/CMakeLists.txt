add_library(openfab_world STATIC
  printer.cpp
  fab_world.cpp
  json_fields.cpp
  transform.cpp
  shape_attributes.cpp
  input_fingerprint.cpp
  world_file.cpp)
openfab_target_defaults(openfab_world)
target_link_libraries(openfab_world
  PUBLIC openfab_common openfab_geometry nlohmann_json::nlohmann_json glm::glm
  PRIVATE openfab_image)
