# app/: the command-line tool (and, later, the Qt desktop application).
add_executable(follicle-cli
  cli/main.cpp
  cli/CommandLine.cpp
  cli/SurfaceSource.cpp
  cli/GrowCommand.cpp
  cli/RenderArguments.cpp
  cli/RenderCommand.cpp
  cli/IsoCommand.cpp
  cli/DistortionCommand.cpp
  cli/StatsCommand.cpp
  cli/ExportArguments.cpp
  cli/HugePageHeap.cpp)
target_include_directories(follicle-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
find_package(CLI11 2.1 REQUIRED)
target_link_libraries(follicle-cli PRIVATE Follicle::vtkHairWidgets Follicle::hair
  Follicle::hair_render VTK::IOPLY VTK::IOXML CLI11::CLI11 follicle_core follicle_warnings)
target_compile_definitions(follicle-cli PRIVATE FOLLICLE_VERSION="${PROJECT_VERSION}")
vtk_module_autoinit(TARGETS follicle-cli MODULES ${VTK_LIBRARIES})

# app/core: the styling session, its VTK scene and its background loader, without Qt (the app,
# its tests and the stroke benchmark share it).
find_package(Threads REQUIRED)
add_library(follicle_core STATIC
  core/StylingSession.cpp core/StylingSession.h
  core/SessionLoader.cpp core/SessionLoader.h
  core/SessionScene.cpp core/SessionScene.h
  core/StrokeSampler.cpp core/StrokeSampler.h
  core/StyleParameters.cpp core/StyleParameters.h
  core/FrameTiming.cpp core/FrameTiming.h
  core/FrameSequence.cpp core/FrameSequence.h
  core/BlendShapes.cpp core/BlendShapes.h
  core/Animation.cpp core/Animation.h)
target_include_directories(follicle_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/core)
find_package(nlohmann_json 3.11 REQUIRED)
target_link_libraries(follicle_core PUBLIC Follicle::vtkHairWidgets Follicle::hair Threads::Threads
  PRIVATE VTK::FiltersSources nlohmann_json::nlohmann_json follicle_warnings)

if(FOLLICLE_BUILD_APP)
  add_subdirectory(gui)
endif()
