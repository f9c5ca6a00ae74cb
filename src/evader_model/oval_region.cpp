#include "oval_region.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace sentinel::dominance {
namespace {

/// Safeguarded Newton iteration for the root of an increasing g on [lo, hi], given
/// g(lo) ≤ 0 ≤ g(hi) (possibly only as limits): Newton's step when it stays inside the
/// bracket, else bisection. `eval(t, g, dg)` fills g(t) and g'(t). Stops after a Newton step
/// below `tolerance` (quadratic convergence makes that iterate exact to rounding) or once the
/// bracket has shrunk to it.
template <class Eval>
double bracketed_newton(Eval&& eval, double lo, double hi, double t, double tolerance,
                        double relative = 0.0) {
  for (int iteration = 0; iteration < 200; ++iteration) {
    double g = 0.0, dg = 0.0;
    eval(t, g, dg);
    if (g == 0.0) return t;
    if (g < 0.0)
      lo = t;
    else
      hi = t;
    const double step = g / dg;
    if (dg > 0.0 && t - step >= lo && t - step <= hi) {
      if (std::abs(step) <= tolerance + relative * std::abs(t)) return t - step;
      t -= step;
      continue;
    }
    const double next = 0.5 * (lo + hi);
    if (hi - lo <= tolerance) return next;
    t = next;
  }
  return t;
}

/// Where the segment from a (|a − c| > radius) to b (|b − c| < radius) enters the circle.
Vec2 segment_enters_circle(const Vec2& a, const Vec2& b, const Vec2& c, double radius) {
  const Vec2 v = a - c, w = b - a;
  const double qa = w.squaredNorm(), qb = v.dot(w), qc = v.squaredNorm() - radius * radius;
  // |v + λw|² = radius²: the smaller root, in the form that does not cancel (qb < 0, qc > 0).
  const double disc = std::max(qb * qb - qa * qc, 0.0);
  const double lambda = qc / (std::sqrt(disc) - qb);
  return a + std::clamp(lambda, 0.0, 1.0) * w;
}

}  // namespace

OvalRegion::OvalRegion(const OneOnOne& game, const Vec2& p, const Vec2& e)
    : game_(game), p_(p), e_(e), k_(game.k), r_(game.capture_radius) {
  const Vec2 w = e - p;
  L_ = w.norm();
  assert(L_ > r_ && r_ > 0.0);
  axis_ = w / L_;
  normal_ = {-axis_.y(), axis_.x()};
  s_ = (k_ - 1.0) * (k_ + 1.0);  // k − 1 is exact for k near 1, so s keeps its digits
  b_back_ = (L_ - r_) / (k_ + 1.0);
  // b_front − b_back = (L − r)(1/(k − 1) − 1/(k + 1)) = 2(L − r)/(k² − 1).
  width_ = s_ > 0.0 ? 2.0 * (L_ - r_) / s_ : std::numeric_limits<double>::infinity();
  half_inv_L_ = 0.5 / L_;
  eta_scale_ = 0.5 * width_ * half_inv_L_;
}

