// The unicycle (thesis eq. 6.3): exact arcs, the limits on speeds and their rates, the angle
// convention, and bad limits named.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sentinel/error.hpp"
#include "sentinel/robot.hpp"

namespace sentinel {
namespace {

TEST(WrapAngle, IsInMinusPiExcludedToPiIncluded) {
  EXPECT_DOUBLE_EQ(wrap_angle(std::numbers::pi), std::numbers::pi);
  EXPECT_DOUBLE_EQ(wrap_angle(-std::numbers::pi), std::numbers::pi);
  EXPECT_NEAR(wrap_angle(3.0 * std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(-0.5 * std::numbers::pi + 4.0 * std::numbers::pi), -0.5 * std::numbers::pi,
              1e-12);
  EXPECT_DOUBLE_EQ(wrap_angle(0.25), 0.25);
}

TEST(Robot, ArcsAreIntegratedExactlyWhateverTheStep) {
  // A full circle of radius v/ω returns to its start; many small steps and a few large ones
  // land on the same arc point.
  RobotState start;
  start.pose = {{1.0, 2.0}, 0.3};
  const RobotLimits free = RobotLimits::unlimited();
  const double v = 0.15, w = 0.6, period = 2.0 * std::numbers::pi / w;
  RobotState fine = start, coarse = start;
  for (int k = 0; k < 1000; ++k) fine = advance(fine, v, w, period / 1000, free);
  for (int k = 0; k < 4; ++k) coarse = advance(coarse, v, w, period / 4, free);
  EXPECT_LT((fine.pose.position - start.pose.position).norm(), 1e-9);
  EXPECT_LT((coarse.pose.position - start.pose.position).norm(), 1e-12);
  EXPECT_NEAR(wrap_angle(fine.pose.heading - start.pose.heading), 0.0, 1e-9);
  // Half a circle: the far side of the circle, a diameter 2v/ω away, heading reversed.
  RobotState half = advance(start, v, w, period / 2, free);
  const Vec2 left{-std::sin(0.3), std::cos(0.3)};
  EXPECT_LT((half.pose.position - (start.pose.position + 2.0 * v / w * left)).norm(), 1e-12);
  // Straight ahead.
  RobotState line = advance(start, v, 0.0, 2.0, free);
  EXPECT_LT((line.pose.position - (start.pose.position + 0.3 * Vec2(std::cos(0.3), std::sin(0.3))))
                .norm(),
            1e-12);
}

TEST(Robot, CommandsAreClampedAndReachedNoFasterThanTheRateLimits) {
  RobotLimits create;  // the defaults: a Create
  RobotState s;
  const double dt = 0.01;
  s = advance(s, 9.0, -9.0, dt, create);
  EXPECT_DOUBLE_EQ(s.speed, create.max_acceleration * dt);
  EXPECT_DOUBLE_EQ(s.turn_rate, -create.max_turn_acceleration * dt);
  for (int k = 0; k < 1000; ++k) s = advance(s, 9.0, -9.0, dt, create);
  EXPECT_DOUBLE_EQ(s.speed, create.max_speed);
  EXPECT_DOUBLE_EQ(s.turn_rate, -create.max_turn_rate);
  // Braking from full speed takes max_speed / max_acceleration.
  int steps = 0;
  while (s.speed > 0.0) s = advance(s, 0.0, 0.0, dt, create), ++steps;
  EXPECT_NEAR(steps * dt, create.max_speed / create.max_acceleration, dt + 1e-12);
}

TEST(Robot, BadLimitsNameTheField) {
  const auto field_of = [](const RobotLimits& limits) {
    try {
      limits.validate("robots.pursuer");
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("none");
  };
  RobotLimits l;
  EXPECT_EQ(field_of(l), "none");
  EXPECT_EQ(field_of(RobotLimits::unlimited()), "none");
  l.diameter = 0.0;
  EXPECT_EQ(field_of(l), "robots.pursuer.diameter");
  l = {};
  l.max_speed = std::nan("");
  EXPECT_EQ(field_of(l), "robots.pursuer.max_speed");
  l = {};
  l.max_turn_rate = -1.0;
  EXPECT_EQ(field_of(l), "robots.pursuer.max_turn_rate");
  l = {};
  l.max_turn_acceleration = 0.0;
  EXPECT_EQ(field_of(l), "robots.pursuer.max_turn_acceleration");
}

}  // namespace
}  // namespace sentinel
