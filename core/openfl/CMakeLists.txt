# OpenFL: the fablet language. Front end (lexer, parser, semantic
# analysis), GLSL compute code generation, in-process SPIR-V compilation
# with glslang and validation with SPIRV-Tools, and the fablet cache.
find_package(SPIRV-Tools REQUIRED CONFIG)

include(${CMAKE_CURRENT_LIST_DIR}/sources.cmake)
add_library(openfab_openfl STATIC ${OPENFAB_OPENFL_SOURCES})
openfab_target_defaults(openfab_openfl)
target_link_libraries(openfab_openfl PUBLIC openfab_common nlohmann_json::nlohmann_json
  PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits SPIRV-Tools-static)
