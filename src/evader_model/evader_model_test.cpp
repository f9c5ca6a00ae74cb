// Oracle tests of the evader model (docs/model.md §3) against independent brute force.
//
// Nothing here reuses the library's closed forms. The references are:
//  * a membership test of D written as |x−p|² − k²|x−e|² over |x−p| + k|x−e| (algebraically the
//    margin |x−p| − r − k|x−e| of docs/model.md §3, but well conditioned as k → 1⁺ and for tiny
//    |e−p|);
//  * D is convex (an Apollonius disk, a half-plane, the inside of a Cartesian oval's inner
//    loop or, for k = 1, the e side of a hyperbola branch) and so is X, so the boundary of
//    D ∩ X is swept by rays from any point inside it, each leaving it once; the exits are
//    found by a safeguarded root search of the membership test clipped to the arena;
//  * x* is the minimiser of |x−d| over that boundary: a dense angular scan finds its basin, and
//    the basin is polished in long double on signs, not values (see BruteT), to ~1e-12 m;
//  * a segment from e into Xsafe stays in X and in D, so D meets Xsafe exactly when the
//    circle arc ∂disk(d, rs) ∩ X does, and the point of D ∩ Xsafe nearest e lies on that arc:
//    the escape decision is the sign of the largest margin over the arc, the escape point the
//    nearest feasible arc point (feasible-arc endpoints found by bisection).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "sentinel/evader_model.hpp"
#include "sentinel/scenario.hpp"
#include "testing/failure_messages.hpp"

namespace sentinel {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Setup {
  double width, height;
  Vec2 d;
  double rs;
};

const Setup kDefaultSetup{5.0, 5.0, {5.0, 2.5}, 1.25};
// A few other arenas: wide, tall, safe house in a corner, interior, on the left edge.
const Setup kOtherSetups[] = {
    {8.0, 4.0, {8.0, 2.0}, 2.0}, {3.0, 6.0, {3.0, 3.0}, 1.0}, {5.0, 5.0, {5.0, 5.0}, 1.5},
    {6.0, 5.0, {3.0, 2.5}, 0.8}, {4.0, 4.0, {0.0, 2.0}, 1.0},
};

struct Case {
  Setup setup;
  Vec2 p, e;
  double k, r;
};

using test_support::fmt;

std::string describe(const Case& c) {
  return "arena " + fmt(c.setup.width) + " x " + fmt(c.setup.height) + ", d = " + fmt(c.setup.d) +
         ", rs = " + fmt(c.setup.rs) + ", p = " + fmt(c.p) + ", e = " + fmt(c.e) +
         ", k = " + fmt(c.k) + ", r = " + fmt(c.r);
}

Scenario scenario_of(const Case& c) {
  Scenario sc;
  sc.arena = {c.setup.width, c.setup.height};
  sc.safe_house = {c.setup.d, c.setup.rs};
  sc.pursuer.position = c.p;
  sc.pursuer.speed = c.k;
  sc.pursuer.capture_radius = c.r;
  sc.evaders.speed = 1.0;
  sc.evaders.positions = {c.e};
  return sc;
}

/// Independent brute-force geometry of one (p, e) pair, in double or in extended precision
/// (long double).
///
/// x* comes in two stages. First the boundary b(θ) of D ∩ X, swept by rays from a point c well
/// inside it, is scanned in double for the basin of |b(θ) − d|. Values alone cannot pin the
/// minimiser down: at a smooth minimum a rounding noise σ of the distance moves the scanned
/// minimiser by ~sqrt(σ) (1e-7 m in double, 1e-9 m in long double). So the basin is then
/// polished in long double on signs only:
///  * the boundary near the minimum is cut into its smooth pieces (an arc of ∂D, a stretch of
///    one arena edge) at the kinks, found by bisection on which piece a ray leaves through;
///  * the curve that carries each piece (∂D unclipped, or the edge's whole line) is swept by
///    rays from an origin of its own that faces it square on, and the stationary point of
///    F = |x − d|² along it is the zero of a five-point symmetric difference of F, found from
///    its sign. Each difference F(b) − F(a) is evaluated as (b − a)·(b + a − 2d), so its noise
///    is that of the points (~1e-18 m), not that of F, and the zero's noise falls as 1/h with
///    the step h; its O(h⁴) offset is checked by halving h;
///  * a stationary point that lies on its own piece is x*; otherwise x* is a kink, whose
///    position is sharp (the distance has a corner there).
/// Checked offline against a quad-precision value scan on every case of the tests below, the
/// result is good to 9e-13 m.
template <class Real>
class BruteT {
 public:
  using V = Eigen::Matrix<Real, 2, 1>;

  BruteT(const OneOnOne& game, const Vec2& p, const Vec2& e)
      : game_(&game),
        p0_(p),
        e0_(e),
        W_(game.arena.width),
        H_(game.arena.height),
        d_(game.safe_center.cast<Real>()),
        rs_(game.safe_radius),
        k_(game.k),
        km1_(Real(game.k) - 1.0L),
        r_(game.capture_radius),
        p_(p.cast<Real>()),
        e_(e.cast<Real>()),
        w_(e_ - p_) {}

  /// |x − p| − r − k|x − e|, evaluated as (|x−p|² − k²|x−e|²)/(|x−p| + k|x−e|) − r with
  /// |x−p|² − |x−e|² = (2x − e − p)·(e − p).
  Real margin(const V& x) const {
    const V b = x - e_;
    const Real num = (Real(2) * x - e_ - p_).dot(w_) - km1_ * (k_ + 1.0L) * b.squaredNorm();
    const Real den = (x - p_).norm() + k_ * b.norm();
    return num / den - r_;
  }
  double margin_of(const Vec2& x) const { return static_cast<double>(margin(V(x.cast<Real>()))); }

  bool in_arena(const V& x, Real tol = 0.0L) const {
    return x.x() >= -tol && x.y() >= -tol && x.x() <= W_ + tol && x.y() <= H_ + tol;
  }
  bool arena_contains(const Vec2& x, double tol = 0.0) const {
    return in_arena(V(x.cast<Real>()), Real(tol));
  }

  /// Distance from o ∈ X to ∂X along the unit vector u, and the edge the ray leaves through
  /// (1 bottom, 2 right, 3 top, 4 left).
  Real rho_arena(const V& o, const V& u, int* edge = nullptr) const {
    Real t = std::numeric_limits<Real>::infinity();
    int which = 0;
    const auto take = [&](Real s, int id) {
      if (s < t) {
        t = s;
        which = id;
      }
    };
    if (u.x() > 0) take((W_ - o.x()) / u.x(), 2);
    if (u.x() < 0) take(-o.x() / u.x(), 4);
    if (u.y() > 0) take((H_ - o.y()) / u.y(), 3);
    if (u.y() < 0) take(-o.y() / u.y(), 1);
    if (edge) *edge = which;
    return std::max(t, Real(0));
  }

  /// Largest ρ in [0, hi] with margin(o + ρu) ≥ 0, given margin(o) ≥ 0 > margin(o + hi u)
  /// (D is convex, so the sign changes once on the segment; Illinois regula falsi, every
  /// third step a bisection).
  Real exit_root(const V& o, const V& u, Real hi) const {
    Real lo = 0.0L;
    Real flo = margin(o), fhi = margin(V(o + hi * u));
    int side = 0;
    for (int it = 0; it < 500 && hi - lo > std::numeric_limits<Real>::epsilon() * (1.0L + hi);
         ++it) {
      Real x;
      if (it % 3 == 2) {
        x = 0.5L * (lo + hi);
      } else {
        x = (lo * fhi - hi * flo) / (fhi - flo);
        if (!(x > lo && x < hi)) x = 0.5L * (lo + hi);
      }
      const Real fx = margin(V(o + x * u));
      if (fx >= 0.0L) {
        lo = x;
        flo = fx;
        if (side == 1) fhi *= 0.5L;
        side = 1;
      } else {
        hi = x;
        fhi = fx;
        if (side == -1) flo *= 0.5L;
        side = -1;
      }
    }
    return lo;
  }
  double exit_root_of(const Vec2& u, double hi) const {
    return static_cast<double>(exit_root(e_, V(u.cast<Real>()), Real(hi)));
  }

