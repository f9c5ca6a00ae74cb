// Shared by the closed-loop tests.
#pragma once

#include "sentinel/planner.hpp"
#include "sentinel/scenario.hpp"

namespace sentinel::closed_loop_test {

/// The plan the closed-loop tests fly: 200 nodes, a fixed seed.
inline Result robot_plan(const Scenario& sc) {
  PlannerSettings s;
  s.max_nodes = 200;
  s.seed = 3;
  return plan(sc, s).result;
}

}  // namespace sentinel::closed_loop_test
