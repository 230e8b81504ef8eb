# GUI tests: Qt Test driving the real main window, each on an Xvfb of its own
# (FOLLICLE_RUN_WITH_XVFB, tests/CMakeLists.txt), and a screenshot of the window against its
# baseline. Also the app's session layer without Qt (app/core's SessionLoader), which the app
# drives.
add_executable(app_core_tests test_session_loader.cpp test_session_core.cpp test_animation.cpp
  test_blend_shapes.cpp)
target_link_libraries(app_core_tests PRIVATE follicle_core VTK::IOXML GTest::gtest_main
  follicle_warnings)
target_compile_definitions(app_core_tests PRIVATE ${FOLLICLE_TEST_DEFINITIONS}
  FOLLICLE_MAKE_TALKING_HEAD="$<TARGET_FILE:follicle-make-talking-head>")
add_dependencies(app_core_tests follicle-make-talking-head)
vtk_module_autoinit(TARGETS app_core_tests MODULES ${VTK_LIBRARIES})
gtest_discover_tests(app_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app_core)

find_package(Qt5 5.15 REQUIRED COMPONENTS Test GLOBAL)
add_executable(gui_tests test_app.cpp)
set_target_properties(gui_tests PROPERTIES AUTOMOC ON
  CROSSCOMPILING_EMULATOR ${FOLLICLE_RUN_WITH_XVFB})
target_link_libraries(gui_tests PRIVATE follicle_gui Qt5::Test VTK::IOXML follicle_warnings)
target_compile_definitions(gui_tests PRIVATE ${FOLLICLE_TEST_DEFINITIONS}
  FOLLICLE_CLI="$<TARGET_FILE:follicle-cli>"
  FOLLICLE_MAKE_TALKING_HEAD="$<TARGET_FILE:follicle-make-talking-head>")
add_dependencies(gui_tests follicle-make-talking-head)
vtk_module_autoinit(TARGETS gui_tests MODULES ${VTK_LIBRARIES} VTK::GUISupportQt)
foreach(name placementStrokeGrowsOnlyNearTheStroke combDragTurnsStrandsTowardsTheDrag
    fasterDragCombsMore colourBrushRecoloursOnlyStrandsUnderIt undoRestoresAndRedoReapplies
    saveThenLoadGivesIdenticalStrands singleStrandIsPlacedAtTheHitPoint autosaveRecoversAfterACrash
    appKilledAfterAStrokeIsRecovered
    statisticsPanelFollowsStrokes styleChangeKeepsTheSurfaceAndItsDistanceField
    heatMapViewShowsDistortion marschnerShadowsTheSkinUnderTheBeard
    atlasMappingShowsItsChartsAndIsMadeOnce badStyleKeepsTheSession
    fileOpenOfABadFileLeavesAnAnsweringApp exportWritesWhatTheCliExports
    fastStrokePaintsAContinuousBand slowThenFastCombLaysTipsAlongTheStroke
    mirroredStrokePaintsAMirroredMap stylePanelMaxLengthRegrowsAndUndoes
    wheelOverAStylePanelFieldEditsNothing playTogglesToPauseAndGrows
    statusBarShowsTheToolAndBrushesFollowTheModel screenSizedBrushKeepsItsSizeOnScreen
    cameraDragDrawsThePreviewThenTheGroom brushBallFollowsTheCameraUnderTheCursor
    smoothDragEvensOutTheComb puffDragRaisesTheBeardOffTheSkin cutDragShortensOnlyUnderTheBrush
    wheelBurstDrawsFewFrames curlBrushPaintedWithTheMouseCurlsTheBeardAndUndoes
    mapBrushesHaveTheirToolsAndShowTheirMaps createdMapsAreAutosavedAndRecovered
    animationScrubsAndPlaysWithTheMouse)
  add_test(NAME gui.${name} COMMAND gui_tests ${name})
  set_tests_properties(gui.${name} PROPERTIES LABELS gui TIMEOUT 120
    ENVIRONMENT "XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/data")
endforeach()

# Threshold 1.0, above the default 0.15: the window holds Qt's widgets and text (antialiased
# glyphs, slider handles, the status bar's counts), which move by a pixel between runs; that is
# far below what a missing groom or dock gives (the head's region blanked: error 3950; the
# toolbox painted over: 54687).
follicle_add_image_test(NAME gui_main_window
  COMMAND follicle --screenshot @OUTPUT@ --size 1100x760
  THRESHOLD 1.0
  LABELS gui)

# The app on an isosurface, with a style given by --style (which Qt would otherwise take for
# its widget style): opens, renders, exits 0.
add_test(NAME gui.screenshot_volume_with_style
  COMMAND ${FOLLICLE_RUN_WITH_XVFB} $<TARGET_FILE:follicle>
    --volume ${CMAKE_BINARY_DIR}/tests/cli/volumes/blobs.vti --iso 0.5
    --style ${PROJECT_SOURCE_DIR}/data/styles/bunny-fur/style.json
    --screenshot ${CMAKE_BINARY_DIR}/tests/Testing/Temporary/gui_volume.png --size 800x600)
