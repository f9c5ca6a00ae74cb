# The Sentinel library: one module per folder, each its own target, from the game up to the
# command-line tool (docs/architecture.md has the picture). A module lists the modules it may
# use in DEPENDS, all of them below it; the include paths enforce it (cmake/SentinelModules.cmake)
# and the layering test checks every include.
include(SentinelModules)

# The game: geometry, scenarios and their rules, the state of a game and its outcome, the
# error types, number formatting and parsing, seeds.
sentinel_module(game
  SOURCES game/scenario.cpp game/format.cpp game/game_state.cpp game/number_text.cpp
    game/stop_condition.cpp
  PUBLIC_LIBS Eigen3::Eigen Boost::headers)

# The pursuer as a vehicle: Dubins paths of bounded curvature (docs/dubins.md).
sentinel_module(vehicle SOURCES vehicle/dubins.cpp vehicle/segment_contact.cpp DEPENDS game)

# Isaacs' evader (docs/model.md §3): dominance regions, x*, and the evaders that deviate.
sentinel_module(evader_model
  SOURCES evader_model/dominance_geometry.cpp evader_model/oval_region.cpp
    evader_model/evader_model.cpp evader_model/evader_policy.cpp
  DEPENDS game)

# The game integrated in continuous time, and the pursuer's drivers (docs/model.md §2).
sentinel_module(simulation
  SOURCES simulation/simulator.cpp simulation/drivers.cpp
  DEPENDS evader_model vehicle)

# V: the one-by-one policy's best capture order (docs/model.md §5).
sentinel_module(value SOURCES value/value.cpp DEPENDS simulation)

# Flying a path: legs of waypoints, then the one-by-one policy (docs/model.md §6).
sentinel_module(flight SOURCES flight/flight.cpp DEPENDS value)

# Reading scenarios and results, writing results: the codecs every method shares.
sentinel_module(io
  SOURCES io/scenario_io.cpp io/result_json.cpp io/json_reader.cpp io/result_reader.cpp
  DEPENDS flight
  PUBLIC_LIBS nlohmann_json::nlohmann_json yaml-cpp)

# The anytime tree planner (docs/planner.md).
sentinel_module(planner
  SOURCES planner/nearest_neighbors.cpp planner/tree_planner.cpp planner/settings.cpp
    planner/plan.cpp planner/plan_json.cpp
  DEPENDS flight io
  PRIVATE_LIBS nanoflann::nanoflann TBB::tbb)

# The optimal-control benchmark: Hermite–Simpson collocation solved with Ipopt.
sentinel_module(optimal_control
  SOURCES optimal_control/smooth_model.cpp optimal_control/collocation.cpp
    optimal_control/optimize.cpp optimal_control/optimization_json.cpp
  DEPENDS planner io
  PRIVATE_LIBS PkgConfig::IPOPT)

# The closed loop (docs/closed-loop.md): robots, motion capture, estimation, control, replanning.
sentinel_module(closed_loop
  SOURCES closed_loop/robot.cpp closed_loop/motion_capture.cpp closed_loop/estimation.cpp
    closed_loop/polar_controller.cpp closed_loop/guidance.cpp closed_loop/referee.cpp
    closed_loop/closed_loop.cpp closed_loop/closed_loop_json.cpp
    closed_loop/closed_loop_settings_io.cpp
  DEPENDS planner io
  PRIVATE_LIBS TBB::tbb)

# Feasibility maps and sweeps: many games, one per cell or case (docs/maps.md).
sentinel_module(feasibility
  SOURCES feasibility/feasibility_map.cpp feasibility/batch_spec.cpp
  DEPENDS planner io
  PRIVATE_LIBS TBB::tbb)

# Plans for an autopilot, a GIS and a ground station: CSV, GeoJSON, QGroundControl missions, the
# arena placed on the Earth by GeographicLib (docs/export.md).
sentinel_module(export SOURCES export/geodesy.cpp export/export.cpp DEPENDS io
  PRIVATE_LIBS PkgConfig::GEOGRAPHICLIB)

# Cases of a map or sweep spread over processes (MPI) and threads.
sentinel_module(distributed SOURCES distributed/cluster.cpp DEPENDS game PRIVATE_LIBS TBB::tbb)
if(MPI_CXX_FOUND)
  target_link_libraries(sentinel_distributed PRIVATE MPI::MPI_CXX)
  target_compile_definitions(sentinel_distributed PRIVATE SENTINEL_HAVE_MPI)
endif()

# Figures (Cairo: SVG, PNG, PDF) and the self-contained HTML viewer of results.
sentinel_module(plot
  SOURCES plot/painter.cpp plot/maps.cpp plot/charts.cpp plot/contour.cpp
    plot/feasibility_figure.cpp plot/render.cpp plot/viewer.cpp
  DEPENDS io planner closed_loop feasibility
  PUBLIC_LIBS PkgConfig::CAIRO)

# The command-line tool: its commands as a library (the CLI's fuzz target parses argv with
# them), and main(). The tool's own headers are "cli/...".
add_library(sentinel_cli STATIC cli/commands.cpp cli/plan_command.cpp cli/figures.cpp
  cli/interrupt.cpp
  cli/plot_command.cpp cli/outputs.cpp cli/map_command.cpp
  cli/batch_command.cpp cli/optimize_command.cpp
  cli/compare_command.cpp cli/run_command.cpp cli/progress.cpp cli/export_command.cpp)
target_link_libraries(sentinel_cli PUBLIC sentinel_plot sentinel_export sentinel_distributed sentinel_feasibility
  sentinel_optimal_control sentinel_closed_loop CLI11::CLI11 PRIVATE TBB::tbb)
target_precompile_headers(sentinel_cli PRIVATE ${SENTINEL_COMMON_PCH} <CLI/CLI.hpp>)
target_compile_options(sentinel_cli PRIVATE ${SENTINEL_GLUE_OPTIONS})
target_include_directories(sentinel_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_property(GLOBAL APPEND PROPERTY SENTINEL_MODULES cli)
set_property(GLOBAL PROPERTY SENTINEL_MODULE_DEPENDS_cli
  "plot;export;distributed;feasibility;optimal_control;closed_loop")
add_executable(sentinel cli/main.cpp)
target_link_libraries(sentinel PRIVATE sentinel_cli)
target_compile_options(sentinel PRIVATE ${SENTINEL_GLUE_OPTIONS})
# The README's build leaves the tool at build/sentinel.
set_target_properties(sentinel PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

sentinel_write_layers(${PROJECT_BINARY_DIR}/layers.json)
