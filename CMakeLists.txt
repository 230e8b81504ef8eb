cmake_minimum_required(VERSION 3.25)
# C is required: Debian's VTK config looks for MPI C.
project(Follicle VERSION 0.1.0 DESCRIPTION "Hair modelling with texture maps" LANGUAGES C CXX)

option(FOLLICLE_BUILD_VTK "Build the vtkHairWidgets VTK module and the command-line tool (needs VTK 9.1)" ON)
option(FOLLICLE_BUILD_APP "Build the Qt styling app (needs Qt 5.15 and VTK's Qt support)" ON)
option(FOLLICLE_BUILD_TESTS "Build the GoogleTest and ctest suites" ON)
option(FOLLICLE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(FOLLICLE_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(FOLLICLE_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only; instruments every target)" OFF)
set(FOLLICLE_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz"
  CACHE FILEPATH "libcgal-demo's data archive holding the test meshes")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ccache, where installed, makes rebuilds across worktrees and presets cheap; CI has none.
find_program(FOLLICLE_CCACHE ccache)
if(FOLLICLE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${FOLLICLE_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${FOLLICLE_CCACHE})
endif()

# libFuzzer needs clang; every target is instrumented (coverage, ASan, UBSan) so the fuzzers
# see into libhair. See doc/FUZZING.md.
if(FOLLICLE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FOLLICLE_BUILD_FUZZERS needs clang: configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang (or the fuzz preset)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings for the project's own targets only.
add_library(follicle_warnings INTERFACE)
target_compile_options(follicle_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference)
if(FOLLICLE_WARNINGS_AS_ERRORS)
  target_compile_options(follicle_warnings INTERFACE -Werror)
endif()

# The real test meshes ship in Debian's libcgal-demo; they are unpacked, never committed.
set(FOLLICLE_MESH_DIR "${CMAKE_BINARY_DIR}/meshes")
if(EXISTS "${FOLLICLE_CGAL_DATA_ARCHIVE}" AND NOT EXISTS "${FOLLICLE_MESH_DIR}/head.off")
  file(ARCHIVE_EXTRACT INPUT "${FOLLICLE_CGAL_DATA_ARCHIVE}" DESTINATION "${CMAKE_BINARY_DIR}/cgal-data"
    PATTERNS data/meshes/head.off data/meshes/bunny00.off data/meshes/torus_quad.off
             data/meshes/nefertiti.off)
  file(GLOB _meshes "${CMAKE_BINARY_DIR}/cgal-data/data/meshes/*.off")
  file(COPY ${_meshes} DESTINATION "${FOLLICLE_MESH_DIR}")
endif()
if(NOT EXISTS "${FOLLICLE_MESH_DIR}/head.off")
  message(WARNING "Test meshes not found: install libcgal-demo (scripts/install-deps.sh)")
endif()

add_subdirectory(libhair)
add_subdirectory(data)
if(FOLLICLE_BUILD_VTK)
  # Every VTK module Follicle uses: those vtk_widgets/vtk.module names, and those the app and
  # the tests use directly. Found here, so the targets and VTK_LIBRARIES (for
  # vtk_module_autoinit) are seen by every folder below.
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonExecutionModel CommonMath CommonTransforms
    FiltersCore FiltersSources FiltersGeneral
    RenderingCore RenderingOpenGL2 RenderingFreeType RenderingUI InteractionStyle
    IOCore IOPLY IOGeometry IOImage IOXML IOLegacy ImagingCore TestingRendering
    # Heat map legends and statistics plots.
    RenderingAnnotation ChartsCore ViewsContext2D RenderingContext2D RenderingContextOpenGL2)
  # Follicle's own VTK module, Follicle::vtkHairWidgets (vtk_widgets/vtk.module), built by
  # VTK's module system: it checks the module's dependencies, makes its export header and
  # applies VTK's autoinit to it. The library is static and not installed as a package.
  include(GNUInstallDirs)
  vtk_module_scan(
    MODULE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/vtk_widgets/vtk.module
    PROVIDES_MODULES FOLLICLE_VTK_MODULES
    WANT_BY_DEFAULT ON
    ENABLE_TESTS OFF
    HIDE_MODULES_FROM_CACHE ON)
  vtk_module_build(
    MODULES ${FOLLICLE_VTK_MODULES}
    PACKAGE FollicleVTK
    INSTALL_HEADERS OFF
    ENABLE_WRAPPING OFF
    # Its tests are tests/vtk, registered by tests/CMakeLists.txt.
    TEST_DIRECTORY_NAME NONE
    # Our warnings (and -Werror with FOLLICLE_WARNINGS_AS_ERRORS) for the module's own code.
    UTILITY_TARGET follicle_warnings)
  # With VTK, the talking head's generator (data/) also writes its frames as blend shapes, a .vtp
  # of displacement arrays.
  target_link_libraries(follicle-make-talking-head PRIVATE VTK::IOXML VTK::CommonDataModel)
  target_compile_definitions(follicle-make-talking-head PRIVATE FOLLICLE_WRITE_SHAPES_VTP)
  vtk_module_autoinit(TARGETS follicle-make-talking-head MODULES VTK::IOXML VTK::CommonDataModel)
  add_subdirectory(app)
endif()
if(FOLLICLE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