OvalRegion::Point OvalRegion::point(double t) const {
  // The boundary point at distance b from e lies where |x − e| = b meets |x − p| = A = r + k b:
  // ξ = (A² − b² − L²)/(2L), η = sqrt((b + ξ)(b − ξ)), with
  //   b + ξ = (k + 1)(b − b_back)(A + L − b)/(2L),  b − ξ = (k − 1)(b_front − b)(L + b + A)/(2L),
  // so both vanish only at their own vertex and are computed without cancellation.
  // (The innermost loop of the evader model: reciprocals are taken once, in the constructor.)
  const double L = L_, k = k_, r = r_, h = half_inv_L_;
  Point pt{};
  if (s_ > 0.0) {
    // t = tan(ψ/4) ∈ [0, 1] gives sin(ψ/2), cos(ψ/2) without trigonometry; derivatives are
    // taken in ψ, then carried over to t.
    const double inv_den = 1.0 / (1.0 + t * t);
    const double sh = 2.0 * t * inv_den, ch = (1.0 - t * t) * inv_den;
    const double u = width_ * sh * sh, v = width_ * ch * ch;  // b − b_back, b_front − b
    const double b = b_back_ + u, A = r + k * b;
    const double b_plus_xi = (k + 1.0) * u * (A + L - b) * h;
    const double b_minus_xi = (k - 1.0) * v * (L + b + A) * h;
    const double xi = 0.5 * (b_plus_xi - b_minus_xi);
    const double db = width_ * sh * ch, ddb = 0.5 * width_ * (ch * ch - sh * sh);
    const double dxi_db = 2.0 * (s_ * b + k * r) * h;
    const double dxi = dxi_db * db, ddxi = 2.0 * s_ * h * db * db + dxi_db * ddb;
    // η = width·sin ψ·Q/(4L) with Q = sqrt(s((A + L)² − b²)), analytic through both vertices.
    const double P = s_ * (A + L - b) * (A + L + b);
    const double dP = 2.0 * s_ * (k * (A + L) - b), ddP = 2.0 * s_ * s_;
    const double Q = std::sqrt(P), half_inv_Q = 0.5 / Q;
    const double dQ = dP * half_inv_Q, ddQ = (ddP - 2.0 * dQ * dQ) * half_inv_Q;
    const double S = 2.0 * sh * ch, C = ch * ch - sh * sh, c = eta_scale_;
    const double eta = c * S * Q, deta = c * (C * Q + S * dQ * db);
    const double ddeta = c * (-S * Q + 2.0 * C * dQ * db + S * (ddQ * db * db + dQ * ddb));
    const double dpsi = 4.0 * inv_den, ddpsi = -8.0 * t * inv_den * inv_den;
    pt.xi = xi;
    pt.eta = eta;
    pt.dxi = dxi * dpsi;
    pt.deta = deta * dpsi;
    pt.ddxi = ddxi * dpsi * dpsi + dxi * ddpsi;
    pt.ddeta = ddeta * dpsi * dpsi + deta * ddpsi;
  } else {
    // k = 1: no front vertex (the branch is open); b = b_back + σ².
    const double b = b_back_ + t * t, A = r + b;
    const double b_plus_xi = 2.0 * t * t * (r + L) * h;
    const double b_minus_xi = (L - r) * (L + b + A) * h;
    pt.xi = 0.5 * (b_plus_xi - b_minus_xi);
    const double db = 2.0 * t, ddb = 2.0;
    pt.dxi = 2.0 * r * h * db;
    pt.ddxi = 2.0 * r * h * ddb;
    // η = σ·Q/L with Q = sqrt((L² − r²)(L + r + 2b)/2).
    const double c0 = (L - r) * (L + r);
    const double Q = std::sqrt(0.5 * c0 * (L + r + 2.0 * b)), half_inv_Q = 0.5 / Q;
    const double dQ = c0 * half_inv_Q, ddQ = -2.0 * dQ * dQ * half_inv_Q;
    pt.eta = 2.0 * t * Q * h;
    pt.deta = 2.0 * (Q + t * dQ * db) * h;
    pt.ddeta = 2.0 * (2.0 * dQ * db + t * (ddQ * db * db + dQ * ddb)) * h;
  }
  return pt;
}

