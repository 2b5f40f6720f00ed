# OpenFL compile time and the compiled Marble fablet's volume phase on the
# Vulkan device (lavapipe in CI): throughput and time to the first slab.
add_executable(openfab_bench_openfl openfl_bench.cpp)
openfab_target_defaults(openfab_bench_openfl)
target_link_libraries(openfab_bench_openfl PRIVATE openfab_openfl openfab_gpu CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(openfab_bench_openfl PRIVATE OPENFAB_SAMPLES="${PROJECT_SOURCE_DIR}/samples")