  /// ρ(u) before clipping, for k > 1 (bounded region), by the same root search.
  double unclipped_extent(const Vec2& u) const {
    const Real hi = (w_.norm() - r_) / km1_ * (1.0L + 1e-9L) + 1e-9L;
    return static_cast<double>(exit_root(e_, V(u.cast<Real>()), hi));
  }

  static V unit(Real theta) { return V(std::cos(theta), std::sin(theta)); }

  /// Where the ray from o (inside D ∩ X) along θ leaves D ∩ X, and through which smooth piece
  /// of the boundary: 0 for ∂D, else the arena edge (numbered as in rho_arena). The point is
  /// always in D ∩ X (on an edge exactly, on ∂D on the inner side of the root).
  struct Exit {
    Real theta;
    V x;
    int piece;
  };
  Exit exit_from(const V& o, Real theta) const {
    const V u = unit(theta);
    int edge = 0;
    const Real rx = rho_arena(o, u, &edge);
    const V xa = o + rx * u;
    if (margin(xa) >= 0.0L) return {theta, xa, edge};
    return {theta, V(o + exit_root(o, u, rx) * u), 0};
  }

  /// The centre of the sweep: the mean of e and of the points where 16 rays from e leave
  /// D ∩ X. It lies strictly inside D ∩ X (a mean of points of a convex set, not all on one
  /// line), so that rays from it sweep the whole boundary continuously, the arena edges
  /// through e included (rays from e itself, when e is on an edge, would skip that edge).
  Vec2 sweep_centre() const {
    V sum = e_;
    for (int j = 0; j < 16; ++j)
      sum += exit_from(e_, 2.0L * std::numbers::pi_v<Real> * (j + 0.5L) / 16).x;
    return (sum / Real(17)).template cast<double>();
  }

  /// Minimises `f` over the circle of angles: dense scan, then repeated finer scans around the
  /// `basins` best local minima. Returns the best angle.
  static Real minimise_angle(const std::function<Real(Real)>& f, int samples, int basins,
                             Real* best_value) {
    std::vector<Real> v(samples);
    const Real step = 2.0L * std::numbers::pi_v<Real> / samples;
    for (int j = 0; j < samples; ++j) v[j] = f(j * step);
    std::vector<int> starts;
    int global = 0;
    for (int j = 0; j < samples; ++j) {
      if (v[j] < v[global]) global = j;
      const Real prev = v[(j + samples - 1) % samples], next = v[(j + 1) % samples];
      if (v[j] < prev && v[j] <= next) starts.push_back(j);
    }
    std::sort(starts.begin(), starts.end(), [&](int a, int b) { return v[a] < v[b]; });
    if (static_cast<int>(starts.size()) > basins) starts.resize(basins);
    if (std::find(starts.begin(), starts.end(), global) == starts.end()) starts.push_back(global);
    Real best_t = global * step, best_f = v[global];
    for (int s : starts) {
      Real c = s * step, fc = v[s], h = step;
      while (h > 10 * std::numeric_limits<Real>::epsilon()) {
        Real bc = c, bf = fc;
        for (int i = -8; i <= 8; ++i) {
          if (i == 0) continue;
          const Real t = c + h * i / 8.0L;
          const Real ft = f(t);
          if (ft < bf) {
            bf = ft;
            bc = t;
          }
        }
        c = bc;
        fc = bf;
        h *= 0.25L;
      }
      if (fc < best_f) {
        best_f = fc;
        best_t = c;
      }
    }
    if (best_value) *best_value = best_f;
    return best_t;
  }

  /// A basin of the swept distance |b(θ) − d|: its scanned minimiser and value, and the
  /// bracket between its neighbouring sweep samples.
  struct Basin {
    Real theta, f, lo, hi;
  };

  /// Stage one of x*: the boundary b(θ) swept from c, sampled adaptively (every angle interval
  /// whose end points are more than 1 cm apart is halved, because rays that graze the boundary
  /// compress long stretches of it into small angles), then every good basin narrowed by
  /// repeated scans between its neighbouring samples (the distance is unimodal in θ within a
  /// basin). Returns the basins, best first.
  std::vector<Basin> basins(const V& c) const {
    const Real two_pi = 2.0L * std::numbers::pi_v<Real>;
    const Real max_gap = 0.01L;
    const int n0 = 1024;
    std::vector<Real> th;
    std::vector<V> pts;
    const auto point = [&](Real t) { return exit_from(c, t).x; };
    const std::function<void(Real, const V&, Real, const V&, int)> subdivide =
        [&](Real a, const V& pa, Real b, const V& pb, int depth) {
          if ((pa - pb).norm() <= max_gap || depth > 64) return;
          const Real m = 0.5L * (a + b);
          const V pm = point(m);
          subdivide(a, pa, m, pm, depth + 1);
          th.push_back(m);
          pts.push_back(pm);
          subdivide(m, pm, b, pb, depth + 1);
        };
    std::vector<V> coarse(n0 + 1);
    for (int j = 0; j <= n0; ++j) coarse[j] = point(two_pi * j / n0);
    for (int j = 0; j < n0; ++j) {
      th.push_back(two_pi * j / n0);
      pts.push_back(coarse[j]);
      subdivide(two_pi * j / n0, coarse[j], two_pi * (j + 1) / n0, coarse[j + 1], 0);
    }
    const int n = static_cast<int>(th.size());
    std::vector<Real> f(n);
    for (int j = 0; j < n; ++j) f[j] = (pts[j] - d_).norm();
    std::vector<int> starts;
    int global = 0;
    for (int j = 0; j < n; ++j) {
      if (f[j] < f[global]) global = j;
      if (f[j] < f[(j + n - 1) % n] && f[j] <= f[(j + 1) % n]) starts.push_back(j);
    }
    std::sort(starts.begin(), starts.end(), [&](int a, int b) { return f[a] < f[b]; });
    if (starts.size() > 4) starts.resize(4);
    if (std::find(starts.begin(), starts.end(), global) == starts.end()) starts.push_back(global);
    std::vector<Basin> out;
    for (int s : starts) {
      const Real bracket_lo = s > 0 ? th[s - 1] : th[n - 1] - two_pi;
      const Real bracket_hi = s + 1 < n ? th[s + 1] : th[0] + two_pi;
      Real lo = bracket_lo, hi = bracket_hi;
      Real bt = th[s], bf = f[s];
      // Down to ~1e-9 m of boundary (the polish takes over from there), judged by the speed
      // |db/dθ| over the bracket.
      const V& before = pts[s > 0 ? s - 1 : n - 1];
      const V& after = pts[s + 1 < n ? s + 1 : 0];
      const Real speed = (after - before).norm() / (bracket_hi - bracket_lo);
      for (int round = 0;
           round < 200 &&
           hi - lo > 8 * std::numeric_limits<Real>::epsilon() * (1.0L + std::abs(bt)) &&
           (hi - lo) * speed > 1e-9L;
           ++round) {
        constexpr int kPoints = 16;
        Real grid[kPoints + 1];
        int best_i = -1;
        for (int i = 0; i <= kPoints; ++i) {
          grid[i] = lo + (hi - lo) * i / kPoints;
          const Real fi = (point(grid[i]) - d_).norm();
          if (fi < bf) {
            bf = fi;
            bt = grid[i];
            best_i = i;
          }
        }
        if (best_i < 0) {  // the incumbent stays best: shrink around it
          const Real w = (hi - lo) / kPoints;
          lo = std::max(lo, bt - w);
          hi = std::min(hi, bt + w);
        } else {
          lo = grid[std::max(best_i - 1, 0)];
          hi = grid[std::min(best_i + 1, kPoints)];
        }
      }
      out.push_back({bt, bf, bracket_lo, bracket_hi});
    }
    std::sort(out.begin(), out.end(), [](const Basin& a, const Basin& b) { return a.f < b.f; });
    return out;
  }

