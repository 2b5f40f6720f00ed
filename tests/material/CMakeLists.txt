openfab_add_gtest(test_material SOURCES property_field_test.cpp property_field_json_test.cpp
  graded_material_stage_test.cpp
  LIBS openfab_material)
