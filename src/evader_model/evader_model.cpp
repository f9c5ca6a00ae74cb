// Isaacs' target-guarding evader (SPEC §3). The closed-form pieces live in
// dominance_geometry.hpp; this file assembles them into the evader's decision.
#include "sentinel/evader_model.hpp"

#include <cassert>
#include <cmath>
#include <limits>

#include "evader_model/dominance_geometry.hpp"
#include "evader_model/oval_region.hpp"

namespace sentinel {

using namespace dominance;

double dominance_margin(const Game& game, const Vec2& p, const Vec2& e, const Vec2& x) {
  return (x - p).norm() - game.capture_radius - game.k * (x - e).norm();
}

bool in_dominance_region(const Game& game, const Vec2& p, const Vec2& e, const Vec2& x,
                         double tolerance) {
  return game.arena.contains(x, tolerance) && dominance_margin(game, p, e, x) >= -tolerance;
}

double dominance_boundary_distance(const Game& game, const Vec2& p, const Vec2& e, const Vec2& u) {
  return boundary_distance(game, p, e, u);
}

namespace {

Vec2 unit_or_zero(const Vec2& v) {
  const double length = v.norm();
  return length > 0.0 ? Vec2(v / length) : Vec2::Zero();
}

/// The intent with its heading, from the target's offset from e.
EvaderIntent intent_towards(const Vec2& target, const Vec2& offset, bool escaping) {
  return {target, escaping, unit_or_zero(offset)};
}

}  // namespace

EvaderIntent evader_intent(const Game& game, const Vec2& p, const Vec2& e) {
  assert((e - p).norm() > game.capture_radius);
  // x* minimises |x − d| over D ∩ X; the safe disk reaches into D ∩ X exactly when x* lies
  // strictly inside it, so one target computation also decides the escape (thesis eq. 3.35).
  // Only then is the escape point, the nearest point of D ∩ Xsafe to e, worked out.
  if (game.capture_radius == 0.0) {
    const ApolloniusFrame frame(game, p, e);
    if (frame.contains_relative(frame.z)) {  // d itself is in D
      const auto escape = escape_point_apollonius(frame);
      const Vec2 target = escape ? *escape : game.safe_center;
      return intent_towards(target, target - e, true);
    }
    const Vec2 nearest = frame.nearest_boundary_point_to_safe_center();
    const Vec2 target = target_point_apollonius(frame, nearest);
    const bool unclipped = game.arena.contains(e + nearest, game.epsilon);
    if (game.capture_distance(target) >= 0.0)
      return intent_towards(target, unclipped ? nearest : Vec2(target - e), false);
    const auto escape = escape_point_apollonius(frame);
    const Vec2 escape_target = escape ? *escape : target;
    return intent_towards(escape_target, escape_target - e, true);
  }
  const OvalRegion region(game, p, e);
  if (region.margin(game.safe_center) >= 0.0) {  // d itself is in D
    const Vec2 target = region.escape_point(game.safe_center);
    return intent_towards(target, target - e, true);
  }
  Vec2 offset;
  const Vec2 target = region.nearest_point_in_arena(game.safe_center, &offset);
  if (game.capture_distance(target) >= 0.0) return intent_towards(target, offset, false);
  const Vec2 escape_target = region.escape_point(target);
  return intent_towards(escape_target, escape_target - e, true);
}

std::optional<double> spse_value(const Game& game, const Vec2& p, const Vec2& e) {
  const EvaderIntent intent = evader_intent(game, p, e);
  if (intent.escaping) return std::nullopt;
  return game.capture_distance(intent.target);
}

}  // namespace sentinel
