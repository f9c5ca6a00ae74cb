// The dominance region with a capture radius r > 0 (docs/model.md, "The evader model"):
// D = { x : |x − p| − r ≥ k|x − e| }, bounded by one loop of a Cartesian oval (for k = 1, a
// hyperbola branch). Private to the evader model.
//
// Everything here rests on three facts, each checked by the oracle tests:
//  * D is convex and symmetric about the axis through p and e, and e is inside it;
//  * the boundary point at distance b from e is where the circles |x − e| = b and
//    |x − p| = r + k b meet: its axis coordinate ξ and height η follow in closed form, with
//    b + ξ and b − ξ factored so that nothing cancels (see `OvalRegion::point`);
//  * so the point of D nearest any outside point z is the unique stationary point of |x − z|²
//    on the half of the boundary facing z, between the back vertex (towards p), where its slope
//    is ≤ 0, and the front vertex (away from p), where it is ≥ 0: a bracketed root.
// Every search below is a safeguarded Newton iteration on a bracket that provably holds one
// root (Newton's step, or bisection when the step would leave the bracket).
#pragma once

#include "sentinel/geometry.hpp"
#include "sentinel/scenario.hpp"

namespace sentinel::dominance {

/// The region of one (p, e) pair with r > 0 and |e − p| > r, in the evader's axis frame:
/// origin e, unit `axis` from p through e, `normal` turned +90° from it.
class OvalRegion {
 public:
  OvalRegion(const OneOnOne& game, const Vec2& p, const Vec2& e);

  /// |x − p| − r − k|x − e|: ≥ 0 exactly on D.
  double margin(const Vec2& x) const { return (x - p_).norm() - r_ - k_ * (x - e_).norm(); }

  /// The point of D nearest z, for z outside D (unclipped by the arena), as its offset from e.
  /// `warm`, when given and ≥ 0, is the search parameter to start from (that of a nearby
  /// state's answer), and receives this answer's: the search is safeguarded, so the result is
  /// the same to rounding from any start; only the number of iterations changes.
  Vec2 nearest_offset(const Vec2& z, double* warm = nullptr) const;
  Vec2 nearest_point(const Vec2& z) const { return e_ + nearest_offset(z); }

  /// x*: the point of D ∩ X nearest z (z in X, outside D). The arena clips only through the
  /// edges that the unclipped nearest point lies beyond (see the .cpp). `offset`, when given,
  /// receives x* − e computed without cancellation; `warm` is passed to nearest_offset.
  Vec2 nearest_point_in_arena(const Vec2& z, Vec2* offset = nullptr, double* warm = nullptr) const;

  /// The point of D ∩ Xsafe nearest e, given `inside`, a point of D ∩ X strictly inside the
  /// safe disk (x* when the evader can escape).
  Vec2 escape_point(const Vec2& inside) const;

  /// One boundary point with its first and second derivatives along the search parameter
  /// (axis-frame coordinates).
  struct Point {
    double xi, eta;      ///< along the axis, across it (η ≥ 0: the upper half)
    double dxi, deta;    ///< first derivatives
    double ddxi, ddeta;  ///< second derivatives
  };
  /// The boundary point at parameter t: for k > 1, t = ψ ∈ [0, π] with
  /// b = b_back + (b_front − b_back)·sin²(ψ/2); for k = 1, t = σ ≥ 0 with b = b_back + σ².
  /// Both parametrisations are analytic through the vertices, where b itself is not.
  Point point(double t) const;

 private:
  Vec2 to_offset(double xi, double eta, double side) const {
    return xi * axis_ + (side * eta) * normal_;
  }
  /// Root of the margin along x(t) = origin + t·u between t_in (inside D) and t_out (outside).
  double crossing_on_line(const Vec2& origin, const Vec2& u, double t_in, double t_out) const;

  const OneOnOne& game_;
  Vec2 p_, e_, axis_, normal_;
  double k_, r_, s_;       ///< k, r, k² − 1
  double L_;               ///< |e − p| > r
  double b_back_, width_;  ///< distance from e to the back vertex; b_front − b_back (k > 1)
  double half_inv_L_, eta_scale_;  ///< 1/(2L) and width/(4L)
};

}  // namespace sentinel::dominance
