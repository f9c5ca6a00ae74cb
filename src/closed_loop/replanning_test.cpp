// Replanning while the pursuer moves (thesis §7.2), against evaders that do not play as the
// planner assumes: over 50 seeded runs per deviating policy, replanning's median achieved
// distance is at least the open-loop plan's and its escape rate at most open loop's. The
// numbers are printed (docs/closed-loop.md "Replanning" quotes them).
#include <gtest/gtest.h>

#include <cstdio>

#include "closed_loop_test_support.hpp"
#include "sentinel/closed_loop.hpp"
#include "sentinel/planner.hpp"

namespace sentinel {
namespace {

using closed_loop_test::robot_plan;

struct PolicyCase {
  const char* name;
  const char* policy;  ///< evader 0's; evader 1 plays Isaacs
  /// The open-loop plan loses an evader to this policy and replanning must not (a plan that
  /// is never replaced would pass the other checks).
  bool open_loop_escapes = false;
};

class ReplanningAgainst : public testing::TestWithParam<PolicyCase> {};

TEST_P(ReplanningAgainst, DoesAtLeastAsWellAsTheOpenLoopPlan) {
  const Scenario sc = default_robot_scenario();
  const Result p = robot_plan(sc);
  ClosedLoopSettings open;  // a Create's limits, Vicon-class noise
  const auto [evader, policy] = parse_evader_policy(std::string("0=") + GetParam().policy, "test");
  open.evader_policies.push_back({evader, policy, "test"});
  ClosedLoopSettings replanning = open;
  replanning.replan.rate = 0.5;
  // A budget that the 50-node trees (0.12 s at most in a Release build) never use up: the
  // runs are then reproducible from their seeds.
  replanning.replan.budget = 1.0;
  replanning.replan.nodes = 50;
  // (The sanitizer build flies 4 runs: it looks for memory errors, not medians.)
  const std::size_t runs = SENTINEL_TEST_SCALE == 1 ? 52 : 4;
  const TrialsSummary a = run_trials(sc, p, open, runs, 1);
  const TrialsSummary b = run_trials(sc, p, replanning, runs, 1);
  std::printf("%-10s open loop: median %.4f m, p5 %.4f, p95 %.4f, escape rate %.3f\n",
              GetParam().name, a.median.distance, a.p5.distance, a.p95.distance, a.escape_rate);
  std::printf(
      "%-10s replanning: median %.4f m, p5 %.4f, p95 %.4f, escape rate %.3f (%.1f "
      "replans per run)\n",
      GetParam().name, b.median.distance, b.p5.distance, b.p95.distance, b.escape_rate,
      b.mean_replans);
  // (Medians of 4 runs say nothing: the sanitizer pass checks only what any run must show.)
  if (SENTINEL_TEST_SCALE == 1) {
    EXPECT_FALSE(a.median.better_than(b.median));
    EXPECT_LE(b.escape_rate, a.escape_rate);
  }
  EXPECT_GT(b.mean_replans, 5.0);
  if (GetParam().open_loop_escapes) {
    EXPECT_EQ(a.escape_rate, 1.0);
    EXPECT_EQ(b.escape_rate, 0.0);
  }
  if (SENTINEL_TEST_SCALE == 1) {
    EXPECT_EQ(b.replans_cut_short, 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(EveryPolicy, ReplanningAgainst,
                         testing::Values(PolicyCase{"isaacs", "isaacs"},
                                         PolicyCase{"straight", "straight"},
                                         PolicyCase{"noisy", "noisy:0.5:0.5"},
                                         PolicyCase{"scripted", "scripted:1,0.5;2.5,0.5", true}),
                         [](const testing::TestParamInfo<PolicyCase>& info) {
                           return std::string(info.param.name);
                         });

TEST(Replanning, ItsPlansStartFromTheEstimatedStateAndTakeOverABudgetLater) {
  const Scenario sc = default_robot_scenario();
  const Result p = robot_plan(sc);
  ClosedLoopSettings s;
  s.replan.rate = 0.5;
  s.replan.budget = 0.4;
  s.replan.nodes = 40;
  const ClosedLoopResult r = run_closed_loop(sc, p, s);
  ASSERT_GE(r.replans.size(), 5u);
  double previous = 0.0;
  for (const ReplanRecord& record : r.replans) {
    EXPECT_NEAR(record.applied - record.time, 0.4, 1e-12);
    EXPECT_GE(record.time - previous, 2.0 - 1e-9);  // one per period (2 s at 0.5 Hz)
    previous = record.time;
    EXPECT_LE(record.nodes, 40u);
    // It plans for the evaders still free when it starts, and chases them in its order.
    for (int i : record.evaders) {
      bool captured_before = false;
      for (const CaptureEvent& c : r.result.flight.captures)
        captured_before |= c.evader == i && c.time <= record.time;
      EXPECT_FALSE(captured_before) << record.time;
    }
    EXPECT_EQ(record.order.size(), record.evaders.size());
  }
  for (std::size_t k = 0; k + 1 < r.replans.size(); ++k) {
    EXPECT_TRUE(r.replans[k].taken_over) << k;
    // Planned in step, it takes over at the first control instant at or after its budget.
    ASSERT_TRUE(r.replans[k].taken_over_at) << k;
    EXPECT_GE(*r.replans[k].taken_over_at, r.replans[k].applied - 1e-9) << k;
    EXPECT_LT(*r.replans[k].taken_over_at, r.replans[k].applied + 1.0 / s.control_rate) << k;
  }

  // A period that is no whole number of control periods, and a budget of the whole period:
  // each plan still takes over before the next replan starts (none is lost).
  ClosedLoopSettings tight = s;
  tight.replan.rate = 3.0;
  tight.replan.budget = 1.0 / 3.0;
  tight.replan.nodes = 10;
  const ClosedLoopResult t = run_closed_loop(sc, p, tight);
  ASSERT_GE(t.replans.size(), 20u);
  for (std::size_t k = 0; k + 1 < t.replans.size(); ++k) {
    EXPECT_TRUE(t.replans[k].taken_over) << k;
    EXPECT_GE(t.replans[k + 1].time - t.replans[k].time, 1.0 / 3.0 - 1e-9) << k;
    EXPECT_LE(t.replans[k].applied, t.replans[k + 1].time + 1e-9) << k;
  }

  // Same seed, same run.
  const ClosedLoopResult again = run_closed_loop(sc, p, s);
  ASSERT_EQ(again.result.flight.captures.size(), r.result.flight.captures.size());
  for (std::size_t k = 0; k < r.result.flight.captures.size(); ++k)
    EXPECT_EQ(again.result.flight.captures[k].distance, r.result.flight.captures[k].distance);
}

TEST(Trials, PercentilesAreNearestRankWorstFirst) {
  std::vector<Outcome> outcomes;
  for (int k = 1; k <= 20; ++k) outcomes.push_back({0, 0.1 * k});
  outcomes.push_back({1, 9.0});                             // an escape ranks below every capture
  EXPECT_EQ(outcome_percentile(outcomes, 4.0).escapes, 1);  // rank ceil(0.84) = 1
  EXPECT_DOUBLE_EQ(outcome_percentile(outcomes, 5.0).distance, 0.1);   // rank ceil(1.05) = 2
  EXPECT_DOUBLE_EQ(outcome_percentile(outcomes, 10.0).distance, 0.2);  // rank ceil(2.1) = 3
  EXPECT_DOUBLE_EQ(outcome_percentile(outcomes, 50.0).distance, 1.0);  // rank 11
  EXPECT_DOUBLE_EQ(outcome_percentile(outcomes, 100.0).distance, 2.0);
}

TEST(Trials, TheSummaryDoesNotDependOnTheThreads) {
  const Scenario sc = default_robot_scenario();
  const Result p = robot_plan(sc);
  ClosedLoopSettings s;
  s.motion_capture.position_noise = 0.01;
  s.seed = 11;
  const TrialsSummary one = run_trials(sc, p, s, 6, 1);
  const TrialsSummary two = run_trials(sc, p, s, 6, 2);
  ASSERT_EQ(one.outcomes.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(one.outcomes[k], two.outcomes[k]);
    ClosedLoopSettings single = s;
    single.seed = s.seed + k;
    EXPECT_EQ(one.outcomes[k], run_closed_loop(sc, p, single).result.value()) << k;
  }
  EXPECT_NE(one.outcomes[0], one.outcomes[1]);  // the noise differs from seed to seed
}

}  // namespace
}  // namespace sentinel

namespace sentinel {
namespace {

TEST(Replanning, ItPlansFromThePredictionAtTakeOverNotFromTheEstimateWhenItStarts) {
  // Evaders that run straight at constant speed, seen without noise: the prediction for the
  // take-over is where they truly are then, and a budget later than where they were when the
  // replan started (0.1 m/s × 0.8 s = 8 cm away).
  const Scenario sc = default_robot_scenario();
  const Result p = robot_plan(sc);
  ClosedLoopSettings s;
  s.motion_capture.position_noise = 0.0;
  s.motion_capture.heading_noise = 0.0;
  s.replan.rate = 0.5;
  s.replan.budget = 0.8;
  s.replan.nodes = 20;
  EvaderPolicySpec straight;
  straight.kind = EvaderPolicySpec::Kind::straight;
  s.evader_policies = {{0, straight, "test"}, {1, straight, "test"}};
  const ClosedLoopResult r = run_closed_loop(sc, p, s);
  const auto truth_at = [&](double t, int evader) {
    const ClosedLoopSample* nearest = &r.series.front();
    for (const ClosedLoopSample& sample : r.series)
      if (std::abs(sample.time - t) < std::abs(nearest->time - t)) nearest = &sample;
    EXPECT_LT(std::abs(nearest->time - t), 1e-6) << "no control instant at " << t;
    return nearest->evaders[static_cast<std::size_t>(evader)].position;
  };
  const auto free_at = [&](double t, int evader) {
    for (const CaptureEvent& c : r.result.flight.captures)
      if (c.evader == evader && c.time <= t + 0.1) return false;
    for (const EscapeEvent& e : r.result.flight.escape_events)
      if (e.evader == evader && e.time <= t + 0.1) return false;
    return true;
  };
  std::size_t checked = 0;
  for (const ReplanRecord& record : r.replans) {
    ASSERT_EQ(record.evader_starts.size(), record.evaders.size());
    if (record.time < 4.0) continue;  // the evader robots have turned onto their lines by then
    for (std::size_t k = 0; k < record.evaders.size(); ++k) {
      const int i = record.evaders[k];
      if (!free_at(record.applied, i)) continue;
      const Vec2 then = truth_at(record.applied, i), when_started = truth_at(record.time, i);
      ASSERT_GT((then - when_started).norm(), 0.05);
      EXPECT_LT((record.evader_starts[k] - then).norm(), 5e-3)
          << "replan at " << record.time << ", evader " << i;
      ++checked;
    }
  }
  EXPECT_GE(checked, 4u);
  // The pursuer too is planned from where it will be at the take-over, flown on along its
  // goals: nearer to where it truly is then than to where it was when the replan started.
  std::size_t pursuer_checked = 0;
  for (const ReplanRecord& record : r.replans) {
    const ClosedLoopSample* then = nullptr;
    const ClosedLoopSample* started = nullptr;
    for (const ClosedLoopSample& sample : r.series) {
      if (std::abs(sample.time - record.applied) < 1e-6) then = &sample;
      if (std::abs(sample.time - record.time) < 1e-6) started = &sample;
    }
    if (!then || !started || then->stationary_turn || started->stationary_turn) continue;
    const double moved = (then->pursuer.position - started->pursuer.position).norm();
    if (moved < 0.05) continue;  // (turning or stopped: nothing to tell apart)
    // (Measured: 1 to 5 mm from where it is then, 12 cm from where it was.)
    EXPECT_LT((record.pursuer_start - then->pursuer.position).norm(),
              0.25 * (record.pursuer_start - started->pursuer.position).norm())
        << "replan at " << record.time;
    ++pursuer_checked;
  }
  EXPECT_GE(pursuer_checked, 2u);
}

}  // namespace
}  // namespace sentinel
