#include "evader_model/dominance_geometry.hpp"

#include <algorithm>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <unsupported/Eigen/Polynomials>
#include <vector>

namespace sentinel::dominance {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTwoPi = 2.0 * std::numbers::pi;

Vec2 unit(double angle) {
  return {std::cos(angle), std::sin(angle)};
}
Vec2 perp(const Vec2& v) {
  return {-v.y(), v.x()};
}

double arena_margin(const Arena& arena, const Vec2& x) {
  return std::min(std::min(x.x(), arena.width - x.x()), std::min(x.y(), arena.height - x.y()));
}

Vec2 clamp_to_arena(const Arena& arena, const Vec2& x) {
  return {std::clamp(x.x(), 0.0, arena.width), std::clamp(x.y(), 0.0, arena.height)};
}

Interval intersect(Interval a, Interval b) {
  return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)};
}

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
  // Measured from the foot of e on the line, where the chord lies: the quadratic is then
  // well conditioned even for a tiny region at the far end of a long edge.
  const double t_e = (e - a).dot(u);
  const Vec2 y0 = a + t_e * u - e;
  const Interval local = quadratic_nonpositive(s, s * y0.dot(u) - u.dot(w), q(y0));
  return intersect({t_e + local.lo, t_e + local.hi}, {0.0, length});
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

