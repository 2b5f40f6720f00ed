# Qt6 and VTK for every Studio directory (ui/, app/studio, tests/ui,
# bench/studio). Imported targets are directory-scoped, so each directory
# that links openfab_ui includes this file. Qt6 only; Debian's VTK Qt module
# (GUISupportQt) is built against Qt5 and must never be linked.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Concurrent Test)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel
  RenderingCore RenderingOpenGL2 RenderingUI InteractionStyle RenderingFreeType
  FiltersSources FiltersCore)
