#include "sentinel/polar_controller.hpp"

#include <cmath>
#include <numbers>

#include "sentinel/error.hpp"
#include "sentinel/format.hpp"

namespace sentinel {

void PolarGains::validate(const std::string& prefix) const {
  const auto check = [&](bool ok, const char* field, double value, const std::string& rule) {
    if (!ok) throw InputError(prefix + "." + field, format_number(value), rule);
  };
  check(std::isfinite(speed) && speed > 0.0, "speed", speed, "must be a speed > 0 (m/s)");
  check(std::isfinite(k_alpha) && k_alpha > 0.0, "k_alpha", k_alpha,
        "must be > 0 (the polar law is stable for k_beta < 0 < k_alpha, k_alpha > k_rho)");
  check(std::isfinite(k_beta) && k_beta < 0.0, "k_beta", k_beta,
        "must be < 0 (the polar law is stable for k_beta < 0 < k_alpha, k_alpha > k_rho)");
  check(std::isfinite(arrival_radius) && arrival_radius > 0.0, "arrival_radius", arrival_radius,
        "must be a distance > 0 (m)");
  // With a constant forward speed kρ = speed/ρ grows as the goal nears; the law stays in its
  // stability range (kα > kρ) down to ρ = speed/kα, where the waypoint must count as reached.
  check(arrival_radius >= speed / k_alpha, "arrival_radius", arrival_radius,
        "must be >= speed / k_alpha = " + format_number(speed / k_alpha) +
            " m, where k_rho = speed / rho reaches k_alpha and the law leaves its stability "
            "range");
}

PolarError polar_error(const Pose& pose, const Vec2& goal, double goal_heading) {
  const Vec2 delta = goal - pose.position;
  PolarError e;
  e.rho = delta.norm();
  e.alpha = wrap_angle(std::atan2(delta.y(), delta.x()) - pose.heading);  // eq. 6.5
  e.beta = wrap_angle(-(pose.heading - goal_heading) - e.alpha);          // eq. 6.6, frame FG
  return e;
}

PolarController::PolarController(const PolarGains& gains) : gains_(gains) {
  gains_.validate("control");
}

void PolarController::set_goal(const Vec2& goal, const Pose& now) {
  goal_ = goal;
  const Vec2 delta = goal - now.position;
  goal_heading_ = delta.norm() > 0.0 ? std::atan2(delta.y(), delta.x()) : now.heading;
}

bool PolarController::arrived(const Pose& pose) const {
  return (goal_ - pose.position).norm() <= gains_.arrival_radius;
}

PolarCommand PolarController::command(const Pose& pose) const {
  const PolarError e = polar_error(pose, goal_, goal_heading_);
  PolarCommand c;
  c.turn_rate = gains_.k_alpha * e.alpha + gains_.k_beta * e.beta;  // eq. 6.8
  // α ∈ (−π/2, π/2] (eq. 6.9): drive at kρ·ρ = kcρ; else the auxiliary law, kρ = 0, turns on
  // the spot until the goal is ahead again.
  c.stationary_turn = !(e.alpha > -std::numbers::pi / 2 && e.alpha <= std::numbers::pi / 2);
  c.speed = c.stationary_turn ? 0.0 : gains_.speed;
  return c;
}

}  // namespace sentinel