namespace {

/// Real roots of Σ c[i] tⁱ (degree ≤ 4, leading zeros trimmed), from the companion matrix.
template <std::size_t N>
int real_polynomial_roots(const double (&c)[N], double (&roots)[N]) {
  int degree = static_cast<int>(N) - 1;
  double scale = 0.0;
  for (double v : c) scale = std::max(scale, std::abs(v));
  if (scale == 0.0) return 0;
  while (degree > 0 && std::abs(c[degree]) <= 1e-14 * scale) --degree;
  if (degree == 0) return 0;
  Eigen::VectorXd coefficients(degree + 1);
  for (int i = 0; i <= degree; ++i) coefficients[i] = c[i] / scale;
  Eigen::PolynomialSolver<double, Eigen::Dynamic> solver(coefficients);
  std::vector<double> found;
  solver.realRoots(found, 1e-7);
  int count = 0;
  for (double t : found)
    if (count < static_cast<int>(N)) roots[count++] = t;
  return count;
}

/// Newton steps on a margin function to polish a root found from the squared equation.
template <class F, class DF>
double polish_root(F&& f, DF&& df, double t) {
  for (int i = 0; i < 4; ++i) {
    const double slope = df(t);
    if (!(std::abs(slope) > 0.0)) break;
    const double step = f(t) / slope;
    t -= step;
    if (std::abs(step) <= 1e-15 * (1.0 + std::abs(t))) break;
  }
  return t;
}

/// The sub-intervals of [lo, hi] where `inside` holds, split at the given breakpoints (every
/// place where membership can change) and classified by their midpoints.
template <std::size_t N, class Inside, class Visit>
void for_each_interval_between(double lo, double hi, double (&breaks)[N], int count,
                               Inside&& inside, Visit&& visit) {
  count = std::clamp(count, 0, static_cast<int>(N));
  // Insertion sort: at most 13 breakpoints (and GCC 12 misreads std::sort's bounds here).
  for (int i = 1; i < count; ++i)
    for (int j = i; j > 0 && breaks[j] < breaks[j - 1]; --j) std::swap(breaks[j], breaks[j - 1]);
  double start = lo;
  bool open = false;
  double open_from = lo;
  for (int i = 0; i <= count; ++i) {
    const double end = i < count ? std::clamp(breaks[i], lo, hi) : hi;
    if (end < start) continue;
    const bool in = inside(0.5 * (start + end));
    if (in && !open) {
      open = true;
      open_from = start;
    } else if (!in && open) {
      visit(open_from, start);
      open = false;
    }
    start = end;
  }
  if (open) visit(open_from, hi);
}

/// Where ∂D crosses the line a + t u (|u| = 1), t measured from the foot of e: the margin
/// equation |x − p| − r = k|x − e|, squared twice, is a quartic in t (thesis appendix A).
int oval_line_crossings(const OvalFrame& f, const Vec2& foot, const Vec2& u, double (&t)[5]) {
  const Vec2 fp = foot - f.p, fe = foot - f.e;
  const double k2 = f.k * f.k, r2k2 = f.r2 * k2;
  const double c2 = 1.0 - k2, c1 = 2.0 * (u.dot(fp) - k2 * u.dot(fe));
  const double c0 = fp.squaredNorm() - f.r2 - k2 * fe.squaredNorm();
  const double b1 = 2.0 * u.dot(fe), b0 = fe.squaredNorm();
  const double coefficients[5] = {c0 * c0 - 4.0 * r2k2 * b0, 2.0 * c1 * c0 - 4.0 * r2k2 * b1,
                                  c1 * c1 + 2.0 * c2 * c0 - 4.0 * r2k2, 2.0 * c2 * c1, c2 * c2};
  const int n = real_polynomial_roots(coefficients, t);
  int kept = 0;
  for (int i = 0; i < n; ++i) {
    const auto margin = [&](double s) { return f.margin(foot + s * u); };
    const auto slope = [&](double s) {
      const Vec2 x = foot + s * u;
      return u.dot((x - f.p).normalized()) - f.k * u.dot((x - f.e).normalized());
    };
    const double root = polish_root(margin, slope, t[i]);
    if (std::abs(margin(root)) <= 1e-9 * f.game.arena.scale()) t[kept++] = root;
  }
  return kept;
}

/// Where ∂D crosses the circle d + rs·(cos θ, sin θ), θ = θ0 + 2·atan(τ): with A, B linear in
/// (cos θ, sin θ), the twice-squared margin equation is a quartic in τ.
int oval_circle_crossings(const OvalFrame& f, const Vec2& center, double radius, double theta0,
                          double (&theta)[5]) {
  const Vec2 cp = center - f.p, ce = center - f.e;
  const Vec2 e0 = unit(theta0), e1 = perp(e0);  // rotate so that τ = 0 is θ0
  const double k2 = f.k * f.k, r2k2 = f.r2 * k2, rr = radius * radius;
  const double a0 = cp.squaredNorm() + rr, a1 = 2.0 * radius * cp.dot(e0),
               a2 = 2.0 * radius * cp.dot(e1);
  const double b0 = ce.squaredNorm() + rr, b1 = 2.0 * radius * ce.dot(e0),
               b2 = 2.0 * radius * ce.dot(e1);
  const double g0 = a0 - f.r2 - k2 * b0, g1 = a1 - k2 * b1, g2 = a2 - k2 * b2;
  // P(τ) = C·(1+τ²), Q(τ) = B·(1+τ²); P² − 4 r² k² Q (1+τ²) = 0.
  const double p2 = g0 - g1, p1 = 2.0 * g2, p0 = g0 + g1;
  const double q2 = b0 - b1, q1 = 2.0 * b2, q0 = b0 + b1;
  const double coefficients[5] = {p0 * p0 - 4.0 * r2k2 * q0, 2.0 * p0 * p1 - 4.0 * r2k2 * q1,
                                  p1 * p1 + 2.0 * p0 * p2 - 4.0 * r2k2 * (q0 + q2),
                                  2.0 * p1 * p2 - 4.0 * r2k2 * q1, p2 * p2 - 4.0 * r2k2 * q2};
  double tau[5];
  const int n = real_polynomial_roots(coefficients, tau);
  int kept = 0;
  const auto point = [&](double th) { return Vec2(center + radius * unit(th)); };
  const auto margin = [&](double th) { return f.margin(point(th)); };
  const auto slope = [&](double th) {
    const Vec2 x = point(th), dx = radius * perp(unit(th));
    return dx.dot((x - f.p).normalized()) - f.k * dx.dot((x - f.e).normalized());
  };
  for (int i = 0; i < n; ++i) {
    const double root = polish_root(margin, slope, theta0 + 2.0 * std::atan(tau[i]));
    if (std::abs(margin(root)) <= 1e-9 * f.game.arena.scale()) theta[kept++] = root;
  }
  return kept;
}

/// Calls visit(foot, lo, hi) for each sub-segment of edge ∩ D ∩ [segment lo, hi] (parameters
/// measured along u from the foot of e on the edge's line).
template <class Visit>
void for_each_edge_interval_in_region(const OvalFrame& f, const Edge& edge, double lo, double hi,
                                      Visit&& visit) {
  const double t_e = (f.e - edge.a).dot(edge.u);
  const Vec2 foot = edge.a + t_e * edge.u;
  double breaks[5];
  const int n = oval_line_crossings(f, foot, edge.u, breaks);
  for_each_interval_between(
      lo - t_e, hi - t_e, breaks, n, [&](double s) { return f.margin(foot + s * edge.u) >= 0.0; },
      [&](double a, double b) { visit(foot, a, b); });
}

/// The crossings of ∂D and of the arena's edges with the circle(center, radius), as angles in
/// [θ0 − π, θ0 + π]; returns their number (at most 5 + 8).
int circle_breakpoints(const OvalFrame& f, const Vec2& center, double radius, double theta0,
                       double (&breaks)[13]) {
  double crossings[5];
  int n = oval_circle_crossings(f, center, radius, theta0, crossings);
  std::copy(crossings, crossings + n, breaks);
  Edge edges[4];
  arena_edges(f.game.arena, edges);
  for (const Edge& edge : edges) {
    const Vec2 ad = edge.a - center;
    const Interval chord =
        quadratic_nonpositive(1.0, edge.u.dot(ad), ad.squaredNorm() - radius * radius);
    if (chord.empty()) continue;
    for (double t : {chord.lo, chord.hi}) {
      const Vec2 x = edge.a + t * edge.u - center;
      breaks[n++] = std::atan2(x.y(), x.x());
    }
  }
  for (int i = 0; i < n; ++i) {
    while (breaks[i] < theta0 - std::numbers::pi) breaks[i] += kTwoPi;
    while (breaks[i] > theta0 + std::numbers::pi) breaks[i] -= kTwoPi;
  }
  return n;
}

/// A point of D ∩ X on the circle(d, radius), if the circle meets D ∩ X.
std::optional<Vec2> region_point_on_circle(const OvalFrame& f, double radius) {
  const Vec2& d = f.game.safe_center;
  const Vec2 v = f.e - d;
  const double theta0 = std::atan2(v.y(), v.x());
  double breaks[13];
  const int n = circle_breakpoints(f, d, radius, theta0, breaks);
  auto point = [&](double theta) { return Vec2(d + radius * unit(theta)); };
  std::optional<Vec2> found;
  for_each_interval_between(
      theta0 - std::numbers::pi, theta0 + std::numbers::pi, breaks, n,
      [&](double theta) {
        const Vec2 x = point(theta);
        return f.margin(x) >= 0.0 && arena_margin(f.game.arena, x) >= 0.0;
      },
      [&](double lo, double hi) {
        if (!found) found = point(0.5 * (lo + hi));
      });
  return found;
}

/// x* by bisection on the distance to d: D ∩ X is connected and holds e, so it meets the
/// circle(d, ρ) exactly for ρ ≥ |x* − d| (when ρ ≤ |e − d|). Exact for any shape of D; used
/// where the oval is too thin for angular sampling (k near 1 with |e − p| near r).
Vec2 target_point_by_bisection(const OvalFrame& f) {
  const Game& game = f.game;
  const Vec2& d = game.safe_center;
  double lo = 0.0, hi = (f.e - d).norm();
  Vec2 rough = f.e;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * (1.0 + hi); ++i) {
    const double mid = 0.5 * (lo + hi);
    if (const auto x = region_point_on_circle(f, mid)) {
      hi = mid;
      rough = *x;
    } else {
      lo = mid;
    }
  }
  // The bisection pins the distance, not the point (the circle touches D along a short arc):
  // polish it into the exact minimiser, a stationary point of |x − d| on ∂D near the rough
  // point, or the best point of an arena edge inside D.
  NearestCandidate best{d};
  bool polished = false;
  const Vec2 r = rough - f.e;
  const double phi = std::atan2(r.y(), r.x());
  for (double delta = 1e-9; delta < 0.5; delta *= 4.0) {
    const double a = phi - delta, b = phi + delta;
    const double sa = f.distance_slope(a), sb = f.distance_slope(b);
    if (!(sa < 0.0 && sb >= 0.0)) continue;
    const double root = bracketed_root([&](double t) { return f.distance_slope(t); }, a, b, sa, sb);
    const Vec2 u = unit(root);
    const Vec2 x = f.e + f.rho(u) * u;
    if (game.arena.contains(x, game.epsilon)) {
      best.offer(clamp_to_arena(game.arena, x));
      polished = true;
    }
    break;
  }
  Edge edges[4];
  arena_edges(game.arena, edges);
  for (const Edge& edge : edges)
    for_each_edge_interval_in_region(f, edge, 0.0, edge.length,
                                     [&](const Vec2& foot, double a, double b) {
                                       const double t_d = (d - foot).dot(edge.u);
                                       best.offer(foot + std::clamp(t_d, a, b) * edge.u);
                                     });
  if (!polished && !best.found()) return rough;
  if (!polished && (rough - d).norm() < std::sqrt(best.best_distance2) - 1e-12) return rough;
  return best.best;
}

}  // namespace

