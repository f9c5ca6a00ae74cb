// Feasibility maps: cells (games) per second with the value method, on 1 and 2 threads, and
// with the planner (docs/maps.md).
#include <benchmark/benchmark.h>

#include "sentinel/feasibility_map.hpp"

namespace sentinel {
namespace {

/// The built-in scenario with a slower pursuer (k = 1.25, docs/scenarios/slow-pursuer.yaml):
/// both outcomes occur, so the cells are not all alike.
Scenario slow_pursuer() {
  Scenario sc = default_scenario();
  sc.pursuer.speed = 1.25;
  sc.simulation.time_step = automatic_time_step(sc);
  return sc;
}

// Args: grid side, threads, method (0 value, 1 plan with 200 nodes).
void BM_Map(benchmark::State& state) {
  const Scenario sc = slow_pursuer();
  MapSettings settings;
  settings.columns = settings.rows = static_cast<std::size_t>(state.range(0));
  settings.threads = static_cast<std::size_t>(state.range(1));
  if (state.range(2) == 1) {
    settings.method = MapMethod::plan;
    settings.planner.max_nodes = 200;
  }
  for (auto _ : state) benchmark::DoNotOptimize(compute_map(sc, settings));
  state.counters["cells/s"] =
      benchmark::Counter(static_cast<double>(settings.columns * settings.rows),
                         benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Map)
    ->Args({80, 1, 0})
    ->Args({80, 2, 0})
    ->Args({10, 1, 1})
    ->Args({10, 2, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace sentinel
