// Oracle tests of the evader model (SPEC §3) against independent brute force.
//
// Nothing here reuses the library's closed forms. The references are:
//  * a membership test of D written as |x−p|² − k²|x−e|² over |x−p| + k|x−e| (algebraically the
//    margin |x−p| − r − k|x−e| of SPEC §3, but well conditioned as k → 1⁺ and for tiny |e−p|);
//  * D ∩ X is star-shaped from e (along a ray from e the margin is convex in the distance and
//    strictly decreasing), so its boundary is swept by rays from e, whose exits are found by a
//    safeguarded root search of the membership test clipped to the arena;
//  * x* is the minimiser of |x−d| over that boundary, found by a dense angular scan and
//    repeated finer scans around the best basins (down to 1e-15 rad);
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

namespace sentinel {
namespace {

constexpr double kPi = std::numbers::pi;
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

std::string fmt(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
std::string fmt(const Vec2& v) {
  return "(" + fmt(v.x()) + ", " + fmt(v.y()) + ")";
}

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
/// (long double). A flat minimum turns a rounding noise σ of the distance into an error of
/// order sqrt(σ) in the minimiser: about 1e-7 m in double, 1e-9 m in long double. The tests
/// screen with double and confirm every discrepancy above 2e-7 m in long double.
template <class Real>
class BruteT {
 public:
  using V = Eigen::Matrix<Real, 2, 1>;

  BruteT(const Game& game, const Vec2& p, const Vec2& e)
      : W_(game.arena.width),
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

  /// Distance from e to ∂X along the unit vector u.
  Real rho_arena(const V& u) const {
    Real t = std::numeric_limits<Real>::infinity();
    if (u.x() > 0) t = std::min(t, (W_ - e_.x()) / u.x());
    if (u.x() < 0) t = std::min(t, -e_.x() / u.x());
    if (u.y() > 0) t = std::min(t, (H_ - e_.y()) / u.y());
    if (u.y() < 0) t = std::min(t, -e_.y() / u.y());
    return std::max(t, Real(0));
  }

  /// Largest ρ in [0, hi] with margin(e + ρu) ≥ 0, given margin(e + hi u) < 0 (Illinois
  /// regula falsi, every third step a bisection).
  Real exit_root(const V& u, Real hi) const {
    Real lo = 0.0L;
    Real flo = margin(e_), fhi = margin(V(e_ + hi * u));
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
      const Real fx = margin(V(e_ + x * u));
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
    return static_cast<double>(exit_root(V(u.cast<Real>()), Real(hi)));
  }

  static V unit(Real theta) { return V(std::cos(theta), std::sin(theta)); }

  /// The point where the ray from e along theta leaves D ∩ X.
  V boundary_point(Real theta) const {
    const V u = unit(theta);
    const Real rx = rho_arena(u);
    if (margin(V(e_ + rx * u)) >= 0.0L) return e_ + rx * u;
    return e_ + exit_root(u, rx) * u;
  }

  /// ρ(u) before clipping, for k > 1 (bounded region), by the same root search.
  double unclipped_extent(const Vec2& u) const {
    const Real hi = (w_.norm() - r_) / km1_ * (1.0L + 1e-9L) + 1e-9L;
    return static_cast<double>(exit_root(V(u.cast<Real>()), hi));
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

  /// x* = argmin over D ∩ X of |x − d| (for d outside D ∩ X), by brute force over the
  /// boundary b(θ) of D ∩ X swept by rays from e. The rays are sampled adaptively, halving
  /// every angle interval whose end points are more than 1 cm apart, because near-grazing rays
  /// (k → 1⁺ with p almost touching e) compress metres of boundary into micro-radians. Every
  /// basin of the sampled distance is then narrowed between its neighbouring samples (the
  /// boundary is ordered by angle, so the distance is unimodal in θ wherever it is along the
  /// boundary).
  Vec2 target() const {
    const Real two_pi = 2.0L * std::numbers::pi_v<Real>;
    const Real max_gap = 0.01L;
    const int n0 = 1024;
    std::vector<Real> th;
    std::vector<V> pts;
    const std::function<void(Real, const V&, Real, const V&, int)> subdivide =
        [&](Real a, const V& pa, Real b, const V& pb, int depth) {
          if ((pa - pb).norm() <= max_gap || depth > 64) return;
          const Real m = 0.5L * (a + b);
          const V pm = boundary_point(m);
          subdivide(a, pa, m, pm, depth + 1);
          th.push_back(m);
          pts.push_back(pm);
          subdivide(m, pm, b, pb, depth + 1);
        };
    std::vector<V> coarse(n0 + 1);
    for (int j = 0; j <= n0; ++j) coarse[j] = boundary_point(two_pi * j / n0);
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
    Real best_t = th[global], best_f = f[global];
    for (int s : starts) {
      Real lo = s > 0 ? th[s - 1] : th[n - 1] - two_pi;
      Real hi = s + 1 < n ? th[s + 1] : th[0] + two_pi;
      Real bt = th[s], bf = f[s];
      for (int round = 0; round < 200 && hi - lo > 8 * std::numeric_limits<Real>::epsilon() *
                                                       (1.0L + std::abs(bt));
           ++round) {
        constexpr int kPoints = 16;
        Real grid[kPoints + 1];
        int best_i = -1;
        for (int i = 0; i <= kPoints; ++i) {
          grid[i] = lo + (hi - lo) * i / kPoints;
          const Real fi = (boundary_point(grid[i]) - d_).norm();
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
      if (bf < best_f) {
        best_f = bf;
        best_t = bt;
      }
    }
    return boundary_point(best_t).template cast<double>();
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
    Real seed = std::fmod(psi_feasible, two_pi);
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
    V best_y = arc_point(psi_feasible);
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
  Real W_, H_;
  V d_;
  Real rs_, k_, km1_, r_;
  V p_, e_, w_;
};

using Brute = BruteT<double>;
using BruteX = BruteT<long double>;

/// Random cases following the brief: k = 1 exactly, k → 1⁺, k up to 3; r = 0 and r up to
/// 0.6; evaders anywhere, on edges and near corners; pairs almost touching.
class CaseGenerator {
 public:
  enum class Radius { mixed, zero, positive };

  explicit CaseGenerator(std::uint64_t seed, bool other_arenas = true,
                         Radius radius = Radius::mixed)
      : rng_(seed), other_arenas_(other_arenas), radius_(radius) {}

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
        const double phi = uniform(0, 2 * kPi);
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
};

/// Collects failures, reporting the first few in full.
struct FailureLog {
  static constexpr int kShown = 20;
  int count = 0;
  void add(const std::string& message) {
    if (++count <= kShown) ADD_FAILURE() << message;
  }
};

/// Runs `cases` random cases against the brute force (see the file comment) and reports every
/// disagreement, counted by kind.
void check_against_brute_force(std::uint64_t seed, int cases, CaseGenerator::Radius radius) {
  constexpr double kTangentBand = 1e-8;  // |max margin on the safe arc| below this: skipped
  CaseGenerator gen(seed, true, radius);
  FailureLog log;
  int skipped = 0, escaping = 0, caught = 0, k_one = 0, k_near_one = 0, touching = 0,
      off_default = 0, on_edge = 0;
  int missed_escape = 0, false_escape = 0, bad_escape_point = 0, infeasible_target = 0,
      suboptimal_target = 0, other_target = 0, bad_spse = 0;
  double worst_target = 0.0, worst_escape = 0.0;

  for (int n = 0; n < cases; ++n) {
    const Case c = gen.next();
    const Scenario sc = scenario_of(c);
    ASSERT_NO_THROW(validate(sc)) << describe(c);
    const Game game(sc);
    k_one += c.k == 1.0;
    k_near_one += c.k > 1.0 && c.k < 1.0 + 1e-5;
    touching += (c.e - c.p).norm() - c.r < 1e-2;
    off_default += c.setup.width != 5.0 || c.setup.d.y() != 2.5;
    on_edge +=
        c.e.x() == 0.0 || c.e.y() == 0.0 || c.e.x() == c.setup.width || c.e.y() == c.setup.height;

    const Brute brute(game, c.p, c.e);
    double psi_max = 0.0;
    const double safe_margin = brute.safe_margin(&psi_max);
    if (std::abs(safe_margin) <= kTangentBand) {
      ++skipped;
      continue;
    }
    const EvaderIntent intent = evader_intent(game, c.p, c.e);
    const std::optional<double> spse = spse_value(game, c.p, c.e);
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
      if (err > 1e-6 || !feasible) {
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
      Vec2 ref = brute.target();
      double err = (intent.target - ref).norm();
      if (err > 2e-7) {  // confirm in extended precision
        ref = BruteX(game, c.p, c.e).target();
        err = (intent.target - ref).norm();
      }
      worst_target = std::max(worst_target, err);
      const bool feasible =
          brute.arena_contains(intent.target, 1e-9) && brute.margin_of(intent.target) >= -1e-9;
      const double ref_dist = (ref - c.setup.d).norm();
      const double got_dist = (intent.target - c.setup.d).norm();
      if (err > 1e-6 || !feasible) {
        ++(!feasible                     ? infeasible_target
           : got_dist > ref_dist + 1e-12 ? suboptimal_target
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
                          << " other x* mismatches, " << bad_spse << " spse_value mismatches";
  // The tangent band is a small fraction, and the mix really covers the cases asked for.
  EXPECT_LT(skipped, cases / 200) << skipped << " near-tangent cases skipped";
  EXPECT_GT(caught, cases / 4);
  EXPECT_GT(escaping, cases / 20);
  EXPECT_GT(k_one, cases / 20);
  EXPECT_GT(k_near_one, cases / 20);
  EXPECT_GT(touching, cases / 10);
  EXPECT_GT(off_default, cases / 5);
  EXPECT_GT(on_edge, cases / 5);
  std::printf(
      "[ oracle   ] %d cases: %d caught, %d escaping, %d near-tangent skipped; worst "
      "x* error %.3g m, worst escape-point error %.3g m\n",
      cases, caught, escaping, skipped, worst_target, worst_escape);
}

TEST(EvaderModelOracle, TargetAndEscapeMatchBruteForceWithoutCaptureRadius) {
  check_against_brute_force(0x5e7717e1ULL, 5000, CaseGenerator::Radius::zero);
}

TEST(EvaderModelOracle, TargetAndEscapeMatchBruteForceWithCaptureRadius) {
  check_against_brute_force(0x5e7717e2ULL, 6000, CaseGenerator::Radius::positive);
}

TEST(EvaderModelOracle, BoundaryDistanceMatchesRootOfMargin) {
  CaseGenerator gen(0xb0da7eULL);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * kPi);
  FailureLog log;
  int checked = 0;
  for (int n = 0; n < 2000; ++n) {
    Case c = gen.next();
    if (c.k != 1.0 && c.k < 1.01) c.k = 1.01 + (c.k - 1.0) * 100.0;
    const Game game(scenario_of(c));
    const Brute brute(game, c.p, c.e);
    const double a = angle(rng);
    const Vec2 u(std::cos(a), std::sin(a));
    const double got = dominance_boundary_distance(game, c.p, c.e, u);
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
      if (std::abs(dominance_margin(game, c.p, c.e, x)) > 1e-9 * (1.0 + got))
        log.add("margin at rho = " + fmt(dominance_margin(game, c.p, c.e, x)) + "; " + describe(c));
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
    const Game game(scenario_of(c));
    std::uniform_real_distribution<double> ux(-0.5, c.setup.width + 0.5),
        uy(-0.5, c.setup.height + 0.5);
    const Vec2 x(ux(rng), uy(rng));
    const double def = (x - c.p).norm() - c.r - c.k * (x - c.e).norm();
    const double got = dominance_margin(game, c.p, c.e, x);
    if (std::abs(got - def) > 1e-12) log.add("margin " + fmt(got) + " vs " + fmt(def));
    const bool inside =
        x.x() >= 0 && x.y() >= 0 && x.x() <= c.setup.width && x.y() <= c.setup.height && def >= 0;
    if (std::abs(def) > 1e-12 && in_dominance_region(game, c.p, c.e, x) != inside)
      log.add("membership of " + fmt(x) + " wrong; " + describe(c));
  }
  EXPECT_EQ(log.count, 0);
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
    const Game game(scenario_of(c));
    const EvaderIntent base = evader_intent(game, c.p, c.e);
    for (const Transform& t : isometries(c.setup.width, c.setup.height)) {
      const Case tc = apply(t, c);
      const Scenario tsc = scenario_of(tc);
      ASSERT_NO_THROW(validate(tsc)) << t.name << "; " << describe(tc);
      const Game tgame(tsc);
      const EvaderIntent got = evader_intent(tgame, tc.p, tc.e);
      if (got.escaping != base.escaping) {
        const double m = Brute(game, c.p, c.e).safe_margin(nullptr);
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
    const Game game(scenario_of(c));
    const EvaderIntent base = evader_intent(game, c.p, c.e);
    for (const Transform& t : isometries(5.0, 5.0)) {
      ASSERT_EQ(t.width, 5.0);
      const Case tc = apply(t, c);
      const Game tgame(scenario_of(tc));
      const EvaderIntent got = evader_intent(tgame, tc.p, tc.e);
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
    const Game game(scenario_of(c));
    const Brute brute(game, c.p, c.e);
    bool clear = true;  // D (unclipped) keeps off the left and bottom edges
    for (int j = 0; j < 720 && clear; ++j) {
      const Vec2 u(std::cos(j * kPi / 360), std::sin(j * kPi / 360));
      const Vec2 x = c.e + brute.unclipped_extent(u) * u;
      clear = x.x() > 1e-3 && x.y() > 1e-3;
    }
    if (!clear) continue;
    const EvaderIntent base = evader_intent(game, c.p, c.e);
    const Vec2 s(shift(rng), shift(rng));
    Case tc = c;
    tc.setup.width += s.x();
    tc.setup.height += s.y();
    tc.setup.d += s;
    tc.p += s;
    tc.e += s;
    const Game tgame(scenario_of(tc));
    const EvaderIntent got = evader_intent(tgame, tc.p, tc.e);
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
  const Game game(scenario_of(c));
  const EvaderIntent in = evader_intent(game, c.p, c.e);
  EXPECT_FALSE(in.escaping);
  EXPECT_NEAR(in.target.x(), 5.0 / 3.0, 1e-12);
  EXPECT_NEAR(in.target.y(), 2.5, 1e-12);
  ASSERT_TRUE(spse_value(game, c.p, c.e).has_value());
  EXPECT_NEAR(*spse_value(game, c.p, c.e), 5.0 - 5.0 / 3.0 - 1.25, 1e-12);
}

TEST(EvaderModelClosedForm, EqualSpeedsGiveTheBisector) {
  // k = 1, r = 0, p = (2, 1), e = (2, 3): D is y ≥ 2; d = (5, 2.5) is inside D, so the evader
  // escapes, towards the nearest safe point, on the segment e → d at rs from d.
  Case c{kDefaultSetup, {2.0, 1.0}, {2.0, 3.0}, 1.0, 0.0};
  const Game game(scenario_of(c));
  const EvaderIntent in = evader_intent(game, c.p, c.e);
  EXPECT_TRUE(in.escaping);
  const Vec2 d(5.0, 2.5), e(2.0, 3.0);
  const Vec2 expected = d + 1.25 * (e - d).normalized();
  EXPECT_NEAR((in.target - expected).norm(), 0.0, 1e-12);
  EXPECT_FALSE(spse_value(game, c.p, c.e).has_value());
  // Pursuer between evader and safe house, p = (3, 2.5), e = (1, 2.5): D is x ≤ 2 (the
  // bisector), so x* = (2, 2.5) and J = 3 − 1.25.
  Case c2{kDefaultSetup, {3.0, 2.5}, {1.0, 2.5}, 1.0, 0.0};
  const Game game2(scenario_of(c2));
  const EvaderIntent in2 = evader_intent(game2, c2.p, c2.e);
  EXPECT_FALSE(in2.escaping);
  EXPECT_NEAR((in2.target - Vec2(2.0, 2.5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(*spse_value(game2, c2.p, c2.e), 3.0 - 1.25, 1e-12);
}

}  // namespace
}  // namespace sentinel
