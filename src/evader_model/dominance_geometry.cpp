#include "dominance_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sentinel::dominance {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Vec2 perp(const Vec2& v) {
  return {-v.y(), v.x()};
}

Interval intersect(Interval a, Interval b) {
  return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)};
}

/// Keeps the candidate nearest to a reference point.
struct NearestCandidate {
  Vec2 reference;
  double best_distance2 = kInf;
  Vec2 best{0.0, 0.0};

  void offer(const Vec2& x) {
    const double d2 = (x - reference).squaredNorm();
    if (d2 < best_distance2) {
      best_distance2 = d2;
      best = x;
    }
  }
  bool found() const { return best_distance2 < kInf; }
};

}  // namespace

Interval quadratic_nonpositive(double A, double B, double C) {
  if (A == 0.0) {
    if (B == 0.0) return C <= 0.0 ? Interval{-kInf, kInf} : Interval{kInf, -kInf};
    const double t0 = -C / (2.0 * B);
    return B > 0.0 ? Interval{-kInf, t0} : Interval{t0, kInf};
  }
  const double disc = B * B - A * C;
  if (disc < 0.0) return {kInf, -kInf};
  const double sq = std::sqrt(disc);
  const double m = B >= 0.0 ? -B - sq : -B + sq;  // |m| = |B| + sq: no cancellation
  if (m == 0.0) return {0.0, 0.0};
  const double t1 = m / A, t2 = C / m;
  return {std::min(t1, t2), std::max(t1, t2)};
}

void arena_edges(const Arena& arena, Edge (&edges)[4]) {
  const double W = arena.width, H = arena.height;
  edges[0] = {{0.0, 0.0}, {1.0, 0.0}, W};
  edges[1] = {{W, 0.0}, {0.0, 1.0}, H};
  edges[2] = {{0.0, H}, {1.0, 0.0}, W};
  edges[3] = {{0.0, 0.0}, {0.0, 1.0}, H};
}

// ---------------------------------------------------------------------------------------
// r = 0: the Apollonius circle / bisector (thesis eq. 3.24–3.28)

ApolloniusFrame::ApolloniusFrame(const OneOnOne& g, const Vec2& p, const Vec2& e_)
    : game(g), e(e_), w(e_ - p), z(g.safe_center - e_), s(g.k * g.k - 1.0), k(g.k) {
  w2 = w.squaredNorm();
  wn = std::sqrt(w2);
}

Vec2 ApolloniusFrame::nearest_boundary_point_to_safe_center() const {
  const double L = (s * z - w).norm();
  return (w * (q(z) / (L + k * wn)) + (k * wn) * z) / L;
}

Interval ApolloniusFrame::chord(const Vec2& a, const Vec2& u, double length) const {
  // Measured from the foot of e on the line, where the chord lies: the quadratic is then
  // well conditioned even for a tiny region at the far end of a long edge.
  const double t_e = (e - a).dot(u);
  const Vec2 y0 = a + t_e * u - e;
  const Interval local = quadratic_nonpositive(s, s * y0.dot(u) - u.dot(w), q(y0));
  return intersect({t_e + local.lo, t_e + local.hi}, {0.0, length});
}

Vec2 target_point_apollonius(const ApolloniusFrame& frame, const Vec2& nearest) {
  const OneOnOne& game = frame.game;
  const Vec2 x = frame.e + nearest;
  if (game.arena.contains(x, game.epsilon)) return clamp_to_arena(game.arena, x);
  // D ∩ X is convex and its nearest point to d is not that of D: it lies on an arena edge,
  // at the projection of d onto the edge's chord through D.
  Edge edges[4];
  arena_edges(game.arena, edges);
  NearestCandidate best{game.safe_center};
  for (const Edge& edge : edges) {
    const Interval chord = frame.chord(edge.a, edge.u, edge.length);
    if (chord.empty()) continue;
    const double t = std::clamp((game.safe_center - edge.a).dot(edge.u), chord.lo, chord.hi);
    best.offer(edge.a + t * edge.u);
  }
  return best.found() ? best.best : frame.e;  // e ∈ D ∩ X: the set is never empty
}

