# openfab_export: printer profiles and the exporters behind `openfab export`
# (voxel-print PNG stacks, mask-projection packages, per-material meshes).
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersGeneral)
# Debian's libzip CMake package references the uninstalled zip tools;
# its pkg-config file is complete.
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET GLOBAL libzip)

add_library(openfab_export STATIC
  accumulating_sink.cpp
  export_limits.cpp
  export_sink.cpp
  export_world.cpp
  fanout_sink.cpp
  file_names.cpp
  layer_journal.cpp
  mask_projection_sink.cpp
  mask_stack_sink.cpp
  mesh_load.cpp
  mesh_spool.cpp
  printer_export.cpp
  printer_profile.cpp
  seam_stitcher.cpp
  sl1_package.cpp
  slab_contour.cpp
  staged_file.cpp
  stl_file.cpp
  support_map_sink.cpp
  surface_mesh_sink.cpp
  threemf_file.cpp
  voxel_count_sink.cpp
  voxel_png_sink.cpp
)
openfab_target_defaults(openfab_export)
target_link_libraries(openfab_export
  PUBLIC openfab_common openfab_world openfab_engine openfab_output nlohmann_json::nlohmann_json
  PRIVATE ZLIB::ZLIB TBB::tbb OpenMeshCore openfab_image PkgConfig::LIB3MF PkgConfig::LIBZIP
          VTK::CommonCore VTK::CommonDataModel VTK::FiltersGeneral)
vtk_module_autoinit(TARGETS openfab_export MODULES VTK::CommonCore VTK::CommonDataModel VTK::FiltersGeneral)
