cmake_minimum_required(VERSION 3.25)
project(OpenFab VERSION 0.1.0 LANGUAGES C CXX)

# The engine is C++20 throughout; every target inherits these settings.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
# RelWithDebInfo keeps symbols for perf/callgrind but optimises like Release.
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g -DNDEBUG")

option(OPENFAB_BUILD_STUDIO "Build the Qt6 OpenFab Studio application" ON)
option(OPENFAB_BUILD_TESTS "Build the test suite" ON)
option(OPENFAB_BUILD_BENCH "Build the benchmarks" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(OpenFabDependencies)
include(OpenFabWarnings)

# Where build-tree binaries find shaders/, printers/ and samples/
# (installed ones look beside themselves: core/common/install_layout.h).
set(OPENFAB_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(core)
add_subdirectory(app)
if(OPENFAB_BUILD_STUDIO)
  add_subdirectory(ui)
endif()
add_subdirectory(packaging)
if(OPENFAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OPENFAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