Vec2 OvalRegion::nearest_offset(const Vec2& z, double* warm) const {
  const Vec2 delta = z - e_;
  const double dxi = delta.dot(axis_), deta_signed = delta.dot(normal_);
  const double side = deta_signed >= 0.0 ? 1.0 : -1.0, deta = std::abs(deta_signed);
  if (deta == 0.0) {
    // z on the axis: by symmetry and uniqueness the nearest point is a vertex.
    const Vec2 back = to_offset(-b_back_, 0.0, 1.0);
    if (!(s_ > 0.0)) return back;
    const Vec2 front = to_offset(b_back_ + width_, 0.0, 1.0);
    return (front - delta).squaredNorm() < (back - delta).squaredNorm() ? front : back;
  }
  // g(t) = ½ d/dt |x(t) − z|²: ≤ 0 at the back vertex (t = 0), ≥ 0 at the front one (or for
  // large σ when k = 1), one root between: the point of D nearest z (convexity).
  const auto eval = [&](double t, double& g, double& dg) {
    const Point pt = point(t);
    const double ex = pt.xi - dxi, ey = pt.eta - deta;
    g = ex * pt.dxi + ey * pt.deta;
    dg = pt.dxi * pt.dxi + pt.deta * pt.deta + ex * pt.ddxi + ey * pt.ddeta;
  };
  // Start from the nearest point of the circle through both vertices (for k = 1, of the
  // tangent line at the vertex): exact for r = 0, where D is that circle (half-plane).
  double b_guess = 0.0;
  if (s_ > 0.0) {
    const double centre = 0.5 * width_, radius = 0.5 * width_ + b_back_;
    const Vec2 from_centre(dxi - centre, deta);
    b_guess = (Vec2(centre, 0.0) + radius * from_centre.normalized()).norm();
  } else {
    b_guess = std::hypot(b_back_, deta);
  }
  double t = 0.0;
  const double b_far = std::max(2.0 * delta.norm() - b_back_, 0.0);  // bounds b − b_back at x*
  if (s_ > 0.0) {
    // b − b_back = width·sin²(ψ/2) and t = tan(ψ/4) = sin(ψ/2)/(1 + cos(ψ/2)).
    const auto parameter = [&](double u) {
      const double f = std::clamp(u / width_, 0.0, 1.0);
      return std::sqrt(f) / (1.0 + std::sqrt(1.0 - f));
    };
    const double hi = b_far < width_ ? parameter(b_far) : 1.0;
    const double start = warm && *warm >= 0.0 ? *warm : parameter(b_guess - b_back_);
    // Relative as well as absolute: for k → 1⁺ the whole region lives at t ~ sqrt(k − 1).
    t = bracketed_newton(eval, 0.0, hi, std::min(start, hi), 1e-15, 1e-8);
  } else {
    const double hi = std::sqrt(b_far) + 1e-300;
    const double start = warm && *warm >= 0.0 ? *warm : std::sqrt(std::max(b_guess - b_back_, 0.0));
    t = bracketed_newton(eval, 0.0, hi, std::min(start, hi), 1e-15 * hi, 1e-8);
  }
  if (warm) *warm = t;
  const Point pt = point(t);
  return to_offset(pt.xi, pt.eta, side);
}

double OvalRegion::crossing_on_line(const Vec2& origin, const Vec2& u, double t_in,
                                    double t_out) const {
  // The margin falls from ≥ 0 at t_in to < 0 at t_out and, D being convex, crosses 0 once.
  const double orientation = t_out > t_in ? 1.0 : -1.0;
  const auto eval = [&](double t, double& g, double& dg) {
    const Vec2 x = origin + t * u;
    const Vec2 xp = x - p_, xe = x - e_;
    const double np = xp.norm(), ne = xe.norm();
    g = -orientation * (np - r_ - k_ * ne);
    dg = -orientation * (u.dot(xp) / np - (ne > 0.0 ? k_ * u.dot(xe) / ne : 0.0));
  };
  const double m_in = margin(origin + t_in * u), m_out = margin(origin + t_out * u);
  const double guess = t_in + (t_out - t_in) * m_in / (m_in - m_out);
  const double lo = std::min(t_in, t_out), hi = std::max(t_in, t_out);
  return bracketed_newton(eval, lo, hi, std::clamp(guess, lo, hi), 1e-13 * game_.arena.scale());
}

