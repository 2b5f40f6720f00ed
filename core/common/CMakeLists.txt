add_library(openfab_common STATIC
  atomic_file.cpp
  checksum.cpp
  memory.cpp)
openfab_target_defaults(openfab_common)
target_link_libraries(openfab_common PUBLIC ZLIB::ZLIB)
