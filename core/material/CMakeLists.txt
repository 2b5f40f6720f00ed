# Material property fields (paper §3.2): control features with core and
# boundary radii, transition functions and the regulated sum h(sum g).
add_library(openfab_material STATIC
  transition.cpp
  control_feature.cpp
  property_field.cpp
  property_field_json.cpp
  graded_material_stage.cpp
  standard_stages.cpp)
openfab_target_defaults(openfab_material)
target_link_libraries(openfab_material
  PUBLIC openfab_common openfab_engine glm::glm nlohmann_json::nlohmann_json TBB::tbb
  PRIVATE openfab_world)
