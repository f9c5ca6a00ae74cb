// Dubins paths (docs/dubins.md): the shortest of the six words between two poses, and the
// shortest path to a point with the heading free — the calls a Dubins planner and chase make
// for every candidate edge and every step.
#include <benchmark/benchmark.h>

#include <numbers>
#include <random>
#include <vector>

#include "sentinel/dubins.hpp"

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

}  // namespace
}  // namespace sentinel
