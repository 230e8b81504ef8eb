# Tests of vtk_widgets, and the image-test machinery every rendering test of Follicle uses.
#
# These tests render: they need an X server even off-screen (Debian's VTK 9.1 has no EGL or
# OSMesa). Run the whole ctest under one Xvfb, which is more robust than one per test:
#   xvfb-run -a -s "-screen 0 1280x1024x24" ctest --test-dir <build> --output-on-failure

# VTK's targets and VTK_LIBRARIES come from vtk_widgets/CMakeLists.txt (found GLOBAL).

# Compares a PNG with its baseline; used by follicle_add_image_test and by the tests below.
add_executable(follicle_image_compare image_compare.cxx)
target_link_libraries(follicle_image_compare PRIVATE VTK::IOImage VTK::ImagingCore
  VTK::CommonDataModel follicle_warnings)
target_compile_definitions(follicle_image_compare PRIVATE ${FOLLICLE_TEST_DEFINITIONS})

include(${CMAKE_CURRENT_SOURCE_DIR}/FollicleImageTest.cmake)

# GoogleTest suites (names start with Vtk).
file(GLOB VTK_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vtk_tests ${VTK_TEST_SOURCES})
target_link_libraries(vtk_tests PRIVATE Follicle::vtk_widgets GTest::gtest_main follicle_warnings)
target_compile_definitions(vtk_tests PRIVATE ${FOLLICLE_TEST_DEFINITIONS}
  FOLLICLE_IMAGE_COMPARE="$<TARGET_FILE:follicle_image_compare>")
add_dependencies(vtk_tests follicle_image_compare)
vtk_module_autoinit(TARGETS vtk_tests MODULES ${VTK_LIBRARIES})
include(GoogleTest)
gtest_discover_tests(vtk_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS vtk)

# Image tests of the renderer itself, on a procedural sphere scene.
add_executable(follicle_render_test_scene render_test_scene.cxx)
target_link_libraries(follicle_render_test_scene PRIVATE Follicle::vtk_widgets follicle_warnings)
vtk_module_autoinit(TARGETS follicle_render_test_scene MODULES ${VTK_LIBRARIES})

foreach(view IN ITEMS front top)
  follicle_add_image_test(NAME vtk_render_sphere_${view}
    COMMAND follicle_render_test_scene @OUTPUT@ ${view} THRESHOLD 0.15 LABELS vtk)
endforeach()
# The helper must be able to fail: the top view compared with the front view's baseline.
follicle_add_image_test(NAME vtk_image_test_detects_difference
  COMMAND follicle_render_test_scene @OUTPUT@ top THRESHOLD 0.15
  BASELINE ${PROJECT_SOURCE_DIR}/tests/baselines/vtk_render_sphere_front.png LABELS vtk WILL_FAIL)
