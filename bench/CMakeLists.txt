add_subdirectory(render)
add_subdirectory(gpu)
