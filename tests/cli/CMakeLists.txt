openfab_add_gtest(test_cli SOURCES cli_test.cpp bad_input_test.cpp LIBS openfab_common nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE OPENFAB_CLI="$<TARGET_FILE:openfab>")
add_dependencies(test_cli openfab)
