add_subdirectory(openfab)
if(OPENFAB_BUILD_STUDIO)
  add_subdirectory(studio)
endif()
