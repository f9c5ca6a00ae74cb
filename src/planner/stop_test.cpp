// The tree planner stopped early by PlanOptions::stop (src/planner/include/sentinel/planner.hpp,
// docs/architecture.md "Stopping"): by a value reached, by a caller's predicate, by a cancel
// flag set from a progress callback or from another thread. Each time "the plan of the tree
// grown so far is returned, with the termination that stopped it", and that plan is a valid
// result: flown again with fly() it gives the value it reports (docs/architecture.md "Adding a
// method": a Result is the flight of its path).
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "sentinel/flight.hpp"
#include "sentinel/planner.hpp"
#include "sentinel/scenario.hpp"
#include "sentinel/stop_condition.hpp"

namespace sentinel {
// Named, not anonymous: unit tests are compiled in unity batches.
namespace planner_stop_test {

/// Settings whose own limit is far away: a run that ends early ended by the stop condition.
PlannerSettings far_limit(std::size_t max_nodes = 20000) {
  PlannerSettings s;
  s.max_nodes = max_nodes;
  s.seed = 7;
  return s;
}

/// The plan's result is the flight of its own path (flight.hpp: "`flight` ==
/// fly(scenario, {legs, flight.order})"), bit for bit.
void expect_refly_gives_its_value(const Scenario& sc, const Plan& p) {
  const Flight again = fly(sc, p.result.path());
  EXPECT_EQ(again.value, p.result.value());
  EXPECT_EQ(again.order, p.result.order());
  EXPECT_EQ(again.captures.size(), p.result.flight.captures.size());
}

// The built-in scenario: V at the root (the one-by-one policy from the start) is 0.52658 m,
// 1000 nodes reach 0.60606 m (README "Command line"). A bound between the two is reached
// part-way.
TEST(PlanStop, ValueAtLeastStopsOnceThePlanMeetsTheBound) {
  const Scenario sc = default_scenario();
  const double bound = 0.58;
  PlanOptions options;
  options.stop = StopCondition::value_at_least(bound);
  const Plan p = plan(sc, far_limit(), options);
  EXPECT_EQ(p.summary.termination, Termination::value_reached) << p.summary.message;
  EXPECT_EQ(p.result.stats.termination, Termination::value_reached);
  EXPECT_LT(p.summary.nodes, 20000u) << "it ran to the node limit";
  // "Once the best outcome has no escape and its closest capture is at least `distance`":
  // the result, flown at the reporting accuracy, meets it.
  EXPECT_EQ(p.result.value().escapes, 0);
  EXPECT_GE(p.result.value().distance, bound);
  EXPECT_EQ(p.summary.best.escapes, 0);
  EXPECT_GE(p.summary.best.distance, bound);
  expect_refly_gives_its_value(sc, p);
}

// StopCondition::when: a caller's predicate, termination `stopped`, and the effort it sees
// counts the tree's nodes.
TEST(PlanStop, APredicateStopsItWithTerminationStopped) {
  const Scenario sc = default_scenario();
  std::atomic<std::size_t> largest_seen{0};
  PlanOptions options;
  options.stop = StopCondition::when(
      [&largest_seen](const Effort& e) {
        std::size_t seen = largest_seen.load();
        while (e.iterations > seen && !largest_seen.compare_exchange_weak(seen, e.iterations)) {
        }
        return e.iterations >= 123;
      },
      "123 nodes");
  const Plan p = plan(sc, far_limit(), options);
  EXPECT_EQ(p.summary.termination, Termination::stopped) << p.summary.message;
  EXPECT_NE(p.summary.message.find("123 nodes"), std::string::npos) << p.summary.message;
  EXPECT_GE(p.summary.nodes, 123u);
  EXPECT_LT(p.summary.nodes, 20000u);
  EXPECT_GE(largest_seen.load(), 123u);
  expect_refly_gives_its_value(sc, p);
}

// "Once `flag` is set (by a signal handler, another thread, a progress callback)": here the
// progress callback, as the Python module's callbacks stop a plan (docs/python.md).
TEST(PlanStop, ACancelFlagSetFromTheProgressCallbackCancelsIt) {
  const Scenario sc = default_scenario();
  std::atomic<bool> cancel{false};
  PlanOptions options;
  options.progress = [&cancel](const PlannerProgress& progress) {
    if (progress.nodes >= 300) cancel = true;
  };
  options.stop = StopCondition::cancelled(cancel);
  const Plan p = plan(sc, far_limit(), options);
  EXPECT_TRUE(cancel.load());
  EXPECT_EQ(p.summary.termination, Termination::cancelled) << p.summary.message;
  EXPECT_EQ(p.result.stats.termination, Termination::cancelled);
  EXPECT_EQ(p.summary.message, "cancelled");
  EXPECT_GE(p.summary.nodes, 300u);
  EXPECT_LT(p.summary.nodes, 20000u);
  // The best so far is still a plan: its value is that of its path, and no worse than V at
  // the root (the tree's best value never decreases, planner.hpp RewireRule::subtree).
  expect_refly_gives_its_value(sc, p);
  const Flight root_policy = fly(sc);
  EXPECT_FALSE(root_policy.value.better_than(p.result.value()));
}

// A flag set by another thread while plan() runs (the closed loop's "a newer replan cancelling
// an older one", docs/architecture.md). The thread waits for the planner's first progress
// report, so that the flag falls in the middle of the growth, not before it.
TEST(PlanStop, ACancelFlagSetFromAnotherThreadCancelsIt) {
  const Scenario sc = default_scenario();
  std::atomic<bool> cancel{false}, growing{false};
  PlanOptions options;
  options.progress = [&growing](const PlannerProgress& progress) {
    if (progress.nodes >= 50) growing = true;
  };
  // Two flags in one chain, the one set being the second (a past bug kept only the first).
  std::atomic<bool> never_set{false};
  options.stop = StopCondition::cancelled(never_set) || StopCondition::cancelled(cancel);
  std::thread canceller([&] {
    while (!growing.load()) std::this_thread::yield();
    cancel = true;
  });
  // A node limit the planner would need tens of seconds to reach.
  const Plan p = plan(sc, far_limit(200000), options);
  canceller.join();
  EXPECT_EQ(p.summary.termination, Termination::cancelled) << p.summary.message;
  EXPECT_LT(p.summary.nodes, 200000u);
  ASSERT_FALSE(p.result.legs.empty());
  expect_refly_gives_its_value(sc, p);
}

// "The settings' own limits apply as well": a stop that never holds leaves the node limit.
TEST(PlanStop, TheSettingsLimitStillAppliesBesideTheStop) {
  const Scenario sc = default_scenario();
  std::atomic<bool> never{false};
  PlanOptions options;
  options.stop = StopCondition::cancelled(never);
  const Plan p = plan(sc, far_limit(150), options);
  EXPECT_EQ(p.summary.termination, Termination::node_limit) << p.summary.message;
  EXPECT_EQ(p.summary.nodes, 150u);
}

}  // namespace planner_stop_test
}  // namespace sentinel
