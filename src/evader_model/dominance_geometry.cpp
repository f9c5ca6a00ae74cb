#include "evader_model/dominance_geometry.hpp"

#include <algorithm>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace sentinel::dominance {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTwoPi = 2.0 * std::numbers::pi;

Vec2 unit(double angle) { return {std::cos(angle), std::sin(angle)}; }
Vec2 perp(const Vec2& v) { return {-v.y(), v.x()}; }

double arena_margin(const Arena& arena, const Vec2& x) {
  return std::min(std::min(x.x(), arena.width - x.x()), std::min(x.y(), arena.height - x.y()));
}

Vec2 clamp_to_arena(const Arena& arena, const Vec2& x) {
  return {std::clamp(x.x(), 0.0, arena.width), std::clamp(x.y(), 0.0, arena.height)};
}

Interval intersect(Interval a, Interval b) { return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)}; }

/// A root of f in [a, b] where f(a), f(b) have opposite signs, to full double precision.
template <class F>
double bracketed_root(F&& f, double a, double b, double fa, double fb) {
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  std::uintmax_t iterations = 100;
  const auto [lo, hi] = boost::math::tools::toms748_solve(
      f, a, b, fa, fb, boost::math::tools::eps_tolerance<double>(52), iterations);
  return 0.5 * (lo + hi);
}

