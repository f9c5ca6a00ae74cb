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

double dominance_boundary_distance(const Game& game, const Vec2& p, const Vec2& e, const Vec2& u) {
  return OvalFrame(game, p, e).rho(u);
}

EvaderIntent evader_intent(const Game& game, const Vec2& p, const Vec2& e) {
  assert((e - p).norm() > game.capture_radius);
  // x* minimises |x − d| over D ∩ X; the safe disk reaches into D ∩ X exactly when x* lies
  // strictly inside it, so one target computation also decides the escape (thesis eq. 3.35).
  // Only then is the escape point, the nearest point of D ∩ Xsafe to e, worked out.
  if (game.capture_radius == 0.0) {
    const ApolloniusFrame frame(game, p, e);
    if (frame.contains_relative(frame.z)) {  // d itself is in D
      const auto escape = escape_point_apollonius(frame);
      return {escape ? *escape : game.safe_center, true};
    }
    const Vec2 target =
        target_point_apollonius(frame, frame.nearest_boundary_point_to_safe_center());
    if (game.capture_distance(target) >= 0.0) return {target, false};
    const auto escape = escape_point_apollonius(frame);
    return {escape ? *escape : target, true};
  }
  const OvalFrame frame(game, p, e);
  const bool center_inside = frame.margin(game.safe_center) >= 0.0;
  const Vec2 target = center_inside ? game.safe_center : target_point_oval(frame);
  if (!center_inside && game.capture_distance(target) >= 0.0) return {target, false};
  const auto escape = escape_point_oval(frame);
  return {escape ? *escape : target, true};
}

std::optional<double> spse_value(const Game& game, const Vec2& p, const Vec2& e) {
  const EvaderIntent intent = evader_intent(game, p, e);
  if (intent.escaping) return std::nullopt;
  return game.capture_distance(intent.target);
}

}  // namespace sentinel
