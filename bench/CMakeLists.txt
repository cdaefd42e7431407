find_package(benchmark REQUIRED)
add_executable(tank_bench tank_bench.cpp)
target_link_libraries(tank_bench PRIVATE etank_tank benchmark::benchmark benchmark::benchmark_main etank_warnings)
