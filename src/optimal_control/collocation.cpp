// Hermite–Simpson collocation of the multi-phase game (docs/optimal_control.md). In the
// compressed form used here the midpoint state of interval [t_k, t_k+1] is the Hermite
// interpolant's, x_m = (x_k + x_k+1)/2 + h/8·(f_k − f_k+1), and the defect is Simpson's rule,
// x_k+1 − x_k − h/6·(f_k + 4 f_m + f_k+1) = 0 (Betts, Practical Methods for Optimal Control,
// §4.6). The pursuer's defects are differentiated by hand; each evader's, which run through
// the evader model, by forward-mode automatic differentiation over the interval's 12 inputs.
#include "collocation.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

namespace sentinel::optimal_control {
namespace {

constexpr int kEvaderLocals = 12;
constexpr double kTiny =
    1e-30;  // keeps |p − e| differentiable at p = e  // p0, p1, e0, e1 (2 each), θ0, θm, θ1, τ
using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, kEvaderLocals, 1>>;

template <typename T>
V2<T> heading_velocity(double speed, const T& theta) {
  using std::cos;
  using std::sin;
  return V2<T>(T(speed) * cos(theta), T(speed) * sin(theta));
}

/// The evader's Hermite–Simpson defect over one interval (see the file comment). Over the
/// interval that ends with its capture, the implicit midpoint rule instead: at the capture the
/// evader's heading is that of a dominance region shrunk to the capture radius, whose
/// direction swings with the last digits of p − e (docs/optimal_control.md "Captures");
/// the midpoint rule never evaluates it there.
template <typename T>
V2<T> evader_defect(const SmoothModel& m, double pursuer_speed, double fraction, const T* x,
                    bool captured_at_end) {
  const V2<T> p0(x[0], x[1]), p1(x[2], x[3]), e0(x[4], x[5]), e1(x[6], x[7]);
  const T h = x[11] * T(fraction);
  const V2<T> g0 = heading_velocity(pursuer_speed, x[8]);
  const V2<T> g1 = heading_velocity(pursuer_speed, x[10]);
  if (captured_at_end) {
    const V2<T> pm = (p0 + p1) / T(2.0) + h / T(8.0) * (g0 - g1);
    const V2<T> em = (e0 + e1) / T(2.0);
    return e1 - e0 - h * evader_velocity(m, pm, em);
  }
  const V2<T> f0 = evader_velocity(m, p0, e0), f1 = evader_velocity(m, p1, e1);
  const V2<T> pm = (p0 + p1) / T(2.0) + h / T(8.0) * (g0 - g1);
  const V2<T> em = (e0 + e1) / T(2.0) + h / T(8.0) * (f0 - f1);
  const V2<T> fm = evader_velocity(m, pm, em);
  return e1 - e0 - h / T(6.0) * (f0 + T(4.0) * fm + f1);
}

/// θ(σ) through (0, θ0), (½, θm), (1, θ1): the heading between collocation points. The
/// collocation sees only cos θ and sin θ at those points, so each is first taken within π of
/// the one before: a heading stored 2π away must not be read as a full turn in between.
double heading_at(double theta0, double theta_mid, double theta1, double sigma) {
  const auto near = [](double theta, double to) {
    return theta - 2.0 * std::numbers::pi * std::round((theta - to) / (2.0 * std::numbers::pi));
  };
  theta_mid = near(theta_mid, theta0);
  theta1 = near(theta1, theta_mid);
  const double l0 = 2.0 * (sigma - 0.5) * (sigma - 1.0), lm = -4.0 * sigma * (sigma - 1.0),
               l1 = 2.0 * sigma * (sigma - 0.5);
  return l0 * theta0 + lm * theta_mid + l1 * theta1;
}

/// Cubic Hermite interpolation on [0, 1] with end slopes h·f0 and h·f1.
Vec2 hermite(const Vec2& x0, const Vec2& f0, const Vec2& x1, const Vec2& f1, double h, double s) {
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * x0 + (s3 - 2 * s2 + s) * h * f0 + (-2 * s3 + 3 * s2) * x1 +
         (s3 - s2) * h * f1;
}

/// The chase form's capture (docs/optimal_control.md "Captures"): from the approach's end
/// (p_A, e_A), the exact one-on-one game's last stage flies both players straight to x*, which
/// stays put (r = 0: it is equidistant from both at the speed ratio), so the chase ends at
/// X = x*(p_A, e_A) with J = F(p_A, e_A) (thesis eq. 3.35). Derivatives in the four inputs.
using Ad4 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 4, 1>>;
void chase_target(const SmoothModel& m, const Vec2& p, const Vec2& e, V2<Ad4>& x, Ad4& value) {
  V2<Ad4> pa, ea;
  for (int a = 0; a < 2; ++a) {
    pa(a) = Ad4(p(a), 4, a);
    ea(a) = Ad4(e(a), 4, 2 + a);
  }
  target_and_margin<Ad4>(m, pa, ea, x, value);
}

}  // namespace

Collocation::Collocation(const Problem& problem, std::vector<PhaseMesh> meshes)
    : problem_(problem), meshes_(std::move(meshes)) {
  const int captures = static_cast<int>(problem_.order.size());
  assert(captures >= 1);
  assert(!problem_.chase_captures || problem_.model.model_radius == 0.0);
  // The phases: one per capture, or in the chase form an approach and a chase per capture
  // but the last. The last capture has neither: its chase has no other evader to collocate,
  // and an approach before it could only lower its value (F is the one-on-one game's value,
  // which no pursuer path raises; thesis chapter 3), while its headings would be variables
  // the payoff does not see, flat directions that kept Ipopt from converging.
  for (int q = 0; q < captures; ++q) {
    if (!problem_.chase_captures) {
      phase_capture_.push_back(q);
      phase_is_chase_.push_back(false);
      continue;
    }
    if (q + 1 == captures && q > 0) break;
    phase_capture_.push_back(q);
    phase_is_chase_.push_back(false);
    if (q + 1 < captures) {
      phase_capture_.push_back(q);
      phase_is_chase_.push_back(true);
    }
  }
  const int n = phases();
  assert(static_cast<int>(meshes_.size()) == n);
  capture_phase_.assign(problem_.evader_starts.size(), -1);
  for (int q = 0; q < captures; ++q)
    capture_phase_[static_cast<std::size_t>(problem_.order[q])] = handover_phase(q);

  phase_first_node_.resize(static_cast<std::size_t>(n));
  int nodes = 0;
  for (int j = 0; j < n; ++j) {
    phase_first_node_[j] = nodes;
    nodes += static_cast<int>(meshes_[j].size()) - 1;
  }
  ++nodes;  // the last phase's end

  int var = 1 + n;  // s, then each phase's duration
  pursuer_vars_.resize(static_cast<std::size_t>(nodes));
  evader_vars_.assign(static_cast<std::size_t>(nodes),
                      std::vector<int>(problem_.evader_starts.size(), -1));
  for (int g = 0; g < nodes; ++g) {
    pursuer_vars_[g] = var;
    var += 2;
    for (std::size_t i = 0; i < problem_.evader_starts.size(); ++i)
      if (g <= phase_end_node(capture_phase_[i])) {
        evader_vars_[g][i] = var;
        var += 2;
      }
  }
  // A chase phase has one heading, at every node and midpoint: the pursuer flies straight.
  node_theta_.resize(static_cast<std::size_t>(n));
  std::vector<int> chase_theta(static_cast<std::size_t>(n), -1);
  for (int j = 0; j < n; ++j) {
    if (chase_phase(j)) chase_theta[j] = var++;
    for (std::size_t k = 0; k < meshes_[j].size(); ++k)
      node_theta_[j].push_back(chase_phase(j) ? chase_theta[j] : var++);
  }

  int row = 0;
  for (int j = 0; j < n; ++j) {
    const PhaseMesh& mesh = meshes_[j];
    int free_evaders = 0;
    for (std::size_t i = 0; i < problem_.evader_starts.size(); ++i)
      free_evaders += free_in_phase(static_cast<int>(i), j) ? 1 : 0;
    for (std::size_t k = 0; k + 1 < mesh.size(); ++k) {
      Interval in;
      in.phase = j;
      in.first_node = phase_first_node_[j] + static_cast<int>(k);
      in.fraction = mesh[k + 1] - mesh[k];
      in.theta0 = node_theta_[j][k];
      in.theta1 = node_theta_[j][k + 1];
      in.theta_mid = chase_phase(j) ? chase_theta[j] : var++;
      in.row = row;
      row += 2 + 2 * free_evaders;
      intervals_.push_back(in);
    }
  }
  capture_row_ = row;
  row += capture_conditions() * capture_rows();
  payoff_row_ = row;
  row += captures;
  separation_row_ = row;
  if (problem_.chase_captures) row += captures;
  variables_ = var;
  constraints_ = row;

  // The Jacobian's structure, in the order jacobian_values fills it. A chase phase's one
  // heading appears three times in each of its defects' rows; the entries add up.
  const auto add = [&](int r, int c) {
    jacobian_rows_.push_back(r);
    jacobian_columns_.push_back(c);
  };
  for (const Interval& in : intervals_) {
    const int p0 = pursuer_var(in.first_node), p1 = pursuer_var(in.first_node + 1);
    const int tau = 1 + in.phase;
    for (int axis = 0; axis < 2; ++axis)
      for (int c : {p0, p0 + 1, p1, p1 + 1, in.theta0, in.theta_mid, in.theta1, tau})
        add(in.row + axis, c);
    int r = in.row + 2;
    for (std::size_t i = 0; i < problem_.evader_starts.size(); ++i) {
      if (!free_in_phase(static_cast<int>(i), in.phase)) continue;
      const int e0 = evader_var(in.first_node, static_cast<int>(i)),
                e1 = evader_var(in.first_node + 1, static_cast<int>(i));
      for (int axis = 0; axis < 2; ++axis)
        for (int c : {p0, p0 + 1, p1, p1 + 1, e0, e0 + 1, e1, e1 + 1, in.theta0, in.theta_mid,
                      in.theta1, tau})
          add(r + axis, c);
      r += 2;
    }
  }
  for (int q = 0; q < capture_conditions(); ++q) {
    const int end = phase_end_node(handover_phase(q)), p = pursuer_var(end),
              e = evader_var(end, problem_.order[q]);
    if (problem_.chase_captures) {
      // p at the chase's end − x*(p_A, e_A).
      const int pc = pursuer_var(phase_end_node(handover_phase(q) + 1));
      for (int axis = 0; axis < 2; ++axis)
        for (int c : {pc + axis, p, p + 1, e, e + 1}) add(capture_row_ + 2 * q + axis, c);
    } else if (problem_.point_capture) {
      for (int axis = 0; axis < 2; ++axis)
        for (int c : {p + axis, e + axis}) add(capture_row_ + 2 * q + axis, c);
    } else {
      for (int c : {p, p + 1, e, e + 1}) add(capture_row_ + q, c);
    }
  }
  for (int q = 0; q < captures; ++q) {
    const int end = phase_end_node(handover_phase(q)), e = evader_var(end, problem_.order[q]);
    if (problem_.chase_captures) {
      const int p = pursuer_var(end);
      for (int c : {p, p + 1, e, e + 1, 0}) add(payoff_row_ + q, c);
    } else {
      for (int c : {e, e + 1, 0}) add(payoff_row_ + q, c);
    }
  }
  if (problem_.chase_captures)
    for (int q = 0; q < captures; ++q) {
      const int end = phase_end_node(handover_phase(q)), p = pursuer_var(end),
                e = evader_var(end, problem_.order[q]);
      for (int c : {p, p + 1, e, e + 1}) add(separation_row_ + q, c);
    }
}

int Collocation::evader_var(int node, int evader) const {
  return evader_vars_[static_cast<std::size_t>(node)][static_cast<std::size_t>(evader)];
}

int Collocation::phase_end_node(int phase) const {
  return phase_first_node_[static_cast<std::size_t>(phase)] +
         static_cast<int>(meshes_[static_cast<std::size_t>(phase)].size()) - 1;
}

void Collocation::variable_bounds(double* lower, double* upper) const {
  constexpr double kFree = 1e20;  // beyond Ipopt's nlp_upper_bound_inf: no bound
  for (int v = 0; v < variables_; ++v) lower[v] = -kFree, upper[v] = kFree;
  for (int j = 0; j < phases(); ++j) {
    lower[1 + j] = chase_phase(j) ? problem_.min_chase : 0.0;
    upper[1 + j] = problem_.time_limit;
  }
  // Every player stays in the arena (at the nodes).
  const auto box = [&](int var) {
    lower[var] = 0.0, upper[var] = problem_.width;
    lower[var + 1] = 0.0, upper[var + 1] = problem_.height;
  };
  for (std::size_t g = 0; g < pursuer_vars_.size(); ++g) {
    box(pursuer_vars_[g]);
    for (int v : evader_vars_[g])
      if (v >= 0) box(v);
  }  // The game starts where the scenario says.
  const auto fix = [&](int var, const Vec2& x) {
    lower[var] = upper[var] = x(0);
    lower[var + 1] = upper[var + 1] = x(1);
  };
  fix(pursuer_vars_[0], problem_.pursuer_start);
  for (std::size_t i = 0; i < problem_.evader_starts.size(); ++i)
    fix(evader_vars_[0][i], problem_.evader_starts[i]);
}

void Collocation::constraint_bounds(double* lower, double* upper) const {
  for (int r = 0; r < payoff_row_; ++r) lower[r] = upper[r] = 0.0;  // defects, captures
  for (int r = payoff_row_; r < separation_row_; ++r) lower[r] = 0.0, upper[r] = 1e20;
  for (int r = separation_row_; r < constraints_; ++r)
    lower[r] = problem_.min_separation, upper[r] = 1e20;
}

double Collocation::objective(const double* z) const {
  double smooth = 0.0;
  for (const Interval& in : intervals_) {
    const double a = z[in.theta_mid] - z[in.theta0], b = z[in.theta1] - z[in.theta_mid];
    smooth += a * a + b * b;
  }
  double approach = 0.0;
  if (problem_.chase_captures)
    for (int j = 0; j < phases(); ++j)
      if (!chase_phase(j)) approach += z[1 + j];
  return -z[0] + problem_.regularization * smooth + problem_.approach_weight * approach;
}

void Collocation::objective_gradient(const double* z, double* gradient) const {
  for (int v = 0; v < variables_; ++v) gradient[v] = 0.0;
  gradient[0] = -1.0;
  const double w = 2.0 * problem_.regularization;
  for (const Interval& in : intervals_) {
    const double a = z[in.theta_mid] - z[in.theta0], b = z[in.theta1] - z[in.theta_mid];
    gradient[in.theta0] -= w * a;
    gradient[in.theta_mid] += w * (a - b);
    gradient[in.theta1] += w * b;
  }
  if (problem_.chase_captures)
    for (int j = 0; j < phases(); ++j)
      if (!chase_phase(j)) gradient[1 + j] += problem_.approach_weight;
}

void Collocation::constraints(const double* z, double* g) const {
  const double vp = problem_.model.pursuer_speed;
  for (const Interval& in : intervals_) {
    const int p0 = pursuer_var(in.first_node), p1 = pursuer_var(in.first_node + 1);
    const double h = z[1 + in.phase] * in.fraction;
    const Vec2 sum = heading_velocity(vp, z[in.theta0]) +
                     4.0 * heading_velocity(vp, z[in.theta_mid]) +
                     heading_velocity(vp, z[in.theta1]);
    const Vec2 dp = position(z, p1) - position(z, p0) - h / 6.0 * sum;
    g[in.row] = dp(0);
    g[in.row + 1] = dp(1);
    int r = in.row + 2;
    for (std::size_t i = 0; i < problem_.evader_starts.size(); ++i) {
      if (!free_in_phase(static_cast<int>(i), in.phase)) continue;
      const int e0 = evader_var(in.first_node, static_cast<int>(i)),
                e1 = evader_var(in.first_node + 1, static_cast<int>(i));
      const double x[kEvaderLocals] = {
          z[p0], z[p0 + 1], z[p1],        z[p1 + 1],       z[e0],        z[e0 + 1],
          z[e1], z[e1 + 1], z[in.theta0], z[in.theta_mid], z[in.theta1], z[1 + in.phase]};
      const Vec2 de = evader_defect<double>(problem_.model, vp, in.fraction, x,
                                            captured_at_end(in, static_cast<int>(i)));
      g[r] = de(0);
      g[r + 1] = de(1);
      r += 2;
    }
  }
  const double rc = problem_.capture_radius;
  const int captures = static_cast<int>(problem_.order.size());
  for (int q = 0; q < captures; ++q) {
    const int end = phase_end_node(handover_phase(q));
    const Vec2 p = position(z, pursuer_var(end)),
               e = position(z, evader_var(end, problem_.order[q]));
    if (problem_.chase_captures) {
      V2<Ad4> x;
      Ad4 value;
      chase_target(problem_.model, p, e, x, value);
      if (q + 1 < captures) {
        const Vec2 pc = position(z, pursuer_var(phase_end_node(handover_phase(q) + 1)));
        g[capture_row_ + 2 * q] = pc(0) - x(0).value();
        g[capture_row_ + 2 * q + 1] = pc(1) - x(1).value();
      }
      g[payoff_row_ + q] = value.value() - z[0];
      g[separation_row_ + q] = std::sqrt((p - e).squaredNorm() + kTiny);
      continue;
    }
    const Vec2 gap = p - e;
    if (problem_.point_capture) {
      g[capture_row_ + 2 * q] = gap(0);
      g[capture_row_ + 2 * q + 1] = gap(1);
    } else {
      // |p − e| − rc: a unit gradient wherever p ≠ e (the solution has |p − e| = rc > 0),
      // where the squared form's vanishes with rc.
      g[capture_row_ + q] = std::sqrt(gap.squaredNorm() + kTiny) - rc;
    }
    g[payoff_row_ + q] =
        (e - problem_.model.safe_center).norm() - problem_.model.safe_radius - z[0];
  }
}

void Collocation::jacobian_values(const double* z, double* values) const {
  const double vp = problem_.model.pursuer_speed;
  std::size_t at = 0;
  for (const Interval& in : intervals_) {
    const int p0 = pursuer_var(in.first_node), p1 = pursuer_var(in.first_node + 1);
    const double tau = z[1 + in.phase], h = tau * in.fraction;
    const double t0 = z[in.theta0], tm = z[in.theta_mid], t1 = z[in.theta1];
    const Vec2 sum =
        heading_velocity(vp, t0) + 4.0 * heading_velocity(vp, tm) + heading_velocity(vp, t1);
    // d/dθ of (cos θ, sin θ) is (−sin θ, cos θ).
    const double c = h / 6.0 * vp;
    const double dx[8] = {-1,
                          0,
                          1,
                          0,
                          c * std::sin(t0),
                          4 * c * std::sin(tm),
                          c * std::sin(t1),
                          -in.fraction / 6.0 * sum(0)};
    const double dy[8] = {0,
                          -1,
                          0,
                          1,
                          -c * std::cos(t0),
                          -4 * c * std::cos(tm),
                          -c * std::cos(t1),
                          -in.fraction / 6.0 * sum(1)};
    for (double v : dx) values[at++] = v;
    for (double v : dy) values[at++] = v;
    for (std::size_t i = 0; i < problem_.evader_starts.size(); ++i) {
      if (!free_in_phase(static_cast<int>(i), in.phase)) continue;
      const int e0 = evader_var(in.first_node, static_cast<int>(i)),
                e1 = evader_var(in.first_node + 1, static_cast<int>(i));
      const int vars[kEvaderLocals] = {p0,        p0 + 1,       p1,        p1 + 1,
                                       e0,        e0 + 1,       e1,        e1 + 1,
                                       in.theta0, in.theta_mid, in.theta1, 1 + in.phase};
      Ad x[kEvaderLocals];
      for (int l = 0; l < kEvaderLocals; ++l) x[l] = Ad(z[vars[l]], kEvaderLocals, l);
      const V2<Ad> de = evader_defect<Ad>(problem_.model, vp, in.fraction, x,
                                          captured_at_end(in, static_cast<int>(i)));
      for (int axis = 0; axis < 2; ++axis)
        for (int l = 0; l < kEvaderLocals; ++l) values[at++] = de(axis).derivatives()(l);
    }
  }
  const int captures = static_cast<int>(problem_.order.size());
  if (problem_.chase_captures) {
    // In the structure's order: every chase's p_C − X rows, then every payoff row.
    std::vector<Eigen::Matrix<double, 4, 1>> dvalue;
    for (int q = 0; q < captures; ++q) {
      const int end = phase_end_node(handover_phase(q));
      V2<Ad4> x;
      Ad4 value;
      chase_target(problem_.model, position(z, pursuer_var(end)),
                   position(z, evader_var(end, problem_.order[q])), x, value);
      dvalue.push_back(value.derivatives());
      if (q + 1 == captures) break;
      for (int axis = 0; axis < 2; ++axis) {
        values[at++] = 1.0;
        for (int l = 0; l < 4; ++l) values[at++] = -x(axis).derivatives()(l);
      }
    }
    for (int q = 0; q < captures; ++q) {
      for (int l = 0; l < 4; ++l) values[at++] = dvalue[static_cast<std::size_t>(q)](l);
      values[at++] = -1.0;
    }
    for (int q = 0; q < captures; ++q) {
      const int end = phase_end_node(handover_phase(q));
      const Vec2 gap =
          position(z, pursuer_var(end)) - position(z, evader_var(end, problem_.order[q]));
      const Vec2 u = gap / std::sqrt(gap.squaredNorm() + kTiny);
      for (double v : {u(0), u(1), -u(0), -u(1)}) values[at++] = v;
    }
    assert(at == jacobian_rows_.size());
    return;
  }
  for (int q = 0; q < captures; ++q) {
    const int end = phase_end_node(q);
    const Vec2 gap =
        position(z, pursuer_var(end)) - position(z, evader_var(end, problem_.order[q]));
    if (problem_.point_capture) {
      for (double v : {1.0, -1.0, 1.0, -1.0}) values[at++] = v;
      continue;
    }
    const double norm = std::sqrt(gap.squaredNorm() + kTiny);
    values[at++] = gap(0) / norm;
    values[at++] = gap(1) / norm;
    values[at++] = -gap(0) / norm;
    values[at++] = -gap(1) / norm;
  }
  for (int q = 0; q < captures; ++q) {
    const Vec2 e = position(z, evader_var(phase_end_node(q), problem_.order[q]));
    const Vec2 u = (e - problem_.model.safe_center).normalized();
    values[at++] = u(0);
    values[at++] = u(1);
    values[at++] = -1.0;
  }
  assert(at == jacobian_rows_.size());
}

std::vector<double> Collocation::point_from(const std::function<Sample(int, double)>& sample,
                                            const std::vector<double>& durations, double s) const {
  std::vector<double> z(static_cast<std::size_t>(variables_), 0.0);
  z[0] = s;
  for (int j = 0; j < phases(); ++j) z[1 + j] = durations[static_cast<std::size_t>(j)];
  double previous_heading = std::numeric_limits<double>::quiet_NaN();
  const auto unwrap = [&](double theta) {
    if (std::isfinite(previous_heading))
      theta = previous_heading + std::remainder(theta - previous_heading, 2.0 * std::numbers::pi);
    previous_heading = theta;
    return theta;
  };
  for (int j = 0; j < phases(); ++j) {
    const PhaseMesh& mesh = meshes_[j];
    for (std::size_t k = 0; k < mesh.size(); ++k) {
      const Sample at = sample(j, mesh[k]);
      const int node = phase_first_node_[j] + static_cast<int>(k);
      z[pursuer_var(node)] = at.pursuer(0);
      z[pursuer_var(node) + 1] = at.pursuer(1);
      for (std::size_t i = 0; i < at.evaders.size(); ++i) {
        const int v = evader_var(node, static_cast<int>(i));
        if (v < 0) continue;
        z[v] = at.evaders[i](0);
        z[v + 1] = at.evaders[i](1);
      }
      z[node_theta_[j][k]] = unwrap(at.heading);
    }
  }
  // The midpoints' headings, unwrapped against their interval's ends.
  for (const Interval& in : intervals_) {
    const PhaseMesh& mesh = meshes_[static_cast<std::size_t>(in.phase)];
    const std::size_t k = static_cast<std::size_t>(in.first_node - phase_first_node_[in.phase]);
    const Sample mid = sample(in.phase, 0.5 * (mesh[k] + mesh[k + 1]));
    const double ends = 0.5 * (z[in.theta0] + z[in.theta1]);
    z[in.theta_mid] = ends + std::remainder(mid.heading - ends, 2.0 * std::numbers::pi);
  }
  return z;
}

Sample Collocation::sample(const double* z, int phase, double fraction) const {
  const PhaseMesh& mesh = meshes_[static_cast<std::size_t>(phase)];
  std::size_t k = 0;
  while (k + 2 < mesh.size() && fraction > mesh[k + 1]) ++k;
  // Intervals are numbered like the nodes they start from: phase after phase, no gaps.
  const Interval* in =
      &intervals_[static_cast<std::size_t>(phase_first_node_[phase] + static_cast<int>(k))];
  assert(in->phase == phase);
  const double sigma = (fraction - mesh[k]) / (mesh[k + 1] - mesh[k]);
  const double h = z[1 + phase] * in->fraction, vp = problem_.model.pursuer_speed;
  const int n0 = in->first_node, n1 = n0 + 1;
  Sample out;
  const Vec2 p0 = position(z, pursuer_var(n0)), p1 = position(z, pursuer_var(n1));
  out.pursuer = hermite(p0, heading_velocity(vp, z[in->theta0]), p1,
                        heading_velocity(vp, z[in->theta1]), h, sigma);
  out.heading = heading_at(z[in->theta0], z[in->theta_mid], z[in->theta1], sigma);
  out.evaders.resize(problem_.evader_starts.size());
  for (std::size_t i = 0; i < out.evaders.size(); ++i) {
    if (free_in_phase(static_cast<int>(i), phase)) {
      const Vec2 e0 = position(z, evader_var(n0, static_cast<int>(i))),
                 e1 = position(z, evader_var(n1, static_cast<int>(i)));
      if (captured_at_end(*in, static_cast<int>(i))) {
        // The midpoint rule's straight segment: the heading at the capture is not evaluated.
        out.evaders[i] = (1.0 - sigma) * e0 + sigma * e1;
        continue;
      }
      out.evaders[i] = hermite(e0, evader_velocity<double>(problem_.model, p0, e0), e1,
                               evader_velocity<double>(problem_.model, p1, e1), h, sigma);
    } else if (problem_.chase_captures) {
      // Chased straight to X (the pursuer's position at the chase's end), at the pursuer's
      // pace, then held there.
      const int chase = capture_phase_[i] + 1;
      const Vec2 x = position(z, pursuer_var(phase_end_node(chase)));
      if (phase == chase) {
        const Vec2 ea =
            position(z, evader_var(phase_end_node(capture_phase_[i]), static_cast<int>(i)));
        out.evaders[i] = (1.0 - fraction) * ea + fraction * x;
      } else {
        out.evaders[i] = x;
      }
    } else {
      out.evaders[i] =
          position(z, evader_var(phase_end_node(capture_phase_[i]), static_cast<int>(i)));
    }
  }
  return out;
}

std::vector<double> Collocation::durations(const double* z) const {
  return std::vector<double>(z + 1, z + 1 + phases());
}

std::vector<double> Collocation::capture_distances(const double* z) const {
  std::vector<double> out;
  for (std::size_t q = 0; q < problem_.order.size(); ++q) {
    const int end = phase_end_node(handover_phase(static_cast<int>(q)));
    const Vec2 e = position(z, evader_var(end, problem_.order[q]));
    if (problem_.chase_captures) {
      V2<Ad4> x;
      Ad4 value;
      chase_target(problem_.model, position(z, pursuer_var(end)), e, x, value);
      out.push_back(value.value());
      continue;
    }
    out.push_back((e - problem_.model.safe_center).norm() - problem_.model.safe_radius);
  }
  return out;
}

Vec2 Collocation::last_chase_target(const double* z, double& duration) const {
  const int end = phase_end_node(phases() - 1);
  const Vec2 p = position(z, pursuer_var(end)),
             e = position(z, evader_var(end, problem_.order.back()));
  V2<Ad4> x;
  Ad4 value;
  chase_target(problem_.model, p, e, x, value);
  const Vec2 target{x(0).value(), x(1).value()};
  duration = (target - p).norm() / problem_.model.pursuer_speed;
  return target;
}

std::vector<int> Collocation::heading_variables() const {
  std::vector<int> out;
  for (const auto& phase : node_theta_) out.insert(out.end(), phase.begin(), phase.end());
  for (const Interval& in : intervals_) out.push_back(in.theta_mid);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<std::vector<double>> Collocation::interval_errors(const double* z) const {
  std::vector<std::vector<double>> errors(static_cast<std::size_t>(phases()));
  const double vp = problem_.model.pursuer_speed;
  constexpr int kSteps = 32;
  for (const Interval& in : intervals_) {
    const double h = z[1 + in.phase] * in.fraction;
    std::vector<int> free;
    for (std::size_t i = 0; i < problem_.evader_starts.size(); ++i)
      if (free_in_phase(static_cast<int>(i), in.phase)) free.push_back(static_cast<int>(i));
    // State: the pursuer, then each free evader.
    std::vector<Vec2> x{position(z, pursuer_var(in.first_node))};
    for (int i : free) x.push_back(position(z, evader_var(in.first_node, i)));
    // An evader met by the pursuer (a point capture at the interval's end) keeps the heading
    // of its approach: its dominance region there has no direction of its own.
    std::vector<Vec2> held(x.size(), Vec2::Zero());
    const double met = 1e-9 * std::max(problem_.width, problem_.height);
    const auto rate = [&](const std::vector<Vec2>& s, double sigma) {
      std::vector<Vec2> f{
          heading_velocity(vp, heading_at(z[in.theta0], z[in.theta_mid], z[in.theta1], sigma))};
      for (std::size_t q = 1; q < s.size(); ++q) {
        if ((s[q] - s[0]).norm() > met)
          held[q] = evader_velocity<double>(problem_.model, s[0], s[q]);
        f.push_back(held[q]);
      }
      return f;
    };
    const auto plus = [](const std::vector<Vec2>& a, const std::vector<Vec2>& b, double c) {
      std::vector<Vec2> out(a);
      for (std::size_t q = 0; q < a.size(); ++q) out[q] += c * b[q];
      return out;
    };
    const double dt = h / kSteps;
    for (int step = 0; step < kSteps; ++step) {
      const double s0 = static_cast<double>(step) / kSteps, ds = 1.0 / kSteps;
      const auto k1 = rate(x, s0);
      const auto k2 = rate(plus(x, k1, dt / 2), s0 + ds / 2);
      const auto k3 = rate(plus(x, k2, dt / 2), s0 + ds / 2);
      const auto k4 = rate(plus(x, k3, dt), s0 + ds);
      for (std::size_t q = 0; q < x.size(); ++q)
        x[q] += dt / 6.0 * (k1[q] + 2.0 * k2[q] + 2.0 * k3[q] + k4[q]);
    }
    double error = (x[0] - position(z, pursuer_var(in.first_node + 1))).norm();
    for (std::size_t q = 0; q < free.size(); ++q)
      error =
          std::max(error, (x[q + 1] - position(z, evader_var(in.first_node + 1, free[q]))).norm());
    errors[static_cast<std::size_t>(in.phase)].push_back(error);
  }
  return errors;
}

void Collocation::pursuer_path(const double* z, std::vector<double>& times,
                               std::vector<Vec2>& points) const {
  times.clear();
  points.clear();
  double phase_start = 0.0;
  for (int j = 0; j < phases(); ++j) {
    const PhaseMesh& mesh = meshes_[static_cast<std::size_t>(j)];
    const double tau = z[1 + j];
    for (std::size_t k = 0; k < mesh.size(); ++k) {
      if (j == 0 || k > 0) {
        times.push_back(phase_start + tau * mesh[k]);
        points.push_back(position(z, pursuer_var(phase_first_node_[j] + static_cast<int>(k))));
      }
      if (k + 1 < mesh.size()) {
        // Inside the interval; the interval that ends in a capture is sampled ever closer
        // to it, so that a replay handing over to a chase just before the capture hands over
        // where the solution's approach, not the chase's, has brought the pursuer.
        // Eight points per interval: flown as straight chords at full speed, a coarser
        // polyline runs ahead of the solution's timing (a chord is shorter than its arc), and
        // the evaders answer the pursuer's position at each instant.
        std::vector<double> at{0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875};
        if (k + 2 == mesh.size() && !problem_.chase_captures)
          at.insert(at.end(), {0.9, 0.97, 0.99, 0.997, 0.999});
        for (double sigma : at) {
          const double f = mesh[k] + sigma * (mesh[k + 1] - mesh[k]);
          times.push_back(phase_start + tau * f);
          points.push_back(sample(z, j, f).pursuer);
        }
      }
    }
    phase_start += tau;
  }
}

}  // namespace sentinel::optimal_control
