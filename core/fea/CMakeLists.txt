# Voxel linear elasticity: 8-node hexahedra on the voxel grid, solved
# matrix-free by block-Jacobi preconditioned CG (paper §4, eq. 6-8).
add_library(openfab_fea STATIC
  hex_stiffness.cpp
  elastic_operator.cpp
  conjugate_gradient.cpp
  tensile_test.cpp)
openfab_target_defaults(openfab_fea)
target_link_libraries(openfab_fea PUBLIC openfab_common TBB::tbb)