/// Calls visit(lo, hi) for every maximal sub-interval of [t0, t1] where m ≥ 0, resolved by
/// `samples` evaluations and bracketed root refinement of each sign change.
template <class M, class Visit>
void for_each_feasible_interval(M&& m, double t0, double t1, int samples, Visit&& visit) {
  const double step = (t1 - t0) / samples;
  double t_prev = t0, m_prev = m(t0);
  double start = m_prev >= 0.0 ? t0 : kInf;
  for (int i = 1; i <= samples; ++i) {
    const double t = i == samples ? t1 : t0 + i * step;
    const double mt = m(t);
    if ((m_prev >= 0.0) != (mt >= 0.0)) {
      const double root = bracketed_root(m, t_prev, t, m_prev, mt);
      if (mt >= 0.0) {
        start = root;
      } else {
        visit(start, root);
        start = kInf;
      }
    }
    t_prev = t;
    m_prev = mt;
  }
  if (start != kInf) visit(start, t1);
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

ApolloniusFrame::ApolloniusFrame(const Game& g, const Vec2& p, const Vec2& e_)
    : game(g), e(e_), w(e_ - p), z(g.safe_center - e_), s(g.k * g.k - 1.0), k(g.k) {
  w2 = w.squaredNorm();
  wn = std::sqrt(w2);
}

Vec2 ApolloniusFrame::nearest_boundary_point_to_safe_center() const {
  const double L = (s * z - w).norm();
  return (w * (q(z) / (L + k * wn)) + (k * wn) * z) / L;
}

Interval ApolloniusFrame::chord(const Vec2& a, const Vec2& u, double length) const {
  const Vec2 y0 = a - e;
  const Interval inside = quadratic_nonpositive(s, s * y0.dot(u) - u.dot(w), q(y0));
  return intersect(inside, {0.0, length});
}

Vec2 target_point_apollonius(const ApolloniusFrame& frame, const Vec2& nearest) {
  const Game& game = frame.game;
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
  const Game& game = frame.game;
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
    const Interval safe =
        intersect(quadratic_nonpositive(1.0, edge.u.dot(ad), ad.squaredNorm() - rs * rs),
                  {0.0, edge.length});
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
// r ≥ 0: the Cartesian oval (SPEC §3, thesis appendix A)

OvalFrame::OvalFrame(const Game& g, const Vec2& p_, const Vec2& e_)
    : game(g), p(p_), e(e_), w(e_ - p_), s(g.k * g.k - 1.0), k(g.k), r(g.capture_radius) {
  w2 = w.squaredNorm();
  r2 = r * r;
}

double OvalFrame::rho(const Vec2& u) const {
  const double b = k * r - w.dot(u), c = w2 - r2;
  const double sq = std::sqrt(b * b + s * c);
  if (b >= 0.0) return c / (b + sq);
  return s > 0.0 ? (sq - b) / s : kInf;  // k = 1 and b < 0: the hyperbola branch is open
}

double OvalFrame::distance_slope(double phi) const {
  const Vec2 u = unit(phi), up = perp(u);
  const double rho_u = rho(u);
  if (!std::isfinite(rho_u)) return std::numeric_limits<double>::quiet_NaN();
  const double drho = rho_u * w.dot(up) / (s * rho_u + k * r - w.dot(u));
  const Vec2 x = e + rho_u * u;
  return (x - game.safe_center).dot(drho * u + rho_u * up);
}

Vec2 target_point_oval(const OvalFrame& frame) {
  const Game& game = frame.game;
  const Vec2& d = game.safe_center;
  constexpr int kSamples = 32;
  NearestCandidate best{d};
  double slope[kSamples];
  for (int j = 0; j < kSamples; ++j) slope[j] = frame.distance_slope(kTwoPi * j / kSamples);
  auto point = [&](double phi) {
    const Vec2 u = unit(phi);
    return Vec2(frame.e + frame.rho(u) * u);
  };
  for (int j = 0; j < kSamples; ++j) {
    const int next = (j + 1) % kSamples;
    // A local minimum of |x(φ) − d| where the slope turns from negative to non-negative.
    if (!(slope[j] < 0.0 && slope[next] >= 0.0)) continue;
    const double a = kTwoPi * j / kSamples, b = kTwoPi * (j + 1) / kSamples;
    const double phi = bracketed_root([&](double t) { return frame.distance_slope(t); }, a, b,
                                      slope[j], slope[next]);
    best.offer(point(phi));
  }
  if (!best.found()) {  // no bracket resolved (a needle-thin region): best sample
    for (int j = 0; j < kSamples; ++j) {
      const Vec2 x = point(kTwoPi * j / kSamples);
      if (std::isfinite(x.x())) best.offer(x);
    }
  }
  if (best.found() && game.arena.contains(best.best, game.epsilon))
    return clamp_to_arena(game.arena, best.best);

  // The minimiser lies on an arena edge, inside D.
  Edge edges[4];
  arena_edges(game.arena, edges);
  NearestCandidate on_edge{d};
  for (const Edge& edge : edges) {
    const double t_d = (d - edge.a).dot(edge.u);
    for_each_feasible_interval(
        [&](double t) { return frame.margin(edge.a + t * edge.u); }, 0.0, edge.length, 48,
        [&](double lo, double hi) { on_edge.offer(edge.a + std::clamp(t_d, lo, hi) * edge.u); });
  }
  if (on_edge.found()) return on_edge.best;
  return clamp_to_arena(game.arena, best.found() ? best.best : frame.e);
}

std::optional<Vec2> escape_point_oval(const OvalFrame& frame) {
  // As for r = 0, the nearest point of D ∩ Xsafe to e is on ∂Xsafe (D is star-shaped from e:
  // the margin decreases along every ray from e because k ≥ 1).
  const Game& game = frame.game;
  const Vec2& d = game.safe_center;
  const double rs = game.safe_radius;
  NearestCandidate best{frame.e};

  // The safe circle, parametrised by angle around the evader's own direction so that the
  // distance to e grows monotonically away from θ_e on either side.
  const Vec2 v = frame.e - d;
  const double theta_e = std::atan2(v.y(), v.x());
  auto arc_point = [&](double theta) { return Vec2(d + rs * unit(theta)); };
  for_each_feasible_interval(
      [&](double theta) {
        const Vec2 x = arc_point(theta);
        return std::min(frame.margin(x), arena_margin(game.arena, x));
      },
      theta_e - std::numbers::pi, theta_e + std::numbers::pi, 64,
      [&](double lo, double hi) { best.offer(arc_point(std::clamp(theta_e, lo, hi))); });

  Edge edges[4];
  arena_edges(game.arena, edges);
  for (const Edge& edge : edges) {
    const Vec2 ad = edge.a - d;
    const Interval safe =
        intersect(quadratic_nonpositive(1.0, edge.u.dot(ad), ad.squaredNorm() - rs * rs),
                  {0.0, edge.length});
    if (safe.empty() || safe.hi - safe.lo <= 0.0) continue;
    const double t_e = (frame.e - edge.a).dot(edge.u);
    for_each_feasible_interval(
        [&](double t) {
          const Vec2 x = edge.a + t * edge.u;
          return std::min(frame.margin(x), rs - (x - d).norm());
        },
        safe.lo, safe.hi, 32,
        [&](double lo, double hi) { best.offer(edge.a + std::clamp(t_e, lo, hi) * edge.u); });
  }
  if (!best.found()) return std::nullopt;
  return best.best;
}

}  // namespace sentinel::dominance
