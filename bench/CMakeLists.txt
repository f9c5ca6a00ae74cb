# Google Benchmark programs: `build/bench/sentinel_bench` (see README, Performance).
add_executable(sentinel_bench foundation_bench.cpp planner_bench.cpp)
target_link_libraries(sentinel_bench PRIVATE sentinel_core benchmark::benchmark benchmark::benchmark_main)
target_include_directories(sentinel_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
