find_package(benchmark REQUIRED)
add_executable(bench_growth bench_growth.cpp)
target_link_libraries(bench_growth PRIVATE Follicle::hair benchmark::benchmark follicle_warnings)
target_compile_definitions(bench_growth PRIVATE ${FOLLICLE_TEST_DEFINITIONS})
