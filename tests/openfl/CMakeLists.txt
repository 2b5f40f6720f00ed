openfab_add_gtest(test_openfl
  SOURCES lexer_test.cpp parser_test.cpp negative_compile_test.cpp compile_test.cpp
          fablet_cache_test.cpp uniform_binder_test.cpp stdlib_catalog_test.cpp distance_band_test.cpp
          surface_copies_test.cpp
  LIBS openfab_openfl)

# Runs compiled fablets on the GPU runtime (lavapipe in CI).
openfab_add_gtest(test_openfl_vulkan
  SOURCES lavapipe_test.cpp
  LIBS openfab_openfl openfab_gpu glm::glm)

# The front-end fuzzer is built by clang in its own project (tests/fuzz)
# and run by CTest for 30 s: new inputs go to a scratch corpus in the build
# tree, seeded with the sample fablets.
find_program(OPENFAB_CLANGXX clang++)
include(CMakeDependentOption)
cmake_dependent_option(OPENFAB_BUILD_FUZZ "Build the OpenFL fuzzer with clang and run it in CTest" ON
  "OPENFAB_CLANGXX" OFF)
if(OPENFAB_BUILD_FUZZ)
  include(ExternalProject)
  set(fuzz_dir ${CMAKE_CURRENT_BINARY_DIR}/fuzz)
  set(fuzz_launcher "")
  if(CMAKE_CXX_COMPILER_LAUNCHER)
    set(fuzz_launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
  endif()
  ExternalProject_Add(openfl_fuzzer
    SOURCE_DIR ${PROJECT_SOURCE_DIR}/tests/fuzz
    BINARY_DIR ${fuzz_dir}
    CMAKE_ARGS -DCMAKE_CXX_COMPILER=${OPENFAB_CLANGXX} -DCMAKE_C_COMPILER=clang -DCMAKE_BUILD_TYPE=RelWithDebInfo
               ${fuzz_launcher}
    BUILD_ALWAYS ON
    INSTALL_COMMAND "")
  add_test(NAME openfl_fuzz_frontend
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
            ${fuzz_dir}/fuzz_openfl_frontend -max_total_time=30 -timeout=10 -rss_limit_mb=2048
            ${fuzz_dir}/corpus ${OPENFAB_SAMPLES}/fablets)
  set_tests_properties(openfl_fuzz_frontend PROPERTIES TIMEOUT 120)
  file(MAKE_DIRECTORY ${fuzz_dir}/corpus)
endif()
