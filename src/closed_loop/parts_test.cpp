// The closed loop's parts as a vehicle integration calls them (docs/closed-loop.md "The loop"):
// a sensor of its own, the estimator, the referee and the guidance, one control cycle at a
// time. Driven by hand they fly the game run_closed_loop flies; the guidance sees only its
// observations; and background replanning hands over plans as a vehicle's planner would.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

#include "closed_loop_test_support.hpp"
#include "sentinel/closed_loop.hpp"
#include "sentinel/guidance.hpp"
#include "sentinel/io.hpp"
#include "sentinel/motion_capture.hpp"
#include "sentinel/referee.hpp"
#include "sentinel/robot.hpp"

namespace sentinel {
namespace {

using closed_loop_test::robot_plan;

/// A sensor a vehicle might have: every pose exactly, at every control instant, at once. Not
/// the library's MotionCapture: the seam is the Sensor interface.
class ExactSensor final : public Sensor {
 public:
  void observe(double now, std::span<const Pose> truth) override {
    MotionCaptureFrame frame;
    frame.time = now;
    for (const Pose& pose : truth)
      frame.poses.emplace_back(Pose{pose.position, wrap_angle(pose.heading)});
    pending_.push_back(std::move(frame));
  }
  std::vector<MotionCaptureFrame> deliver(double) override { return std::exchange(pending_, {}); }

