// The core-speed benchmarks of docs/benchmarks.md: the evader model per call (median and worst
// over random positions), V for many evaders, the planner on the public suite
// (bench/scenarios), and how closely `plan` keeps a time budget.
//
//   build/bench/sentinel_bench --benchmark_filter='BM_Core'
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <string>
#include <vector>

#include "plan_bench_support.hpp"
#include "sentinel/evader_model.hpp"
#include "sentinel/io.hpp"
#include "sentinel/planner.hpp"
#include "sentinel/value.hpp"

namespace sentinel {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

Scenario suite(const std::string& name) {
  return load_scenario(std::string(SENTINEL_SOURCE_DIR) + "/bench/scenarios/" + name + ".yaml");
}

/// The evader model per call, over random (p, e) pairs in the thesis arena on a grid of (k, r):
/// every pair is timed in 8 runs of 8 calls and its fastest run kept (so that a timer tick or
/// an interrupt is not mistaken for a slow case); the counters are the median, the 99th
/// percentile and the worst pair, in ns per call.
void BM_CoreEvaderIntentPerCall(benchmark::State& state) {
  const bool with_radius = state.range(0) != 0;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> per_call;
  for (auto _ : state) {
    per_call.clear();
    for (const double k : {1.0, 1.0 + 1e-6, 1.05, 1.25, 1.5, 2.0}) {
      for (const double r :
           with_radius ? std::vector<double>{0.05, 0.2, 0.4, 0.6} : std::vector<double>{0.0}) {
        Scenario sc = default_scenario();
        sc.pursuer.speed = k;
        sc.pursuer.capture_radius = r;
        const GameConstants game(sc);
        for (int n = 0; n < (with_radius ? 100 : 400); ++n) {
          const Vec2 p{5.0 * u(rng), 5.0 * u(rng)}, e{5.0 * u(rng), 5.0 * u(rng)};
          if ((e - p).norm() <= r * 1.001 + 1e-6 || game.in_safe_house(e)) continue;
          double best = 1e9;
          for (int rep = 0; rep < 8; ++rep) {
            const Clock::time_point start = Clock::now();
            for (int j = 0; j < 8; ++j)
              benchmark::DoNotOptimize(evader_intent(game.one_on_one(0), p, e));
            best = std::min(best, seconds_since(start) / 8.0);
          }
          per_call.push_back(best * 1e9);
        }
      }
    }
  }
  std::sort(per_call.begin(), per_call.end());
  state.counters["median_ns"] = per_call[per_call.size() / 2];
  state.counters["p99_ns"] = per_call[per_call.size() * 99 / 100];
  state.counters["worst_ns"] = per_call.back();
  state.counters["pairs"] = static_cast<double>(per_call.size());
  state.SetLabel(with_radius ? "k in [1, 2], r in (0, 0.6]" : "k in [1, 2], r = 0");
}
BENCHMARK(BM_CoreEvaderIntentPerCall)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond);

/// V of the initial state of the suite's many-evader scenarios, and of 64 evaders on the entry
/// boundary of the thesis arena.
Scenario sixty_four() {
  Scenario sc = default_scenario();
  sc.pursuer.speed = 2.0;
  sc.pursuer.position = {4.0, 2.5};
  sc.evaders.positions.clear();
  for (int i = 0; i < 64; ++i) {
    const double s = 10.0 * (i + 0.5) / 64.0;  // left edge, then left halves of top and bottom
    sc.evaders.positions.push_back(s < 5.0   ? Vec2(0.0, s)
                                   : s < 7.5 ? Vec2(s - 5.0, 5.0)
                                             : Vec2(s - 7.5, 0.0));
  }
  return sc;
}

