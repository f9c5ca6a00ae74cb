// Failure-message helpers shared by the simulation tests: every number printed with all its
// digits, so that a failing case can be rebuilt from the message.
#pragma once

#include <string>

#include "sentinel/format.hpp"
#include "sentinel/scenario.hpp"

namespace sentinel::simulation_test {

inline std::string fmt(double v) {
  return format_number(v);
}
inline std::string fmt(const Vec2& v) {
  return format_point(v);
}

inline std::string describe(const Scenario& sc) {
  std::string s = "arena " + fmt(sc.arena.width) + " x " + fmt(sc.arena.height) +
                  ", d = " + fmt(sc.safe_house.center) + ", rs = " + fmt(sc.safe_house.radius) +
                  ", p = " + fmt(sc.pursuer.position) + ", vP = " + fmt(sc.pursuer.speed) +
                  ", r = " + fmt(sc.pursuer.capture_radius) + ", vE = " + fmt(sc.evaders.speed) +
                  ", dt = " + fmt(sc.simulation.time_step) + ", evaders";
  for (const Vec2& e : sc.evaders.positions) {
    s += ' ';  // piece by piece: GCC 12 warns falsely on "literal" + std::string (bug 105329)
    s += fmt(e);
  }
  return s;
}

}  // namespace sentinel::simulation_test