Vec2 target_point_oval(const OvalFrame& frame) {
  const Game& game = frame.game;
  const Vec2& d = game.safe_center;
  // A needle-shaped region (its reach along w = e − p far beyond its reach across) defeats
  // angular sampling: bisect on the distance instead.
  const double wn = std::sqrt(frame.w2);
  const Vec2 along = frame.w / wn;
  if (!(frame.rho(along) <= 4.0 * frame.rho(perp(along)))) return target_point_by_bisection(frame);
  // Local minima of |x(φ) − d| along the oval, bracketed by samples of the slope and refined
  // to full precision. (k = 1 never gets here: its region is open along w, so it always
  // counts as needle-shaped above.)
  constexpr int samples = 48;
  const double step = kTwoPi / samples;
  auto angle = [&](int j) { return j * step; };
  auto point = [&](double phi) {
    const Vec2 u = unit(phi);
    return Vec2(frame.e + frame.rho(u) * u);
  };
  std::vector<double> slope(samples);
  for (int j = 0; j < samples; ++j) slope[j] = frame.distance_slope(angle(j));
  NearestCandidate oval{d}, inside_arena{d};
  for (int j = 0; j < samples; ++j) {
    const int next = (j + 1) % samples;
    if (!(slope[j] < 0.0 && slope[next] >= 0.0)) continue;
    const double a = angle(j), b = a + step;
    const Vec2 x = point(bracketed_root([&](double t) { return frame.distance_slope(t); }, a, b,
                                        slope[j], slope[next]));
    oval.offer(x);
    if (game.arena.contains(x, game.epsilon)) inside_arena.offer(x);
  }
  if (oval.found() && game.arena.contains(oval.best, game.epsilon))
    return clamp_to_arena(game.arena, oval.best);

  // The minimiser over D ∩ X lies on an arena edge inside D (or at another local minimum of
  // the oval that is inside X): edges are cut exactly where ∂D crosses them.
  Edge edges[4];
  arena_edges(game.arena, edges);
  for (const Edge& edge : edges) {
    for_each_edge_interval_in_region(frame, edge, 0.0, edge.length,
                                     [&](const Vec2& foot, double lo, double hi) {
                                       const double t_d = (d - foot).dot(edge.u);
                                       inside_arena.offer(foot + std::clamp(t_d, lo, hi) * edge.u);
                                     });
  }
  if (inside_arena.found()) return clamp_to_arena(game.arena, inside_arena.best);
  return frame.e;  // e ∈ D ∩ X: reached only if every crossing was lost to rounding
}

