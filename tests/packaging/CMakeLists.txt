# The Debian package: built from the install rules, unpacked into a scratch
# root and run from there (needs the Studio, which the package holds).
if(OPENFAB_BUILD_STUDIO)
  add_test(NAME packaging_deb_unpacks_and_runs
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh" "${PROJECT_BINARY_DIR}" "${PROJECT_SOURCE_DIR}"
            "${CMAKE_CURRENT_BINARY_DIR}/deb")
  set_tests_properties(packaging_deb_unpacks_and_runs PROPERTIES TIMEOUT 300)
endif()
