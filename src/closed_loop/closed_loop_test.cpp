// The closed loop: an ideal loop achieves the plan to within what its control rate allows, a
// Create's limits cost stationary turns and distance, the estimators report what the robots
// did, and bad settings are named.
#include <gtest/gtest.h>

#include <cmath>

#include "closed_loop_test_support.hpp"
#include "sentinel/closed_loop.hpp"
#include "sentinel/error.hpp"
#include "sentinel/io.hpp"
#include "sentinel/planner.hpp"

namespace sentinel {
namespace {

/// A thesis §6.3 robot case (5 m arena, rs = 1.25 m, pursuer 0.15 m/s, k = 1.5, r = 0.5 m, the
/// pursuer near the safe house and the evaders on the left): `sentinel run`'s built-in one.
Scenario robot_scenario() {
  return default_robot_scenario();
}

using closed_loop_test::robot_plan;

/// No noise, no latency, no limits, and a dead-beat heading loop (kα = control rate: the
/// heading error is gone one period after it appears).
ClosedLoopSettings ideal(double rate) {
  ClosedLoopSettings s;
  s.control_rate = rate;
  s.motion_capture.rate = rate;
  s.motion_capture.position_noise = 0.0;
  s.motion_capture.heading_noise = 0.0;
  s.pursuer_robot = s.evader_robot = RobotLimits::unlimited();
  s.k_alpha = rate;
  s.k_beta = -1e-6;
  s.arrival_radius = 0.15 / rate * 1.000001;  // speed / kα: one period's flight
  return s;
}

TEST(ClosedLoop, AnIdealLoopAchievesThePlanToWithinItsControlRate) {
  const Scenario sc = robot_scenario();
  const Result p = robot_plan(sc);
  ASSERT_EQ(p.flight.value.escapes, 0);
  double previous = std::numeric_limits<double>::infinity();
  for (double rate : {100.0, 400.0, 1600.0}) {
    const ClosedLoopResult r = run_closed_loop(sc, p, ideal(rate));
    ASSERT_EQ(r.result.flight.value.escapes, 0) << rate;
    ASSERT_EQ(r.result.flight.captures.size(), p.flight.captures.size());
    // Each goal the pursuer is given (a waypoint, or the first x* of a chase) costs at most a
    // period's flight, vP/rate, in reaching it and one more in the heading's one-period lag;
    // the capture is found within a period's relative motion, (vP + vE)/rate.
    const std::size_t goals = p.legs.front().waypoints.size() + sc.evader_count();
    const double tolerance = (2.0 * goals * 0.15 + 0.25) / rate;
    for (std::size_t k = 0; k < r.result.flight.captures.size(); ++k) {
      EXPECT_EQ(r.result.flight.captures[k].evader, p.flight.captures[k].evader) << rate;
      EXPECT_NEAR(r.result.flight.captures[k].distance, p.flight.captures[k].distance, tolerance)
          << rate;
      EXPECT_NEAR(r.result.flight.captures[k].time, p.flight.captures[k].time,
                  2.0 * tolerance / 0.1)
          << rate;
    }
    const double error = std::abs(r.result.flight.value.distance - p.flight.value.distance);
    EXPECT_LE(error, tolerance) << rate;
    EXPECT_LT(error, previous + 1e-9) << rate;  // and it shrinks with the period
    previous = error;
  }
}

TEST(ClosedLoop, ACreateTurnsOnTheSpotAfterACaptureAndGetsNoFartherThanPlanned) {
  const Scenario sc = robot_scenario();
  const Result p = robot_plan(sc);
  ClosedLoopSettings s;  // a Create's limits, Vicon-class noise, the default gains
  const ClosedLoopResult r = run_closed_loop(sc, p, s);
  ASSERT_EQ(r.result.flight.value.escapes, 0);
  ASSERT_EQ(r.result.flight.captures.size(), 2u);
  EXPECT_LE(r.result.flight.value.distance, p.flight.value.distance);
  // The thesis (§6.4): the turns on the spot come right after the first capture, when the
  // next evader is behind.
  EXPECT_GE(r.stationary_turns, 1);
  bool turned_after_capture = false;
  for (const ClosedLoopSample& sample : r.series)
    if (sample.stationary_turn && sample.time > r.result.flight.captures[0].time &&
        sample.time < r.result.flight.captures[0].time + 2.0)
      turned_after_capture = true;
  EXPECT_TRUE(turned_after_capture);
}

TEST(ClosedLoop, TheEstimatesFollowTheRobotsAndTheSpeedIsThePursuers) {
  const Scenario sc = robot_scenario();
  ClosedLoopSettings s;
  s.motion_capture.position_noise = 0.002;
  const ClosedLoopResult r = run_closed_loop(sc, robot_plan(sc), s);
  ASSERT_GT(r.series.size(), 100u);
  double worst = 0.0, cruising_since = 0.0;
  int cruising = 0;
  for (const ClosedLoopSample& sample : r.series) {
    if (sample.pursuer_speed != 0.15 || sample.stationary_turn) cruising_since = sample.time;
    if (sample.time < 2.0) continue;
    worst = std::max(worst, (sample.pursuer_estimate - sample.pursuer.position).norm());
    // After 3 s cruising at its speed command (the filter's time constant is about 0.6 s),
    // the filter reads 0.15 m/s to within 1 cm/s.
    if (sample.time - cruising_since >= 3.0) {
      ++cruising;
      EXPECT_NEAR(sample.pursuer_speed_estimate, 0.15, 0.01) << sample.time;
    }
  }
  EXPECT_LT(worst, 0.02);  // within a couple of centimetres, with 2 mm of noise
  EXPECT_GT(cruising, 100);
}

TEST(ClosedLoop, AnEscapeIsTimedWhenTheEvaderGetsHome) {
  // Evader 0 starts 0.15 m from the safe house, out of the pursuer's reach, and is home in
  // 1.5 s; the game goes on until evader 1 is caught.
  Scenario sc = robot_scenario();
  sc.pursuer.position = {0.5, 4.5};
  sc.evaders.positions = {{3.6, 2.5}, {0.0, 0.5}};
  const ClosedLoopSettings s;
  const ClosedLoopResult r = run_closed_loop(sc, robot_plan(sc), s);
  ASSERT_EQ(r.result.flight.escaped(), std::vector<int>{0});
  ASSERT_EQ(r.result.flight.escape_events.size(), 1u);
  ASSERT_EQ(r.result.flight.captures.size(), 1u);
  EXPECT_LT(r.result.flight.escape_events[0].time, 2.0);
  EXPECT_GT(r.seconds, 10.0);
  // Home at the end of that period, and not at the end of the one before.
  const GameConstants game(sc);
  int checked = 0;
  for (const ClosedLoopSample& x : r.series) {
    const double gap = r.result.flight.escape_events[0].time - x.time;
    if (std::abs(gap) < 1e-9) {
      EXPECT_TRUE(game.in_safe_house(x.evaders[0].position, game.epsilon));
      ++checked;
    } else if (std::abs(gap - 1.0 / s.control_rate) < 1e-9) {
      EXPECT_FALSE(game.in_safe_house(x.evaders[0].position, game.epsilon));
      ++checked;
    }
  }
  EXPECT_EQ(checked, 2);
}

TEST(ClosedLoop, TheLastPeriodEndsAtTheTimeLimit) {
  // A limit that is no whole number of 50 Hz periods, long before any capture: every evader is
  // free at the limit, which ends the game there (docs/model.md §2: they count as escaped).
  Scenario sc = robot_scenario();
  sc.simulation.time_limit = 5.01;
  const ClosedLoopResult r =
      run_closed_loop(sc, robot_plan(robot_scenario()), ClosedLoopSettings{});
  EXPECT_TRUE(r.result.flight.captures.empty());
  EXPECT_EQ(r.result.flight.escaped().size(), 2u);
  EXPECT_DOUBLE_EQ(r.seconds, 5.01);
  for (const EscapeEvent& e : r.result.flight.escape_events) EXPECT_DOUBLE_EQ(e.time, 5.01);
  ASSERT_FALSE(r.series.empty());
  EXPECT_DOUBLE_EQ(r.series.back().time, 5.01);
  EXPECT_EQ(r.result.flight.value.escapes, 2);
}

TEST(ClosedLoop, BadSettingsNameTheField) {
  const Scenario sc = robot_scenario();
  const Result p = robot_plan(sc);
  const auto field_of = [&](const ClosedLoopSettings& s) {
    try {
      (void)run_closed_loop(sc, p, s);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("none");
  };
  ClosedLoopSettings s;
  s.control_rate = 0.0;
  EXPECT_EQ(field_of(s), "closed_loop.control_rate");
  s = {};
  s.motion_capture.position_noise = -1.0;
  EXPECT_EQ(field_of(s), "closed_loop.motion_capture.position_noise");
  s = {};
  s.pursuer_robot.max_speed = 0.1;  // slower than the game's 0.15 m/s
  EXPECT_EQ(field_of(s), "closed_loop.pursuer_robot.max_speed");
  s = {};
  s.k_beta = 0.5;
  EXPECT_EQ(field_of(s), "closed_loop.k_beta");
  s = {};
  s.kalman.measurement_noise = 0.0;
  EXPECT_EQ(field_of(s), "closed_loop.kalman.measurement_noise");
  // Replanning and the evaders' policies.
  s = {};
  s.replan.rate = 1.0;
  s.replan.budget = 1.5;  // longer than the 1 s period
  EXPECT_EQ(field_of(s), "closed_loop.replan.budget");
  s.replan.budget = 1.0;
  EXPECT_EQ(field_of(s), "none");
  s.replan.nodes = 1;
  EXPECT_EQ(field_of(s), "closed_loop.replan.nodes");
  s = {};
  s.replan.rate = -1.0;
  EXPECT_EQ(field_of(s), "closed_loop.replan.rate");
  s = {};
  s.evader_policies.push_back({2, {}, "closed_loop.evader_policies[0]"});  // two evaders only
  EXPECT_EQ(field_of(s), "closed_loop.evader_policies[0]");
  s = {};
  s.evader_policies.push_back({0, {}, "a"});
  s.evader_policies.push_back({0, {}, "b"});
  EXPECT_EQ(field_of(s), "b");
  // A capture radius the robots cannot reach: the 0.35 m Creates touch first.
  Scenario small = sc;
  small.pursuer.capture_radius = 0.3;
  try {
    (void)run_closed_loop(small, p, ClosedLoopSettings{});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "pursuer.capture_radius");
  }
}

TEST(ClosedLoopSettingsFile, TheScenarioFilesSectionSetsEveryField) {
  const std::string text = R"(
arena: {width: 5, height: 5}
pursuer: {position: [4, 2.5], speed: 0.15, capture_radius: 0.5}
evaders: {speed: 0.1, positions: [[0, 1.5], [0, 4]]}
closed_loop:
  control_rate: 40
  motion_capture: {rate: 120, position_noise: 0.001, heading_noise: 0.01, latency: 0.02, dropout: 0.1}
  kalman: {process_noise: 0.2, measurement_noise: 0.02}
  pursuer_robot: {diameter: 0.3, max_speed: 0.4, max_turn_rate: 1.5, max_acceleration: 0.8, max_turn_acceleration: 5}
  evader_robot: {max_speed: 0.3}
  k_alpha: 2.5
  k_beta: -0.4
  arrival_radius: 0.07
  replan: {rate: 1, budget: 0.25, nodes: 80}
  evader_policies: ["1=straight", "0=noisy:0.2:1"]
)";
  const ClosedLoopSettings s = read_closed_loop_settings(text, "test");
  EXPECT_EQ(s.control_rate, 40.0);
  EXPECT_EQ(s.motion_capture.rate, 120.0);
  EXPECT_EQ(s.motion_capture.position_noise, 0.001);
  EXPECT_EQ(s.motion_capture.heading_noise, 0.01);
  EXPECT_EQ(s.motion_capture.latency, 0.02);
  EXPECT_EQ(s.motion_capture.dropout, 0.1);
  EXPECT_EQ(s.kalman.process_noise, 0.2);
  EXPECT_EQ(s.kalman.measurement_noise, 0.02);
  EXPECT_EQ(s.pursuer_robot.diameter, 0.3);
  EXPECT_EQ(s.pursuer_robot.max_speed, 0.4);
  EXPECT_EQ(s.pursuer_robot.max_turn_rate, 1.5);
  EXPECT_EQ(s.pursuer_robot.max_acceleration, 0.8);
  EXPECT_EQ(s.pursuer_robot.max_turn_acceleration, 5.0);
  EXPECT_EQ(s.evader_robot.max_speed, 0.3);
  EXPECT_EQ(s.evader_robot.diameter, RobotLimits{}.diameter);  // left out: the default
  EXPECT_EQ(s.k_alpha, 2.5);
  EXPECT_EQ(s.k_beta, -0.4);
  EXPECT_EQ(s.arrival_radius, 0.07);
  EXPECT_EQ(s.replan.rate, 1.0);
  EXPECT_EQ(s.replan.budget, 0.25);
  EXPECT_EQ(s.replan.nodes, 80u);
  ASSERT_EQ(s.evader_policies.size(), 2u);
  EXPECT_EQ(s.evader_policies[0].evader, 1);
  EXPECT_EQ(s.evader_policies[0].policy.kind, EvaderPolicySpec::Kind::straight);
  EXPECT_EQ(s.evader_policies[1].policy.text(), "noisy:0.2:1");
  EXPECT_EQ(s.evader_policies[1].field, "closed_loop.evader_policies[1]");
  s.validate(parse_scenario(text, "test"));  // and the scenario reader takes the section
}

TEST(ClosedLoopSettingsFile, UnknownKeysAndBadValuesAreNamed) {
  const auto field_of = [](const std::string& section) {
    try {
      (void)read_closed_loop_settings("closed_loop:\n" + section, "test");
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("none");
  };
  EXPECT_EQ(field_of("  control_rte: 50\n"), "closed_loop.control_rte");
  EXPECT_EQ(field_of("  replan: {rate: 1, nodez: 3}\n"), "closed_loop.replan.nodez");
  EXPECT_EQ(field_of("  replan: {nodes: 2.5}\n"), "closed_loop.replan.nodes");
  EXPECT_EQ(field_of("  motion_capture: {rate: fast}\n"), "closed_loop.motion_capture.rate");
  EXPECT_EQ(field_of("  pursuer_robot: {max_speed: [1]}\n"), "closed_loop.pursuer_robot.max_speed");
  EXPECT_EQ(field_of("  evader_policies: [\"0=zigzag\"]\n"), "closed_loop.evader_policies[0]");
  EXPECT_EQ(field_of("  evader_policies: 0=straight\n"), "closed_loop.evader_policies");
  EXPECT_EQ(field_of("  k_alpha: 3\n"), "none");
  EXPECT_EQ(read_closed_loop_settings("arena: {width: 5}", "t").control_rate, 50.0);
}

TEST(ClosedLoopSettingsFile, ASectionIsThereEvenWhenItRestatesTheDefaults) {
  EXPECT_FALSE(read_closed_loop_section("arena: {width: 5}", "t"));
  const auto restated = read_closed_loop_section("closed_loop: {control_rate: 50}", "t");
  ASSERT_TRUE(restated);
  EXPECT_EQ(restated->control_rate, 50.0);
  EXPECT_EQ(read_closed_loop_section("closed_loop: {control_rate: 20}", "t")->control_rate, 20.0);
}

TEST(ClosedLoop, NoiseBeyondTheArenaOrAHalfTurnIsRefused) {
  // Larger noise overflowed the Kalman filter into NaN (found by the Python module's tests).
  const Scenario sc = default_robot_scenario();
  ClosedLoopSettings s;
  s.motion_capture.position_noise = sc.arena.scale();
  EXPECT_NO_THROW(s.validate(sc));
  s.motion_capture.position_noise = 1.01 * sc.arena.scale();
  EXPECT_THROW(s.validate(sc), InputError);
  s.motion_capture.position_noise = 0.0;
  s.motion_capture.heading_noise = 3.2;
  EXPECT_THROW(s.validate(sc), InputError);
}

}  // namespace
}  // namespace sentinel
