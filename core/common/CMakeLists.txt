include(GNUInstallDirs)
add_library(openfab_common STATIC
  atomic_file.cpp
  checksum.cpp
  install_layout.cpp
  memory.cpp)
openfab_target_defaults(openfab_common)
target_link_libraries(openfab_common PUBLIC ZLIB::ZLIB)
# Relative to the install prefix, as the install rules (and the .deb) lay
# them out; install_layout.h finds the prefix from the running executable.
target_compile_definitions(openfab_common PRIVATE
  OPENFAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  OPENFAB_INSTALL_BINDIR="${CMAKE_INSTALL_BINDIR}"
  OPENFAB_INSTALL_DATADIR="${CMAKE_INSTALL_DATADIR}/openfab")