std::optional<Vec2> escape_point_oval(const OvalFrame& frame) {
  // As for r = 0, the nearest point of D ∩ Xsafe to e is on ∂Xsafe (D is star-shaped from e:
  // the margin decreases along every ray from e because k ≥ 1). Each piece of ∂Xsafe is cut
  // exactly where ∂D or an arena edge crosses it.
  const Game& game = frame.game;
  const Vec2& d = game.safe_center;
  const double rs = game.safe_radius;
  NearestCandidate best{frame.e};

  // The safe circle, with angles measured from the evader's own direction θ_e so that the
  // distance to e grows with |θ − θ_e| on [θ_e − π, θ_e + π].
  const Vec2 v = frame.e - d;
  const double theta_e = std::atan2(v.y(), v.x());
  Edge edges[4];
  arena_edges(game.arena, edges);
  double breaks[13];
  const int n = circle_breakpoints(frame, d, rs, theta_e, breaks);
  auto arc_point = [&](double theta) { return Vec2(d + rs * unit(theta)); };
  for_each_interval_between(
      theta_e - std::numbers::pi, theta_e + std::numbers::pi, breaks, n,
      [&](double theta) {
        const Vec2 x = arc_point(theta);
        return frame.margin(x) >= 0.0 && arena_margin(game.arena, x) >= 0.0;
      },
      [&](double lo, double hi) { best.offer(arc_point(std::clamp(theta_e, lo, hi))); });

  for (const Edge& edge : edges) {
    const Vec2 ad = edge.a - d;
    const Interval safe = intersect(
        quadratic_nonpositive(1.0, edge.u.dot(ad), ad.squaredNorm() - rs * rs), {0.0, edge.length});
    if (safe.empty() || safe.hi - safe.lo <= 0.0) continue;
    for_each_edge_interval_in_region(
        frame, edge, safe.lo, safe.hi, [&](const Vec2& foot, double lo, double hi) {
          const double t = std::clamp((frame.e - foot).dot(edge.u), lo, hi);
          best.offer(foot + t * edge.u);
        });
  }
  if (!best.found()) return std::nullopt;
  return best.best;
}

}  // namespace sentinel::dominance
