// Foundation benchmarks: the evader model (the innermost call), V, and the simulator.
#include <benchmark/benchmark.h>

#include <random>

#include "sentinel/evader_model.hpp"
#include "sentinel/flight.hpp"
#include "sentinel/simulation.hpp"
#include "sentinel/value.hpp"

namespace sentinel {
namespace {

Scenario scenario_with(int evaders, double capture_radius) {
  Scenario sc = default_scenario();
  sc.pursuer.capture_radius = capture_radius;
  sc.evaders.positions.clear();
  for (int i = 0; i < evaders; ++i)
    sc.evaders.positions.push_back({0.0, 0.5 + 4.0 * i / std::max(1, evaders - 1)});
  return sc;
}

/// Random (p, e) pairs in the arena, away from the safe house, fixed seed.
std::vector<std::pair<Vec2, Vec2>> random_pairs(const GameConstants& game, std::size_t count) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 5.0);
  std::vector<std::pair<Vec2, Vec2>> pairs;
  while (pairs.size() < count) {
    const Vec2 p{u(rng), u(rng)}, e{u(rng), u(rng)};
    if ((e - p).norm() <= game.capture_radius + 0.05 || game.in_safe_house(e)) continue;
    pairs.emplace_back(p, e);
  }
  return pairs;
}

void BM_EvaderIntent(benchmark::State& state) {
  const Scenario sc = scenario_with(1, state.range(0) / 100.0);
  const GameConstants game(sc);
  const auto pairs = random_pairs(game, 1024);
  std::size_t j = 0;
  for (auto _ : state) {
    const auto& [p, e] = pairs[j++ & 1023];
    benchmark::DoNotOptimize(evader_intent(game.one_on_one(0), p, e));
  }
  state.SetLabel(state.range(0) == 0 ? "r = 0" : "r = 0.3");
}
BENCHMARK(BM_EvaderIntent)->Arg(0)->Arg(30);

void BM_StateValue(benchmark::State& state) {
  const Scenario sc = scenario_with(static_cast<int>(state.range(0)), 0.0);
  const GameConstants game(sc);
  const GameState start = GameState::initial(sc, game);
  std::size_t orders = 0;
  for (auto _ : state) {
    const ValueResult v = state_value(game, start);
    orders = v.orders_evaluated;
    benchmark::DoNotOptimize(v);
  }
  state.counters["orders"] = static_cast<double>(orders);
  state.SetLabel(std::to_string(state.range(0)) + " free evaders");
}
BENCHMARK(BM_StateValue)->Arg(2)->Arg(3)->Arg(5)->Unit(benchmark::kMicrosecond);

void BM_SimulateOneSecond(benchmark::State& state) {
  Scenario sc = scenario_with(3, 0.0);
  sc.simulation.time_limit = 1.0;  // exactly one simulated second of the 3-evader game
  const GameConstants game(sc);
  const Simulator simulator(game);
  for (auto _ : state) {
    GameState s = GameState::initial(sc, game);
    WaypointDriver driver({{0.5, 2.5}});
    simulator.run(s, driver);
    benchmark::DoNotOptimize(s);
  }
  state.SetLabel("3 evaders, dt = " + std::to_string(sc.simulation.time_step) + " s");
}
BENCHMARK(BM_SimulateOneSecond)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sentinel
