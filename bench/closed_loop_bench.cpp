// The closed loop's costs (docs/closed-loop.md): one replan from a mid-game state (what a
// vehicle must fit in its replan budget), and whole flown games, open loop and replanning.
#include <benchmark/benchmark.h>

#include "sentinel/closed_loop.hpp"
#include "sentinel/planner.hpp"
#include "sentinel/simulation.hpp"

namespace {

using namespace sentinel;

Result robot_plan(const Scenario& sc) {
  PlannerSettings s;
  s.max_nodes = 200;
  return plan(sc, s).result;
}

/// One replan, nodes = range(0), from the built-in robot case 8 s in (the pursuer has flown
/// toward its first waypoint), warm-started with the rest of the plan.
void BM_Replan(benchmark::State& state) {
  const Scenario sc = default_robot_scenario();
  const Result p = robot_plan(sc);
  const GameConstants game(sc);
  GameState mid = GameState::initial(sc, game);
  const std::vector<Vec2> path = all_waypoints(p.legs);
  WaypointDriver driver(path);
  RunOptions options;
  options.monitor = [](const GameState& s, const StepMemory&) { return s.time < 8.0; };
  Simulator(game).run(mid, driver, options);
  const Continuation rest = continuation(sc, mid);
  PlannerSettings settings;
  settings.max_nodes = static_cast<std::size_t>(state.range(0));
  settings.threads = 1;
  for (auto _ : state) benchmark::DoNotOptimize(replan(rest.scenario, settings, path));
}
BENCHMARK(BM_Replan)->Arg(50)->Arg(150)->Arg(500)->Unit(benchmark::kMillisecond);

/// A whole flown game of the built-in robot case (about 28 s of game time at 50 Hz): open
/// loop (range 0 = 0) or replanning at range(0) Hz with 150-node trees.
void BM_ClosedLoopRun(benchmark::State& state) {
  const Scenario sc = default_robot_scenario();
  const Result p = robot_plan(sc);
  ClosedLoopSettings s;
  s.replan.rate = static_cast<double>(state.range(0));
  s.replan.budget = s.replan.rate > 0.0 ? 0.5 / s.replan.rate : 0.5;
  for (auto _ : state) benchmark::DoNotOptimize(run_closed_loop(sc, p, s));
}
BENCHMARK(BM_ClosedLoopRun)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
