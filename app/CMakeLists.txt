# app/: the command-line tool (and, later, the Qt desktop application).
add_executable(follicle-cli
  cli/main.cpp
  cli/Arguments.cpp
  cli/SurfaceSource.cpp
  cli/GrowCommand.cpp)
target_include_directories(follicle-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(follicle-cli PRIVATE Follicle::vtk_widgets Follicle::hair follicle_warnings)
vtk_module_autoinit(TARGETS follicle-cli MODULES ${VTK_LIBRARIES})
