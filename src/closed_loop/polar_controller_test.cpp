// The polar-coordinate law of thesis eq. 6.4–6.8: its coordinates, the stationary turn outside
// (−π/2, π/2], and the property that matters: from any heading, with gains in the stability
// range, the robot reaches its waypoint without straying (a bounded region).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "sentinel/error.hpp"
#include "sentinel/polar_controller.hpp"

namespace sentinel {
namespace {

TEST(PolarError, IsThesisEquations6_4To6_6) {
  // Robot at the origin facing +x; the goal frame faces +x too.
  PolarError e = polar_error({{0.0, 0.0}, 0.0}, {2.0, 0.0}, 0.0);
  EXPECT_DOUBLE_EQ(e.rho, 2.0);
  EXPECT_DOUBLE_EQ(e.alpha, 0.0);
  EXPECT_DOUBLE_EQ(e.beta, 0.0);
  // The goal to the left: α = π/2; β = −θ_G − α with the robot's heading in the goal frame.
  e = polar_error({{0.0, 0.0}, 0.0}, {0.0, 3.0}, std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(e.rho, 3.0);
  EXPECT_NEAR(e.alpha, std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(e.beta, -(0.0 - std::numbers::pi / 2) - std::numbers::pi / 2, 1e-15);
  // Behind: α = π (the interval's closed end is +π).
  e = polar_error({{1.0, 1.0}, 0.0}, {0.0, 1.0}, std::numbers::pi);
  EXPECT_DOUBLE_EQ(e.alpha, std::numbers::pi);
}

TEST(PolarController, TurnsOnTheSpotWhenTheGoalIsNotAhead) {
  PolarController c({});
  const Pose here{{1.0, 1.0}, 0.0};
  c.set_goal({0.0, 1.2}, here);  // behind, a little to the left
  PolarCommand cmd = c.command(here);
  EXPECT_TRUE(cmd.stationary_turn);
  EXPECT_EQ(cmd.speed, 0.0);
  EXPECT_GT(cmd.turn_rate, 0.0);  // towards it, the short way (left)
  // Just inside (−π/2, π/2] it drives, at the constant forward speed.
  c.set_goal({1.0, 2.0}, here);  // α = π/2 exactly: the interval's closed end
  cmd = c.command(here);
  EXPECT_FALSE(cmd.stationary_turn);
  EXPECT_EQ(cmd.speed, PolarGains{}.speed);
  c.set_goal({1.0, 0.0}, here);  // α = −π/2: outside
  EXPECT_TRUE(c.command(here).stationary_turn);
}

TEST(PolarController, ReachesItsWaypointFromAnyHeadingWithoutStraying) {
  // A property over start headings and gains drawn in the stability range, with a Create's
  // limits and without any: the waypoint is reached, and the robot never gets farther from it
  // than where it started plus what the limits allow (a turn at speed before the stationary
  // turn takes over).
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double dt = 0.01;
  int runs = 0;
  for (const RobotLimits& limits : {RobotLimits{}, RobotLimits::unlimited()}) {
    for (int h = 0; h < 36; ++h) {
      PolarGains g;
      g.speed = 0.05 + 0.25 * unit(rng);
      g.k_alpha = 1.0 + 4.0 * unit(rng);
      g.k_beta = -(0.05 + 0.9 * unit(rng)) * g.k_alpha * 0.6;  // kα + 5/3·kβ > 0
      g.arrival_radius = std::max(0.05, g.speed / g.k_alpha);
      PolarController c(g);
      RobotState s;
      s.pose = {{1.0, 1.0}, -std::numbers::pi + 2.0 * std::numbers::pi * h / 36.0};
      const Vec2 goal{3.0, 2.0};
      c.set_goal(goal, s.pose);
      const double start = (goal - s.pose.position).norm();
      double farthest = 0.0;
      double t = 0.0;
      for (; t < 120.0 && !c.arrived(s.pose); t += dt) {
        const PolarCommand cmd = c.command(s.pose);
        s = advance(s, cmd.speed, cmd.turn_rate, dt, limits);
        farthest = std::max(farthest, (goal - s.pose.position).norm());
      }
      EXPECT_TRUE(c.arrived(s.pose)) << "heading " << h << ", t " << t;
      // While the robot brakes into a stationary turn it may overshoot by v²/(2a); with the
      // turn-rate limit it also runs out a turning circle's worth, v/ω_max.
      const double slack =
          std::isfinite(limits.max_acceleration)
              ? g.speed * g.speed / limits.max_acceleration + 2.0 * g.speed / limits.max_turn_rate
              : 1e-9;
      EXPECT_LE(farthest, start + slack) << "heading " << h;
      ++runs;
    }
  }
  EXPECT_EQ(runs, 72);
}

TEST(PolarGains, GainsOutsideTheStabilityRangeAreNamed) {
  const auto field_of = [](const PolarGains& g) {
    try {
      g.validate("control");
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("none");
  };
  PolarGains g;
  EXPECT_EQ(field_of(g), "none");
  g.k_beta = 0.0;
  EXPECT_EQ(field_of(g), "control.k_beta");
  g = {};
  g.k_alpha = -1.0;
  EXPECT_EQ(field_of(g), "control.k_alpha");
  g = {};
  g.speed = 0.0;
  EXPECT_EQ(field_of(g), "control.speed");
  g = {};
  g.arrival_radius = 0.01;  // below speed / k_alpha = 0.05
  EXPECT_EQ(field_of(g), "control.arrival_radius");
  EXPECT_THROW(PolarController{g}, InputError);
}

}  // namespace
}  // namespace sentinel
