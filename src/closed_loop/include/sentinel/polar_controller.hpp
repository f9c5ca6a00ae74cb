// The robots' waypoint controller (docs/closed-loop.md "Control"): the polar-coordinate law of
// thesis eq. 6.4–6.8 (after Astolfi; Siegwart & Nourbakhsh, *Introduction to Autonomous Mobile
// Robots*, §3.6) with a constant forward speed, kρ = kcρ/ρ, and a stationary turn whenever
// α leaves (−π/2, π/2] (thesis eq. 6.9, where the law's stability holds).
#pragma once

#include <string>

#include "sentinel/robot.hpp"

namespace sentinel {

/// The law's gains. validate() keeps them in the stability range of the polar law with
/// kρ > 0: kβ < 0 < kα, and kα > kρ = kcρ/ρ wherever the law drives, i.e. down to the arrival
/// radius, ρ ≥ kcρ/kα.
struct PolarGains {
  double speed = 0.15;           ///< kcρ: the constant forward speed, m/s (thesis §6.3), > 0
  double k_alpha = 3.0;          ///< kα, 1/s, > 0
  double k_beta = -0.5;          ///< kβ, 1/s, < 0
  double arrival_radius = 0.05;  ///< a waypoint is reached within it, m, ≥ speed / k_alpha

  /// Errors name `<prefix>.<field>`.
  void validate(const std::string& prefix) const;
};

/// What the law asks of the robot.
struct PolarCommand {
  double speed = 0.0;      ///< v, m/s
  double turn_rate = 0.0;  ///< ω, rad/s
  bool stationary_turn = false;
};

/// The polar coordinates of a pose relative to a goal (thesis eq. 6.4–6.6): ρ the distance,
/// α the goal's bearing from the robot's heading, β the goal heading's offset from the line
/// of sight (the goal frame is rotated by θg), angles in (−π, π].
struct PolarError {
  double rho = 0.0, alpha = 0.0, beta = 0.0;
};
PolarError polar_error(const Pose& pose, const Vec2& goal, double goal_heading);

class PolarController {
 public:
  explicit PolarController(const PolarGains& gains);

  /// A new waypoint. Its heading θg is the direction from where the robot is now to it (the
  /// thesis gives waypoints without headings, §6.2).
  void set_goal(const Vec2& goal, const Pose& now);
  const Vec2& goal() const { return goal_; }
  double goal_heading() const { return goal_heading_; }

  /// True within the arrival radius of the goal.
  bool arrived(const Pose& pose) const;
  /// The law at `pose` (the estimated pose: the controller never sees the true one).
  PolarCommand command(const Pose& pose) const;

 private:
  PolarGains gains_;
  Vec2 goal_{0.0, 0.0};
  double goal_heading_ = 0.0;
};

}  // namespace sentinel
