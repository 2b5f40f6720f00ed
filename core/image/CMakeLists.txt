# Image files (textures in, support maps and plots out) through OpenImageIO,
# which lives in a plugin loaded on first use: linked into every program it
# cost 0.4-0.8 s at each start, loading its 260 shared libraries.
include(GNUInstallDirs)
add_library(openfab_image_oiio MODULE oiio/oiio_plugin.cpp)
openfab_target_defaults(openfab_image_oiio)
target_link_libraries(openfab_image_oiio PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(openfab_image_oiio PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden)
install(TARGETS openfab_image_oiio LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}/openfab")

add_library(openfab_image STATIC image_file.cpp plugin_loader.cpp)
openfab_target_defaults(openfab_image)
target_link_libraries(openfab_image PRIVATE openfab_common ${CMAKE_DL_LIBS})
target_compile_definitions(openfab_image PRIVATE
  OPENFAB_IMAGE_PLUGIN_BUILT="$<TARGET_FILE:openfab_image_oiio>"
  OPENFAB_IMAGE_PLUGIN_INSTALLED="${CMAKE_INSTALL_LIBDIR}/openfab/$<TARGET_FILE_NAME:openfab_image_oiio>")
# Whatever links the image module gets a plugin to load.
add_dependencies(openfab_image openfab_image_oiio)
