// Failure-message helpers shared by the simulation tests: every number printed with all its
// digits, so that a failing case can be rebuilt from the message.
#pragma once

#include <string>

#include "sentinel/format.hpp"
#include "sentinel/scenario.hpp"
#include "testing/failure_messages.hpp"

namespace sentinel::simulation_test {

using test_support::fmt;

inline std::string describe(const Scenario& sc) {
  std::string s = "arena " + fmt(sc.arena.width) + " x " + fmt(sc.arena.height) +
                  ", d = " + fmt(sc.safe_house.center) + ", rs = " + fmt(sc.safe_house.radius) +
                  ", p = " + fmt(sc.pursuer.position) + ", vP = " + fmt(sc.pursuer.speed) +
                  ", r = " + fmt(sc.pursuer.capture_radius) + ", vE = " + fmt(sc.evaders.speed) +
                  ", dt = " + fmt(sc.simulation.time_step) + ", evaders";
  if (sc.pursuer.turn_radius)
    s = "heading " + fmt(sc.pursuer.heading.value_or(0.0)) +
        ", ρ = " + fmt(*sc.pursuer.turn_radius) + ", " + s;
  for (const Vec2& e : sc.evaders.positions) {
    s += ' ';  // piece by piece: GCC 12 warns falsely on "literal" + std::string (bug 105329)
    s += fmt(e);
  }
  return s;
}

/// Every length times `length`, every speed times `speed`, every time (the step and the limit)
/// times length / speed: the same game in other units (docs/model.md §1 has no absolute scale).
inline Scenario in_other_units(Scenario sc, double length, double speed) {
  sc.arena.width *= length;
  sc.arena.height *= length;
  sc.safe_house.center *= length;
  sc.safe_house.radius *= length;
  sc.pursuer.position *= length;
  sc.pursuer.capture_radius *= length;
  if (sc.pursuer.turn_radius) *sc.pursuer.turn_radius *= length;
  for (Vec2& e : sc.evaders.positions) e *= length;
  sc.pursuer.speed *= speed;
  sc.evaders.speed *= speed;
  for (double& v : sc.evaders.speeds) v *= speed;
  sc.simulation.time_step *= length / speed;
  sc.simulation.time_limit *= length / speed;
  return sc;
}

/// The thesis arena (5 m square, half-disk safe house of radius 1.25 m on the right edge),
/// evader speed 1, pursuer speed k, capture radius r, at the default scenario's time step.
inline Scenario thesis_scenario(const Vec2& p, std::vector<Vec2> evaders, double k, double r) {
  Scenario sc = default_scenario();
  sc.pursuer.position = p;
  sc.pursuer.speed = k;
  sc.pursuer.capture_radius = r;
  sc.evaders.speed = 1.0;
  sc.evaders.positions = std::move(evaders);
  return sc;
}

}  // namespace sentinel::simulation_test
