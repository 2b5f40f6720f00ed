# Studio GUI tests: QTest executables run on an X server (see
# run_gui_test.sh). Screenshots go to ${CMAKE_BINARY_DIR}/test-artifacts.
if(NOT OPENFAB_BUILD_STUDIO)
  return()
endif()
include(${PROJECT_SOURCE_DIR}/ui/studio_dependencies.cmake)
set(OPENFAB_TEST_ARTIFACTS "${CMAKE_BINARY_DIR}/test-artifacts")

# openfab_add_qtest(<name> SOURCES <files...> LIBS <targets...>)
function(openfab_add_qtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  openfab_target_defaults(${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} Qt6::Test)
  target_compile_definitions(${name} PRIVATE
    OPENFAB_TEST_ARTIFACTS="${OPENFAB_TEST_ARTIFACTS}"
    OPENFAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name}
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_gui_test.sh" $<TARGET_FILE:${name}>)
  # Software OpenGL (llvmpipe) on a 2-core machine is slow to start.
  set_tests_properties(${name} PROPERTIES TIMEOUT 300 LABELS gui)
endfunction()

openfab_add_qtest(ui_vtk_views_test SOURCES vtk_views_test.cpp LIBS openfab_ui)
openfab_add_qtest(ui_main_window_test SOURCES main_window_test.cpp LIBS openfab_ui)
