find_package(benchmark REQUIRED)
add_executable(bench_growth bench_growth.cpp)
target_link_libraries(bench_growth PRIVATE Follicle::hair benchmark::benchmark follicle_warnings)
target_compile_definitions(bench_growth PRIVATE ${FOLLICLE_TEST_DEFINITIONS})

# Rendering benchmarks: needs an X display (run under xvfb-run; see bench_render.cpp).
if(FOLLICLE_BUILD_VTK)
  add_executable(bench_render bench_render.cpp)
  target_link_libraries(bench_render PRIVATE Follicle::vtk_widgets benchmark::benchmark
    follicle_warnings)
  vtk_module_autoinit(TARGETS bench_render MODULES ${VTK_LIBRARIES})
endif()
