# The HTML viewer in a real headless Chromium (skipped, with a message saying so, where no
# Chromium is installed), and `sentinel plot` driven from the outside.
find_program(SENTINEL_CHROMIUM NAMES chromium chromium-browser google-chrome-stable google-chrome)
if(NOT SENTINEL_CHROMIUM)
  set(SENTINEL_CHROMIUM "")
endif()

add_executable(sentinel_viewer_tests viewer_test.cpp plot_cli_test.cpp)
target_link_libraries(sentinel_viewer_tests PRIVATE sentinel_plot
  GTest::gtest GTest::gtest_main)
target_include_directories(sentinel_viewer_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(sentinel_viewer_tests PRIVATE
  SENTINEL_BINARY="$<TARGET_FILE:sentinel>"
  SENTINEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SENTINEL_CHROMIUM="${SENTINEL_CHROMIUM}")
add_dependencies(sentinel_viewer_tests sentinel)
target_precompile_headers(sentinel_viewer_tests PRIVATE ${SENTINEL_COMMON_PCH} <gtest/gtest.h>)
target_compile_options(sentinel_viewer_tests PRIVATE ${SENTINEL_DRIVER_TEST_OPTIONS})
gtest_discover_tests(sentinel_viewer_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES TIMEOUT 120)
