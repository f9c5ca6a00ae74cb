// Plane geometry used throughout Sentinel: 2-D vectors and small helpers.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace sentinel {

/// A point or a vector of the plane, in metres.
using Vec2 = Eigen::Vector2d;

/// The 2-D cross product (z component of a × b).
inline double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// The axis-aligned arena X = [0, W] × [0, H] (docs/model.md §1).
struct Arena {
  double width = 5.0;   ///< W, metres
  double height = 5.0;  ///< H, metres

  /// True when x lies in X, allowing `tolerance` metres outside it.
  bool contains(const Vec2& x, double tolerance = 0.0) const {
    return x.x() >= -tolerance && x.y() >= -tolerance && x.x() <= width + tolerance &&
           x.y() <= height + tolerance;
  }
  /// The largest side, used to scale tolerances (docs/model.md §2: ε = 1e-9·max(W, H)).
  double scale() const { return width > height ? width : height; }
};

/// `x` moved onto X where it lies outside (rounding only ever puts a point there: targets and
/// waypoints are in X).
inline Vec2 clamp_to_arena(const Arena& arena, const Vec2& x) {
  return {std::clamp(x.x(), 0.0, arena.width), std::clamp(x.y(), 0.0, arena.height)};
}

/// A point leaving `a` at constant `velocity` for up to `horizon` seconds, and a point fixed at
/// `b`: the time of their closest approach (in [0, horizon]) and their distance then. The one
/// closest-approach rule of the simulator's knife-edge test and the closed loop's referee.
inline std::pair<double, double> closest_approach(const Vec2& a, const Vec2& velocity,
                                                  double horizon, const Vec2& b) {
  const double t = velocity.squaredNorm() > 0.0
                       ? std::clamp((b - a).dot(velocity) / velocity.squaredNorm(), 0.0, horizon)
                       : 0.0;
  return {t, (a + t * velocity - b).norm()};
}

/// Two points moving evenly from a0 to a1 and from b0 to b1 over an interval: the fraction of
/// it at which they come closest, and their distance then (their relative motion is a point
/// leaving b0 − a0 at (b1 − a1) − (b0 − a0) per interval, against the origin).
inline std::pair<double, double> closest_approach(const Vec2& a0, const Vec2& a1, const Vec2& b0,
                                                  const Vec2& b1) {
  const Vec2 d0 = b0 - a0, dd = (b1 - a1) - d0;
  return closest_approach(d0, dd, 1.0, Vec2::Zero());
}

/// Where a vehicle is and which way it faces: the closed loop's robots and the Dubins pursuer
/// (docs/dubins.md).
struct Pose {
  Vec2 position{0.0, 0.0};
  double heading = 0.0;  ///< rad, counter-clockwise from +x
};

/// An angle wrapped to (−π, π].
inline double wrap_angle(double angle) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::remainder(angle, kTwoPi);  // [−π, π]
  if (wrapped <= -std::numbers::pi) wrapped += kTwoPi;
  return wrapped;
}

/// An angle wrapped to [0, 2π).
inline double wrap_angle_positive(double angle) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  const double a = std::fmod(angle, kTwoPi);
  const double wrapped = a < 0.0 ? a + kTwoPi : a;
  return wrapped >= kTwoPi ? 0.0 : wrapped;  // (a + 2π of a tiny negative a rounds to 2π)
}

/// The safe house disk(d, rs); the evaders' refuge is this disk intersected with the arena.
struct SafeHouse {
  Vec2 center{5.0, 2.5};  ///< d
  double radius = 1.25;   ///< rs
};

}  // namespace sentinel