  /// F(b) − F(a) for F(x) = |x − d|², as (b − a)·(b + a − 2d): no cancellation between the
  /// two squares, so the sign is right as long as the points are.
  Real rise(const V& a, const V& b) const { return (b - a).dot(b + a - Real(2) * d_); }
  Real dist2(const V& x) const { return (x - d_).squaredNorm(); }

  /// Stage two of x*: the polished minimiser of |b(θ) − d| near θ0, within the basin
  /// [lo, hi] of rays from `centre`. Meant for long double (see the class comment).
  Vec2 polish(const Vec2& centre, Real theta0, Real lo, Real hi) const {
    const V c = centre.cast<Real>();
    const Real tau = 1e-10L;
    const Real speed =
        std::max((exit_from(c, theta0 + tau).x - exit_from(c, theta0 - tau).x).norm() / (2 * tau),
                 Real(1e-12));
    // A window of ~10 µm of boundary around θ0: far wider than the scan's ~1e-7 m
    // uncertainty; widened whenever the minimum lands on its end.
    Real half = 1e-5L / speed;
    for (;;) {
      const Real a = std::max(lo, theta0 - half), b = std::min(hi, theta0 + half);
      V x;
      if (polish_window(c, theta0, a, b, a == lo && b == hi, &x)) return x.template cast<double>();
      half *= 8;
    }
  }

  /// x* = argmin over D ∩ X of |x − d| (for d outside D ∩ X); see the class comment.
  Vec2 target() const {
    const Vec2 c = sweep_centre();
    const std::vector<Basin> found = basins(c.cast<Real>());
    const BruteT<long double> fine(*game_, p0_, e0_);
    Vec2 best = Vec2::Zero();
    long double best_f = std::numeric_limits<long double>::infinity();
    for (const Basin& b : found) {
      if (b.f > found.front().f + 1e-6) break;  // clearly not the global minimum
      const Vec2 x = fine.polish(c, b.theta, b.lo, b.hi);
      const long double f = fine.dist2(x.cast<long double>());
      if (f < best_f) {
        best_f = f;
        best = x;
      }
    }
    return best;
  }

  V arc_point(Real psi) const { return d_ + rs_ * unit(psi); }
  Vec2 arc_point_of(double psi) const { return arc_point(psi).template cast<double>(); }

  /// max over the arc ∂disk(d, rs) ∩ X of the margin, and the angle where it is attained.
  double safe_margin(double* psi_best) const {
    Real best = 0.0L;
    const Real psi = minimise_angle(
        [&](Real s) {
          const V y = arc_point(s);
          return in_arena(y, Real(1e-14)) ? -margin(y) : std::numeric_limits<Real>::infinity();
        },
        4096, 4, &best);
    if (psi_best) *psi_best = static_cast<double>(psi);
    return static_cast<double>(-best);
  }

  bool arc_feasible(Real psi) const {
    const V y = arc_point(psi);
    return in_arena(y, Real(1e-14)) && margin(y) >= 0.0L;
  }

  /// The point of D ∩ Xsafe nearest e (it lies on the arc), given a feasible arc angle.
  Vec2 escape_point(double psi_feasible) const {
    const Real two_pi = 2.0L * std::numbers::pi_v<Real>;
    const int n = 4096;
    std::vector<Real> psis;
    for (int j = 0; j < n; ++j) psis.push_back(two_pi * j / n);
    Real seed = std::fmod(Real(psi_feasible), two_pi);
    if (seed < 0) seed += two_pi;
    psis.push_back(seed);
    std::sort(psis.begin(), psis.end());
    std::vector<Real> candidates;
    const V toward_e = e_ - d_;
    const Real psi_e = std::atan2(toward_e.y(), toward_e.x());
    if (arc_feasible(psi_e)) candidates.push_back(psi_e);
    for (std::size_t j = 0; j < psis.size(); ++j) {
      Real a = psis[j];
      Real b = j + 1 < psis.size() ? psis[j + 1] : psis[0] + two_pi;
      const bool fa = arc_feasible(a);
      if (fa == arc_feasible(b)) continue;
      // Bisect to the feasibility boundary, keeping the feasible side.
      for (int it = 0; it < 70; ++it) {
        const Real m = 0.5L * (a + b);
        if (arc_feasible(m) == fa)
          a = m;
        else
          b = m;
      }
      candidates.push_back(fa ? a : b);
    }
    Real best = std::numeric_limits<Real>::infinity();
    V best_y = arc_point(Real(psi_feasible));
    for (Real psi : candidates) {
      const V y = arc_point(psi);
      const Real dist = (y - e_).norm();
      if (dist < best) {
        best = dist;
        best_y = y;
      }
    }
    return best_y.template cast<double>();
  }

 private:
  using Sample = Exit;

  /// Appends the kinks between a and b (rays leaving through different pieces), in order of
  /// angle, each as the pair of rays closest on either side (bisection on the piece).
  void find_kinks(const V& c, Sample a, const Sample& b,
                  std::vector<std::pair<Sample, Sample>>& out) const {
    for (int kinks = 0; a.piece != b.piece && kinks < 8; ++kinks) {
      Sample lo = a, hi = b;
      for (int it = 0; it < 200; ++it) {
        const Real m = 0.5L * (lo.theta + hi.theta);
        if (!(m > lo.theta && m < hi.theta)) break;
        const Sample s = exit_from(c, m);
        (s.piece == a.piece ? lo : hi) = s;
      }
      out.push_back({lo, hi});
      a = hi;
    }
  }

  /// Where the ray from o (in D) along u leaves D, unclipped by the arena, trying the distance
  /// t first and doubling it; false if the ray stays in D for 1 km. The root search starts
  /// from the farthest distance seen in D, so that o may lie on ∂D itself (where the sign of
  /// the margin next to o is rounding).
  bool leaves_d(const V& o, const V& u, Real t, V* x) const {
    Real t_in = 0;
    while (!(margin(V(o + t * u)) < 0.0L)) {
      if (!(t <= 1e3L)) return false;
      t_in = t;
      t *= 2;
    }
    const V start = o + t_in * u;
    *x = start + exit_root(start, u, t - t_in) * u;
    return true;
  }

  /// The smooth curve that carries one piece of the boundary, continued beyond the piece's
  /// ends: ∂D itself (piece 0), or the line of an arena edge. It is swept by rays from its own
  /// origin o, placed at a distance a from the curve on the curve's normal through a seed point
  /// near the minimum, so that the rays meet the curve square on there and their angle φ runs
  /// evenly along it (rays from the sweep centre may graze the boundary, which skews a
  /// symmetric difference in θ).
  struct Carrier {
    int piece;
    V o;
    Real a, phi0;  ///< the ray φ0 meets the curve at the seed, at distance a
  };

