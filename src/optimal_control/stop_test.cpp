// The optimiser stopped early (optimal_control.hpp, docs/optimal_control.md, docs/architecture.md
// "Stopping"): by its time budget, by a stop condition's time, by a cancel flag set before it
// starts or while it solves. Each time it reports the termination that stopped it and "the best
// result so far", which is never worse than the plan it started from (OptimizeSettings::planner:
// "whose value the result never falls below", judged by docs/model.md §2's ranking,
// Outcome::better_than), and is honest: its legs, flown again in the exact model, give the value
// it reports ("Honest value").
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "sentinel/flight.hpp"
#include "sentinel/io.hpp"
#include "sentinel/optimal_control.hpp"
#include "sentinel/stop_condition.hpp"

namespace sentinel {
// Named, not anonymous: unit tests are compiled in unity batches.
namespace optimize_stop_test {

/// Three evaders, k = 1.5, r = 0: its six capture orders took over 300 s to solve
/// (docs/optimal_control.md "Measured"), so any early stop here is the stop's doing.
Scenario long_case() {
  // Appended piece by piece: GCC 12 warns falsely (-Warray-bounds) on std::string + "literal".
  std::string path = SENTINEL_SOURCE_DIR;
  path += "/bench/scenarios/e03_k1.5_r0.0_thesis.yaml";
  return load_scenario(path);
}

OptimizeSettings small_plan() {
  OptimizeSettings s;
  s.planner.max_nodes = 200;
  s.planner.seed = 1;
  return s;
}

void expect_no_worse_than_the_plan_and_honest(const Scenario& sc, const OptimizeResult& r) {
  ASSERT_TRUE(r.plan_value) << "init = plan reports the plan's value";
  EXPECT_FALSE(r.plan_value->better_than(r.result.value()))
      << "the plan (" << r.plan_value->escapes << " escapes, " << r.plan_value->distance
      << " m) beats the result (" << r.result.value().escapes << ", " << r.result.value().distance
      << " m)";
  const Flight again = fly(sc, r.result.path());
  EXPECT_EQ(again.value, r.result.value()) << "the reported value is not that of its legs";
  EXPECT_EQ(again.order, r.result.order());
  if (r.kept_plan) {
    EXPECT_EQ(r.result.method, "tree");
  }
}

// OptimizeSettings::time_budget: "when it is spent, the solve under way stops at its best
// feasible iterate and the best result so far is reported, termination time_budget".
TEST(OptimizeStop, ItsTimeBudgetEndsItWithTerminationTimeBudget) {
  const Scenario sc = long_case();
  OptimizeSettings s = small_plan();
  s.time_budget = 1.0;
  const OptimizeResult r = optimize(sc, s);
  EXPECT_EQ(r.result.stats.termination, Termination::time_budget) << r.result.stats.message;
  expect_no_worse_than_the_plan_and_honest(sc, r);
}

// A better plan (1000 nodes) and a predicate that ends the first solve early, after a fixed
// number of the optimiser's checks (the plan's nodes, then Ipopt's iterations: the same on any
// machine, unlike a time budget). The solve's iterate then replays worse than the plan (0.5449
// m against 0.5511 m), and the plan must be reported instead: termination `stopped`.
TEST(OptimizeStop, ASolveCutShortNeverReportsLessThanThePlan) {
  const Scenario sc = long_case();
  OptimizeSettings s = small_plan();
  s.planner.max_nodes = 1000;
  s.planner.threads = 1;
  std::atomic<std::size_t> checks{0};
  const OptimizeResult r = optimize(
      sc, s, StopCondition::when([&checks](const Effort&) { return ++checks >= 1050; }, "1050"));
  EXPECT_EQ(r.result.stats.termination, Termination::stopped) << r.result.stats.message;
  ASSERT_EQ(r.solves.size(), 1u) << "the predicate was to stop the first solve";
  ASSERT_TRUE(r.solves[0].replayed);
  expect_no_worse_than_the_plan_and_honest(sc, r);
  // What this case is for: the cut-short solve is the worse one here.
  EXPECT_TRUE(r.plan_value->better_than(*r.solves[0].replayed));
  EXPECT_TRUE(r.kept_plan);
}

// The same budget given as the caller's stop condition rather than a setting.
TEST(OptimizeStop, AStopConditionsSecondsEndItWithTerminationTimeBudget) {
  const Scenario sc = long_case();
  const OptimizeResult r = optimize(sc, small_plan(), StopCondition::seconds(1.0));
  EXPECT_EQ(r.result.stats.termination, Termination::time_budget) << r.result.stats.message;
  expect_no_worse_than_the_plan_and_honest(sc, r);
}

// A flag already set when the call starts: nothing is solved, yet a result comes back (the
// plan of the tree grown so far, flown) and says it was cancelled.
TEST(OptimizeStop, ACancelFlagSetBeforeItStartsCancelsItWithAValidResult) {
  const Scenario sc = long_case();
  std::atomic<bool> cancel{true};
  const OptimizeResult r = optimize(sc, small_plan(), StopCondition::cancelled(cancel));
  EXPECT_EQ(r.result.stats.termination, Termination::cancelled) << r.result.stats.message;
  expect_no_worse_than_the_plan_and_honest(sc, r);
}

// A flag set by another thread while the solver runs: "a deadline and cancel flags end the
// Ipopt solve under way at its best feasible iterate". The thread sets it once the optimiser's
// checks have gone past the plan's (one per node of its 200, then Ipopt's iterations): inside
// the solves on any machine, however slow (a fixed sleep fell before them under the sanitizers).
TEST(OptimizeStop, ACancelFlagSetWhileItSolvesCancelsIt) {
  const Scenario sc = long_case();
  OptimizeSettings s = small_plan();
  s.planner.threads = 1;
  std::atomic<bool> cancel{false}, solving{false};
  std::atomic<std::size_t> checks{0};
  std::thread canceller([&cancel, &solving] {
    while (!solving) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    cancel = true;
  });
  const StopCondition watch = StopCondition::when(
      [&checks, &solving](const Effort&) {
        if (++checks == 260) solving = true;
        return false;
      },
      "watch");
  const OptimizeResult r = optimize(sc, s, watch || StopCondition::cancelled(cancel));
  solving = true;  // (should the optimiser end first, the thread still ends)
  canceller.join();
  EXPECT_EQ(r.result.stats.termination, Termination::cancelled) << r.result.stats.message;
  EXPECT_FALSE(r.solves.empty()) << "the flag fell before any solve began";
  expect_no_worse_than_the_plan_and_honest(sc, r);
}

}  // namespace optimize_stop_test
}  // namespace sentinel
