// Dubins paths (docs/dubins.md): the shortest of the six words between two poses, and the
// shortest path to a point with the heading free — the calls a Dubins planner and chase make
// for every candidate edge and every step.
#include <benchmark/benchmark.h>

#include <numbers>
#include <random>
#include <vector>

#include "plan_bench_support.hpp"
#include "sentinel/dubins.hpp"
#include "sentinel/planner.hpp"
#include "sentinel/value.hpp"

namespace sentinel {
namespace {

std::vector<Pose> random_poses(std::size_t count) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Pose> poses;
  for (std::size_t i = 0; i < count; ++i)
    poses.push_back({{5.0 * u(rng), 5.0 * u(rng)}, 2.0 * std::numbers::pi * u(rng)});
  return poses;
}

void BM_ShortestDubinsPath(benchmark::State& state) {
  const std::vector<Pose> poses = random_poses(1025);
  std::size_t j = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(shortest_dubins_path(poses[j], poses[j + 1], 0.5));
    j = (j + 1) % 1024;
  }
}
BENCHMARK(BM_ShortestDubinsPath);

void BM_ShortestPathToPoint(benchmark::State& state) {
  const std::vector<Pose> poses = random_poses(1025);
  std::size_t j = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(shortest_path_to_point(poses[j], poses[j + 1].position, 0.5));
    j = (j + 1) % 1024;
  }
}
BENCHMARK(BM_ShortestPathToPoint);

/// The planner benchmark's thesis-like cases (bench/planner_bench.cpp) with a capture radius of
/// 0.1 m, the pursuer a point (ρ = 0: range(1) == 0) or a vehicle of turn radius range(1)/100 m
/// heading west, towards the evaders (docs/model.md §7).
Scenario vehicle_scenario(int evaders, int rho_cm) {
  Scenario sc = default_scenario();
  sc.pursuer.speed = evaders == 2 ? 1.5 : evaders == 3 ? 1.7 : 2.0;
  sc.pursuer.capture_radius = 0.1;
  sc.evaders.positions.clear();
  for (int i = 0; i < evaders; ++i)
    sc.evaders.positions.push_back({0.0, 0.5 + 4.0 * i / (evaders - 1)});
  if (rho_cm > 0) {
    sc.pursuer.heading = std::numbers::pi;
    sc.pursuer.turn_radius = rho_cm / 100.0;
  }
  sc.simulation.time_step = automatic_time_step(sc);
  return sc;
}

// The target: a 200-node Dubins plan costs at most 3x the point pursuer's 200-node plan
// on the same scenario (docs/benchmarks.md "A vehicle").
void BM_VehiclePlan(benchmark::State& state) {
  bench::time_plans(
      state, vehicle_scenario(static_cast<int>(state.range(0)), static_cast<int>(state.range(1))),
      200);
}
BENCHMARK(BM_VehiclePlan)
    ->ArgsProduct({{2, 3}, {0, 10, 25, 50, 100}})
    ->Unit(benchmark::kMillisecond);

// V from the start: the one-by-one policy's order search over the vehicle's chases.
void BM_VehicleValue(benchmark::State& state) {
  const Scenario sc =
      vehicle_scenario(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const GameConstants game(sc);
  const GameState start = GameState::initial(sc, game);
  for (auto _ : state) benchmark::DoNotOptimize(state_value(game, start));
}
BENCHMARK(BM_VehicleValue)->ArgsProduct({{2, 3, 5}, {0, 25}})->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sentinel
