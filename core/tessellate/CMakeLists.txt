# Tessellation (thesis §4.2): base triangles to patches to micropolygons,
# named so that displaced surfaces stay closed, and the surface phase
# interface that displaces them.
add_library(openfab_tessellate STATIC
  surface_frames.cpp
  patches.cpp
  patch_path.cpp
  micro_triangulation.cpp
  micro_patch.cpp
  displaced_patches.cpp
  displacement_memo.cpp)
openfab_target_defaults(openfab_tessellate)
target_link_libraries(openfab_tessellate PUBLIC openfab_geometry glm::glm PRIVATE TBB::tbb)
