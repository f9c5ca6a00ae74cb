// A ground robot for the closed loop (docs/closed-loop.md "Robots"): a unicycle — forward speed
// v and turn rate ω — with limits on both and on their rates, integrated at a fixed control
// rate. Defaults are those of an iRobot Create, the robot of thesis chapter 6.
#pragma once

#include <string>

#include "sentinel/geometry.hpp"

namespace sentinel {

// A robot's pose is a Pose (geometry.hpp), its heading kept in (−π, π] by wrap_angle.

/// What a robot can do. Validated by validate(), whose errors name `<prefix>.<field>`.
struct RobotLimits {
  /// Body diameter, m (a Create: 0.35 m; the thesis' smallest capture radius, 0.5 m, comes
  /// from it). > 0.
  double diameter = 0.35;
  /// |v| ≤ max_speed, m/s (a Create: 0.5 m/s). > 0.
  double max_speed = 0.5;
  /// |ω| ≤ max_turn_rate, rad/s (a Create's wheels at ±0.5 m/s, 0.26 m apart: 3.8 rad/s;
  /// its drive firmware turns in place at about 2 rad/s). > 0.
  double max_turn_rate = 2.0;
  /// |dv/dt| ≤ max_acceleration, m/s²; infinity: none. > 0.
  double max_acceleration = 1.0;
  /// |dω/dt| ≤ max_turn_acceleration, rad/s²; infinity: none. > 0.
  double max_turn_acceleration = 10.0;

  void validate(const std::string& prefix) const;
  /// No limit at all (for the loop's idealised runs): every bound infinite.
  static RobotLimits unlimited();
};

/// A robot's true state: its pose and the speeds it is moving at.
struct RobotState {
  Pose pose;
  double speed = 0.0;      ///< v, m/s
  double turn_rate = 0.0;  ///< ω, rad/s
};

/// One control period of `dt` seconds (thesis eq. 6.3, ẋ = v cos θ, ẏ = v sin θ, θ̇ = ω): the
/// commanded (v, ω) is clamped to the limits, reached from the current speeds no faster than
/// the rate limits allow over the period, then held for the period and integrated exactly
/// (a straight line or a circular arc).
RobotState advance(const RobotState& state, double speed_command, double turn_command, double dt,
                   const RobotLimits& limits);

}  // namespace sentinel
