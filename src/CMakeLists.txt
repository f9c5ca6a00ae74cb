# The Sentinel library: one folder per module, each named for what it holds.
add_library(sentinel_core
  game/scenario.cpp
  game/format.cpp
  evader_model/dominance_geometry.cpp
  evader_model/oval_region.cpp
  evader_model/evader_model.cpp
  evader_model/evader_policy.cpp
  simulation/game_state.cpp
  simulation/simulator.cpp
  simulation/drivers.cpp
  value/value.cpp
  simulation/play.cpp
  planner/nearest_neighbors.cpp
  planner/tree_planner.cpp
  planner/settings.cpp
  planner/plan.cpp
  io/scenario_io.cpp
  io/result_json.cpp
  io/waypoint_file.cpp
  io/number_text.cpp
  feasibility/feasibility_map.cpp
  io/batch_spec.cpp
)
target_precompile_headers(sentinel_core PRIVATE ${SENTINEL_COMMON_PCH})
target_include_directories(sentinel_core
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sentinel_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp nanoflann::nanoflann TBB::tbb)

add_subdirectory(plot)

# The optimal-control benchmark: Hermite–Simpson collocation solved with Ipopt.
add_library(sentinel_optimal_control optimal_control/smooth_model.cpp
  optimal_control/collocation.cpp optimal_control/optimize.cpp)
target_link_libraries(sentinel_optimal_control PUBLIC sentinel_core PRIVATE PkgConfig::IPOPT)
target_include_directories(sentinel_optimal_control PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_precompile_headers(sentinel_optimal_control PRIVATE ${SENTINEL_COMMON_PCH})

# The closed loop's parts (docs/closed-loop.md): robots, motion capture, estimation, control.
add_library(sentinel_closed_loop closed_loop/robot.cpp closed_loop/motion_capture.cpp
  closed_loop/estimation.cpp closed_loop/polar_controller.cpp
  closed_loop/closed_loop.cpp closed_loop/closed_loop_json.cpp
  closed_loop/closed_loop_settings_io.cpp)
target_link_libraries(sentinel_closed_loop PUBLIC sentinel_core PRIVATE TBB::tbb yaml-cpp)
target_include_directories(sentinel_closed_loop PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_precompile_headers(sentinel_closed_loop PRIVATE ${SENTINEL_COMMON_PCH})

# Cases of a map or sweep spread over processes (MPI) and threads.
add_library(sentinel_distributed distributed/cluster.cpp)
target_link_libraries(sentinel_distributed PUBLIC sentinel_core PRIVATE TBB::tbb)
if(MPI_CXX_FOUND)
  target_link_libraries(sentinel_distributed PRIVATE MPI::MPI_CXX)
  target_compile_definitions(sentinel_distributed PRIVATE SENTINEL_HAVE_MPI)
endif()

# The command-line tool: its commands as a library (the CLI's fuzz target parses argv with
# them), and main().
add_library(sentinel_cli STATIC cli/commands.cpp cli/plan_command.cpp cli/figures.cpp
  cli/plot_command.cpp cli/outputs.cpp cli/map_command.cpp
  cli/batch_command.cpp cli/optimize_command.cpp
  cli/compare_command.cpp cli/run_command.cpp)
target_link_libraries(sentinel_cli PUBLIC sentinel_core sentinel_plot sentinel_distributed
  sentinel_optimal_control sentinel_closed_loop CLI11::CLI11 PRIVATE TBB::tbb)
target_precompile_headers(sentinel_cli PRIVATE ${SENTINEL_COMMON_PCH} <CLI/CLI.hpp>)
target_compile_options(sentinel_cli PRIVATE ${SENTINEL_GLUE_OPTIONS})
target_include_directories(sentinel_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(sentinel cli/main.cpp)
target_link_libraries(sentinel PRIVATE sentinel_cli)
target_compile_options(sentinel PRIVATE ${SENTINEL_GLUE_OPTIONS})
# The README's build leaves the tool at build/sentinel.
set_target_properties(sentinel PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