  V carrier_point(const Carrier& k, Real phi) const {
    const V u = unit(phi);
    if (k.piece == 0) {
      V x;
      const Real cosine = std::max(std::cos(phi - k.phi0), Real(0.25));
      if (leaves_d(k.o, u, 1.5L * k.a / cosine, &x)) return x;
      return k.o + Real(1e3) * u;  // not reached near the seed
    }
    const int axis = k.piece == 2 || k.piece == 4 ? 0 : 1;
    const Real level = k.piece == 2 ? W_ : k.piece == 3 ? H_ : Real(0);
    V x = k.o + ((level - k.o[axis]) / u[axis]) * u;
    x[axis] = level;
    return x;
  }

  /// The carrier of `piece` through the seed x (a point of that piece's curve); for ∂D, c is
  /// a point inside D.
  bool make_carrier(int piece, const V& x, const V& c, Carrier* k) const {
    const Real pi = std::numbers::pi_v<Real>;
    switch (piece) {
      case 1:
        *k = {piece, V(x.x(), Real(1)), Real(1), -pi / 2};
        return true;
      case 2:
        *k = {piece, V(W_ - 1, x.y()), Real(1), Real(0)};
        return true;
      case 3:
        *k = {piece, V(x.x(), H_ - 1), Real(1), pi / 2};
        return true;
      case 4:
        *k = {piece, V(Real(1), x.y()), Real(1), pi};
        return true;
    }
    // ∂D: its tangent at x from two points 1e-7 m or so either side (rays from c, which meet
    // ∂D at least that far apart), the normal turned towards c.
    const V r = x - c;
    const Real theta = std::atan2(r.y(), r.x()), tau = 1e-7L / r.norm();
    V xm, xp;
    if (!leaves_d(c, unit(theta - tau), r.norm(), &xm) ||
        !leaves_d(c, unit(theta + tau), r.norm(), &xp))
      return false;
    const V t = (xp - xm).normalized();
    V n(-t.y(), t.x());
    if (n.dot(c - x) < 0) n = -n;
    // The origin halfway across D along that normal (at most 1 m in).
    V far;
    const Real chord = leaves_d(x, n, Real(1e-9), &far) ? (far - x).norm() : Real(2);
    const Real a = std::min(chord / 2, Real(1));
    if (!(a > 1e-12L)) {  // D is too thin there to matter: sweep ∂D from c itself
      *k = {0, c, r.norm(), theta};
      return true;
    }
    *k = {0, V(x + a * n), a, std::atan2(-n.y(), -n.x())};
    return true;
  }

  /// The half-step h (in φ) of the symmetric difference on a carrier: 0.1 mm of curve (at most
  /// a twentieth of the rays' length a), or 2% of the local radius of curvature, or of the
  /// length over which the rays' speed |dx/dφ| changes, where those are smaller (the five-point
  /// difference below then puts its zero within ~(h/scale)⁴·scale of the stationary point;
  /// carrier_minimum checks it). Long steps matter: the noise of g is that of the points, so
  /// the zero's noise falls as 1/h, and far along the thin wedge of a k ≈ 1 region whose
  /// pursuer almost touches the evader the margin is so flat that the points themselves are
  /// only good to ~2e-17 m.
  Real carrier_half_step(const Carrier& k) const {
    Real hs = std::min(Real(1e-4), k.a / 20);
    for (int it = 0; it < 8; ++it) {
      const Real hp = hs / k.a;  // the rays' speed at the seed is a
      const V x0 = carrier_point(k, k.phi0 - hp), xm = carrier_point(k, k.phi0),
              x1 = carrier_point(k, k.phi0 + hp);
      const V u = xm - x0, v = x1 - x0;
      const Real l0 = u.norm(), l1 = (x1 - xm).norm(), chord = v.norm();
      if (!(l0 > 0 && l1 > 0)) break;
      const Real speed = (l0 + l1) / (2 * hp);
      const Real curvature = 2 * std::abs(u.x() * v.y() - u.y() * v.x()) / (l0 * l1 * chord);
      const Real speed_scale = 0.5L * (l0 + l1) / std::abs(std::log(l1 / l0));
      const Real scale = std::min(1 / curvature, speed_scale);
      if (!(hs > 0.02L * scale)) return hs / speed;
      hs = 0.02L * scale;
    }
    return hs / k.a;
  }

  /// The zero of the five-point symmetric difference g(φ) = 8[F(φ+h) − F(φ−h)] − [F(φ+2h) −
  /// F(φ−2h)] ≈ 12h·F'(φ) of F along a carrier, in [lo, hi], by a bracketing search on its sign
  /// (Illinois regula falsi, every fourth step a bisection); false unless g rises through zero
  /// there.
  bool stencil_zero(const Carrier& k, Real h, Real lo, Real hi, Real* phi) const {
    const auto P = [&](Real t) { return carrier_point(k, t); };
    const auto g = [&](Real t) {
      return 8 * rise(P(t - h), P(t + h)) - rise(P(t - 2 * h), P(t + 2 * h));
    };
    Real glo = g(lo), ghi = g(hi);
    if (!(glo < 0 && ghi > 0)) return false;
    int side = 0;
    for (int it = 0; it < 200 && (hi - lo) * k.a > 1e-15L; ++it) {
      Real m = it % 4 == 3 ? 0.5L * (lo + hi) : (lo * ghi - hi * glo) / (ghi - glo);
      if (!(m > lo && m < hi)) m = 0.5L * (lo + hi);
      if (!(m > lo && m < hi)) break;
      const Real gm = g(m);
      if (gm < 0) {
        lo = m;
        glo = gm;
        if (side == -1) ghi *= 0.5L;
        side = -1;
      } else if (gm > 0) {
        hi = m;
        ghi = gm;
        if (side == 1) glo *= 0.5L;
        side = 1;
      } else {
        lo = hi = m;
      }
    }
    *phi = 0.5L * (lo + hi);
    return true;
  }

  /// The minimum of |x − d| on a carrier within φ0 ± Φ; false if there is none inside. The
  /// zero of g is offset from the minimum by O(h⁴) (in units of the length over which the
  /// curve changes), and the step's estimate of that length can be fooled where the curvature
  /// itself varies fast (near the sharp vertex of a region whose pursuer almost touches the
  /// evader), so h is halved until the zero stops moving: by 16× per halving while the offset
  /// dominates; the rounding noise instead grows as 1/h, and halving stops when it takes over.
  bool carrier_minimum(const Carrier& k, Real Phi, V* out) const {
    Real h = carrier_half_step(k), phi;
    if (!stencil_zero(k, h, k.phi0 - Phi, k.phi0 + Phi, &phi)) return false;
    V x = carrier_point(k, phi);
    Real last_move = std::numeric_limits<Real>::infinity();
    for (int it = 0; it < 8; ++it) {
      h /= 2;
      Real next;
      if (!stencil_zero(k, h, phi - 4 * h, phi + 4 * h, &next) &&
          !stencil_zero(k, h, k.phi0 - Phi, k.phi0 + Phi, &next))
        break;
      const V y = carrier_point(k, next);
      const Real move = (y - x).norm();
      if (!(move < last_move / 4)) break;  // rounding, not the offset, moved it
      phi = next;
      x = y;
      last_move = move;
      if (move <= 1e-13L) break;
    }
    *out = x;
    return true;
  }

