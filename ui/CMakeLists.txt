# openfab_ui: the Qt6 widgets and VTK views of OpenFab Studio. Qt6 only;
# Debian's VTK Qt module is built against Qt5, so VTK is hosted by our own
# QOpenGLWidget bridge (vtk/vtk_view_widget.h) and no VTK GUISupportQt is
# linked.
include(studio_dependencies.cmake)

set(CMAKE_AUTOMOC ON)

add_library(openfab_ui STATIC
  vtk/vtk_view_widget.cpp
  vtk/vtk_event_forwarder.cpp
  vtk/world_view.cpp
  vtk/pan_zoom_image_style.cpp
  vtk/slice_image_view.cpp
  editor/openfl_highlighter.cpp
  editor/code_editor.cpp
  editor/find_bar.cpp
  editor/problems_list.cpp
  editor/fablet_compiler.cpp
  editor/fablet_editor.cpp
  preview/fablet_runtime.cpp
  preview/mixture_recorder.cpp
  preview/slice_capture_sink.cpp
  preview/preview_session.cpp
  preview/slice_preview.cpp
  preview/slice_images.cpp
  preview/voxel_readout.cpp
  window/world_document.cpp
  window/declared_uniforms.cpp
  window/world_panel.cpp
  window/export_job.cpp
  window/system_status.cpp
  window/scene_from_world.cpp
  window/recent_files.cpp
  window/main_window.cpp
  window/main_window_actions.cpp
)
openfab_target_defaults(openfab_ui)
# The engine names palette data `slots`, which Qt's keyword macros would
# swallow; Studio code uses Q_SIGNALS / Q_SLOTS / Q_EMIT instead.
target_compile_definitions(openfab_ui PUBLIC QT_NO_KEYWORDS)
target_link_libraries(openfab_ui PUBLIC
  openfab_core openfab_openfl openfab_gpu openfab_fablet
  Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Concurrent
  ${VTK_LIBRARIES})
# VTK's object factories (OpenGL2 overrides, FreeType text) register through
# autoinit; without this the render window would be the abstract base.
vtk_module_autoinit(TARGETS openfab_ui MODULES ${VTK_LIBRARIES})
