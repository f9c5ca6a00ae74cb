// Planner benchmarks: plan time against node count and evader count, and best value
// against nodes (thesis §5: 200 nodes took ~7 s for SP2E and ~12 s for SP3E on a 2.1 GHz
// Core 2 Duo).
#include <benchmark/benchmark.h>

#include "sentinel/planner.hpp"

namespace sentinel {
namespace {

/// Thesis-like cases: 5 m arena, half-disk safe house, evaders on the left edge.
Scenario bench_scenario(int evaders) {
  Scenario sc = default_scenario();
  sc.pursuer.speed = evaders == 2 ? 1.5 : evaders == 3 ? 1.7 : 2.0;
  sc.evaders.positions.clear();
  for (int i = 0; i < evaders; ++i)
    sc.evaders.positions.push_back({0.0, 0.5 + 4.0 * i / (evaders - 1)});
  sc.simulation.time_step = automatic_time_step(sc);
  return sc;
}

void BM_Plan(benchmark::State& state) {
  const int evaders = static_cast<int>(state.range(0));
  const Scenario sc = bench_scenario(evaders);
  PlannerSettings settings;
  settings.max_nodes = static_cast<std::size_t>(state.range(1));
  Plan result;
  for (auto _ : state) {
    result = plan(sc, settings);
    benchmark::DoNotOptimize(result);
  }
  state.counters["distance"] = result.result.flight.value.distance;
  state.counters["V_per_node"] =
      static_cast<double>(result.summary.value_evaluations) / result.summary.nodes;
  state.SetLabel(std::to_string(evaders) + " evaders, " + std::to_string(settings.max_nodes) +
                 " nodes");
}
BENCHMARK(BM_Plan)->ArgsProduct({{2, 3, 5}, {200, 1000}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Plan)
    ->Args({2, 10000})
    ->Args({3, 10000})
    ->Args({5, 10000})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

/// Best value against nodes for the fixed 2- and 3-evader scenarios (one run, seed 1).
void BM_BestValueVsNodes(benchmark::State& state) {
  const int evaders = static_cast<int>(state.range(0));
  const Scenario sc = bench_scenario(evaders);
  PlannerSettings settings;
  settings.max_nodes = static_cast<std::size_t>(state.range(1));
  Plan result;
  PlanOptions keep;
  keep.keep_tree = true;
  for (auto _ : state) result = plan(sc, settings, keep);
  state.counters["distance"] = result.result.flight.value.distance;
  state.counters["escapes"] = result.result.flight.value.escapes;
  state.counters["root_distance"] = result.tree->nodes.front().value.distance;
}
BENCHMARK(BM_BestValueVsNodes)
    ->ArgsProduct({{2, 3}, {25, 50, 100, 200, 400, 800, 1600, 3200}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sentinel
