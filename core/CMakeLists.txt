# The engine, one static library per pipeline concept, in pipeline order.
# No Qt here: the Studio links these libraries like the command line does.
add_subdirectory(common)    # errors, atomic files, hashing, memory accounting
add_subdirectory(image)     # image files through the OpenImageIO plugin, loaded on first use
add_subdirectory(world)     # fab world: printer, materials, shapes, objects
add_subdirectory(geometry)  # meshes, mesh files, transforms, mesh checks
add_subdirectory(tessellate) # micropolygons: patches, crack-free tessellation, the surface phase
add_subdirectory(voxel)     # solid voxelization by the parity rule
add_subdirectory(openfl)    # fablet language: OpenFL to GLSL to SPIR-V, fablet cache
add_subdirectory(support)   # support material below overhangs
add_subdirectory(dither)    # mixtures to one material per voxel
add_subdirectory(material)  # property fields: control features, regulated sum
add_subdirectory(fea)       # voxel linear elasticity, tensile tests
add_subdirectory(tiles)     # tile libraries, tile dithering, mask images
add_subdirectory(gpu)       # Vulkan compute runtime, OpenFL stdlib reference
add_subdirectory(engine)    # slab streaming, working sets, stages
add_subdirectory(fablet)    # fablet runtime: compiled fablets as volume stages, nearest queries
add_subdirectory(output)    # output sinks: PNG slice stack, manifest
add_subdirectory(export)    # printer profiles, exporters: masks, SL1, meshes, 3MF

# openfab_core: the whole engine as one link target for apps and tests.
add_library(openfab_core INTERFACE)
target_link_libraries(openfab_core INTERFACE
  openfab_common openfab_image openfab_world openfab_geometry openfab_tessellate openfab_voxel openfab_openfl
  openfab_support openfab_dither openfab_material openfab_fea openfab_tiles openfab_engine openfab_fablet openfab_output openfab_export
  openfab_gpu_reference openfab_gpu)
