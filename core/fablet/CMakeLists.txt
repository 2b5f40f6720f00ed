# The fablet runtime: compiled OpenFL fablets bound to fab world objects and
# run as the engine's volume stages on the compute device, with the
# nearest-surface queries and surface attributes they read.
add_library(openfab_fablet STATIC
  kernel.cpp
  surface_records.cpp
  fablet_surface_phase.cpp
  texture_binding.cpp
  nearest_surface.cpp
  octant_grid.cpp
  nearest_cells.cpp
  nearest_attributes.cpp
  patch_geometry.cpp
  displaced_nearest.cpp
  fablet_volume_stage.cpp
  fablet_runtime.cpp)
openfab_target_defaults(openfab_fablet)
target_link_libraries(openfab_fablet
  PUBLIC openfab_engine openfab_tessellate openfab_openfl openfab_gpu openfab_world openfab_geometry glm::glm nlohmann_json::nlohmann_json
  PRIVATE openfab_material embree openfab_image TBB::tbb)
