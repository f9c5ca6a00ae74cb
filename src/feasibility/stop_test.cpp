// Maps stopped by a cancel flag (feasibility_map.hpp: compute_map runs "until `stop` holds (its
// deadlines and cancel flags: termination says it stopped)"; docs/architecture.md "Stopping").
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "sentinel/feasibility_map.hpp"
#include "sentinel/scenario.hpp"
#include "sentinel/stop_condition.hpp"

namespace sentinel {
// Named, not anonymous: unit tests are compiled in unity batches.
namespace map_stop_test {

MapSettings plan_map(std::size_t grid) {
  MapSettings s;
  s.columns = s.rows = grid;
  s.method = MapMethod::plan;
  s.planner.max_nodes = 200;
  s.threads = 2;
  return s;
}

TEST(MapStop, AFlagSetBeforehandCancelsTheMap) {
  std::atomic<bool> cancel{true};
  const FeasibilityMap map =
      compute_map(default_scenario(), plan_map(10), StopCondition::cancelled(cancel));
  EXPECT_EQ(map.termination, Termination::cancelled);
}

// Set while the cells are computed: 40 x 40 plans of 200 nodes would take about half a minute
// (docs/maps.md "Speed": 59 cells/s), so the map ends by the flag.
TEST(MapStop, AFlagSetWhileItRunsCancelsTheMap) {
  std::atomic<bool> cancel{false}, started{false};
  std::atomic<bool> never{false};
  // The predicate sees the map's checks begin; the flag is the second of the chain.
  const StopCondition stop = StopCondition::cancelled(never) ||
                             StopCondition::when(
                                 [&started](const Effort&) {
                                   started = true;
                                   return false;
                                 },
                                 "watch") ||
                             StopCondition::cancelled(cancel);
  std::thread canceller([&] {
    while (!started.load()) std::this_thread::yield();
    cancel = true;
  });
  const FeasibilityMap map = compute_map(default_scenario(), plan_map(40), stop);
  canceller.join();
  EXPECT_EQ(map.termination, Termination::cancelled);
}

// Without a stop the same settings complete (the termination is not "cancelled" by default).
TEST(MapStop, AnUnsetFlagLetsTheMapComplete) {
  std::atomic<bool> cancel{false};
  const FeasibilityMap map =
      compute_map(default_scenario(), plan_map(3), StopCondition::cancelled(cancel));
  EXPECT_EQ(map.termination, Termination::completed);
  for (const MapCell& cell : map.cells) EXPECT_TRUE(cell.outcome);
}

}  // namespace map_stop_test
}  // namespace sentinel