 private:
  std::vector<MotionCaptureFrame> pending_;
};

/// run_closed_loop's settings that make its motion capture the exact sensor above: a frame at
/// every control instant, no noise, no latency, no dropout.
ClosedLoopSettings exact_sensing() {
  ClosedLoopSettings s;
  s.motion_capture.rate = s.control_rate;
  s.motion_capture.position_noise = 0.0;
  s.motion_capture.heading_noise = 0.0;
  s.motion_capture.latency = 0.0;
  s.motion_capture.dropout = 0.0;
  return s;
}

struct HandFlown {
  std::vector<CaptureEvent> captures;
  std::vector<EscapeEvent> escapes;
  std::vector<Vec2> pursuer;  // at every control instant
};

/// The loop a vehicle integration writes: sense, estimate, decide, act, judge, once a period.
HandFlown fly_by_hand(const Scenario& sc, const Result& plan, const ClosedLoopSettings& s) {
  const std::size_t n = sc.evader_count();
  const GameConstants game(sc);
  ExactSensor sensor;
  Estimator estimator(steady_state_kalman(1.0 / s.control_rate, s.kalman), n + 1);
  Referee referee(game, n);
  PursuerGuidance pursuer(sc, plan, s.gains(sc.pursuer.speed), s.replan, s.seed);
  std::vector<EvaderGuidance> evaders;
  for (std::size_t i = 0; i < n; ++i)
    evaders.emplace_back(sc, i, EvaderPolicySpec{}.make(0, 0.0), s.gains(sc.evaders.speed_of(i)));

  std::vector<RobotState> robots(n + 1);
  const auto face = [](RobotState& robot, const Vec2& goal) {
    const Vec2 to = goal - robot.pose.position;
    robot.pose.heading = std::atan2(to.y(), to.x());
  };
  robots[0].pose.position = sc.pursuer.position;
  face(robots[0], pursuer.first_goal(sc.pursuer.position, sc.evaders.positions));
  for (std::size_t i = 0; i < n; ++i) {
    robots[1 + i].pose.position = sc.evaders.positions[i];
    face(robots[1 + i], evaders[i].first_goal(sc.pursuer.position, sc.evaders.positions[i]));
  }

  HandFlown flown;
  const double dt = 1.0 / s.control_rate;
  for (std::size_t tick = 0;; ++tick) {
    const double t = static_cast<double>(tick) * dt;
    flown.pursuer.push_back(robots[0].pose.position);
    if (referee.free_count() == 0 || t >= game.time_limit) break;
    std::vector<Pose> truth;
    for (const RobotState& r : robots) truth.push_back(r.pose);
    sensor.observe(t, truth);
    estimator.update(sensor.deliver(t));
    const Observations seen{t, estimator.tracks(), referee.announced()};
    const GuidanceCommand to_pursuer = pursuer.update(seen);
    std::vector<GuidanceCommand> to_evaders;
    for (EvaderGuidance& e : evaders) to_evaders.push_back(e.update(seen));
    const double h = std::min(dt, game.time_limit - t);
    const std::vector<RobotState> before = robots;
    robots[0] = advance(robots[0], to_pursuer.speed, to_pursuer.turn_rate, h, s.pursuer_robot);
    for (std::size_t i = 0; i < n; ++i)
      if (seen.free(i))
        robots[1 + i] =
            advance(robots[1 + i], to_evaders[i].speed, to_evaders[i].turn_rate, h, s.evader_robot);
    referee.judge(t, h, before, robots);
  }
  flown.captures = referee.captures();
  flown.escapes = referee.escapes();
  return flown;
}

TEST(ClosedLoopParts, DrivenByHandWithASensorOfItsOwnTheyFlyTheGameRunClosedLoopFlies) {
  const Scenario sc = default_robot_scenario();
  const Result p = robot_plan(sc);
  const ClosedLoopSettings s = exact_sensing();
  const HandFlown hand = fly_by_hand(sc, p, s);
  const ClosedLoopResult run = run_closed_loop(sc, p, s);

  ASSERT_EQ(hand.captures.size(), sc.evader_count());  // the robot case is all captured
  ASSERT_EQ(run.result.flight.captures.size(), hand.captures.size());
  for (std::size_t k = 0; k < hand.captures.size(); ++k) {
    // The referee reports captures as found, the run by time: the same here, one per period.
    EXPECT_EQ(run.result.flight.captures[k].evader, hand.captures[k].evader) << k;
    EXPECT_EQ(run.result.flight.captures[k].time, hand.captures[k].time) << k;
    EXPECT_EQ(run.result.flight.captures[k].distance, hand.captures[k].distance) << k;
  }
  EXPECT_TRUE(hand.escapes.empty());
  ASSERT_EQ(run.result.flight.trajectory.pursuer.size(), hand.pursuer.size());
  for (std::size_t k = 0; k < hand.pursuer.size(); ++k)
    ASSERT_EQ(run.result.flight.trajectory.pursuer[k], hand.pursuer[k]) << k;
}

TEST(ClosedLoopParts, ThePursuersGuidanceIgnoresWhatIsSeenOfAnEvaderOnceItIsOut) {
  // docs/closed-loop.md "Sensing": a tagged evader leaves the game, so whatever its track
  // shows afterwards (a robot driven off, a marker lost) must not steer the pursuer.
  const Scenario sc = default_robot_scenario();
  const std::size_t n = sc.evader_count();
  // The one-by-one policy from evader 0 on, which is out from the start.
  PursuerPath path;
  for (std::size_t i = 0; i < n; ++i) path.order.push_back(static_cast<int>(i));
  const Result p = flown_result(sc, "file", path);
  const ClosedLoopSettings s = exact_sensing();
  const KalmanSettings kalman = s.kalman;
  const double dt = 1.0 / s.control_rate;
  PursuerGuidance a(sc, p, s.gains(sc.pursuer.speed), s.replan, s.seed);
  PursuerGuidance b(sc, p, s.gains(sc.pursuer.speed), s.replan, s.seed);
  Estimator seen_a(steady_state_kalman(dt, kalman), n + 1);
  Estimator seen_b(steady_state_kalman(dt, kalman), n + 1);
  std::vector<Announcement> announced(n);
  announced[0] = {EvaderStatus::captured, 0.0, sc.evaders.positions[0]};
  // The same truth for both but evader 0, which b sees wander across the arena.
  for (int tick = 0; tick < 200; ++tick) {
    const double t = tick * dt;
    MotionCaptureFrame fa, fb;
    fa.time = fb.time = t;
    const Vec2 pursuer = sc.pursuer.position + Vec2(-0.001 * tick, 0.0);
    fa.poses.emplace_back(Pose{pursuer, M_PI});
    fb.poses.emplace_back(Pose{pursuer, M_PI});
    for (std::size_t i = 0; i < n; ++i) {
      fa.poses.emplace_back(Pose{sc.evaders.positions[i], 0.0});
      fb.poses.emplace_back(Pose{
          i == 0 ? Vec2(0.02 * tick, 4.0 - 0.01 * tick) : sc.evaders.positions[i], 0.3 * tick});
    }
    seen_a.update({fa});
    seen_b.update({fb});
    const GuidanceCommand ca = a.update({t, seen_a.tracks(), announced});
    const GuidanceCommand cb = b.update({t, seen_b.tracks(), announced});
    ASSERT_EQ(ca.speed, cb.speed) << t;
    ASSERT_EQ(ca.turn_rate, cb.turn_rate) << t;
  }
}

TEST(ClosedLoopParts, BackgroundPlansTakeOverOnceReadyAndNeverBeforeTheirBudget) {
  // docs/closed-loop.md "Background replanning": paced to the wall clock, each replan runs
  // beside the loop and its plan takes over at the first control instant at or after its
  // budget once it is ready; one still running when the next is due is cancelled.
  const Scenario sc = default_robot_scenario();
  const Result p = robot_plan(sc);
  ClosedLoopSettings s;
  s.replan.rate = 1.0;
  s.replan.budget = 0.5;
  s.replan.nodes = 30;
  s.replan.background = true;
  s.real_time = true;
  const double flown_seconds = 3.5;  // three replans, at 0, 1 and 2 s
  const auto wall_start = std::chrono::steady_clock::now();
  const ClosedLoopResult r = run_closed_loop(
      sc, p, s, StopCondition::nodes(static_cast<std::size_t>(flown_seconds * s.control_rate)));
  EXPECT_EQ(r.result.stats.termination, Termination::node_limit);
  ASSERT_GE(r.replans.size(), 3u);
  const double dt = 1.0 / s.control_rate;
  bool any_taken_over = false;
  for (const ReplanRecord& record : r.replans) {
    EXPECT_FALSE(record.taken_over && record.cancelled) << record.time;
    EXPECT_EQ(record.taken_over, record.taken_over_at.has_value()) << record.time;
    if (!record.taken_over) continue;
    any_taken_over = true;
    EXPECT_NEAR(record.applied, record.time + s.replan.budget, 1e-9) << record.time;
    ASSERT_TRUE(record.taken_over_at) << record.time;
    EXPECT_GE(*record.taken_over_at, record.applied - 1e-9) << record.time;
    // At a control instant (the next plan is started from the one taken over by then).
    const double instant = *record.taken_over_at / dt;
    EXPECT_NEAR(instant, std::round(instant), 1e-6) << *record.taken_over_at;
    EXPECT_LE(record.nodes, s.replan.nodes);
  }
  // A 30-node tree takes milliseconds: its budget of half a second is no race.
  EXPECT_TRUE(any_taken_over);
  // Paced: the loop took at least the game time it flew (it sleeps until each instant).
  EXPECT_NEAR(r.seconds, flown_seconds, dt);
  EXPECT_GE(std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(),
            r.seconds - dt);
}

}  // namespace
}  // namespace sentinel
