# A C++ project that uses an installed Sentinel, as a user's would (docs/python.md,
# "Building and importing"): the test suite installs Sentinel into a prefix, then builds this
# with -DCMAKE_PREFIX_PATH=<prefix> and runs it (CTest: Package.find_package).
cmake_minimum_required(VERSION 3.25)
project(sentinel_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Sentinel 0.1 REQUIRED)
add_executable(sentinel_consumer main.cpp)
# Every installed library, each by its own target: a target the package does not export, or one
# whose dependencies it does not find, fails this build.
target_link_libraries(sentinel_consumer PRIVATE Sentinel::sentinel_game Sentinel::sentinel_vehicle
  Sentinel::sentinel_evader_model Sentinel::sentinel_simulation Sentinel::sentinel_value
  Sentinel::sentinel_flight Sentinel::sentinel_io Sentinel::sentinel_planner
  Sentinel::sentinel_optimal_control Sentinel::sentinel_closed_loop Sentinel::sentinel_feasibility
  Sentinel::sentinel_distributed Sentinel::sentinel_plot)
