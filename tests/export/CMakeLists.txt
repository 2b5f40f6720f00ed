# Tests of openfab_export. Exported files are judged by independent readers:
# lib3mf (3MF), admesh (closed, manifold STL), OpenImageIO (PNG stacks) and
# libzip (SL1 packages).
find_program(ADMESH_EXECUTABLE admesh)
# Optional: `apt-get install prusa-slicer` enables the PrusaSlicer test.
find_program(PRUSA_SLICER_EXECUTABLE prusa-slicer)
if(NOT PRUSA_SLICER_EXECUTABLE)
  set(PRUSA_SLICER_EXECUTABLE "")
endif()
openfab_add_gtest(openfab_export_tests
  SOURCES
    printer_export_test.cpp
    printer_profile_test.cpp
    prusa_slicer_test.cpp
    surface_mesh_sink_test.cpp
    synthetic_print.cpp
    export_test_support.cpp
    export_world_test.cpp
  LIBS openfab_export openfab_geometry openfab_material OpenImageIO::OpenImageIO PkgConfig::LIBZIP)
target_compile_definitions(openfab_export_tests PRIVATE
  ADMESH_EXECUTABLE="${ADMESH_EXECUTABLE}"
  PRUSA_SLICER_EXECUTABLE="${PRUSA_SLICER_EXECUTABLE}")

# `openfab export` end to end: a real world through the engine for two
# profiles, then the manifest is checked by the test script.
foreach(printer connex500 mipsl-two-material)
  add_test(NAME openfab_export_cli_${printer}
    COMMAND ${CMAKE_COMMAND} -DOPENFAB=$<TARGET_FILE:openfab> -DPRINTER=${printer}
            -DWORLD=${OPENFAB_TEST_DATA}/export/two-materials.fab
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-${printer}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/export_cli_test.cmake)
endforeach()
