# follicle_vtk: the VTK side of Follicle (strand source, mesh conversion and reading, off-screen
# rendering). libhair stays free of VTK; everything that needs VTK lives here.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel
  FiltersCore FiltersSources FiltersGeneral
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingUI InteractionStyle
  IOPLY IOGeometry IOImage IOXML IOLegacy ImagingCore TestingRendering
  # Heat map legends and statistics plots (vtkHairHeatMap, vtkHairPlots).
  RenderingAnnotation ChartsCore ViewsContext2D RenderingContextOpenGL2
  # Imported targets are otherwise local to this directory; app/ and tests/ link them too.
  GLOBAL)
# For vtk_module_autoinit in the sibling directories (app/, tests/vtk/).
set(VTK_LIBRARIES ${VTK_LIBRARIES} PARENT_SCOPE)

file(GLOB FOLLICLE_VTK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cxx)
file(GLOB FOLLICLE_VTK_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)

# The strand shaders live in shaders/*.glsl and are embedded into a generated header at build
# time (EmbedShaders.cmake), so the library carries them and editing one rebuilds it.
file(GLOB FOLLICLE_SHADER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.glsl)
set(FOLLICLE_SHADER_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/FollicleShaders.h)
add_custom_command(OUTPUT ${FOLLICLE_SHADER_HEADER}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${FOLLICLE_SHADER_HEADER} "-DSOURCES=${FOLLICLE_SHADER_SOURCES}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/shaders/EmbedShaders.cmake
  DEPENDS ${FOLLICLE_SHADER_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/shaders/EmbedShaders.cmake
  COMMENT "Embedding the strand shaders"
  VERBATIM)

add_library(follicle_vtk ${FOLLICLE_VTK_SOURCES} ${FOLLICLE_VTK_HEADERS} ${FOLLICLE_SHADER_HEADER})
add_library(Follicle::vtk_widgets ALIAS follicle_vtk)
target_include_directories(follicle_vtk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# VTK's headers do not build cleanly with our warning set. The VTK:: targets are imported, so
# their include directories reach this target and its consumers as SYSTEM (-isystem) and
# -Werror judges only our code; NO_SYSTEM_FROM_IMPORTED OFF states that we rely on it.
set_target_properties(follicle_vtk PROPERTIES POSITION_INDEPENDENT_CODE ON
  NO_SYSTEM_FROM_IMPORTED OFF)
target_link_libraries(follicle_vtk PUBLIC Follicle::hair ${VTK_LIBRARIES} PRIVATE follicle_warnings)
# Without the generated autoinit the object factories (render window, mappers) return null.
vtk_module_autoinit(TARGETS follicle_vtk MODULES ${VTK_LIBRARIES})