std::optional<Vec2> escape_point_apollonius(const ApolloniusFrame& frame) {
  // The nearest point of D ∩ Xsafe to e lies on ∂Xsafe (the segment from e to any point of
  // D ∩ Xsafe stays in the convex D and enters Xsafe through its boundary). On each smooth
  // piece of ∂Xsafe the distance to e is unimodal, so the minimiser is the piece's own
  // nearest point, a corner of Xsafe, or a crossing with ∂D: all are offered below.
  const OneOnOne& game = frame.game;
  const Vec2& d = game.safe_center;
  const double rs = game.safe_radius, tol = game.epsilon;
  const Vec2 p = frame.e - frame.w;
  NearestCandidate best{frame.e};
  auto offer = [&](const Vec2& x) {
    if (!game.arena.contains(x, tol) || (x - d).norm() > rs + tol) return;
    if ((x - p).norm() - frame.k * (x - frame.e).norm() < -tol) return;
    best.offer(x);
  };

  const Vec2 v = frame.e - d;
  if (v.squaredNorm() > 0.0) {
    // The nearest point of the whole safe disk: when it is in X and in D, no other point of
    // D ∩ Xsafe can be nearer (the common case of an evader running straight home).
    offer(d + rs * v.normalized());
    if (best.found()) return best.best;
  }

  Edge edges[4];
  arena_edges(game.arena, edges);
  for (const Edge& edge : edges) {
    const Vec2 ad = edge.a - d;
    const Interval safe = intersect(
        quadratic_nonpositive(1.0, edge.u.dot(ad), ad.squaredNorm() - rs * rs), {0.0, edge.length});
    if (safe.empty()) continue;
    offer(edge.a + std::clamp((frame.e - edge.a).dot(edge.u), safe.lo, safe.hi) * edge.u);
    offer(edge.a + safe.lo * edge.u);
    offer(edge.a + safe.hi * edge.u);
    const Interval inside = frame.chord(edge.a, edge.u, edge.length);
    if (!inside.empty()) {
      offer(edge.a + inside.lo * edge.u);
      offer(edge.a + inside.hi * edge.u);
    }
  }

  // ∂D ∩ safe circle, through their radical line y·n = h (relative to e).
  const Vec2 n = frame.s * frame.z - frame.w;
  const double n2 = n.squaredNorm();
  if (n2 > 0.0) {
    const double h = 0.5 * (frame.w2 + frame.s * (frame.z.squaredNorm() - rs * rs));
    const double nn = std::sqrt(n2);
    const double delta = (h - frame.z.dot(n)) / nn;
    if (std::abs(delta) <= rs) {
      const Vec2 foot = frame.z + (delta / nn) * n;
      const Vec2 along = (std::sqrt(rs * rs - delta * delta) / nn) * perp(n);
      offer(frame.e + foot + along);
      offer(frame.e + foot - along);
    }
  }
  if (!best.found()) return std::nullopt;
  return best.best;
}

// ---------------------------------------------------------------------------------------
// Any r ≥ 0: the boundary distance along a ray (docs/model.md §3)

double boundary_distance(const OneOnOne& game, const Vec2& p, const Vec2& e, const Vec2& u) {
  const Vec2 w = e - p;
  const double k = game.k, r = game.capture_radius, s = (k - 1.0) * (k + 1.0);
  const double b = k * r - w.dot(u), c = w.squaredNorm() - r * r;
  const double sq = std::sqrt(b * b + s * c);
  if (b >= 0.0) return c / (b + sq);
  return s > 0.0 ? (sq - b) / s : std::numeric_limits<double>::infinity();  // k = 1: open branch
}

}  // namespace sentinel::dominance
