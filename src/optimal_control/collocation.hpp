// The multi-phase game of thesis chapter 5 transcribed by Hermite–Simpson collocation
// (docs/optimal_control.md "Transcription"): phase j ends with the capture of the j-th evader
// of a fixed order; the states are every player's position at the mesh nodes, the control is
// the pursuer's heading at the nodes and interval midpoints, and each phase's duration is
// free. Private to the optimal-control module; optimize() is its public face.
#pragma once

#include <functional>
#include <vector>

#include "optimal_control/smooth_model.hpp"
#include "sentinel/geometry.hpp"

namespace sentinel::optimal_control {

/// One phase's mesh: its interval boundaries as fractions of the phase's duration,
/// 0 = t0 < t1 < … < tM = 1.
using PhaseMesh = std::vector<double>;

struct Problem {
  SmoothModel model;
  double width = 5.0, height = 5.0;  ///< the arena [0, W] × [0, H]
  Vec2 pursuer_start{0.0, 0.0};
  std::vector<Vec2> evader_starts;
  std::vector<int> order;  ///< the capture order: every evader once
  /// Capture when |p − e| reaches it (> 0), or, with `point_capture`, when p = e (two
  /// equations, well conditioned where the one of a tiny circle is not).
  double capture_radius = 0.0;
  bool point_capture = false;
  double time_limit = 200.0;     ///< upper bound of every phase's duration
  double regularization = 1e-6;  ///< weight of the heading's smoothness in the objective
};

/// Every player's position (and the heading) at one instant of one phase, for guesses and
/// for moving a solution onto another mesh.
struct Sample {
  Vec2 pursuer;
  std::vector<Vec2> evaders;  ///< all of them, captured ones included
  double heading = 0.0;
};

class Collocation {
 public:
  Collocation(const Problem& problem, std::vector<PhaseMesh> meshes);

  const Problem& problem() const { return problem_; }
  const std::vector<PhaseMesh>& meshes() const { return meshes_; }
  int variable_count() const { return variables_; }
  int constraint_count() const { return constraints_; }
  int jacobian_nonzeros() const { return static_cast<int>(jacobian_rows_.size()); }
  int phases() const { return static_cast<int>(problem_.order.size()); }

  void variable_bounds(double* lower, double* upper) const;
  void constraint_bounds(double* lower, double* upper) const;

  /// Minimised: −s plus the heading regularisation.
  double objective(const double* z) const;
  void objective_gradient(const double* z, double* gradient) const;
  void constraints(const double* z, double* g) const;
  /// The Jacobian's sparsity, as (row, column) pairs in the order `jacobian_values` fills.
  const std::vector<int>& jacobian_rows() const { return jacobian_rows_; }
  const std::vector<int>& jacobian_columns() const { return jacobian_columns_; }
  void jacobian_values(const double* z, double* values) const;

  /// A point of the NLP from samples: `sample(phase, fraction)` for each node and midpoint,
  /// with the phases' durations and s. Headings are unwrapped along each phase.
  std::vector<double> point_from(const std::function<Sample(int, double)>& sample,
                                 const std::vector<double>& durations, double s) const;
  /// The solution `z` at a fraction of a phase: Hermite cubic states, quadratic heading.
  Sample sample(const double* z, int phase, double fraction) const;

  double payoff(const double* z) const { return z[0]; }
  std::vector<double> durations(const double* z) const;
  /// Each capture's distance J (|e − d| − rs at its phase's end), in capture order.
  std::vector<double> capture_distances(const double* z) const;
  /// Per phase and interval, the largest distance between the node state the collocation
  /// holds at the interval's end and the smoothed dynamics integrated across it (RK4, the
  /// heading interpolated as the collocation does): the transcription's error, in the
  /// problem's unit of length.
  std::vector<std::vector<double>> interval_errors(const double* z) const;
  /// The pursuer's path through every node and interval midpoint (and, in each phase's last
  /// interval, points ever closer to its capture), with their times.
  void pursuer_path(const double* z, std::vector<double>& times, std::vector<Vec2>& points) const;
  /// The variables that hold headings (at nodes and interval midpoints), each once.
  std::vector<int> heading_variables() const;

 private:
  struct Interval {
    int phase, first_node;  ///< global node index of its start
    double fraction;        ///< its length as a fraction of the phase's duration
    int theta0, theta_mid, theta1;
    int row;  ///< first constraint row (pursuer defect, then each free evader's)
  };
  int pursuer_var(int node) const { return pursuer_vars_[static_cast<std::size_t>(node)]; }
  int evader_var(int node, int evader) const;
  /// Whether evader i is free (a state variable) during phase j.
  bool free_in_phase(int evader, int phase) const { return capture_phase_[evader] >= phase; }
  int phase_end_node(int phase) const;
  /// Whether `in` is the interval that ends with evader `evader`'s capture.
  bool captured_at_end(const Interval& in, int evader) const {
    return problem_.order[static_cast<std::size_t>(in.phase)] == evader &&
           in.first_node + 1 == phase_end_node(in.phase);
  }
  Vec2 position(const double* z, int var) const { return {z[var], z[var + 1]}; }

  Problem problem_;
  std::vector<PhaseMesh> meshes_;
  std::vector<int> capture_phase_;  ///< per evader: the phase its capture ends
  std::vector<int> phase_first_node_;
  std::vector<int> pursuer_vars_;
  std::vector<std::vector<int>> evader_vars_;  ///< [node][evader], −1 when not a variable
  std::vector<std::vector<int>> node_theta_;   ///< [phase][node in phase]
  std::vector<Interval> intervals_;
  int capture_rows() const { return problem_.point_capture ? 2 : 1; }
  int variables_ = 0, constraints_ = 0, capture_row_ = 0, payoff_row_ = 0;
  std::vector<int> jacobian_rows_, jacobian_columns_;
};

}  // namespace sentinel::optimal_control
