add_executable(openfab
  main.cpp
  cli_support.cpp
  render_command.cpp
  info_command.cpp
  paths_command.cpp
  devices_command.cpp
  export_command.cpp
  tiles_command.cpp
  compile_command.cpp)
openfab_target_defaults(openfab)
target_link_libraries(openfab PRIVATE openfab_core CLI11::CLI11 TBB::tbb)
include(GNUInstallDirs)
install(TARGETS openfab RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
