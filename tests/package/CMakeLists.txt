# A C++ project that uses an installed Sentinel, as a user's would (docs/python.md,
# "Building and importing"): the test suite installs Sentinel into a prefix, then builds this
# with -DCMAKE_PREFIX_PATH=<prefix> and runs it (CTest: Package.find_package).
cmake_minimum_required(VERSION 3.25)
project(sentinel_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Sentinel 0.1 REQUIRED)
add_executable(sentinel_consumer main.cpp)
target_link_libraries(sentinel_consumer PRIVATE Sentinel::sentinel_core Sentinel::sentinel_plot
  Sentinel::sentinel_optimal_control Sentinel::sentinel_closed_loop)
