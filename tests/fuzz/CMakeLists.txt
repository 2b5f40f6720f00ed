# Standalone clang project for the OpenFL front-end fuzzer. The main build
# configures it through ExternalProject (tests/openfl/CMakeLists.txt) with
# clang, whatever compiler the main build uses, because libFuzzer and its
# coverage instrumentation exist only in clang. By hand:
#   cmake -S tests/fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++
#   cmake --build build-fuzz && build-fuzz/fuzz_openfl_frontend -max_total_time=30 samples/fablets
cmake_minimum_required(VERSION 3.25)
project(OpenFabOpenflFuzz LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the OpenFL fuzzer needs clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
get_filename_component(OPENFAB_ROOT "${CMAKE_CURRENT_LIST_DIR}/../.." ABSOLUTE)

find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(glslang REQUIRED)
find_package(SPIRV-Tools REQUIRED CONFIG)
find_package(nlohmann_json REQUIRED)

include(${OPENFAB_ROOT}/core/openfl/sources.cmake)
list(TRANSFORM OPENFAB_OPENFL_SOURCES PREPEND ${OPENFAB_ROOT}/core/openfl/)
# glslang is built without RTTI, so UBSan cannot check vptrs of its classes.
set(sanitizers -fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined)

# The code under test, instrumented for coverage.
add_library(openfl_fuzzable STATIC ${OPENFAB_OPENFL_SOURCES}
  ${OPENFAB_ROOT}/core/common/atomic_file.cpp ${OPENFAB_ROOT}/core/common/checksum.cpp
  ${OPENFAB_ROOT}/core/common/install_layout.cpp)
target_include_directories(openfl_fuzzable PUBLIC ${OPENFAB_ROOT})
target_compile_options(openfl_fuzzable PRIVATE -O1 -g -fsanitize=fuzzer-no-link ${sanitizers})
target_compile_definitions(openfl_fuzzable PRIVATE OPENFAB_SOURCE_DIR="${OPENFAB_ROOT}"
  OPENFAB_INSTALL_BINDIR="bin" OPENFAB_INSTALL_DATADIR="share/openfab")
target_link_libraries(openfl_fuzzable PUBLIC nlohmann_json::nlohmann_json ZLIB::ZLIB
  glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits SPIRV-Tools-static)

add_executable(fuzz_openfl_frontend openfl_frontend_fuzzer.cpp)
target_compile_options(fuzz_openfl_frontend PRIVATE -O1 -g -fsanitize=fuzzer ${sanitizers})
target_link_options(fuzz_openfl_frontend PRIVATE -fsanitize=fuzzer ${sanitizers})
target_link_libraries(fuzz_openfl_frontend PRIVATE openfl_fuzzable)
