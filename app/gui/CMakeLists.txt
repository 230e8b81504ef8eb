# follicle: the Qt styling application. Its widgets live in a library (follicle_gui) so that
# the GUI tests drive the very same classes.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets OpenGL GLOBAL)
find_package(VTK 9.1 REQUIRED COMPONENTS GUISupportQt RenderingOpenGL2 GLOBAL)

add_library(follicle_gui STATIC
  Autosave.cpp Autosave.h
  BackgroundLoader.cpp BackgroundLoader.h
  ColourWheel.cpp ColourWheel.h
  EditCommand.h
  MainWindow.cpp MainWindowMenus.cpp MainWindow.h
  ModelView.cpp ModelView.h
  RecentFiles.cpp RecentFiles.h
  StatisticsPanel.cpp StatisticsPanel.h
  StylePanel.cpp StylePanel.h
  Timeline.cpp Timeline.h
  ToolBox.cpp ToolBox.h)
set_target_properties(follicle_gui PROPERTIES AUTOMOC ON)
target_include_directories(follicle_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(follicle_gui PUBLIC follicle_core Qt5::Widgets Qt5::OpenGL
  VTK::GUISupportQt PRIVATE follicle_warnings)
target_compile_definitions(follicle_gui PUBLIC
  FOLLICLE_DEFAULT_MESH="${FOLLICLE_MESH_DIR}/head.off"
  FOLLICLE_DEFAULT_STYLE="${PROJECT_SOURCE_DIR}/data/styles/full-beard/style.json")

add_executable(follicle main.cpp)
target_link_libraries(follicle PRIVATE follicle_gui follicle_warnings)
vtk_module_autoinit(TARGETS follicle follicle_gui MODULES ${VTK_LIBRARIES} VTK::GUISupportQt)
