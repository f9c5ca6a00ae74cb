// Uses an installed Sentinel through its package config: reads a scenario, computes V and a
// plan, and touches each installed library once, so that a missing header, target or link
// dependency in the package fails this build or this run.
#include <sentinel/closed_loop.hpp>
#include <sentinel/io.hpp>
#include <sentinel/optimal_control.hpp>
#include <sentinel/planner.hpp>
#include <sentinel/plot.hpp>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: sentinel_consumer SCENARIO\n";
    return 2;
  }
  const sentinel::Scenario scenario = sentinel::load_scenario(argv[1]);
  const sentinel::GameReport policy = sentinel::play(scenario, {});
  sentinel::PlannerSettings settings;
  settings.max_nodes = 200;
  const sentinel::Plan plan = sentinel::plan(scenario, settings);
  sentinel::OptimizeSettings{}.validate();
  const sentinel::Scenario robot = sentinel::default_robot_scenario();
  std::cout << "V " << policy.value.distance << ", plan " << plan.report.value.distance
            << ", robot case with " << robot.evader_count() << " evaders, figure kind "
            << sentinel::figure_kind_name(sentinel::FigureKind::plan) << "\n";
  // The planner's plan is never worse than the one-by-one policy from the start.
  return plan.report.value.better_than(policy.value) || plan.report.value == policy.value ? 0 : 1;
}
