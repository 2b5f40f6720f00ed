add_library(openfab_geometry STATIC
  triangle_mesh.cpp
  mesh_check.cpp
  mesh_reader.cpp
  openmesh_reader.cpp
  threemf_reader.cpp)
openfab_target_defaults(openfab_geometry)
target_link_libraries(openfab_geometry
  PUBLIC openfab_common glm::glm
  PRIVATE OpenMeshCore PkgConfig::LIB3MF)
