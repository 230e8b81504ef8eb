# GUI tests: Qt Test driving the real main window under Xvfb (scripts/test.sh runs ctest inside
# one xvfb-run), and a screenshot of the window against its baseline.
find_package(Qt5 5.15 REQUIRED COMPONENTS Test GLOBAL)
add_executable(gui_tests test_app.cpp)
set_target_properties(gui_tests PROPERTIES AUTOMOC ON)
target_link_libraries(gui_tests PRIVATE follicle_gui Qt5::Test follicle_warnings)
target_compile_definitions(gui_tests PRIVATE ${FOLLICLE_TEST_DEFINITIONS})
vtk_module_autoinit(TARGETS gui_tests MODULES ${VTK_LIBRARIES} VTK::GUISupportQt)
foreach(name placementStrokeGrowsOnlyNearTheStroke combDragTurnsStrandsTowardsTheDrag
    fasterDragCombsMore colourBrushRecoloursOnlyStrandsUnderIt undoRestoresAndRedoReapplies
    saveThenLoadGivesIdenticalStrands singleStrandIsPlacedAtTheHitPoint autosaveRecoversAfterACrash
    appKilledAfterAStrokeIsRecovered
    statisticsPanelFollowsStrokes styleChangeKeepsTheSurfaceAndItsDistanceField
    heatMapViewShowsDistortion badStyleKeepsTheSession)
  add_test(NAME gui.${name} COMMAND gui_tests ${name})
  set_tests_properties(gui.${name} PROPERTIES LABELS gui TIMEOUT 120
    ENVIRONMENT "XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/data")
endforeach()

follicle_add_image_test(NAME gui_main_window
  COMMAND follicle --screenshot @OUTPUT@ --size 1100x760
  THRESHOLD 1.0
  LABELS gui)

# The app on an isosurface, with a style given by --style (which Qt would otherwise take for
# its widget style): opens, renders, exits 0.
add_test(NAME gui.screenshot_volume_with_style
  COMMAND follicle --volume ${CMAKE_BINARY_DIR}/tests/cli/volumes/blobs.vti --iso 0.5
    --style ${PROJECT_SOURCE_DIR}/data/styles/bunny-fur/style.json
    --screenshot ${CMAKE_BINARY_DIR}/tests/Testing/Temporary/gui_volume.png --size 800x600)
set_tests_properties(gui.screenshot_volume_with_style PROPERTIES LABELS gui TIMEOUT 120
  FIXTURES_REQUIRED iso_volumes FAIL_REGULAR_EXPRESSION "invalid style override|cannot open")
