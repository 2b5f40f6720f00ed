# All third-party packages come from Debian 12; packaging/install-deps.sh
# installs them. Each find_package names exactly what we use.
find_package(Threads REQUIRED)          # before glslang, whose config needs it
find_package(TBB REQUIRED)
find_package(embree 3.13 REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(glm REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(OpenImageIO 2.4 REQUIRED)
# Debian's OpenImageIO config lists /usr/include/opencv4 among its include
# directories although OpenCV is only an optional plugin dependency; CMake
# refuses a non-existent path, so drop it rather than install OpenCV.
foreach(oiio_target OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
  if(TARGET ${oiio_target})
    get_target_property(oiio_dirs ${oiio_target} INTERFACE_INCLUDE_DIRECTORIES)
    if(oiio_dirs)
      list(REMOVE_ITEM oiio_dirs "/usr/include/opencv4")
      set_target_properties(${oiio_target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${oiio_dirs}")
    endif()
  endif()
endforeach()
find_package(glslang REQUIRED)
find_package(Vulkan REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# lib3mf 1.8 ships only a pkg-config file.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIB3MF REQUIRED IMPORTED_TARGET lib3MF)

if(OPENFAB_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(OPENFAB_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
