# libFuzzer targets (docs/hardening.md): each reader that takes what another program wrote.
# Built in the clang sanitizer tree (scripts/test sets SENTINEL_FUZZ=ON); CTest runs each for
# SENTINEL_FUZZ_SECONDS from its seed corpus in the repository, into a working corpus in the
# build tree. scripts/fuzz runs them for longer.
set(SENTINEL_FUZZ_SECONDS 15 CACHE STRING "Seconds each fuzz target runs under CTest")
set(SENTINEL_FUZZ_TARGETS scenario_reader result_reader waypoint_list cli_args)
foreach(name IN LISTS SENTINEL_FUZZ_TARGETS)
  add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
  target_link_libraries(${name}_fuzzer PRIVATE sentinel_cli)
  target_include_directories(${name}_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  # One unit per target: a unity batch would put four LLVMFuzzerTestOneInput in one file.
  set_target_properties(${name}_fuzzer PROPERTIES UNITY_BUILD OFF)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name}/)
  file(MAKE_DIRECTORY ${work} ${artifacts})
  # -timeout: an input that takes 10 s is a hang; -rss_limit_mb: 2 GB is a leak or a blow-up.
  add_test(NAME Fuzz.${name}
    COMMAND ${name}_fuzzer -max_total_time=${SENTINEL_FUZZ_SECONDS} -timeout=10
      -rss_limit_mb=2048 -print_final_stats=1 -dict=${CMAKE_CURRENT_SOURCE_DIR}/dictionaries/${name}.dict
      -artifact_prefix=${artifacts} ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(Fuzz.${name} PROPERTIES TIMEOUT 600 LABELS fuzz)
endforeach()
