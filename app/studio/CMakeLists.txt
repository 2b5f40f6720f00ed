# openfab-studio: the Qt6 desktop application (ui/ holds its widgets).
include(${PROJECT_SOURCE_DIR}/ui/studio_dependencies.cmake)
add_executable(openfab-studio main.cpp)
openfab_target_defaults(openfab-studio)
target_link_libraries(openfab-studio PRIVATE openfab_ui)
# The window icon, compiled in so the binary runs from the build tree.
qt_add_resources(openfab-studio studio_icons
  PREFIX "/"
  BASE "${PROJECT_SOURCE_DIR}/packaging/icons"
  FILES "${PROJECT_SOURCE_DIR}/packaging/icons/openfab-studio-256.png")
install(TARGETS openfab-studio RUNTIME DESTINATION bin)
install(FILES "${PROJECT_SOURCE_DIR}/packaging/openfab-studio.desktop" DESTINATION share/applications)
install(FILES "${PROJECT_SOURCE_DIR}/packaging/icons/openfab-studio.svg"
  DESTINATION share/icons/hicolor/scalable/apps)
install(FILES "${PROJECT_SOURCE_DIR}/packaging/icons/openfab-studio-256.png"
  DESTINATION share/icons/hicolor/256x256/apps RENAME openfab-studio.png)
