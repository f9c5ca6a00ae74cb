// Uses an installed Sentinel through its package config: reads a scenario, computes V and a
// plan, and touches each installed library once, so that a missing header, target or link
// dependency in the package fails this build or this run.
#include <sentinel/batch.hpp>
#include <sentinel/closed_loop.hpp>
#include <sentinel/cluster.hpp>
#include <sentinel/dubins.hpp>
#include <sentinel/evader_model.hpp>
#include <sentinel/feasibility_map.hpp>
#include <sentinel/flight.hpp>
#include <sentinel/io.hpp>
#include <sentinel/optimal_control.hpp>
#include <sentinel/planner.hpp>
#include <sentinel/plot.hpp>
#include <sentinel/result_json.hpp>
#include <sentinel/simulation.hpp>
#include <sentinel/value.hpp>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: sentinel_consumer SCENARIO\n";
    return 2;
  }
  const sentinel::Scenario scenario = sentinel::load_scenario(argv[1]);  // io
  const sentinel::GameConstants game(scenario);                          // game
  const sentinel::GameState start = sentinel::GameState::initial(scenario, game);
  const auto one_on_one =  // evader_model
      sentinel::spse_value(game.one_on_one(0), scenario.pursuer.position,
                           scenario.evaders.positions[0]);
  sentinel::GameState chased = start;  // simulation
  sentinel::PolicyDriver driver({0});
  sentinel::Simulator(game).run(chased, driver);
  const sentinel::ValueResult v = sentinel::state_value(game, start);  // value
  const sentinel::Flight policy = sentinel::fly(scenario);             // flight
  sentinel::PlannerSettings settings;                                  // planner
  settings.max_nodes = 200;
  const sentinel::Plan plan = sentinel::plan(scenario, settings);
  sentinel::OptimizeSettings{}.validate();                              // optimal_control
  const sentinel::Scenario robot = sentinel::default_robot_scenario();  // closed_loop
  sentinel::MapSettings map;                                            // feasibility
  map.columns = map.rows = 3;
  const sentinel::Vec2 cell = sentinel::map_cell_point(scenario, map, 1, 1);
  const bool mpi = sentinel::Cluster::mpi_built_in();                  // distributed
  const sentinel::DubinsPath turn = sentinel::shortest_path_to_point(  // vehicle
      {scenario.pursuer.position, 0.0}, scenario.evaders.positions[0], 0.5);
  std::cout << "V " << v.outcome.distance << " (flown " << policy.value.distance << "), plan "
            << plan.result.value().distance << ", one-on-one " << (one_on_one ? *one_on_one : -1.0)
            << ", chase ended at t = " << chased.time << ", robot case with "
            << robot.evader_count() << " evaders, map cell [" << cell.x() << ", " << cell.y()
            << "], MPI " << (mpi ? "yes" : "no") << ", Dubins " << sentinel::word_name(turn.word)
            << " " << turn.length() << " m, figure kind "
            << sentinel::figure_kind_name(sentinel::FigureKind::plan) << ", JSON "  // plot
            << sentinel::result_to_json(scenario, plan.result, "plan")["format"] << "\n";
  // The planner's plan is never worse than the one-by-one policy from the start.
  return plan.result.value().better_than(policy.value) || plan.result.value() == policy.value ? 0
                                                                                              : 1;
}
