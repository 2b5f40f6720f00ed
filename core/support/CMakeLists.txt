add_library(openfab_support STATIC support_map.cpp)
openfab_target_defaults(openfab_support)
target_link_libraries(openfab_support PUBLIC openfab_world openfab_voxel PRIVATE TBB::tbb)
# Filling a layer's support visits every voxel of every layer below the
# print's top; GCC vectorizes that loop only at -O3.
set_source_files_properties(support_map.cpp PROPERTIES COMPILE_OPTIONS "-O3")
