find_package(GTest REQUIRED)

set(FOLLICLE_TEST_DEFINITIONS
  FOLLICLE_MESH_DIR="${FOLLICLE_MESH_DIR}"
  FOLLICLE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  FOLLICLE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  FOLLICLE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/Testing/Temporary")

# Every test that renders runs on an X server of its own: run-with-xvfb.sh starts a private Xvfb,
# waits until it accepts connections, runs the test and stops it (the reasons are in the script).
# ctest needs no X server around it. Test programs that render take it as their
# CROSSCOMPILING_EMULATOR (a prefix ctest puts before the program, even when not
# cross-compiling); tests of other commands put it first.
set(FOLLICLE_RUN_WITH_XVFB "${CMAKE_CURRENT_SOURCE_DIR}/support/run-with-xvfb.sh")

# Header-only helpers shared by the tests and benchmarks (tests/support).
add_library(follicle_test_support INTERFACE)
target_include_directories(follicle_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)

# libhair unit tests: one executable, one ctest entry per test.
# unit/ mirrors libhair/src: one folder per concept.
file(GLOB_RECURSE HAIR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(hair_tests ${HAIR_TEST_SOURCES})
target_link_libraries(hair_tests PRIVATE Follicle::hair Follicle::hair_render GTest::gtest_main follicle_warnings
  follicle_test_support)
target_compile_definitions(hair_tests PRIVATE ${FOLLICLE_TEST_DEFINITIONS})
# OpenImageIO, linked into the tests only, is the independent reader that libhair's own PNG
# codec (libpng) is checked against (unit/io/test_image_io.cpp).
target_link_libraries(hair_tests PRIVATE PkgConfig::OIIO)
include(GoogleTest)
gtest_discover_tests(hair_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Fuzz targets (with FOLLICLE_BUILD_FUZZERS) and the replay of their corpora (always).
add_subdirectory(fuzz)

if(FOLLICLE_BUILD_VTK)
  add_subdirectory(vtk)
  add_subdirectory(render)
  add_subdirectory(cli)
  add_subdirectory(bad_inputs)
  if(FOLLICLE_BUILD_APP)
    add_subdirectory(gui)
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/figures/CMakeLists.txt)
    add_subdirectory(figures)
  endif()
endif()
if(FOLLICLE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
