add_library(openfab_engine STATIC
  mixture.cpp
  volume_stage.cpp
  displaced_surface.cpp
  placed_object.cpp
  render.cpp)
openfab_target_defaults(openfab_engine)
target_link_libraries(openfab_engine
  PUBLIC openfab_common openfab_world openfab_voxel openfab_dither openfab_support openfab_tessellate TBB::tbb)
