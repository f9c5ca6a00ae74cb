# Google Benchmark programs: `build/bench/sentinel_bench` (see README, Performance).
add_executable(sentinel_bench foundation_bench.cpp planner_bench.cpp core_bench.cpp map_bench.cpp
  closed_loop_bench.cpp vehicle_bench.cpp)
target_link_libraries(sentinel_bench PRIVATE sentinel_feasibility sentinel_closed_loop sentinel_vehicle benchmark::benchmark benchmark::benchmark_main)
target_include_directories(sentinel_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
# The core benchmarks read the public suite (bench/scenarios).
target_compile_definitions(sentinel_bench PRIVATE SENTINEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
