# What `cmake --install` lays out under a prefix, and the Debian package
# (`cpack -G DEB`, or packaging/make-deb.sh) made from the same rules:
#   bin/openfab, bin/openfab-studio                the programs
#   lib/openfab/openfab_image_oiio.so              the image plugin (core/image)
#   share/openfab/{shaders,printers,samples}       what the programs read
#   share/applications, share/icons                the Studio's desktop entry
# The programs find share/ and lib/ relative to their own folder
# (core/common/install_layout.h), so the tree works under any prefix.
include(GNUInstallDirs)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/shaders/" DESTINATION "${CMAKE_INSTALL_DATADIR}/openfab/shaders")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/samples/" DESTINATION "${CMAKE_INSTALL_DATADIR}/openfab/samples")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/printers/" DESTINATION "${CMAKE_INSTALL_DATADIR}/openfab/printers"
        FILES_MATCHING PATTERN "*.json")
install(FILES "${PROJECT_SOURCE_DIR}/README.md" DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/openfab")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME openfab)
set(CPACK_PACKAGE_VENDOR "OpenFab")
set(CPACK_PACKAGE_CONTACT "OpenFab developers <openfab@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "multi-material voxel printing from meshes and fablets")
string(CONCAT CPACK_PACKAGE_DESCRIPTION
  "OpenFab turns meshes and small shader-like programs (fablets, written in OpenFL) into printer-ready "
  "multi-material voxel slices for inkjet and mask-projection printers, streaming slab by slab in a fixed "
  "memory budget. This package holds the openfab command line, OpenFab Studio, the OpenFL shader library, "
  "printer profiles and the sample gallery.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
# Linked libraries come from dpkg-shlibdeps; what is only loaded at run time
# is named here: a Vulkan driver (lavapipe when there is no GPU driver) and
# the font the tile reports' plots are labelled with.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "mesa-vulkan-drivers | vulkan-icd, fonts-dejavu-core")
# The build's own folders (tests, benchmarks) install nothing; CPack packs
# every install rule above and in core/ and app/.
include(CPack)
