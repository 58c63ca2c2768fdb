find_package(benchmark REQUIRED)
add_executable(bench_planar bench_planar.cpp)
target_link_libraries(bench_planar PRIVATE raycert::exact raycert_sets benchmark::benchmark)
