# Unit tests live beside the code they cover (src/<module>/*_test.cpp); the tests that drive
# the command-line tool live in tests/cli. All run through CTest.
file(GLOB SENTINEL_UNIT_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*/*_test.cpp)
# The sanitizer pass looks for memory errors and undefined behaviour, which a quarter of the
# heaviest oracle tests' random cases exercise as well as all of them; it runs 5 to 10 times
# slower, and the test command must stay under 20 minutes. The Release pass runs every case.
if(SENTINEL_SANITIZE)
  set(SENTINEL_TEST_SCALE 4)
else()
  set(SENTINEL_TEST_SCALE 1)
endif()
add_executable(sentinel_tests ${SENTINEL_UNIT_TESTS})
# OMPL's DubinsStateSpace is a test reference for src/vehicle (Debian's libompl-dev). Found by
# hand: Debian's omplConfig.cmake links the development files of Boost's serialization,
# filesystem and system libraries and of ODE, none of which the state space needs, and the
# shared libompl brings its own run-time dependencies.
find_path(SENTINEL_OMPL_INCLUDE_DIR ompl/base/spaces/DubinsStateSpace.h PATH_SUFFIXES ompl-1.5
  REQUIRED)
find_library(SENTINEL_OMPL_LIBRARY NAMES ompl REQUIRED)
target_link_libraries(sentinel_tests PRIVATE sentinel_feasibility sentinel_plot sentinel_export sentinel_optimal_control
  sentinel_closed_loop sentinel_vehicle ${SENTINEL_OMPL_LIBRARY} GTest::gtest GTest::gtest_main)
target_include_directories(sentinel_tests SYSTEM PRIVATE ${SENTINEL_OMPL_INCLUDE_DIR})
target_include_directories(sentinel_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(sentinel_tests PRIVATE SENTINEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SENTINEL_TEST_SCALE=${SENTINEL_TEST_SCALE})
target_precompile_headers(sentinel_tests PRIVATE ${SENTINEL_COMMON_PCH} <gtest/gtest.h> <random>)
target_compile_options(sentinel_tests PRIVATE ${SENTINEL_UNIT_TEST_OPTIONS})
# NO_PRETTY_VALUES: a parameter's bytes (addresses among them) would name the test, a name that
# changes from build to build; the index or the suite's own name generator names it instead.
gtest_discover_tests(sentinel_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES TIMEOUT 600)

file(GLOB SENTINEL_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp)
if(SENTINEL_CLI_TESTS)
  add_executable(sentinel_cli_tests ${SENTINEL_CLI_TESTS})
  target_link_libraries(sentinel_cli_tests PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(sentinel_cli_tests PRIVATE
    SENTINEL_BINARY="$<TARGET_FILE:sentinel>"
    SENTINEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SENTINEL_TEST_SCALE=${SENTINEL_TEST_SCALE}
    # Empty without MPI: then the mpirun tests skip themselves.
    SENTINEL_MPIEXEC="$<$<BOOL:${MPI_CXX_FOUND}>:${MPIEXEC_EXECUTABLE}>")
  add_dependencies(sentinel_cli_tests sentinel)
  target_compile_options(sentinel_cli_tests PRIVATE ${SENTINEL_DRIVER_TEST_OPTIONS})
  target_precompile_headers(sentinel_cli_tests PRIVATE <gtest/gtest.h> <nlohmann/json.hpp> <string>
    <vector> <filesystem>)
  gtest_discover_tests(sentinel_cli_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES TIMEOUT 600)
endif()
add_subdirectory(viewer)

# The Python module's tests and examples, and the installed package (tests/python).
if(SENTINEL_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# The layers (docs/architecture.md): every include of the library goes down the modules'
# declared dependencies (build/layers.json, from src/CMakeLists.txt), checked file by file; the
# checker's own test plants an upward include, a private one and a cycle, and expects each to fail.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME Layering.includes
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.py
    ${PROJECT_BINARY_DIR}/layers.json ${PROJECT_SOURCE_DIR}/src)
add_test(NAME Layering.checker_catches_upward_includes
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.py --self-test)
