// Replanning's planner side (thesis §7.2): a mid-game state as the root (continuation), a tree
// warm-started with the previous plan's path, and a stop the caller can cancel.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "sentinel/planner.hpp"
#include "sentinel/simulation.hpp"
#include "tree_planner_inspector.hpp"

namespace sentinel {
namespace {

Scenario three_evaders() {
  Scenario sc = default_scenario();
  sc.pursuer.capture_radius = 0.3;
  sc.evaders.positions = {{0.0, 0.8}, {0.0, 2.5}, {0.0, 4.2}};
  return sc;
}

/// The state after the pursuer has flown straight to `waypoint` (the evaders playing Isaacs).
GameState after_flying_to(const Scenario& sc, const Vec2& waypoint) {
  const GameConstants game(sc);
  GameState state = GameState::initial(sc, game);
  WaypointDriver driver({waypoint});
  Simulator(game).run(state, driver);
  return state;
}

TEST(Continuation, TheRestOfTheGameIsTheSameGame) {
  // Markov: flying the continuation's plan from the mid-game state is the game flown on from
  // there. Flying w then the path and order in the full game must give the same captures as
  // the continuation scenario does from its start.
  const Scenario sc = three_evaders();
  const Vec2 w{2.5, 3.0};
  const GameState mid = after_flying_to(sc, w);
  ASSERT_GT(mid.time, 0.5);
  ASSERT_EQ(mid.free_count(), 3u);
  const Continuation rest = continuation(sc, mid);
  EXPECT_EQ(rest.evaders, (std::vector<int>{0, 1, 2}));
  EXPECT_DOUBLE_EQ(rest.scenario.simulation.time_limit, sc.simulation.time_limit - mid.time);
  const std::vector<Vec2> path{{1.5, 2.0}, {1.0, 1.0}};
  const std::vector<int> order{0, 1, 2};
  const Flight from_here = fly(rest.scenario, PursuerPath(path, order));
  std::vector<Vec2> whole{w};
  whole.insert(whole.end(), path.begin(), path.end());
  const Flight from_start = fly(sc, PursuerPath(whole, order));
  ASSERT_EQ(from_here.captures.size(), from_start.captures.size());
  for (std::size_t k = 0; k < from_here.captures.size(); ++k) {
    EXPECT_EQ(from_here.captures[k].evader, from_start.captures[k].evader);
    EXPECT_NEAR(from_here.captures[k].distance, from_start.captures[k].distance, 1e-6);
    EXPECT_NEAR(from_here.captures[k].time + mid.time, from_start.captures[k].time, 1e-6);
  }
}

TEST(Continuation, CapturedAndEscapedEvadersLeaveIt) {
  const Scenario sc = three_evaders();
  const GameConstants game(sc);
  GameState state = GameState::initial(sc, game);
  state.time = 3.0;
  state.evaders[0].status = EvaderStatus::captured;
  state.evaders[2].status = EvaderStatus::escaped;
  const Continuation rest = continuation(sc, state);
  EXPECT_EQ(rest.evaders, std::vector<int>{1});
  ASSERT_EQ(rest.scenario.evader_count(), 1u);
  EXPECT_EQ(rest.scenario.evaders.positions[0], sc.evaders.positions[1]);
}

/// Two evaders (no spawned subtrees: the tree is the root and what is added to it), r > 0.
Scenario two_evaders() {
  Scenario sc = default_scenario();
  sc.pursuer.capture_radius = 0.3;
  return sc;
}

TEST(Replan, AWarmStartNeverLosesThePreviousPath) {
  // A good plan's path, given to a replan with too few nodes to find it again, is kept: the
  // replan's value is at least the path's own (re-steered, then the best order).
  const Scenario sc = two_evaders();
  PlannerSettings big;
  big.max_nodes = 400;
  const Plan good = plan(sc, big);
  ASSERT_GE(good.waypoints().size(), 1u);
  PlannerSettings small;
  small.max_nodes = good.waypoints().size() + 1;  // the root and the path: no sample at all
  const Plan cold = replan(sc, small, {});
  const Plan warm = replan(sc, small, good.waypoints());
  ASSERT_TRUE(good.result.flight.value.better_than(cold.result.flight.value))
      << "the test needs a path better than the one-by-one policy";
  EXPECT_FALSE(good.result.flight.value.better_than(warm.result.flight.value));
  EXPECT_NEAR(warm.result.flight.value.distance, good.result.flight.value.distance, 1e-6);
  EXPECT_EQ(warm.summary.nodes, small.max_nodes);
}

TEST(Replan, WarmStartNodesFollowThePath) {
  const Scenario sc = two_evaders();
  PlannerSettings s;
  s.max_nodes = 10;
  TreePlanner planner(sc, s);
  const std::vector<Vec2> path{{3.0, 3.0}, {2.0, 3.5}, {1.5, 3.0}};
  ASSERT_EQ(planner.warm_start(path), 3u);
  const auto& nodes = TreePlannerInspector(planner).nodes();
  ASSERT_EQ(nodes.size(), 4u);
  for (std::size_t k = 1; k < nodes.size(); ++k) {
    EXPECT_EQ(nodes[k].parent, static_cast<int>(k) - 1);
    EXPECT_EQ(nodes[k].target, path[k - 1]);
    EXPECT_NEAR((nodes[k].state.pursuer - path[k - 1]).norm(), 0.0, 1e-9);
  }
}

TEST(Replan, ACancelledSolveStops) {
  const Scenario sc = three_evaders();
  PlannerSettings s;
  s.max_nodes = 0;
  s.time_budget = 600.0;  // far beyond the test: only the flag can stop it
  s.threads = 1;
  TreePlanner planner(sc, s);
  std::atomic<bool> cancel{false};
  const PlannerSummary summary =
      planner.solve(StopCondition::seconds(600.0) || StopCondition::cancelled(cancel),
                    [&](const PlannerProgress& p) {
                      if (p.nodes >= 40) cancel = true;
                    });
  EXPECT_EQ(summary.termination, Termination::cancelled);
  EXPECT_GE(summary.nodes, 40u);
  EXPECT_LT(summary.nodes, 200u);
  EXPECT_NE(summary.message.find("cancelled"), std::string::npos);

  // From another thread, as a loop whose state moved on would.
  std::atomic<bool> later{false};
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    later = true;
  });
  PlannerSettings r = s;
  r.time_budget = 0.0;
  r.max_nodes = 10'000'000;
  const Plan p = replan(sc, r, {}, StopCondition::cancelled(later));
  canceller.join();
  // (No time limit, and a node limit hours away: only the flag can have stopped it.)
  EXPECT_EQ(p.summary.termination, Termination::cancelled);
  EXPECT_LT(p.summary.seconds, 30.0);
}

}  // namespace
}  // namespace sentinel