  /// The polished minimiser within the window [A, B] of rays from c (see the class comment).
  /// Returns false when it lies on an end of the window that is not a kink (unless
  /// `accept_ends`): the window must then grow.
  bool polish_window(const V& c, Real theta0, Real A, Real B, bool accept_ends, V* out) const {
    constexpr int kLabels = 8;
    std::vector<Sample> s;
    for (int i = 0; i <= kLabels; ++i)
      s.push_back(exit_from(c, i == kLabels ? B : A + (B - A) * i / kLabels));
    std::vector<std::pair<Sample, Sample>> kinks;
    for (int i = 0; i < kLabels; ++i) find_kinks(c, s[i], s[i + 1], kinks);

    // A stationary point of a piece's carrier that lies on the piece itself is the minimum
    // (the distance only grows from it towards the piece's ends, so it beats the kinks
    // there, and comparing values would bring back the sqrt(σ) noise).
    std::vector<const Sample*> seeds(5, nullptr);  // per piece, the sample nearest θ0
    std::vector<const Sample*> all;
    for (const Sample& x : s) all.push_back(&x);
    for (const auto& [left, right] : kinks) {
      all.push_back(&left);
      all.push_back(&right);
    }
    for (const Sample* x : all) {
      const Sample*& seed = seeds[x->piece];
      if (!seed || std::abs(x->theta - theta0) < std::abs(seed->theta - theta0)) seed = x;
    }
    const Real arc = std::max((s.back().x - s.front().x).norm(), Real(1e-9));
    const V* best = nullptr;
    V stationary[5];
    for (int piece = 0; piece < 5; ++piece) {
      if (!seeds[piece]) continue;
      Carrier k;
      if (!make_carrier(piece, seeds[piece]->x, c, &k)) continue;
      const Real Phi = std::min(Real(1.2), std::atan(arc / k.a));
      V& x = stationary[piece];
      if (!carrier_minimum(k, Phi, &x)) continue;
      const bool on_piece = piece == 0 ? in_arena(x) : in_arena(x) && margin(x) >= 0.0L;
      if (on_piece && (!best || dist2(x) < dist2(*best))) best = &x;
    }
    if (best) {
      *out = *best;
      return true;
    }
    // Otherwise the minimum is at a kink (taken on its arena side, exactly on the edge), or
    // beyond the window.
    const Sample* end = dist2(s.front().x) < dist2(s.back().x) ? &s.front() : &s.back();
    const Sample* pick = end;
    for (const auto& [left, right] : kinks) {
      const Sample* kink = left.piece != 0 ? &left : &right;
      if (dist2(kink->x) < dist2(pick->x)) pick = kink;
    }
    if (pick == end && !accept_ends) return false;
    *out = pick->x;
    return true;
  }
  const OneOnOne* game_;
  Vec2 p0_, e0_;
  Real W_, H_;
  V d_;
  Real rs_, k_, km1_, r_;
  V p_, e_, w_;
};

using Brute = BruteT<double>;

/// Random cases following the brief: k = 1 exactly, k → 1⁺, k up to 3; r = 0 and r up to
/// 0.6; evaders anywhere, on edges and near corners; pairs almost touching.
class CaseGenerator {
 public:
  enum class Radius { mixed, zero, positive };
  /// `equal`: k = 1 exactly in every case (the open, hyperbola-bounded regions).
  enum class Speed { mixed, equal };

  explicit CaseGenerator(std::uint64_t seed, bool other_arenas = true,
                         Radius radius = Radius::mixed, Speed speed = Speed::mixed)
      : rng_(seed), other_arenas_(other_arenas), radius_(radius), speed_(speed) {}

  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }

  Case next() {
    Case c;
    const double pick = uniform(0, 1);
    c.setup = kDefaultSetup;
    if (other_arenas_ && pick < 0.4) c.setup = kOtherSetups[std::min(4, int(pick / 0.08))];
    const double W = c.setup.width, H = c.setup.height;

    const double kp = uniform(0, 1);
    c.k = kp < 0.10   ? 1.0
          : kp < 0.15 ? 1.0 + 1e-9
          : kp < 0.20 ? 1.0 + 1e-6
          : kp < 0.23 ? 3.0
          : kp < 0.28 ? 1.0 + uniform(0.0, 0.01)
                      : uniform(1.0, 3.0);
    if (speed_ == Speed::equal) c.k = 1.0;
    const double rp = uniform(0, 1);
    c.r = rp < 0.4 ? 0.0 : rp < 0.43 ? 0.6 : uniform(0.0, 0.6);
    if (radius_ == Radius::zero) c.r = 0.0;
    if (radius_ == Radius::positive) c.r = rp < 0.05 ? 0.6 : uniform(1e-3, 0.6);

    for (;;) {
      const double ep = uniform(0, 1);
      if (ep < 0.45) {
        c.e = {uniform(0, W), uniform(0, H)};
      } else if (ep < 0.70) {  // on an edge
        const int side = int(uniform(0, 4));
        const double t = uniform(0, 1);
        c.e = side == 0   ? Vec2(t * W, 0.0)
              : side == 1 ? Vec2(W, t * H)
              : side == 2 ? Vec2(t * W, H)
                          : Vec2(0.0, t * H);
      } else if (ep < 0.85) {  // at or near a corner
        const int corner = int(uniform(0, 4));
        const double ox = uniform(0, 1) < 0.3 ? 0.0 : uniform(0, 1e-3);
        const double oy = uniform(0, 1) < 0.3 ? 0.0 : uniform(0, 1e-3);
        c.e = {corner & 1 ? W - ox : ox, corner & 2 ? H - oy : oy};
      } else {  // on the entry boundary
        c.e = {0.0, uniform(0, H)};
      }
      if ((c.e - c.setup.d).norm() <= c.setup.rs * (1.0 + 1e-6)) continue;

      if (uniform(0, 1) < 0.3) {  // almost touching: |e − p| slightly above r
        const double delta = std::pow(10.0, uniform(-6.0, -2.0));
        const double phi = uniform(0, 2 * std::numbers::pi);
        c.p = c.e + (c.r + delta) * Vec2(std::cos(phi), std::sin(phi));
        if (!(c.p.x() >= 0 && c.p.y() >= 0 && c.p.x() <= W && c.p.y() <= H)) continue;
        if (!((c.e - c.p).norm() > c.r)) continue;
      } else {
        c.p = {uniform(0, W), uniform(0, H)};
        if ((c.e - c.p).norm() <= c.r + 1e-3) continue;
      }
      return c;
    }
  }

 private:
  std::mt19937_64 rng_;
  bool other_arenas_;
  Radius radius_;
  Speed speed_;
};

/// Collects failures, reporting the first few in full.
struct FailureLog {
  static constexpr int kShown = 20;
  int count = 0;
  void add(const std::string& message) {
    if (++count <= kShown) ADD_FAILURE() << message;
  }
};

// The brute-force comparison: ≥ 10,000 cases in all (the model's promise; the sanitizer pass
// runs a quarter of them, tests/CMakeLists.txt), of which an explicit
// family with k = 1 exactly and r > 0, where D is bounded by one branch of a hyperbola and
// is open towards the arena edges.
constexpr int kCasesWithoutRadius = 5000;
constexpr int kCasesWithRadius = 6000;
constexpr int kCasesEqualSpeedsWithRadius = 2000;
static_assert(kCasesWithoutRadius + kCasesWithRadius + kCasesEqualSpeedsWithRadius >= 10000);

// x* to 1e-9 m, as the model promises: the polished brute force is good to ~1e-12 m (see
// BruteT), so the whole tolerance is the library's.
constexpr double kTargetTolerance = 1e-9;
// The escape point to 1e-9 m too: the brute force's arc ends come from bisection on the sign
// of the margin, which is sharp wherever the arc crosses ∂D at a fair angle (cases where it
// nearly grazes ∂D are the tangent band, skipped); in double it agrees with the same search
// in long double to 7e-13 m on every case here.
constexpr double kEscapeTolerance = 1e-9;