void BM_CoreValue(benchmark::State& state, const Scenario& sc) {
  const GameConstants game(sc);
  const GameState start = GameState::initial(sc, game);
  ValueResult v;
  for (auto _ : state) {
    v = state_value(game, start);
    benchmark::DoNotOptimize(v);
  }
  state.counters["escapes"] = v.outcome.escapes;
  state.counters["distance"] = v.outcome.distance;
  state.counters["exact"] = v.exact;
  state.counters["orders"] = static_cast<double>(v.orders_evaluated);
}
BENCHMARK_CAPTURE(BM_CoreValue, e05_k1p5_r0p0, suite("e05_k1.5_r0.0_thesis"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CoreValue, e10_k2p0_r0p0, suite("e10_k2.0_r0.0_thesis"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CoreValue, e20_k1p5_r0p0, suite("e20_k1.5_r0.0_thesis"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CoreValue, e20_k2p0_r0p2, suite("e20_k2.0_r0.2_thesis"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CoreValue, 64_evaders, sixty_four())->Unit(benchmark::kMillisecond);

/// The planner on suite scenarios at a node count; counters: the plan's value and V
/// evaluations per node.
void BM_CorePlan(benchmark::State& state, const Scenario& sc) {
  bench::time_plans(state, sc, static_cast<std::size_t>(state.range(0)));
}
#define SENTINEL_PLAN_BENCH(tag, file)                                                       \
  BENCHMARK_CAPTURE(BM_CorePlan, tag, suite(file))->Arg(200)->Unit(benchmark::kMillisecond); \
  BENCHMARK_CAPTURE(BM_CorePlan, tag, suite(file))                                           \
      ->Arg(10000)                                                                           \
      ->Iterations(1)                                                                        \
      ->Unit(benchmark::kMillisecond)
/// A suite scenario with its capture radius replaced: the r = 0 and r > 0 costs of one game.
Scenario with_radius(const std::string& file, double r) {
  Scenario sc = suite(file);
  sc.pursuer.capture_radius = r;
  return sc;
}
BENCHMARK_CAPTURE(BM_CorePlan, e02_k1p5_as_r0, with_radius("e02_k1.5_r0.0_thesis_a", 0.0))
    ->Arg(200)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CorePlan, e02_k1p5_as_r0p2, with_radius("e02_k1.5_r0.0_thesis_a", 0.2))
    ->Arg(200)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CorePlan, e02_k1p5_as_r0p5, with_radius("e02_k1.5_r0.0_thesis_a", 0.5))
    ->Arg(200)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CorePlan, e03_k1p5_as_r0, with_radius("e03_k1.5_r0.0_thesis", 0.0))
    ->Arg(200)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CorePlan, e03_k1p5_as_r0p2, with_radius("e03_k1.5_r0.0_thesis", 0.2))
    ->Arg(200)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CorePlan, e03_k1p5_as_r0p5, with_radius("e03_k1.5_r0.0_thesis", 0.5))
    ->Arg(200)
    ->Unit(benchmark::kMillisecond);

SENTINEL_PLAN_BENCH(e02_k1p5_r0p0, "e02_k1.5_r0.0_thesis_a");
SENTINEL_PLAN_BENCH(e02_k2p0_r0p2, "e02_k2.0_r0.2_thesis");
SENTINEL_PLAN_BENCH(e02_k1p0_r0p2, "e02_k1.0_r0.2_thesis");
SENTINEL_PLAN_BENCH(e03_k1p5_r0p0, "e03_k1.5_r0.0_thesis");
SENTINEL_PLAN_BENCH(e03_k1p2_r0p2, "e03_k1.2_r0.2_thesis");
SENTINEL_PLAN_BENCH(e03_k2p0_r0p5, "e03_k2.0_r0.5_thesis");

/// `plan` under a time budget: the wall time of the whole call against the budget (counter
/// over_s: wall − budget; the target is at most 10% + 20 ms).
void BM_CorePlanTimeBudget(benchmark::State& state, const Scenario& sc) {
  PlannerSettings settings;
  settings.max_nodes = 0;
  settings.time_budget = static_cast<double>(state.range(0)) / 1000.0;
  double worst = 0.0, nodes = 0.0;
  for (auto _ : state) {
    const Clock::time_point start = Clock::now();
    const Plan result = plan(sc, settings);
    const double wall = seconds_since(start);
    worst = std::max(worst, wall - settings.time_budget);
    nodes = static_cast<double>(result.summary.nodes);
  }
  state.counters["over_s"] = worst;
  state.counters["allowed_s"] = 0.1 * settings.time_budget + 0.02;
  state.counters["nodes"] = nodes;
}
BENCHMARK_CAPTURE(BM_CorePlanTimeBudget, e02, suite("e02_k1.5_r0.0_thesis_a"))
    ->Arg(100)
    ->Arg(1000)
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CorePlanTimeBudget, e10, suite("e10_k1.5_r0.2_thesis"))
    ->Arg(100)
    ->Arg(1000)
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CorePlanTimeBudget, e20, suite("e20_k1.2_r0.5_thesis"))
    ->Arg(100)
    ->Arg(1000)
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CorePlanTimeBudget, 64_evaders, sixty_four())
    ->Arg(100)
    ->Arg(1000)
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sentinel
