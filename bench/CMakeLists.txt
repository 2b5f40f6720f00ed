# Benchmarks write JSON reports (see bench/README.md); they are never timed
# unit tests.
add_subdirectory(render)
add_subdirectory(gpu)
add_subdirectory(dither)
add_subdirectory(export)
add_subdirectory(openfl)
add_subdirectory(stages)    # Google Benchmark micro-benchmarks of each stage
add_subdirectory(studio)   # Studio edit-to-slice latency (when the Studio is built)