Vec2 OvalRegion::nearest_point_in_arena(const Vec2& z, Vec2* offset, double* warm) const {
  const Arena& arena = game_.arena;
  const double tol = game_.epsilon;
  const Vec2 relative = nearest_offset(z, warm);
  const Vec2 x = e_ + relative;
  if (arena.contains(x, tol)) {
    if (offset) *offset = relative;
    return clamp_to_arena(arena, x);
  }
  // D ∩ X is convex; its point nearest z lies on an arena edge that x lies beyond (were it on
  // another edge, or inside X, it would also be the nearest point of a convex superset that
  // contains x, hence x itself). On that edge's line, D's chord holds the point where the
  // segment e → x crosses the line, so the chord's end towards z's foot is one bracketed root.
  struct EdgeLine {
    Vec2 origin, u;
    double length;
    int coordinate;  // of x that leaves the arena
    double level;    // the line is {coordinate = level}
  };
  const double W = arena.width, H = arena.height;
  const EdgeLine lines[4] = {{{0.0, 0.0}, {0.0, 1.0}, H, 0, 0.0},
                             {{W, 0.0}, {0.0, 1.0}, H, 0, W},
                             {{0.0, 0.0}, {1.0, 0.0}, W, 1, 0.0},
                             {{0.0, H}, {1.0, 0.0}, W, 1, H}};
  Vec2 best = e_;
  double best_distance = (e_ - z).squaredNorm();
  for (const EdgeLine& line : lines) {
    const int c = line.coordinate;
    const bool beyond = line.level == 0.0 ? x[c] < -tol : x[c] > line.level + tol;
    if (!beyond) continue;
    const double lambda = (line.level - e_[c]) / (x[c] - e_[c]);
    const Vec2 q = e_ + std::clamp(lambda, 0.0, 1.0) * (x - e_);
    const int along = 1 - c;
    const double t_q = q[along], t_z = z[along];
    double t = t_z;
    if (margin(line.origin + t_z * line.u) < 0.0)
      t = crossing_on_line(line.origin, line.u, t_q, t_z);
    if (t < -tol || t > line.length + tol) continue;  // the chord misses this edge
    const Vec2 candidate = line.origin + std::clamp(t, 0.0, line.length) * line.u;
    const double distance = (candidate - z).squaredNorm();
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  if (offset) *offset = best - e_;
  return best;
}

Vec2 OvalRegion::escape_point(const Vec2& inside) const {
  // The point of D ∩ Xsafe nearest e is the first point of Xsafe on some ray from e, so it lies
  // on the arc of the safe circle that e sees; along that arc the distance to e grows with the
  // angle from e's own direction, and the arc points in D (and in X) form one interval (both
  // sets are convex and hold e). That interval holds c0, where the segment e → `inside` enters
  // the disk; its end towards e's direction is the answer.
  const Vec2& d = game_.safe_center;
  const double rs = game_.safe_radius;
  const Arena& arena = game_.arena;
  const Vec2 toward_e = (e_ - d).normalized();
  const Vec2 nearest = d + rs * toward_e;
  if (margin(nearest) >= 0.0 && arena.contains(nearest, 0.0)) return nearest;

  const Vec2 c0 = segment_enters_circle(e_, inside, d, rs);
  // Arc points from c0 towards e's direction, by the half-angle tangent τ = tan(α/2) (α the
  // angle turned from c0): z(τ) = d + rs·((1 − τ²)u0 + 2τ·v)/(1 + τ²), no trigonometry.
  const Vec2 u0 = (c0 - d) / rs;
  const double turn = u0.x() * toward_e.y() - u0.y() * toward_e.x();
  const Vec2 v = turn >= 0.0 ? Vec2(-u0.y(), u0.x()) : Vec2(u0.y(), -u0.x());
  const auto arc = [&](double tau) {
    return Vec2(d + (rs / (1.0 + tau * tau)) * ((1.0 - tau * tau) * u0 + (2.0 * tau) * v));
  };
  // e's own direction is less than a right angle from c0 (both on the arc e sees).
  double limit = std::abs(turn) / (1.0 + u0.dot(toward_e));
  // The first arena line the arc crosses on its way there: d_c + z_c(τ) = level is the
  // quadratic (d_c − level − rs·u0_c)τ² + 2 rs·v_c τ + (d_c − level + rs·u0_c) = 0.
  for (int c = 0; c < 2; ++c) {
    for (const double level : {0.0, c == 0 ? arena.width : arena.height}) {
      const double offset = d[c] - level;
      const double A = offset - rs * u0[c], B = rs * v[c], C = offset + rs * u0[c];
      const double disc = B * B - A * C;
      if (disc < 0.0) continue;
      const double q = -(B + std::copysign(std::sqrt(disc), B));
      for (const double tau : {q != 0.0 ? C / q : -1.0, A != 0.0 ? q / A : -1.0})
        if (tau > 0.0 && tau < limit) limit = tau;
    }
  }
  if (margin(arc(limit)) >= 0.0) return arc(limit);
  // The margin along the arc falls from ≥ 0 at c0 to < 0 at `limit`: one crossing.
  const auto eval = [&](double tau, double& g, double& dg) {
    const double w = 1.0 / (1.0 + tau * tau);
    const Vec2 x = d + (rs * w) * ((1.0 - tau * tau) * u0 + (2.0 * tau) * v);
    const Vec2 tangent = (2.0 * rs * w * w) * ((1.0 - tau * tau) * v - (2.0 * tau) * u0);
    const Vec2 xp = x - p_, xe = x - e_;
    g = -((xp.norm() - r_) - k_ * xe.norm());
    dg = -(tangent.dot(xp) / xp.norm() - k_ * tangent.dot(xe) / xe.norm());
  };
  return arc(bracketed_newton(eval, 0.0, limit, 0.5 * limit, 1e-13));  // τ to ~1e-13 rs
}

}  // namespace sentinel::dominance