/// Runs `cases` random cases against the brute force (see the file comment) and reports every
/// disagreement, counted by kind.
void check_against_brute_force(std::uint64_t seed, int cases, CaseGenerator::Radius radius,
                               CaseGenerator::Speed speed = CaseGenerator::Speed::mixed) {
  constexpr double kTangentBand = 1e-8;  // |max margin on the safe arc| below this: skipped
  CaseGenerator gen(seed, true, radius, speed);
  FailureLog log;
  int skipped = 0, escaping = 0, caught = 0, k_one = 0, k_near_one = 0, touching = 0,
      off_default = 0, on_edge = 0, equal_speed_radius = 0, equal_speed_radius_touching = 0;
  int missed_escape = 0, false_escape = 0, bad_escape_point = 0, infeasible_target = 0,
      suboptimal_target = 0, other_target = 0, bad_spse = 0;
  double worst_target = 0.0, worst_escape = 0.0;

  for (int n = 0; n < cases; ++n) {
    const Case c = gen.next();
    const Scenario sc = scenario_of(c);
    ASSERT_NO_THROW(validate(sc)) << describe(c);
    const GameConstants game(sc);
    const bool close = (c.e - c.p).norm() - c.r < 1e-2;
    k_one += c.k == 1.0;
    k_near_one += c.k > 1.0 && c.k < 1.0 + 1e-5;
    touching += close;
    equal_speed_radius += c.k == 1.0 && c.r > 0.0;
    equal_speed_radius_touching += c.k == 1.0 && c.r > 0.0 && close;
    off_default += c.setup.width != 5.0 || c.setup.d.y() != 2.5;
    on_edge +=
        c.e.x() == 0.0 || c.e.y() == 0.0 || c.e.x() == c.setup.width || c.e.y() == c.setup.height;

    const Brute brute(game.one_on_one(0), c.p, c.e);
    double psi_max = 0.0;
    const double safe_margin = brute.safe_margin(&psi_max);
    if (std::abs(safe_margin) <= kTangentBand) {
      ++skipped;
      continue;
    }
    const EvaderIntent intent = evader_intent(game.one_on_one(0), c.p, c.e);
    const std::optional<double> spse = spse_value(game.one_on_one(0), c.p, c.e);
    const bool expect_escape = safe_margin > 0.0;
    if (intent.escaping != expect_escape) {
      ++(expect_escape ? missed_escape : false_escape);
      log.add("escaping = " + std::to_string(intent.escaping) + " (target " + fmt(intent.target) +
              ", margin " + fmt(brute.margin_of(intent.target)) + "), brute force max margin " +
              "over the safe arc = " + fmt(safe_margin) + " at " +
              fmt(brute.arc_point_of(psi_max)) + "; " + describe(c));
      continue;
    }
    if (expect_escape) {
      ++escaping;
      const Vec2 ref = brute.escape_point(psi_max);
      const double err = (intent.target - ref).norm();
      worst_escape = std::max(worst_escape, err);
      const bool feasible =
          game.in_safe_house(intent.target, 1e-9) && brute.margin_of(intent.target) >= -1e-9;
      if (err > kEscapeTolerance || !feasible) {
        ++bad_escape_point;
        log.add("escape target " + fmt(intent.target) + " (margin " +
                fmt(brute.margin_of(intent.target)) +
                ", |t-d| = " + fmt((intent.target - c.setup.d).norm()) +
                ", |t-e| = " + fmt((intent.target - c.e).norm()) + "), brute force " + fmt(ref) +
                " (|x-e| = " + fmt((ref - c.e).norm()) + "), error " + fmt(err) + "; " +
                describe(c));
      }
      if (spse.has_value()) {
        ++bad_spse;
        log.add("spse_value given for an escaping evader; " + describe(c));
      }
    } else {
      ++caught;
      const Vec2 ref = brute.target();
      const double err = (intent.target - ref).norm();
      worst_target = std::max(worst_target, err);
      const bool feasible =
          brute.arena_contains(intent.target, 1e-9) && brute.margin_of(intent.target) >= -1e-9;
      // Distances in long double, so that the 1e-10 m comparison is not rounding. (The r = 0
      // closed form gives away up to ~6e-11 m of distance to rounding when k − 1 ~ 1e-6 and p
      // almost touches e, where 1/(k² − 1) is large.)
      const Eigen::Matrix<long double, 2, 1> dl = c.setup.d.cast<long double>();
      const double ref_dist = static_cast<double>((ref.cast<long double>() - dl).norm());
      const double got_dist = static_cast<double>((intent.target.cast<long double>() - dl).norm());
      // x* must be in D ∩ X, never farther from d than the brute-force minimiser (which is in
      // D ∩ X, so it bounds the true minimum from above), and at it.
      if (!feasible || got_dist > ref_dist + 1e-10 || err > kTargetTolerance) {
        ++(!feasible                     ? infeasible_target
           : got_dist > ref_dist + 1e-10 ? suboptimal_target
                                         : other_target);
        log.add("x* " + fmt(intent.target) + " (margin " + fmt(brute.margin_of(intent.target)) +
                ", |x*-d| = " + fmt(got_dist) + "), brute force " + fmt(ref) +
                " (|x-d| = " + fmt(ref_dist) + "), error " + fmt(err) + "; " + describe(c));
      }
      if (!spse.has_value() || std::abs(*spse - game.capture_distance(intent.target)) > 1e-12) {
        ++bad_spse;
        log.add("spse_value " + (spse ? fmt(*spse) : std::string("none")) +
                " != capture_distance(x*) " + fmt(game.capture_distance(intent.target)) + "; " +
                describe(c));
      }
    }
  }
  EXPECT_EQ(log.count, 0) << "disagreements with the brute force: " << missed_escape
                          << " missed escapes, " << false_escape << " false escapes, "
                          << bad_escape_point << " wrong escape points, " << infeasible_target
                          << " x* outside D ∩ X, " << suboptimal_target
                          << " x* farther from d than the brute-force minimiser, " << other_target
                          << " other x* mismatches (> " << kTargetTolerance << " m), " << bad_spse
                          << " spse_value mismatches";
  // The tangent band is a small fraction, and the mix really covers the cases asked for.
  EXPECT_LT(skipped, cases / 200) << skipped << " near-tangent cases skipped";
  EXPECT_GT(caught, cases / 4);
  EXPECT_GT(escaping, cases / 20);
  EXPECT_GT(k_one, cases / 20);
  if (speed == CaseGenerator::Speed::equal) {
    EXPECT_EQ(equal_speed_radius, cases);
  } else {
    EXPECT_GT(k_near_one, cases / 20);
  }
  EXPECT_GT(touching, cases / 10);
  EXPECT_GT(off_default, cases / 5);
  EXPECT_GT(on_edge, cases / 5);
  std::printf(
      "[ oracle   ] %d cases (%d with k = 1 and r > 0, %d of them almost touching): %d caught, "
      "%d escaping, %d near-tangent skipped; worst x* error %.3g m, worst escape-point error "
      "%.3g m\n",
      cases, equal_speed_radius, equal_speed_radius_touching, caught, escaping, skipped,
      worst_target, worst_escape);
}

TEST(EvaderModelOracle, TargetAndEscapeMatchBruteForceWithoutCaptureRadius) {
  check_against_brute_force(0x5e7717e1ULL, kCasesWithoutRadius / SENTINEL_TEST_SCALE,
                            CaseGenerator::Radius::zero);
}

TEST(EvaderModelOracle, TargetAndEscapeMatchBruteForceWithCaptureRadius) {
  check_against_brute_force(0x5e7717e2ULL, kCasesWithRadius / SENTINEL_TEST_SCALE,
                            CaseGenerator::Radius::positive);
}

