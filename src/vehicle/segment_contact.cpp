// First contact along a segment by Lipschitz branch and bound (segment_contact.hpp).
#include "sentinel/segment_contact.hpp"

#include <cassert>
#include <cmath>
#include <vector>

namespace sentinel {

std::optional<double> first_contact(const Pose& from, Turn turn, double length, double turn_radius,
                                    const MovingPoint& point, double radius, double tolerance) {
  assert(length >= 0.0 && radius >= 0.0 && tolerance > 0.0);
  const auto gap = [&](double s) {
    const Pose p = advance(from, turn, s, turn_radius);
    return (p.position - (point.start + s * point.drift)).norm() - radius;
  };
  if (gap(0.0) <= 0.0) return 0.0;
  // |d gap / ds| ≤ |dP/ds| + |dT/ds| = 1 + |drift|.
  const double lipschitz = 1.0 + point.drift.norm();
  // Depth-first, earliest interval first: the first interval narrowed to the tolerance that may
  // hold a contact is where the first contact is.
  struct Interval {
    double a, b;
  };
  std::vector<Interval> stack{{0.0, length}};
  while (!stack.empty()) {
    const Interval iv = stack.back();
    stack.pop_back();
    const double mid = 0.5 * (iv.a + iv.b), half = 0.5 * (iv.b - iv.a);
    const double at_mid = gap(mid);
    if (at_mid - lipschitz * half > 0.0) continue;  // no contact anywhere in [a, b]
    if (half <= 0.5 * tolerance) {
      // A contact at or before `mid` when gap(mid) ≤ 0: bisect the sign change from a, which
      // has gap > 0 (every earlier interval was excluded). Else the bound alone kept it: no
      // contact at this resolution unless b touches, which the next interval decides.
      if (at_mid > 0.0 && gap(iv.b) > 0.0) continue;
      double lo = iv.a, hi = at_mid <= 0.0 ? mid : iv.b;
      for (int k = 0; k < 200 && hi - lo > 1e-15 * (1.0 + hi); ++k) {
        const double m = 0.5 * (lo + hi);
        (gap(m) <= 0.0 ? hi : lo) = m;
      }
      return hi;
    }
    stack.push_back({mid, iv.b});  // later half below, so that the earlier half comes first
    stack.push_back({iv.a, mid});
  }
  return std::nullopt;
}

}  // namespace sentinel
