// The dominance region of one evader and its two extreme points, split into small pure
// pieces (private to the evader model).
//
//  * r = 0: D is the Apollonius disk (k > 1) or the bisector half-plane (k = 1). Written in
//    coordinates y = x − e with w = e − p and s = k² − 1, D = { q(y) ≤ 0 },
//    q(y) = s|y|² − 2 y·w − |w|²: one "generalised circle" that covers both cases and stays
//    well conditioned as k → 1⁺ (thesis eq. 3.24–3.28 split the cases and divide by k² − 1).
//  * r > 0: D is bounded by the Cartesian oval |x − p| − k|x − e| = r (oval_region.hpp); seen
//    from e along u its boundary is at ρ(u), the non-negative root of
//    s ρ² + 2(k r − w·u) ρ + (r² − |w|²) = 0 (thesis appendix A's terminal condition).
#pragma once

#include <optional>

#include "sentinel/geometry.hpp"
#include "sentinel/scenario.hpp"

namespace sentinel::dominance {

/// A closed interval of a line parameter; empty when lo > hi.
struct Interval {
  double lo, hi;
  bool empty() const { return lo > hi; }
};

/// {t : A t² + 2 B t + C ≤ 0} for A ≥ 0, with the roots taken in the cancellation-free form.
Interval quadratic_nonpositive(double A, double B, double C);

/// One arena edge as a segment a + t u, t ∈ [0, length], |u| = 1.
struct Edge {
  Vec2 a, u;
  double length;
};
/// The four edges of X: bottom, right, top, left.
void arena_edges(const Arena& arena, Edge (&edges)[4]);

/// r = 0 region in evader-relative coordinates.
struct ApolloniusFrame {
  ApolloniusFrame(const OneOnOne& game, const Vec2& p, const Vec2& e);

  double q(const Vec2& y) const { return s * y.squaredNorm() - 2.0 * y.dot(w) - w2; }
  bool contains_relative(const Vec2& y) const { return q(y) <= 0.0; }
  /// The point of ∂D nearest to d (relative to e), for d outside D. From c + R (z − c)/|z − c|
  /// with c = w/s, R = k|w|/s, rearranged so that nothing is divided by s.
  Vec2 nearest_boundary_point_to_safe_center() const;
  /// The chord of D on the segment a + t u, t ∈ [0, length] (absolute coordinates).
  Interval chord(const Vec2& a, const Vec2& u, double length) const;

  const OneOnOne& game;
  Vec2 e, w, z;  ///< evader, e − p, d − e
  double s, k, w2, wn;
};

/// x* for r = 0 (docs/model.md §3 step 2): `nearest` (relative to e) when it is in X, else the best
/// point of the chords of D on the arena edges.
Vec2 target_point_apollonius(const ApolloniusFrame& frame, const Vec2& nearest);
/// The point of D ∩ Xsafe nearest to the evader, when D meets Xsafe (r = 0).
std::optional<Vec2> escape_point_apollonius(const ApolloniusFrame& frame);

/// ρ(u) of docs/model.md §3 for any r ≥ 0: the distance from e to ∂D along the unit vector u,
/// before clipping to the arena; +∞ where D is unbounded along u (k = 1). Requires |e − p| > r.
double boundary_distance(const OneOnOne& game, const Vec2& p, const Vec2& e, const Vec2& u);

}  // namespace sentinel::dominance
