add_subdirectory(openfab)
