# Studio latencies (issue 7): edit to slice, and far slider jumps; small
# mains writing JSON.
if(NOT OPENFAB_BUILD_STUDIO)
  return()
endif()
include(${PROJECT_SOURCE_DIR}/ui/studio_dependencies.cmake)
add_executable(openfab_bench_studio edit_to_slice_bench.cpp)
openfab_target_defaults(openfab_bench_studio)
target_link_libraries(openfab_bench_studio PRIVATE openfab_ui nlohmann_json::nlohmann_json)
target_compile_definitions(openfab_bench_studio PRIVATE OPENFAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(openfab_bench_studio_jump slice_jump_bench.cpp)
openfab_target_defaults(openfab_bench_studio_jump)
target_link_libraries(openfab_bench_studio_jump PRIVATE openfab_ui nlohmann_json::nlohmann_json)
target_compile_definitions(openfab_bench_studio_jump PRIVATE OPENFAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
