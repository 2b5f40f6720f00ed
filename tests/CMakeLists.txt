# Unit tests (GoogleTest, one executable per module) and end-to-end tests of
# the command line, all run by CTest. Test data lives in tests/data and
# samples/, never in ../shared.
include(GoogleTest)

set(OPENFAB_TEST_DATA "${PROJECT_SOURCE_DIR}/tests/data")
set(OPENFAB_SAMPLES "${PROJECT_SOURCE_DIR}/samples")

# openfab_add_gtest(<name> SOURCES <files...> LIBS <targets...>)
function(openfab_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  openfab_target_defaults(${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    OPENFAB_TEST_DATA="${OPENFAB_TEST_DATA}"
    OPENFAB_SAMPLES="${OPENFAB_SAMPLES}"
    OPENFAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(common)
add_subdirectory(engine)
add_subdirectory(world)
add_subdirectory(image)
add_subdirectory(tessellate)
add_subdirectory(cli)
add_subdirectory(export)
add_subdirectory(dither)
add_subdirectory(material)
add_subdirectory(fea)
add_subdirectory(gpu)
add_subdirectory(openfl)
add_subdirectory(fablet)
add_subdirectory(ui)          # Studio GUI tests (QTest under Xvfb), when the Studio is built
add_subdirectory(tiles)
add_subdirectory(output)
add_subdirectory(packaging)
