find_package(benchmark REQUIRED)
add_executable(bench_growth bench_growth.cpp)
target_link_libraries(bench_growth PRIVATE Follicle::hair benchmark::benchmark follicle_warnings)
target_compile_definitions(bench_growth PRIVATE ${FOLLICLE_TEST_DEFINITIONS})
# The lab (issue 5): distortion report, statistics of 1M strands, LSCM on the seamed bunny.
add_executable(bench_lab bench_lab.cpp)
target_link_libraries(bench_lab PRIVATE Follicle::hair benchmark::benchmark follicle_warnings)
target_compile_definitions(bench_lab PRIVATE ${FOLLICLE_TEST_DEFINITIONS})

# Atlases (issue 17): the whole bunny, with charting, flattening and packing apart.
add_executable(bench_atlas bench_atlas.cpp)
target_link_libraries(bench_atlas PRIVATE Follicle::hair benchmark::benchmark follicle_warnings)
target_compile_definitions(bench_atlas PRIVATE ${FOLLICLE_TEST_DEFINITIONS})

# Rendering benchmarks: needs an X display (run under xvfb-run; see bench_render.cpp).
if(FOLLICLE_BUILD_VTK)
  add_executable(bench_render bench_render.cpp)
  target_link_libraries(bench_render PRIVATE Follicle::vtkHairWidgets benchmark::benchmark
    follicle_warnings)
  vtk_module_autoinit(TARGETS bench_render MODULES ${VTK_LIBRARIES})
  # Isosurfaces: Follicle against vtkMarchingCubes and vtkFlyingEdges3D (no display needed).
  add_executable(bench_isosurface bench_isosurface.cpp)
  target_link_libraries(bench_isosurface PRIVATE Follicle::vtkHairWidgets VTK::FiltersCore
    benchmark::benchmark follicle_warnings follicle_test_support)
  vtk_module_autoinit(TARGETS bench_isosurface MODULES ${VTK_LIBRARIES})
  # Finite elements: 1M linear hexahedra against vtkContourFilter; higher-order triangles/s.
  add_executable(bench_elements bench_elements.cpp)
  target_link_libraries(bench_elements PRIVATE Follicle::vtkHairWidgets VTK::FiltersCore VTK::IOXML
    benchmark::benchmark
    follicle_warnings follicle_test_support)
  vtk_module_autoinit(TARGETS bench_elements MODULES ${VTK_LIBRARIES})
endif()

# follicle-cli grow on the bunny, stage by stage: reading, preparation, the style's maps, the
# collision surface's parts, the strand cap, the growth (issue 12's whole-process floor).
if(FOLLICLE_BUILD_VTK)
  add_executable(bench_preparation bench_preparation.cpp)
  target_link_libraries(bench_preparation PRIVATE Follicle::vtkHairWidgets Follicle::hair
    benchmark::benchmark follicle_warnings)
  target_compile_definitions(bench_preparation PRIVATE ${FOLLICLE_TEST_DEFINITIONS})
  vtk_module_autoinit(TARGETS bench_preparation MODULES ${VTK_LIBRARIES})
endif()

# The styling app's stroke: pick + stamp + regrow + render-data update per stamp (X display).
if(FOLLICLE_BUILD_VTK)
  add_executable(bench_stroke bench_stroke.cpp)
  target_link_libraries(bench_stroke PRIVATE follicle_core benchmark::benchmark follicle_warnings)
  target_compile_definitions(bench_stroke PRIVATE ${FOLLICLE_TEST_DEFINITIONS})
  vtk_module_autoinit(TARGETS bench_stroke MODULES ${VTK_LIBRARIES})
endif()
