#include "sentinel/robot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sentinel/error.hpp"
#include "sentinel/format.hpp"

namespace sentinel {

void RobotLimits::validate(const std::string& prefix) const {
  const auto positive = [&](const char* field, double value) {
    // Infinity is allowed (no limit); zero, negatives and NaN are not.
    if (!(value > 0.0))
      throw InputError(prefix + "." + field, format_number(value),
                       "must be > 0 (infinity: no limit)");
  };
  positive("diameter", diameter);
  if (!std::isfinite(diameter))
    throw InputError(prefix + ".diameter", format_number(diameter), "must be finite");
  positive("max_speed", max_speed);
  positive("max_turn_rate", max_turn_rate);
  positive("max_acceleration", max_acceleration);
  positive("max_turn_acceleration", max_turn_acceleration);
}

RobotLimits RobotLimits::unlimited() {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  RobotLimits limits;
  limits.max_speed = limits.max_turn_rate = limits.max_acceleration = limits.max_turn_acceleration =
      kInf;
  return limits;
}

namespace {
/// `from` moved towards `to` by at most `step` (infinite step: `to`).
double towards(double from, double to, double step) {
  return from + std::clamp(to - from, -step, step);
}
}  // namespace

RobotState advance(const RobotState& state, double speed_command, double turn_command, double dt,
                   const RobotLimits& limits) {
  RobotState next = state;
  const double v_goal = std::clamp(speed_command, -limits.max_speed, limits.max_speed);
  const double w_goal = std::clamp(turn_command, -limits.max_turn_rate, limits.max_turn_rate);
  next.speed = towards(state.speed, v_goal, limits.max_acceleration * dt);
  next.turn_rate = towards(state.turn_rate, w_goal, limits.max_turn_acceleration * dt);
  const double v = next.speed, w = next.turn_rate, theta = state.pose.heading;
  const double turn = w * dt;
  if (std::abs(turn) < 1e-9) {
    // Straight (to second order in the turn: the arc's chord, rotated by half the turn).
    const double mid = theta + 0.5 * turn;
    next.pose.position += v * dt * Vec2(std::cos(mid), std::sin(mid));
  } else {
    const double radius = v / w;
    next.pose.position += radius * Vec2(std::sin(theta + turn) - std::sin(theta),
                                        std::cos(theta) - std::cos(theta + turn));
  }
  next.pose.heading = wrap_angle(theta + turn);
  return next;
}

}  // namespace sentinel