TEST(EvaderModelOracle, TargetAndEscapeMatchBruteForceWithEqualSpeedsAndCaptureRadius) {
  // k = 1 with r > 0: D is the side of a hyperbola branch around e (foci p and e), unbounded,
  // so the arena always clips it; with |e − p| just above r the branch's vertex sits almost
  // at e and the region is very sharp there.
  check_against_brute_force(0x5e7717e3ULL, kCasesEqualSpeedsWithRadius / SENTINEL_TEST_SCALE,
                            CaseGenerator::Radius::positive, CaseGenerator::Speed::equal);
}

TEST(EvaderModelOracle, BoundaryDistanceMatchesRootOfMargin) {
  CaseGenerator gen(0xb0da7eULL);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  FailureLog log;
  int checked = 0;
  for (int n = 0; n < 2000; ++n) {
    Case c = gen.next();
    if (c.k != 1.0 && c.k < 1.01) c.k = 1.01 + (c.k - 1.0) * 100.0;
    const GameConstants game(scenario_of(c));
    const Brute brute(game.one_on_one(0), c.p, c.e);
    const double a = angle(rng);
    const Vec2 u(std::cos(a), std::sin(a));
    const double got = dominance_boundary_distance(game.one_on_one(0), c.p, c.e, u);
    const Vec2 w = c.e - c.p;
    if (c.k == 1.0) {
      // Unbounded exactly when the margin tends to w·u − r ≥ 0 (skip near-parallel rays).
      const double limit = w.dot(u) - c.r;
      if (std::abs(limit) < 1e-6) continue;
      if (limit > 0) {
        if (got != kInf && got < 1e6)
          log.add("expected +inf, got " + fmt(got) + "; " + describe(c));
        ++checked;
        continue;
      }
      double hi = 1.0;
      while (brute.margin_of(c.e + hi * u) >= 0.0) hi *= 2.0;
      const double ref = brute.exit_root_of(u, hi);
      if (std::abs(got - ref) > 1e-9 * (1.0 + ref))
        log.add("rho " + fmt(got) + " vs " + fmt(ref) + "; u = " + fmt(u) + "; " + describe(c));
    } else {
      const double ref = brute.unclipped_extent(u);
      if (std::abs(got - ref) > 1e-9 * (1.0 + ref))
        log.add("rho " + fmt(got) + " vs " + fmt(ref) + "; u = " + fmt(u) + "; " + describe(c));
    }
    // The point at ρ(u) is on the boundary of the (unclipped) region.
    if (std::isfinite(got)) {
      const Vec2 x = c.e + got * u;
      if (std::abs(dominance_margin(game.one_on_one(0), c.p, c.e, x)) > 1e-9 * (1.0 + got))
        log.add("margin at rho = " + fmt(dominance_margin(game.one_on_one(0), c.p, c.e, x)) + "; " +
                describe(c));
    }
    ++checked;
  }
  EXPECT_EQ(log.count, 0);
  EXPECT_GT(checked, 1800);
}

TEST(EvaderModelOracle, MarginAndMembershipFollowTheDefinition) {
  CaseGenerator gen(0xd0e5ULL);
  std::mt19937_64 rng(3);
  FailureLog log;
  for (int n = 0; n < 2000; ++n) {
    const Case c = gen.next();
    const GameConstants game(scenario_of(c));
    std::uniform_real_distribution<double> ux(-0.5, c.setup.width + 0.5),
        uy(-0.5, c.setup.height + 0.5);
    const Vec2 x(ux(rng), uy(rng));
    const double def = (x - c.p).norm() - c.r - c.k * (x - c.e).norm();
    const double got = dominance_margin(game.one_on_one(0), c.p, c.e, x);
    if (std::abs(got - def) > 1e-12) log.add("margin " + fmt(got) + " vs " + fmt(def));
    const bool inside =
        x.x() >= 0 && x.y() >= 0 && x.x() <= c.setup.width && x.y() <= c.setup.height && def >= 0;
    if (std::abs(def) > 1e-12 && in_dominance_region(game.one_on_one(0), c.p, c.e, x) != inside)
      log.add("membership of " + fmt(x) + " wrong; " + describe(c));
  }
  EXPECT_EQ(log.count, 0);
}

// catchable_intent is evader_intent without the escape point, and a warm start is a guess
// only: from any starting parameter (a stale one, the bracket's ends, the answer of another
// state) it finds the same x* and the same decision.
TEST(EvaderModelOracle, CatchableIntentAndWarmStartsAgreeWithTheFullModel) {
  CaseGenerator gen(0x3a7fULL, true, CaseGenerator::Radius::positive);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  FailureLog log;
  int escaping = 0;
  double worst = 0.0;
  IntentWarmStart carried;  // the last case's answer: a start from an unrelated state
  for (int n = 0; n < 3000; ++n) {
    const Case c = gen.next();
    const GameConstants game(scenario_of(c));
    const EvaderIntent full = evader_intent(game.one_on_one(0), c.p, c.e);
    escaping += full.escaping;
    for (const double start : {-1.0, 0.0, 1.0, u(rng), 3.0 * u(rng), carried.parameter}) {
      IntentWarmStart warm{start};
      const EvaderIntent got = catchable_intent(game.one_on_one(0), c.p, c.e, &warm);
      const double gap = (got.nearest - full.nearest).norm();
      worst = std::max(worst, gap);
      if (got.escaping != full.escaping || gap > 1e-12 ||
          (!full.escaping && (got.target - full.target).norm() > 1e-12) ||
          (full.escaping && got.target != got.nearest))
        log.add("start " + fmt(start) + ": x* " + fmt(got.nearest) + " vs " + fmt(full.nearest) +
                ", escaping " + std::to_string(got.escaping) + "; " + describe(c));
    }
    catchable_intent(game.one_on_one(0), c.p, c.e, &carried);
  }
  EXPECT_EQ(log.count, 0);
  EXPECT_GT(escaping, 100);
  std::printf("[ warm     ] 3000 cases x 6 starts (%d escaping): worst x* difference %.3g m\n",
              escaping, worst);
}

// ----- Invariances --------------------------------------------------------------------------

struct Transform {
  std::string name;
  std::function<Vec2(const Vec2&)> map;  ///< maps a point of the original arena
  double width, height;                  ///< the image arena
};

std::vector<Transform> isometries(double W, double H) {
  return {
      {"rotate 90", [=](const Vec2& x) { return Vec2(H - x.y(), x.x()); }, H, W},
      {"rotate 180", [=](const Vec2& x) { return Vec2(W - x.x(), H - x.y()); }, W, H},
      {"rotate 270", [=](const Vec2& x) { return Vec2(x.y(), W - x.x()); }, H, W},
      {"mirror x", [=](const Vec2& x) { return Vec2(W - x.x(), x.y()); }, W, H},
      {"mirror y", [=](const Vec2& x) { return Vec2(x.x(), H - x.y()); }, W, H},
      {"transpose", [=](const Vec2& x) { return Vec2(x.y(), x.x()); }, H, W},
  };
}

Case apply(const Transform& t, const Case& c) {
  Case out = c;
  out.setup.width = t.width;
  out.setup.height = t.height;
  out.setup.d = t.map(c.setup.d);
  out.p = t.map(c.p);
  out.e = t.map(c.e);
  return out;
}

