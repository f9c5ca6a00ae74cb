// What every planner benchmark times and reports: plan() at a node count, repeated, with the
// plan's value (escapes, distance) and V evaluations per node as counters.
#pragma once

#include <benchmark/benchmark.h>

#include <cstddef>

#include "sentinel/planner.hpp"

namespace sentinel::bench {

inline void time_plans(benchmark::State& state, const Scenario& sc, std::size_t nodes) {
  PlannerSettings settings;
  settings.max_nodes = nodes;
  Plan result;
  for (auto _ : state) {
    result = plan(sc, settings);
    benchmark::DoNotOptimize(result);
  }
  state.counters["escapes"] = result.result.flight.value.escapes;
  state.counters["distance"] = result.result.flight.value.distance;
  state.counters["V_per_node"] =
      static_cast<double>(result.summary.value_evaluations) / result.summary.nodes;
}

}  // namespace sentinel::bench
