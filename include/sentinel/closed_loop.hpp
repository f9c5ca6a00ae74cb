// The closed loop (docs/closed-loop.md): a plan flown by simulated robots that see each other
// only through motion capture. Each evader's guidance runs the Isaacs model on the measured
// poses; the pursuer's waypoint planner follows the plan's waypoints, then hands over to the
// one-on-one Isaacs guidance for each capture (thesis Fig. 6.2); the polar law drives every
// robot to its current goal; a Kalman filter estimates every robot's velocity.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sentinel/estimation.hpp"
#include "sentinel/motion_capture.hpp"
#include "sentinel/polar_controller.hpp"
#include "sentinel/report.hpp"
#include "sentinel/robot.hpp"

namespace sentinel {

/// How the loop is flown. The robots' forward speeds are the scenario's vP and vE (the polar
/// law's constant kcρ); everything else is here. validate() names `closed_loop.<field>`.
struct ClosedLoopSettings {
  /// Control periods per second: guidance and control run, and the robots are integrated
  /// (exactly, as arcs), once per period. > 0, at most 10000.
  double control_rate = 50.0;
  MotionCaptureSettings motion_capture;
  KalmanSettings kalman;
  RobotLimits pursuer_robot;  ///< a Create by default
  RobotLimits evader_robot;   ///< a Create by default
  /// The polar law's gains (its speed comes from the scenario): kα, kβ and the arrival radius
  /// (PolarGains), the same for every robot.
  double k_alpha = 3.0;
  double k_beta = -0.5;
  double arrival_radius = 0.05;
  std::uint64_t seed = 1;  ///< every random choice (the motion capture's noise) flows from it

  /// Checks every field against `scenario` (the polar law's stability range uses its speeds).
  void validate(const Scenario& scenario) const;
  PolarGains gains(double speed) const;
};

/// The loop at one control instant: the true state, and what the estimators made of it.
struct ClosedLoopSample {
  double time = 0.0;
  Pose pursuer;                 ///< true
  std::vector<Pose> evaders;    ///< true (a captured or escaped evader stays where it ended)
  double pursuer_speed = 0.0;   ///< true forward speed
  Vec2 pursuer_estimate{0, 0};  ///< the Kalman filter's position
  double pursuer_speed_estimate = 0.0;
  std::vector<Vec2> evader_estimates;
  std::vector<double> evader_speed_estimates;
  bool stationary_turn = false;  ///< the pursuer is turning on the spot (eq. 6.9)
};

/// What the loop achieved, beside what the plan promised.
struct ClosedLoopResult {
  GameReport planned;  ///< the plan replayed by the simulator (the model's own outcome)
  Outcome achieved;
  std::vector<CaptureEvent> captures;  ///< by time
  std::vector<int> escapes;            ///< reached the safe house, or free at the time limit
  std::vector<ClosedLoopSample> series;
  int stationary_turns = 0;  ///< how often the pursuer started a turn on the spot
  double seconds = 0.0;      ///< game time flown
};

/// Flies `plan` (its legs' waypoints, then its report's order; timed legs are flown along
/// their waypoints) on `scenario`. Throws InputError for bad settings.
ClosedLoopResult run_closed_loop(const Scenario& scenario, const Solution& plan,
                                 const ClosedLoopSettings& settings);

}  // namespace sentinel
