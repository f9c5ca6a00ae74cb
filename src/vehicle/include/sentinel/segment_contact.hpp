// Where, along one segment of a pursuer's path (a line or an arc, docs/dubins.md "Motion"), the
// pursuer first comes within a distance of a point that moves at constant velocity: a capture
// located inside a step on an arc, as the simulator locates one on a line in closed form.
#pragma once

#include <optional>

#include "sentinel/dubins.hpp"

namespace sentinel {

/// A point moving at constant velocity, parametrised by the pursuer's arc length s: it is at
/// `start + s·drift` (drift = its velocity over the pursuer's speed).
struct MovingPoint {
  Vec2 start{0.0, 0.0};
  Vec2 drift{0.0, 0.0};
};

/// The smallest s ∈ [0, length] at which the pursuer, `s` metres along the segment of `turn`
/// (radius ρ) from `from`, is within `radius` of `point`; nothing when it never is. Found to
/// `tolerance` metres of s by branch and bound on the distance, which changes by at most
/// 1 + |drift| per metre of s: an interval whose midpoint is farther than that allows cannot
/// hold a contact, so no early contact is missed however briefly the two touch.
std::optional<double> first_contact(const Pose& from, Turn turn, double length, double turn_radius,
                                    const MovingPoint& point, double radius, double tolerance);

}  // namespace sentinel
