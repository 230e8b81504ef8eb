# Tests of the vtkHairWidgets module, and the image-test machinery every rendering test of Follicle uses.
#
# These tests render: they need an X server even off-screen (Debian's VTK 9.1 has no EGL or
# OSMesa). Each gets one of its own from ${FOLLICLE_RUN_WITH_XVFB} (tests/CMakeLists.txt), so a
# plain `ctest --test-dir <build>` runs them.

# VTK's targets and VTK_LIBRARIES come from the top-level CMakeLists.txt.

# Compares a PNG with its baseline; used by follicle_add_image_test and by the tests below.
add_executable(follicle_image_compare image_compare.cxx)
target_link_libraries(follicle_image_compare PRIVATE VTK::IOImage VTK::ImagingCore
  VTK::CommonDataModel follicle_warnings)
target_compile_definitions(follicle_image_compare PRIVATE ${FOLLICLE_TEST_DEFINITIONS})

include(${CMAKE_CURRENT_SOURCE_DIR}/FollicleImageTest.cmake)

# GoogleTest suites (names start with Vtk).
file(GLOB VTK_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vtk_tests ${VTK_TEST_SOURCES})
target_link_libraries(vtk_tests PRIVATE Follicle::vtkHairWidgets VTK::FiltersCore VTK::IOImage
  VTK::IOXML GTest::gtest_main follicle_warnings follicle_test_support)
target_compile_definitions(vtk_tests PRIVATE ${FOLLICLE_TEST_DEFINITIONS}
  FOLLICLE_IMAGE_COMPARE="$<TARGET_FILE:follicle_image_compare>")
add_dependencies(vtk_tests follicle_image_compare)
vtk_module_autoinit(TARGETS vtk_tests MODULES ${VTK_LIBRARIES})
set_target_properties(vtk_tests PROPERTIES CROSSCOMPILING_EMULATOR ${FOLLICLE_RUN_WITH_XVFB})
include(GoogleTest)
gtest_discover_tests(vtk_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS vtk)

# Image tests of the renderer itself, on a procedural sphere scene.
add_executable(follicle_render_test_scene render_test_scene.cxx)
target_link_libraries(follicle_render_test_scene PRIVATE Follicle::vtkHairWidgets follicle_warnings)
vtk_module_autoinit(TARGETS follicle_render_test_scene MODULES ${VTK_LIBRARIES})

foreach(view IN ITEMS front top)
  follicle_add_image_test(NAME vtk_render_sphere_${view}
    COMMAND follicle_render_test_scene @OUTPUT@ ${view} THRESHOLD 0.15 LABELS vtk)
endforeach()
# The helper must be able to fail: the top view compared with the front view's baseline.
follicle_add_image_test(NAME vtk_image_test_detects_difference
  COMMAND follicle_render_test_scene @OUTPUT@ top THRESHOLD 0.15
  BASELINE ${PROJECT_SOURCE_DIR}/tests/baselines/vtk_render_sphere_front.png LABELS vtk WILL_FAIL)

# vtkHairStrandActor's modes on the same scene (issue 3). Flat, asked for explicitly, must still
# match the front baseline drawn before shading existed.
follicle_add_image_test(NAME vtk_render_sphere_flat
  COMMAND follicle_render_test_scene @OUTPUT@ front --shading flat THRESHOLD 0.15
  BASELINE ${PROJECT_SOURCE_DIR}/tests/baselines/vtk_render_sphere_front.png LABELS vtk)
follicle_add_image_test(NAME vtk_render_sphere_kajiya_kay
  COMMAND follicle_render_test_scene @OUTPUT@ front --shading kajiya-kay THRESHOLD 0.15
  LABELS vtk)
# Kajiya-Kay must differ from flat: the Kajiya-Kay image against the flat baseline fails.
follicle_add_image_test(NAME vtk_kajiya_kay_differs_from_flat
  COMMAND follicle_render_test_scene @OUTPUT@ front --shading kajiya-kay THRESHOLD 0.15
  BASELINE ${PROJECT_SOURCE_DIR}/tests/baselines/vtk_render_sphere_front.png LABELS vtk WILL_FAIL)
# Wide lines on a driver whose widest line is 1 pixel: VTK's geometry shader path.
follicle_add_image_test(NAME vtk_render_sphere_kajiya_kay_wide
  COMMAND follicle_render_test_scene @OUTPUT@ front --shading kajiya-kay --line-width 6
    --small-line-driver THRESHOLD 0.15 LABELS vtk)
follicle_add_image_test(NAME vtk_render_sphere_root_to_tip
  COMMAND follicle_render_test_scene @OUTPUT@ front --shading kajiya-kay --root-to-tip 0.8
  THRESHOLD 0.15 LABELS vtk)
# World width: the same strands at zoom 1 and 0.5 (half the pixels per world unit).
follicle_add_image_test(NAME vtk_render_sphere_world_width_near
  COMMAND follicle_render_test_scene @OUTPUT@ front --shading kajiya-kay --world-width 0.03
  THRESHOLD 0.15 LABELS vtk)
follicle_add_image_test(NAME vtk_render_sphere_world_width_far
  COMMAND follicle_render_test_scene @OUTPUT@ front --shading kajiya-kay --world-width 0.03
    --zoom 0.5 THRESHOLD 0.15 LABELS vtk)
follicle_add_image_test(NAME vtk_render_sphere_volume
  COMMAND follicle_render_test_scene @OUTPUT@ left --show-volume THRESHOLD 0.15 LABELS vtk)
follicle_add_image_test(NAME vtk_render_sphere_texture
  COMMAND follicle_render_test_scene @OUTPUT@ front --texture-surface THRESHOLD 0.15 LABELS vtk)
