// Closed-loop trials stopped by a cancel flag (closed_loop.hpp: run_trials flies "until `stop`
// holds"; TrialsSummary::termination is "completed, or what stopped the trials before every one
// was flown"; docs/architecture.md "Stopping").
#include <gtest/gtest.h>

#include <atomic>

#include "closed_loop_test_support.hpp"
#include "sentinel/closed_loop.hpp"
#include "sentinel/stop_condition.hpp"

namespace sentinel {
// Named, not anonymous: unit tests are compiled in unity batches.
namespace trials_stop_test {

TEST(TrialsStop, AFlagSetBeforehandCancelsTheTrials) {
  const Scenario sc = default_robot_scenario();
  const Result p = closed_loop_test::robot_plan(sc);
  std::atomic<bool> cancel{true};
  const TrialsSummary summary =
      run_trials(sc, p, ClosedLoopSettings{}, 20, 1, StopCondition::cancelled(cancel));
  EXPECT_EQ(summary.termination, Termination::cancelled);
  EXPECT_LT(summary.outcomes.size(), 20u);
}

// The flag set from a predicate once some trials have flown: the rest are not flown.
TEST(TrialsStop, AFlagSetPartWayCancelsTheRest) {
  const Scenario sc = default_robot_scenario();
  const Result p = closed_loop_test::robot_plan(sc);
  std::atomic<bool> cancel{false};
  std::atomic<std::size_t> checks{0};
  // Counted checks, not time: the flag is set after the loop has been consulted many times
  // (once per control period at least), i.e. part-way through the first trials.
  const StopCondition stop = StopCondition::when(
                                 [&](const Effort&) {
                                   if (++checks == 2000) cancel = true;
                                   return false;
                                 },
                                 "count") ||
                             StopCondition::cancelled(cancel);
  const TrialsSummary summary = run_trials(sc, p, ClosedLoopSettings{}, 200, 1, stop);
  EXPECT_TRUE(cancel.load()) << "the trials made fewer than 2000 checks";
  EXPECT_EQ(summary.termination, Termination::cancelled);
  EXPECT_LT(summary.outcomes.size(), 200u);
}

TEST(TrialsStop, AnUnsetFlagLetsEveryTrialFly) {
  const Scenario sc = default_robot_scenario();
  const Result p = closed_loop_test::robot_plan(sc);
  std::atomic<bool> cancel{false};
  const TrialsSummary summary =
      run_trials(sc, p, ClosedLoopSettings{}, 3, 1, StopCondition::cancelled(cancel));
  EXPECT_EQ(summary.termination, Termination::completed);
  EXPECT_EQ(summary.outcomes.size(), 3u);
}

}  // namespace trials_stop_test
}  // namespace sentinel
