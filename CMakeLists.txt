cmake_minimum_required(VERSION 3.25)
project(sentinel VERSION 0.1.0 LANGUAGES CXX)

# Sentinel: real-time planning for one pursuer against several evaders
# (G. Lau, "Path Planning Algorithms for Autonomous Border Patrol Vehicles", 2012).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SENTINEL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SENTINEL_BUILD_TESTS "Build the test suite" ON)
option(SENTINEL_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SENTINEL_BUILD_PYTHON "Build the Python module (pybind11; docs/python.md)" ON)
# The libraries are linked into the Python module (a shared object) as well as into the tool.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

add_compile_options(-Wall -Wextra -Wpedantic)

# Precompiled headers: nlohmann/json, Eigen, GoogleTest and CLI11 are in nearly every
# translation unit and dominate the build (two builds in the test command, on 2 cores).
set(SENTINEL_COMMON_PCH <nlohmann/json.hpp> <Eigen/Core> <algorithm> <cmath> <optional>
  <string> <vector> <filesystem> <functional> <sstream>)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports -Wrestrict for "literal" + std::string inside libstdc++ (GCC bug 105329,
  # fixed in 13): a false positive in the standard library's own code, not in ours.
  add_compile_options(-Wno-restrict)
  # The same libstdc++ code, inlined differently once the headers are precompiled, trips the
  # sibling false positive -Wstringop-overflow (GCC bugs 105651, 106199).
  add_compile_options(-Wno-stringop-overflow)
endif()
# The command-line glue and the tests are compiled at -O1 in Release: they are most of the
# build's translation units, and at -O3 three quarters of their compile time went to
# optimising inlined JSON, CLI11 and GoogleTest code that runs once per command or test. The
# libraries (the game, the planner, the solver) keep Release's -O3.
set(SENTINEL_GLUE_OPTIONS $<$<CONFIG:Release>:-O1>)
# The tests' own translation units. In the sanitizer build they carry no debug info (a test's
# failures name their file and line through GoogleTest; the libraries and the tool keep -g1
# for the sanitizers' reports), and the tests that drive the tool, which only start it and
# read what it writes, are not optimised: a third of that build's time went to them.
if(SENTINEL_SANITIZE)
  set(SENTINEL_UNIT_TEST_OPTIONS -g0)
  set(SENTINEL_DRIVER_TEST_OPTIONS -O0 -g0)
else()
  set(SENTINEL_UNIT_TEST_OPTIONS ${SENTINEL_GLUE_OPTIONS})
  set(SENTINEL_DRIVER_TEST_OPTIONS ${SENTINEL_GLUE_OPTIONS})
endif()
if(SENTINEL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer targets (fuzz/, docs/hardening.md): clang only. Every library is built with the
# fuzzer's coverage instrumentation; only the fuzz targets link libFuzzer's main.
option(SENTINEL_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
if(SENTINEL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SENTINEL_FUZZ needs clang (CXX=clang++): libFuzzer is part of clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(PkgConfig REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nanoflann REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
# Boost.Container's small_vector holds a game state's evaders (header-only).
find_package(Boost 1.74 REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)
# MPI (Open MPI from Debian, installed by scripts/install-deps) lets `mpirun -np N sentinel
# batch|map` spread a sweep over processes and machines (docs/maps.md); without it Sentinel
# still builds, and refuses to run under a launcher.
option(SENTINEL_USE_MPI "Build the MPI runner of map and batch when MPI is found" ON)
if(SENTINEL_USE_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API; MPI-2's C++ bindings are deprecated
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  message(STATUS "Sentinel: map and batch run under MPI (${MPIEXEC_EXECUTABLE})")
else()
  message(STATUS "Sentinel: no MPI found; map and batch run on one machine")
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
add_subdirectory(src)

if(SENTINEL_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# `cmake --install`: the libraries, their public headers, the tool, the Python module and a
# package config, so that C++ projects can `find_package(Sentinel)` (docs/python.md,
# "Installing"; tests/package builds such a project).
include(CMakePackageConfigHelpers)
# Every library module (each installs its own headers, cmake/SentinelModules.cmake).
set(SENTINEL_LIBRARIES sentinel_game sentinel_vehicle sentinel_evader_model sentinel_simulation sentinel_value
  sentinel_flight sentinel_io sentinel_planner sentinel_optimal_control sentinel_closed_loop
  sentinel_feasibility sentinel_export sentinel_distributed sentinel_plot)
install(TARGETS ${SENTINEL_LIBRARIES}
  EXPORT SentinelTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS sentinel RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT SentinelTargets NAMESPACE Sentinel::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Sentinel)
configure_package_config_file(cmake/SentinelConfig.cmake.in
  ${PROJECT_BINARY_DIR}/SentinelConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Sentinel)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/SentinelConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/SentinelConfig.cmake
  ${PROJECT_BINARY_DIR}/SentinelConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Sentinel)

if(SENTINEL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(SENTINEL_FUZZ)
  add_subdirectory(fuzz)
endif()

if(SENTINEL_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
