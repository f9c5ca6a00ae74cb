// Isaacs' target-guarding evader (SPEC §3). The closed-form pieces live in
// dominance_geometry.hpp; this file assembles them into the evader's decision.
#include "sentinel/evader_model.hpp"

#include <cassert>
#include <cmath>
#include <limits>

#include "evader_model/dominance_geometry.hpp"

namespace sentinel {

using namespace dominance;

double dominance_margin(const Game& game, const Vec2& p, const Vec2& e, const Vec2& x) {
  return (x - p).norm() - game.capture_radius - game.k * (x - e).norm();
}

bool in_dominance_region(const Game& game, const Vec2& p, const Vec2& e, const Vec2& x,
                         double tolerance) {
  return game.arena.contains(x, tolerance) && dominance_margin(game, p, e, x) >= -tolerance;
}

double dominance_boundary_distance(const Game& game, const Vec2& p, const Vec2& e,
                                   const Vec2& u) {
  return OvalFrame(game, p, e).rho(u);
}

EvaderIntent evader_intent(const Game& game, const Vec2& p, const Vec2& e) {
  assert((e - p).norm() > game.capture_radius);
  if (game.capture_radius == 0.0) {
    const ApolloniusFrame frame(game, p, e);
    // d is the evader's goal; its nearest point on ∂D is x* whenever it lies in X, and it
    // also tells whether the safe disk can reach into D at all.
    const Vec2 nearest = frame.nearest_boundary_point_to_safe_center();
    const bool safe_center_inside = frame.contains_relative(frame.z);
    if (safe_center_inside || (nearest - frame.z).norm() < game.safe_radius) {
      if (auto escape = escape_point_apollonius(frame)) return {*escape, true};
    }
    return {target_point_apollonius(frame, nearest), false};
  }
  const OvalFrame frame(game, p, e);
  if (oval_may_reach_safe_house(frame)) {
    if (auto escape = escape_point_oval(frame)) return {*escape, true};
  }
  return {target_point_oval(frame), false};
}

std::optional<double> spse_value(const Game& game, const Vec2& p, const Vec2& e) {
  const EvaderIntent intent = evader_intent(game, p, e);
  if (intent.escaping) return std::nullopt;
  return game.capture_distance(intent.target);
}

}  // namespace sentinel