set_tests_properties(gui.screenshot_volume_with_style PROPERTIES LABELS gui TIMEOUT 120
  FIXTURES_REQUIRED iso_volumes FAIL_REGULAR_EXPRESSION "invalid style override|[Cc]annot open")
# Finite elements (issue 19): the infarcted heart's strain isosurface from a .vtu.
add_test(NAME gui.screenshot_heart_volume
  COMMAND ${FOLLICLE_RUN_WITH_XVFB} $<TARGET_FILE:follicle>
    --volume ${CMAKE_BINARY_DIR}/tests/cli/volumes/heart-infarct.vtu --iso -0.2
    --style ${PROJECT_SOURCE_DIR}/data/styles/bunny-fur/style.json
    --screenshot ${CMAKE_BINARY_DIR}/tests/Testing/Temporary/gui_heart.png --size 800x600)
set_tests_properties(gui.screenshot_heart_volume PROPERTIES LABELS gui TIMEOUT 120
  FIXTURES_REQUIRED iso_volumes FAIL_REGULAR_EXPRESSION "invalid style override|[Cc]annot open")

# Issue 13: a start-up mesh that cannot be opened ends the app with status 1 and one line on
# stderr naming the file (it exited 0, silently). XDG_RUNTIME_DIR: Qt warns without one.
set(runtime_dir ${CMAKE_CURRENT_BINARY_DIR}/runtime)
file(MAKE_DIRECTORY ${runtime_dir})
file(CHMOD ${runtime_dir} DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
add_test(NAME gui.screenshot_of_a_mesh_that_is_not_one_fails
  COMMAND ${FOLLICLE_RUN_WITH_XVFB} ${CMAKE_COMMAND} -DEXPECT_EXIT=1 "-DEXPECT_STDERR=unknown mesh format"
    -DEXPECT_FILE=/etc/passwd -P ${PROJECT_SOURCE_DIR}/tests/cli/ExpectExit.cmake --
    $<TARGET_FILE:follicle> --mesh /etc/passwd
    --screenshot ${CMAKE_BINARY_DIR}/tests/Testing/Temporary/gui_not_a_mesh.png)
add_test(NAME gui.screenshot_of_a_style_that_is_not_one_fails
  COMMAND ${FOLLICLE_RUN_WITH_XVFB} ${CMAKE_COMMAND} -DEXPECT_EXIT=1 "-DEXPECT_STDERR=invalid JSON"
    -DEXPECT_FILE=/etc/passwd -P ${PROJECT_SOURCE_DIR}/tests/cli/ExpectExit.cmake --
    $<TARGET_FILE:follicle> --style /etc/passwd
    --screenshot ${CMAKE_BINARY_DIR}/tests/Testing/Temporary/gui_not_a_style.png)
set_tests_properties(gui.screenshot_of_a_mesh_that_is_not_one_fails
  gui.screenshot_of_a_style_that_is_not_one_fails PROPERTIES LABELS gui TIMEOUT 120
  ENVIRONMENT "XDG_RUNTIME_DIR=${runtime_dir}")

# The same without --screenshot, answered as a person would (xdotool): the message comes alone,
# then the app exits 1. The corrupt map on the bunny with one thread fails after the progress
# dialog has shown. Each on an X server of its own, so no other client's window is on top.
add_test(NAME gui.startup_with_a_mesh_that_is_not_one_exits_1
  COMMAND ${FOLLICLE_RUN_WITH_XVFB} ${CMAKE_CURRENT_SOURCE_DIR}/startup_failure.sh /etc/passwd
    $<TARGET_FILE:follicle> --mesh /etc/passwd)
add_test(NAME gui.startup_with_a_corrupt_map_exits_1
  COMMAND ${FOLLICLE_RUN_WITH_XVFB} ${CMAKE_CURRENT_SOURCE_DIR}/startup_failure.sh placement.png
    $<TARGET_FILE:follicle> --threads 1 --mesh ${FOLLICLE_MESH_DIR}/bunny00.off
    --style ${PROJECT_SOURCE_DIR}/tests/bad_inputs/maps/corrupt_png/style.json)
set_tests_properties(gui.startup_with_a_mesh_that_is_not_one_exits_1
  gui.startup_with_a_corrupt_map_exits_1 PROPERTIES LABELS gui TIMEOUT 180)

# The app starts without OpenImageIO too (only the follicle_oiio module links it).
add_test(NAME gui.no_openimageio_at_startup
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:follicle>
    -P ${PROJECT_SOURCE_DIR}/tests/cli/CheckNoOpenImageIO.cmake)
set_tests_properties(gui.no_openimageio_at_startup PROPERTIES LABELS gui)
