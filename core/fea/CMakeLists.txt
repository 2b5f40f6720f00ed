# Voxel linear elasticity: 8-node hexahedra on the voxel grid, solved
# matrix-free by block-Jacobi preconditioned CG (paper §4, eq. 6-8).
add_library(openfab_fea STATIC
  hex_stiffness.cpp
  elastic_operator.cpp
  conjugate_gradient.cpp
  tensile_test.cpp)
openfab_target_defaults(openfab_fea)
target_link_libraries(openfab_fea PUBLIC openfab_common TBB::tbb)
# The element product is nearly all of a solve's time; GCC vectorizes it
# only at -O3 (twice as fast as -O2, measured in bench/dither). Plain
# x86-64 code, so packages still run on any CPU.
set_source_files_properties(elastic_operator.cpp PROPERTIES COMPILE_OPTIONS "-O3")
