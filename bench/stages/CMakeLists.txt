# Google Benchmark micro-benchmarks of the pipeline's stages.
find_package(benchmark REQUIRED)
add_executable(openfab_bench_stages stage_benchmarks.cpp)
openfab_target_defaults(openfab_bench_stages)
target_link_libraries(openfab_bench_stages PRIVATE openfab_core openfab_fablet benchmark::benchmark)
target_compile_definitions(openfab_bench_stages PRIVATE OPENFAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
