// Isaacs' target-guarding evader (docs/model.md §3). The closed-form pieces live in
// dominance_geometry.hpp; this file assembles them into the evader's decision.
#include "sentinel/evader_model.hpp"

#include <cassert>
#include <cmath>
#include <limits>

#include "dominance_geometry.hpp"
#include "oval_region.hpp"

namespace sentinel {

using namespace dominance;

double dominance_margin(const OneOnOne& game, const Vec2& p, const Vec2& e, const Vec2& x) {
  return (x - p).norm() - game.capture_radius - game.k * (x - e).norm();
}

bool in_dominance_region(const OneOnOne& game, const Vec2& p, const Vec2& e, const Vec2& x,
                         double tolerance) {
  return game.arena.contains(x, tolerance) && dominance_margin(game, p, e, x) >= -tolerance;
}

double dominance_boundary_distance(const OneOnOne& game, const Vec2& p, const Vec2& e,
                                   const Vec2& u) {
  return boundary_distance(game, p, e, u);
}

namespace {

Vec2 unit_or_zero(const Vec2& v) {
  const double length = v.norm();
  return length > 0.0 ? Vec2(v / length) : Vec2::Zero();
}

/// The intent of an evader that can be caught: x* is its target.
EvaderIntent caught_towards(const Vec2& x_star, const Vec2& offset) {
  const Vec2 heading = unit_or_zero(offset);
  return {x_star, false, heading, x_star, heading};
}

/// The intent of an evader that can escape, with x* (and its offset from e) beside it.
EvaderIntent escaping_towards(const Vec2& target, const Vec2& e, const Vec2& x_star,
                              const Vec2& x_star_offset) {
  return {target, true, unit_or_zero(target - e), x_star, unit_or_zero(x_star_offset)};
}

}  // namespace

namespace {

/// The evader's decision; the escape point (the nearest point of D ∩ Xsafe to e) is worked
/// out only when `escape_point` is set, else an evader that can escape keeps x* as target.
EvaderIntent decide(const OneOnOne& game, const Vec2& p, const Vec2& e, bool escape_point,
                    IntentWarmStart* warm = nullptr) {
  assert((e - p).norm() > game.capture_radius);
  // x* minimises |x − d| over D ∩ X; the safe disk reaches into D ∩ X exactly when x* lies
  // strictly inside it, so one target computation also decides the escape (thesis eq. 3.35).
  // Only then is the escape point, the nearest point of D ∩ Xsafe to e, worked out.
  const Vec2& d = game.safe_center;
  if (game.capture_radius == 0.0) {
    const ApolloniusFrame frame(game, p, e);
    if (frame.contains_relative(frame.z)) {  // d itself is in D
      if (!escape_point) return escaping_towards(d, e, d, frame.z);
      const auto escape = escape_point_apollonius(frame);
      return escaping_towards(escape ? *escape : d, e, d, frame.z);
    }
    const Vec2 nearest = frame.nearest_boundary_point_to_safe_center();
    const Vec2 target = target_point_apollonius(frame, nearest);
    const bool unclipped = game.arena.contains(e + nearest, game.epsilon);
    const Vec2 offset = unclipped ? nearest : Vec2(target - e);
    if (game.capture_distance(target) >= 0.0) return caught_towards(target, offset);
    if (!escape_point) return escaping_towards(target, e, target, offset);
    const auto escape = escape_point_apollonius(frame);
    return escaping_towards(escape ? *escape : target, e, target, offset);
  }
  const OvalRegion region(game, p, e);
  if (region.margin(d) >= 0.0)  // d itself is in D
    return escaping_towards(escape_point ? region.escape_point(d) : d, e, d, d - e);
  Vec2 offset;
  const Vec2 target = region.nearest_point_in_arena(d, &offset, warm ? &warm->parameter : nullptr);
  if (game.capture_distance(target) >= 0.0) return caught_towards(target, offset);
  return escaping_towards(escape_point ? region.escape_point(target) : target, e, target, offset);
}

}  // namespace

EvaderIntent evader_intent(const OneOnOne& game, const Vec2& p, const Vec2& e) {
  return decide(game, p, e, true);
}

EvaderIntent catchable_intent(const OneOnOne& game, const Vec2& p, const Vec2& e,
                              IntentWarmStart* warm) {
  return decide(game, p, e, false, warm);
}

std::optional<double> spse_value(const OneOnOne& game, const Vec2& p, const Vec2& e) {
  const EvaderIntent intent = evader_intent(game, p, e);
  if (intent.escaping) return std::nullopt;
  return game.capture_distance(intent.target);
}

}  // namespace sentinel
