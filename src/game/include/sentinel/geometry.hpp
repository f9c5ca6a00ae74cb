// Plane geometry used throughout Sentinel: 2-D vectors and small helpers.
#pragma once

#include <Eigen/Core>
#include <cmath>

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

/// The safe house disk(d, rs); the evaders' refuge is this disk intersected with the arena.
struct SafeHouse {
  Vec2 center{5.0, 2.5};  ///< d
  double radius = 1.25;   ///< rs
};

}  // namespace sentinel
