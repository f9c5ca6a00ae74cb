// The closed loop: an ideal loop achieves the plan to within what its control rate allows, a
// Create's limits cost stationary turns and distance, the estimators report what the robots
// did, and bad settings are named.
#include <gtest/gtest.h>

#include <cmath>

#include "sentinel/closed_loop.hpp"
#include "sentinel/error.hpp"
#include "sentinel/planner.hpp"

namespace sentinel {
namespace {

/// A thesis §6.3 robot case: 5 m arena, rs = 1.25 m, pursuer 0.15 m/s, k = 1.5, r = 0.5 m,
/// the pursuer near the safe house and the evaders on the left.
Scenario robot_scenario() {
  Scenario sc = default_scenario();
  sc.pursuer.position = {4.0, 2.5};
  sc.pursuer.speed = 0.15;
  sc.pursuer.capture_radius = 0.5;
  sc.evaders.speed = 0.1;
  sc.evaders.positions = {{0.0, 1.5}, {0.0, 4.0}};
  sc.simulation.time_step = automatic_time_step(sc);
  return sc;
}

Solution robot_plan(const Scenario& sc) {
  PlannerSettings s;
  s.max_nodes = 200;
  s.seed = 3;
  return plan(sc, s).solution();
}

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
  const Solution p = robot_plan(sc);
  ASSERT_EQ(p.report.value.escapes, 0);
  double previous = std::numeric_limits<double>::infinity();
  for (double rate : {100.0, 400.0, 1600.0}) {
    const ClosedLoopResult r = run_closed_loop(sc, p, ideal(rate));
    ASSERT_EQ(r.achieved.escapes, 0) << rate;
    ASSERT_EQ(r.captures.size(), p.report.captures.size());
    // Each goal the pursuer is given (a waypoint, or the first x* of a chase) costs at most a
    // period's flight, vP/rate, in reaching it and one more in the heading's one-period lag;
    // the capture is found within a period's relative motion, (vP + vE)/rate.
    const std::size_t goals = p.legs.front().waypoints.size() + sc.evader_count();
    const double tolerance = (2.0 * goals * 0.15 + 0.25) / rate;
    for (std::size_t k = 0; k < r.captures.size(); ++k) {
      EXPECT_EQ(r.captures[k].evader, p.report.captures[k].evader) << rate;
      EXPECT_NEAR(r.captures[k].distance, p.report.captures[k].distance, tolerance) << rate;
      EXPECT_NEAR(r.captures[k].time, p.report.captures[k].time, 2.0 * tolerance / 0.1) << rate;
    }
    const double error = std::abs(r.achieved.distance - p.report.value.distance);
    EXPECT_LE(error, tolerance) << rate;
    EXPECT_LT(error, previous + 1e-9) << rate;  // and it shrinks with the period
    previous = error;
  }
}

TEST(ClosedLoop, ACreateTurnsOnTheSpotAfterACaptureAndGetsNoFartherThanPlanned) {
  const Scenario sc = robot_scenario();
  const Solution p = robot_plan(sc);
  ClosedLoopSettings s;  // a Create's limits, Vicon-class noise, the default gains
  const ClosedLoopResult r = run_closed_loop(sc, p, s);
  ASSERT_EQ(r.achieved.escapes, 0);
  ASSERT_EQ(r.captures.size(), 2u);
  EXPECT_LE(r.achieved.distance, p.report.value.distance);
  // The thesis (§6.4): the turns on the spot come right after the first capture, when the
  // next evader is behind.
  EXPECT_GE(r.stationary_turns, 1);
  bool turned_after_capture = false;
  for (const ClosedLoopSample& sample : r.series)
    if (sample.stationary_turn && sample.time > r.captures[0].time &&
        sample.time < r.captures[0].time + 2.0)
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

TEST(ClosedLoop, BadSettingsNameTheField) {
  const Scenario sc = robot_scenario();
  const Solution p = robot_plan(sc);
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
}

}  // namespace
}  // namespace sentinel
