// The evader model as the optimal-control problem sees it (docs/optimal_control.md "The
// problem"): every function here is smooth in the positions, and templated on the scalar so
// that automatic differentiation (Eigen's AutoDiffScalar) gives the exact first derivatives.
// Departures from the exact model of src/evader_model, each corrected by re-simulating the
// solution with the exact model: the switch between "run to x*" and "run to the safe house"
// is the sigmoid of thesis eq. 5.3–5.4; the escaping evader runs for the safe-house centre d;
// x* is that of the unbounded plane (not clipped to the arena).
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <unsupported/Eigen/AutoDiff>

#include "sentinel/geometry.hpp"

namespace sentinel::optimal_control {

template <typename T>
using V2 = Eigen::Matrix<T, 2, 1>;

inline double value_of(double x) {
  return x;
}
template <typename D>
double value_of(const Eigen::AutoDiffScalar<D>& x) {
  return x.value();
}

/// The smoothed game: the evader model's capture radius `model_radius` (0: the Apollonius
/// circle or, for k = 1, the bisector), the sigmoid's sharpness `zeta` (1/m).
struct SmoothModel {
  double k = 1.0, evader_speed = 1.0, pursuer_speed = 1.0, safe_radius = 1.0;
  Vec2 safe_center{0.0, 0.0};
  double model_radius = 0.0;
  double zeta = 100.0;
};

/// σ(z) = 1/(1 + e^−z), evaluated so that no exponential of a large positive argument is
/// ever taken (the sharpness makes |z| reach thousands).
template <typename T>
T sigmoid(const T& z) {
  using std::exp;
  if (value_of(z) >= 0.0) return T(1.0) / (T(1.0) + exp(-z));
  const T ez = exp(z);
  return ez / (T(1.0) + ez);
}

/// The nearest point to d of the dominance region with r = model_radius > 0, for the
/// positions' values: on the Cartesian oval |x − p| − k|x − e| = r (docs/model.md §3), found
/// by a scan of the boundary's polar form around e and Newton's method on the optimality
/// condition. Requires |e − p| > r.
Vec2 oval_nearest_point(const SmoothModel& m, const Vec2& p, const Vec2& e);

/// G(x) = [g(x), ∇g(x) × (x − d)] with g(x) = |x − p| − k|x − e| − r: zero at x* (on the
/// oval, with the oval's normal through d).
template <typename S>
V2<S> oval_condition(const SmoothModel& m, const V2<S>& p, const V2<S>& e, const V2<S>& x) {
  using std::sqrt;
  const V2<S> xp = x - p, xe = x - e;
  const S np = sqrt(xp.squaredNorm()), ne = sqrt(xe.squaredNorm());
  const V2<S> grad = xp / np - S(m.k) * xe / ne;
  const V2<S> xd = x - m.safe_center.cast<S>();
  V2<S> out;
  out(0) = np - S(m.k) * ne - S(m.model_radius);
  out(1) = grad(0) * xd(1) - grad(1) * xd(0);
  return out;
}

/// G's Jacobian in x at the values p, e, x.
Eigen::Matrix2d oval_condition_jacobian(const SmoothModel& m, const Vec2& p, const Vec2& e,
                                        const Vec2& x);

/// x* and the signed one-on-one value F (|x* − d| − rs when d ∉ D, else −|x* − d| − rs; its
/// sign is the escape decision, thesis eq. 3.35), with exact first derivatives in T.
template <typename T>
void target_and_margin(const SmoothModel& m, const V2<T>& p, const V2<T>& e, V2<T>& x_star,
                       T& margin) {
  using std::sqrt;
  const V2<T> d = m.safe_center.cast<T>();
  const double k = m.k;
  if (m.model_radius <= 0.0) {
    if (k > 1.0) {
      // Apollonius circle (docs/model.md §3): centre (k²e − p)/(k² − 1), radius k|e−p|/(k²−1).
      const V2<T> c = (T(k * k) * e - p) / T(k * k - 1.0);
      const T radius = T(k) * sqrt((e - p).squaredNorm()) / T(k * k - 1.0);
      const V2<T> cd = d - c;
      const T dist = sqrt(cd.squaredNorm());
      x_star = c + radius * cd / dist;
      margin = dist - radius - T(m.safe_radius);
    } else {
      // k = 1: the perpendicular bisector; d's signed distance to it decides.
      const V2<T> mid = (p + e) / T(2.0);
      const V2<T> n = (e - p) / sqrt((e - p).squaredNorm());
      const T side = (d - mid).dot(n);  // > 0: d on the evader's side, inside D
      x_star = d - side * n;
      margin = -side - T(m.safe_radius);
    }
    return;
  }
  // r > 0: x* solves G(x; p, e) = 0. One Newton step from the converged value, carried out
  // in T, has the implicit function theorem's derivative −G_x⁻¹ G_(p,e) (G(x0) = 0 in value).
  const Vec2 pv{value_of(p(0)), value_of(p(1))}, ev{value_of(e(0)), value_of(e(1))};
  const Vec2 x0 = oval_nearest_point(m, pv, ev);
  const Eigen::Matrix2d jx_inv = oval_condition_jacobian(m, pv, ev, x0).inverse();
  const V2<T> x0t = x0.cast<T>();
  const V2<T> g = oval_condition<T>(m, p, e, x0t);
  x_star = x0t - jx_inv.cast<T>() * g;
  const bool d_inside =
      (m.safe_center - pv).norm() - m.model_radius >= k * (m.safe_center - ev).norm();
  const T dist = sqrt((x_star - d).squaredNorm());
  margin = (d_inside ? -dist : dist) - T(m.safe_radius);
}

/// A free evader's velocity (thesis eq. 5.4): full speed towards the blend σ(ζF)·x* +
/// (1 − σ(ζF))·d of its two targets.
template <typename T>
V2<T> evader_velocity(const SmoothModel& m, const V2<T>& p, const V2<T>& e) {
  using std::sqrt;
  const double gap = std::sqrt(
      (Vec2{value_of(e(0)), value_of(e(1))} - Vec2{value_of(p(0)), value_of(p(1))}).squaredNorm());
  if (gap <= m.model_radius + 1e-12) {
    // Inside the model's capture radius (an iterate the solver may visit): no dominance
    // region; the evader flees straight away from the pursuer.
    const V2<T> away = e - p;
    const T n = sqrt(away.squaredNorm() + T(1e-24));
    return T(m.evader_speed) * away / n;
  }
  V2<T> x_star;
  T margin;
  target_and_margin(m, p, e, x_star, margin);
  const T w = sigmoid<T>(T(m.zeta) * margin);
  const V2<T> target = w * x_star + (T(1.0) - w) * m.safe_center.cast<T>();
  const V2<T> to = target - e;
  return T(m.evader_speed) * to / sqrt(to.squaredNorm() + T(1e-24));
}

}  // namespace sentinel::optimal_control