TEST(EvaderModelInvariance, RotationsAndMirrorsTransformTheTarget) {
  CaseGenerator gen(0x1a7a7eULL);
  FailureLog log;
  int compared = 0, tangent = 0;
  for (int n = 0; n < 1500; ++n) {
    const Case c = gen.next();
    const GameConstants game(scenario_of(c));
    const EvaderIntent base = evader_intent(game.one_on_one(0), c.p, c.e);
    for (const Transform& t : isometries(c.setup.width, c.setup.height)) {
      const Case tc = apply(t, c);
      const Scenario tsc = scenario_of(tc);
      ASSERT_NO_THROW(validate(tsc)) << t.name << "; " << describe(tc);
      const GameConstants tgame(tsc);
      const EvaderIntent got = evader_intent(tgame.one_on_one(0), tc.p, tc.e);
      if (got.escaping != base.escaping) {
        const double m = Brute(game.one_on_one(0), c.p, c.e).safe_margin(nullptr);
        if (std::abs(m) < 1e-9) {
          ++tangent;
          continue;
        }
        log.add(t.name + ": escaping " + std::to_string(got.escaping) + " vs " +
                std::to_string(base.escaping) + "; " + describe(c));
        continue;
      }
      const Vec2 expected = t.map(base.target);
      if ((got.target - expected).norm() > 1e-9)
        log.add(t.name + ": target " + fmt(got.target) + ", expected " + fmt(expected) +
                " (error " + fmt((got.target - expected).norm()) + ", escaping " +
                std::to_string(base.escaping) + "); " + describe(c));
      ++compared;
    }
  }
  EXPECT_EQ(log.count, 0);
  EXPECT_LT(tangent, 10);
  EXPECT_GT(compared, 8000);
}

TEST(EvaderModelInvariance, RotationsOfTheSquareDefaultArena) {
  // The square arena with the thesis' safe house: a rotation moves the safe house to another
  // edge, the arena itself maps onto itself.
  CaseGenerator gen(0x90ULL, /*other_arenas=*/false);
  FailureLog log;
  for (int n = 0; n < 1000; ++n) {
    const Case c = gen.next();
    const GameConstants game(scenario_of(c));
    const EvaderIntent base = evader_intent(game.one_on_one(0), c.p, c.e);
    for (const Transform& t : isometries(5.0, 5.0)) {
      ASSERT_EQ(t.width, 5.0);
      const Case tc = apply(t, c);
      const GameConstants tgame(scenario_of(tc));
      const EvaderIntent got = evader_intent(tgame.one_on_one(0), tc.p, tc.e);
      const Vec2 expected = t.map(base.target);
      if (got.escaping != base.escaping || (got.target - expected).norm() > 1e-9)
        log.add(t.name + ": (" + std::to_string(got.escaping) + ", " + fmt(got.target) +
                ") expected (" + std::to_string(base.escaping) + ", " + fmt(expected) + "); " +
                describe(c));
    }
  }
  EXPECT_EQ(log.count, 0);
}

TEST(EvaderModelInvariance, TranslationWhereTheMovedEdgesDoNotBind) {
  // The arena always starts at the origin, so a translation by (a, b) ≥ 0 is embedded in the
  // arena [0, W + a] × [0, H + b]: its right and top edges are the translated ones; the left
  // and bottom edges move away, which changes nothing when D stays clear of them.
  CaseGenerator gen(0x7a5ULL);
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> shift(0.0, 3.0);
  FailureLog log;
  int compared = 0;
  for (int n = 0; n < 20000 && compared < 1500; ++n) {
    Case c = gen.next();
    if (c.k < 1.05) continue;
    const GameConstants game(scenario_of(c));
    const Brute brute(game.one_on_one(0), c.p, c.e);
    bool clear = true;  // D (unclipped) keeps off the left and bottom edges
    for (int j = 0; j < 720 && clear; ++j) {
      const Vec2 u(std::cos(j * std::numbers::pi / 360), std::sin(j * std::numbers::pi / 360));
      const Vec2 x = c.e + brute.unclipped_extent(u) * u;
      clear = x.x() > 1e-3 && x.y() > 1e-3;
    }
    if (!clear) continue;
    const EvaderIntent base = evader_intent(game.one_on_one(0), c.p, c.e);
    const Vec2 s(shift(rng), shift(rng));
    Case tc = c;
    tc.setup.width += s.x();
    tc.setup.height += s.y();
    tc.setup.d += s;
    tc.p += s;
    tc.e += s;
    const GameConstants tgame(scenario_of(tc));
    const EvaderIntent got = evader_intent(tgame.one_on_one(0), tc.p, tc.e);
    const Vec2 expected = base.target + s;
    if (got.escaping != base.escaping || (got.target - expected).norm() > 1e-9)
      log.add("shift " + fmt(s) + ": (" + std::to_string(got.escaping) + ", " + fmt(got.target) +
              ") expected (" + std::to_string(base.escaping) + ", " + fmt(expected) + "); " +
              describe(c));
    ++compared;
  }
  EXPECT_EQ(log.count, 0);
  EXPECT_GE(compared, 1000);
}

// ----- A few hand-made cases with known answers --------------------------------------------

TEST(EvaderModelClosedForm, ApolloniusCircleInsideTheArena) {
  // r = 0, k = 2, p = (3, 2.5), e = (1, 2.5): c = (k²e − p)/(k² − 1) = (1/3, 2.5),
  // R = k|e − p|/(k² − 1) = 4/3; d = (5, 2.5) lies on the axis, x* = c + R = (5/3, 2.5).
  Case c{kDefaultSetup, {3.0, 2.5}, {1.0, 2.5}, 2.0, 0.0};
  const GameConstants game(scenario_of(c));
  const EvaderIntent in = evader_intent(game.one_on_one(0), c.p, c.e);
  EXPECT_FALSE(in.escaping);
  EXPECT_NEAR(in.target.x(), 5.0 / 3.0, 1e-12);
  EXPECT_NEAR(in.target.y(), 2.5, 1e-12);
  ASSERT_TRUE(spse_value(game.one_on_one(0), c.p, c.e).has_value());
  EXPECT_NEAR(*spse_value(game.one_on_one(0), c.p, c.e), 5.0 - 5.0 / 3.0 - 1.25, 1e-12);
}

TEST(EvaderModelClosedForm, EqualSpeedsGiveTheBisector) {
  // k = 1, r = 0, p = (2, 1), e = (2, 3): D is y ≥ 2; d = (5, 2.5) is inside D, so the evader
  // escapes, towards the nearest safe point, on the segment e → d at rs from d.
  Case c{kDefaultSetup, {2.0, 1.0}, {2.0, 3.0}, 1.0, 0.0};
  const GameConstants game(scenario_of(c));
  const EvaderIntent in = evader_intent(game.one_on_one(0), c.p, c.e);
  EXPECT_TRUE(in.escaping);
  const Vec2 d(5.0, 2.5), e(2.0, 3.0);
  const Vec2 expected = d + 1.25 * (e - d).normalized();
  EXPECT_NEAR((in.target - expected).norm(), 0.0, 1e-12);
  EXPECT_FALSE(spse_value(game.one_on_one(0), c.p, c.e).has_value());
  // Pursuer between evader and safe house, p = (3, 2.5), e = (1, 2.5): D is x ≤ 2 (the
  // bisector), so x* = (2, 2.5) and J = 3 − 1.25.
  Case c2{kDefaultSetup, {3.0, 2.5}, {1.0, 2.5}, 1.0, 0.0};
  const GameConstants game2(scenario_of(c2));
  const EvaderIntent in2 = evader_intent(game2.one_on_one(0), c2.p, c2.e);
  EXPECT_FALSE(in2.escaping);
  EXPECT_NEAR((in2.target - Vec2(2.0, 2.5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(*spse_value(game2.one_on_one(0), c2.p, c2.e), 3.0 - 1.25, 1e-12);
}

}  // namespace
}  // namespace sentinel
