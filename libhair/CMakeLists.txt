# libhair: surfaces, mappings, style maps and their I/O, pores, strand growth, collision,
# statistics. Depends on GLM, CGAL, libpng (PNG maps), nlohmann-json (style files, inside
# io/Json.cpp only), zlib (PNG checksums) and oneTBB (parallelFor): no Qt, no VTK. OpenImageIO
# (every other image format) is reached only through the follicle_oiio module below.
find_package(glm REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(TBB REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(Threads REQUIRED)
find_package(PNG 1.6 REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's OpenImageIO CMake config insists on openimageio-tools; pkg-config does not.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET GLOBAL OpenImageIO>=2.4)

# One folder per concept (core, surface, style, mapping, growth, brush, analysis, io, iso), its
# public headers mirrored under include/hair/; doc/ARCHITECTURE.md says what each holds.
file(GLOB_RECURSE HAIR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB_RECURSE HAIR_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/hair/*.h)

# The few translation units that use CGAL compile apart: CGAL's flags (-frounding-math) must not
# reach the growth kernels, and CGAL headers are slow, so they stay in as few files as possible.
set(HAIR_CGAL_SOURCES)
foreach(name surface/MeshPreparation surface/BoundingVolume mapping/AutoUv analysis/InsideTest)
  list(APPEND HAIR_CGAL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}.cpp)
endforeach()
list(REMOVE_ITEM HAIR_SOURCES ${HAIR_CGAL_SOURCES})
# The AVX-512 probe's and the shape pass's x86-64-v4 clone's targets include FMA, and GCC 12
# would fuse their multiplies and adds: their bits must be the AVX2 and scalar paths' (no
# contraction anywhere else either: the default targets have no FMA).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/growth/SurfaceProbeAvx512.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/growth/StrandShape.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/growth/Cantilever.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
add_library(hair_cgal OBJECT ${HAIR_CGAL_SOURCES})
target_include_directories(hair_cgal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Parameterization (AutoUv.cpp) solves with Eigen: Eigen3 must be found before CGAL's support.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
target_link_libraries(hair_cgal PRIVATE CGAL::CGAL CGAL::Eigen3_support glm::glm follicle_warnings)
target_compile_definitions(hair_cgal PRIVATE GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
set_target_properties(hair_cgal PROPERTIES POSITION_INDEPENDENT_CODE ON)

# render/ is a library of its own, hair_render (below): it alone links Embree.
file(GLOB_RECURSE HAIR_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/render/*.cpp)
file(GLOB_RECURSE HAIR_RENDER_HEADERS CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/include/hair/render/*.h)
list(REMOVE_ITEM HAIR_SOURCES ${HAIR_RENDER_SOURCES})
list(REMOVE_ITEM HAIR_HEADERS ${HAIR_RENDER_HEADERS})

add_library(hair ${HAIR_SOURCES} ${HAIR_HEADERS})
add_library(Follicle::hair ALIAS hair)
target_include_directories(hair PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hair PUBLIC glm::glm Threads::Threads
  PRIVATE PNG::PNG ${CMAKE_DL_LIBS} nlohmann_json::nlohmann_json ZLIB::ZLIB TBB::tbb
  follicle_warnings)
# follicle_oiio: every OpenImageIO call (libhair/oiio), in a module that io/ImageIO.cpp
# dlopen()s on the first image that is not a PNG. Linked into an executable, OpenImageIO's 260
# shared libraries took half a second of every start. Built beside follicle-cli; ImageIO looks
# for it beside the running executable, then at the path it was built to.
add_library(follicle_oiio MODULE ${CMAKE_CURRENT_SOURCE_DIR}/oiio/FollicleOiio.cpp)
target_include_directories(follicle_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(follicle_oiio PRIVATE PkgConfig::OIIO follicle_warnings)
set_target_properties(follicle_oiio PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/app)
add_dependencies(hair follicle_oiio)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/io/ImageIO.cpp PROPERTIES
  COMPILE_DEFINITIONS "FOLLICLE_OIIO_MODULE_NAME=\"$<TARGET_FILE_NAME:follicle_oiio>\";FOLLICLE_OIIO_MODULE_PATH=\"$<TARGET_FILE:follicle_oiio>\"")
# Linking the object library adds its objects and CGAL's libraries (GMP, MPFR), link-only.
target_link_libraries(hair PRIVATE hair_cgal)
target_compile_definitions(hair PUBLIC GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
set_target_properties(hair PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The strand kernels vectorise only when sqrt needs no errno and comparisons may be evaluated
# speculatively; libhair reads neither errno nor floating-point exception flags. Results stay
# IEEE (no -ffast-math), so they are the same for any thread count.
target_compile_options(hair PRIVATE -fno-math-errno -fno-trapping-math)

# Rendering: the Chiang et al. 2016 hair BSDF, the cameras of the named views, the deep opacity
# maps of interactive self-shadowing, and the path tracer on Embree 3 (libembree-dev), which only
# src/render/PathTracer.cpp includes.
find_package(embree 3.13 REQUIRED)
add_library(hair_render ${HAIR_RENDER_SOURCES} ${HAIR_RENDER_HEADERS})
add_library(Follicle::hair_render ALIAS hair_render)
target_link_libraries(hair_render PUBLIC hair PRIVATE embree follicle_warnings)
target_include_directories(hair_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set_target_properties(hair_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(hair_render PRIVATE -fno-math-errno -fno-trapping-math)
