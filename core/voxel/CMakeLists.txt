add_library(openfab_voxel STATIC
  fixed_mesh.cpp
  fixed_triangle.cpp
  parity_voxelizer.cpp)
openfab_target_defaults(openfab_voxel)
target_link_libraries(openfab_voxel PUBLIC glm::glm)
