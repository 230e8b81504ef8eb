# Follicle::vtkHairWidgets, the VTK module (vtk.module) holding Follicle's VTK side. libhair
# stays free of VTK; everything that needs VTK lives here. The top-level CMakeLists.txt finds VTK
# and builds this folder with vtk_module_scan / vtk_module_build; vtk_module_add_module makes the
# library and its export header, vtkHairWidgetsModule.h (VTKHAIRWIDGETS_EXPORT).

# The strand shaders live in shaders/*.glsl and are embedded into a generated header at build
# time (EmbedShaders.cmake), so the library carries them and editing one rebuilds it.
set(shader_sources
  shaders/HairStrandFSDec.glsl
  shaders/HairStrandFSLight.glsl
  shaders/HairStrandGSDec.glsl
  shaders/HairStrandGSImpl.glsl
  shaders/HairStrandMarschnerVSDec.glsl
  shaders/HairStrandVSDec.glsl
  shaders/HairStrandVSImpl.glsl
  shaders/HairStrandWidthGSDec.glsl
  shaders/HairStrandWidthGSImpl.glsl
  shaders/HairStrandWidthVSDec.glsl
  shaders/HairStrandWidthVSImpl.glsl)
list(TRANSFORM shader_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(shader_header ${CMAKE_CURRENT_BINARY_DIR}/generated/FollicleShaders.h)
add_custom_command(OUTPUT ${shader_header}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${shader_header} "-DSOURCES=${shader_sources}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/shaders/EmbedShaders.cmake
  DEPENDS ${shader_sources} ${CMAKE_CURRENT_SOURCE_DIR}/shaders/EmbedShaders.cmake
  COMMENT "Embedding the strand shaders"
  VERBATIM)

# VTK classes: <class>.h is public, <class>.cxx its implementation.
set(classes
  vtkHairBrushInteractorStyle
  vtkHairBrushPicker
  vtkHairMeshReader
  vtkHairSelfShadow
  vtkHairStrandActor
  vtkHairStrandSource
  vtkHairStrandWriter
  vtkHairTiledStrands
  vtkHairVolumeReader)

# Free functions (namespace follicle), public.
set(function_files
  CameraViews       # the named views and a camera framing a box from one
  FileExtension     # lowerExtension: the extension that picks a reader or writer
  GroomRendering    # renderToImage / renderToPng: a groom on its surface, off-screen
  HeatMap           # per-face values (distortion, density) on the surface with a legend
  MeshConversion    # hair::TriangleMesh / PolygonSoup <-> vtkPolyData
  MeshFiles         # readMeshFile: .obj .ply .stl .vtp .off -> hair::PolygonSoup
  OffscreenRender   # the display check, the off-screen window, its capture
  PngFile           # writePngAtomically
  StatisticsPlots   # strand statistics as histogram charts
  StrandFiles       # strands to and from .vtp, .hair, .obj, .usda
  SurfaceTexture    # a style map shown on the surface
  UnstructuredGrids # finite-element meshes (.vtu, legacy .vtk) <-> hair::ElementMesh
  VolumeFiles       # scalar volumes (.vti .mha .mhd .vts .vtu .vtk) <-> hair::Volume
  VolumeWireframe)  # the collision ellipsoid as polygons
set(sources ${function_files})
list(TRANSFORM sources APPEND .cxx)
set(headers ${function_files})
list(TRANSFORM headers APPEND .h)

# Private: the implementation's own helpers, not on the module's include path (so nothing
# outside the module includes them) and never installed.
set(private_sources
  private/MeshFileChecks.cxx)
set(private_headers
  private/MeshFileChecks.h
  private/VtkErrorCollector.h
  ${shader_header})

vtk_module_add_module(Follicle::vtkHairWidgets
  # One library inside each program, as before: nothing to install or to find at run time.
  FORCE_STATIC
  CLASSES ${classes}
  SOURCES ${sources} ${private_sources}
  HEADERS ${headers}
  PRIVATE_HEADERS ${private_headers})
vtk_module_include(Follicle::vtkHairWidgets
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/private ${CMAKE_CURRENT_BINARY_DIR}/generated)
vtk_module_link(Follicle::vtkHairWidgets PUBLIC Follicle::hair)
# The opacity shadow and the fibre colours (hair/render, which also holds the path tracer).
vtk_module_link(Follicle::vtkHairWidgets PRIVATE Follicle::hair_render)
# VTK's headers do not build cleanly with our warning set. The VTK:: targets are imported, so
# their include directories reach this target and its consumers as SYSTEM (-isystem) and
# -Werror judges only our code; NO_SYSTEM_FROM_IMPORTED OFF states that we rely on it.
vtk_module_set_properties(Follicle::vtkHairWidgets NO_SYSTEM_FROM_IMPORTED OFF)
