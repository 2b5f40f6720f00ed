# Volume-phase throughput of a Perlin marble kernel on the Vulkan device,
# glslang compile time and time to the first slab; writes JSON.
add_executable(openfab_bench_volume_phase volume_phase_bench.cpp)
openfab_target_defaults(openfab_bench_volume_phase)
target_link_libraries(openfab_bench_volume_phase PRIVATE openfab_gpu nlohmann_json::nlohmann_json)
