// x* of the smoothed model for r > 0: the point of the Cartesian oval nearest the safe house.
#include "smooth_model.hpp"

#include <limits>
#include <numbers>

namespace sentinel::optimal_control {
namespace {

/// ρ(u): the distance from e to the oval along the unit direction u (docs/model.md §3), +∞
/// where the region is unbounded (k = 1).
double boundary_distance(const SmoothModel& m, const Vec2& w, const Vec2& u) {
  const double r = m.model_radius, k = m.k, wu = w.dot(u), w2 = w.squaredNorm();
  if (k == 1.0) {
    if (r - wu <= 0.0) return std::numeric_limits<double>::infinity();
    return (w2 - r * r) / (2.0 * (r - wu));
  }
  const double a = k * k - 1.0, b = k * r - wu, c = r * r - w2;
  return (-b + std::sqrt(std::max(0.0, b * b - a * c))) / a;
}

}  // namespace

Eigen::Matrix2d oval_condition_jacobian(const SmoothModel& m, const Vec2& p, const Vec2& e,
                                        const Vec2& x) {
  using Ad2 = Eigen::AutoDiffScalar<Eigen::Vector2d>;
  V2<Ad2> xa;
  xa(0) = Ad2(x(0), 2, 0);
  xa(1) = Ad2(x(1), 2, 1);
  const V2<Ad2> g = oval_condition<Ad2>(m, p.cast<Ad2>(), e.cast<Ad2>(), xa);
  Eigen::Matrix2d j;
  j.row(0) = g(0).derivatives().transpose();
  j.row(1) = g(1).derivatives().transpose();
  return j;
}

Vec2 oval_nearest_point(const SmoothModel& m, const Vec2& p, const Vec2& e) {
  const Vec2 w = e - p, d = m.safe_center;
  const auto point = [&](double phi) {
    const Vec2 u{std::cos(phi), std::sin(phi)};
    const double rho = boundary_distance(m, w, u);
    return std::isfinite(rho) ? Vec2(e + rho * u) : Vec2(Vec2::Constant(1e300));
  };
  const auto cost = [&](double phi) { return (point(phi) - d).squaredNorm(); };
  // The oval is star-shaped about e: scan its polar form, then narrow the best bracket by
  // golden sections (the distance to d is unimodal on it), then polish with Newton on G.
  constexpr int kScan = 72;
  const double step = 2.0 * std::numbers::pi / kScan;
  double best_phi = 0.0, best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kScan; ++i) {
    const double phi = i * step, c = cost(phi);
    if (c < best) best = c, best_phi = phi;
  }
  double lo = best_phi - step, hi = best_phi + step;
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = hi - golden * (hi - lo), b = lo + golden * (hi - lo);
  double fa = cost(a), fb = cost(b);
  for (int i = 0; i < 60 && hi - lo > 1e-12; ++i) {
    if (fa < fb) {
      hi = b, b = a, fb = fa;
      a = hi - golden * (hi - lo), fa = cost(a);
    } else {
      lo = a, a = b, fa = fb;
      b = lo + golden * (hi - lo), fb = cost(b);
    }
  }
  Vec2 x = point(0.5 * (lo + hi));
  for (int i = 0; i < 4; ++i) {
    const Vec2 g = oval_condition<double>(m, p, e, x);
    if (g.norm() < 1e-15) break;
    const Vec2 dx = oval_condition_jacobian(m, p, e, x).lu().solve(g);
    if (!dx.allFinite() || dx.norm() > 1e-3 * (1.0 + w.norm())) break;  // stay on this branch
    x -= dx;
  }
  return x;
}

}  // namespace sentinel::optimal_control
