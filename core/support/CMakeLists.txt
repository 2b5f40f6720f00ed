add_library(openfab_support STATIC support_map.cpp)
openfab_target_defaults(openfab_support)
target_link_libraries(openfab_support PUBLIC openfab_world openfab_voxel PRIVATE TBB::tbb)
