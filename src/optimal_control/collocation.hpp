// The multi-phase game of thesis chapter 5 transcribed by Hermite–Simpson collocation
// (docs/optimal_control.md "Transcription"): phase j ends with the capture of the j-th evader
// of a fixed order (or, in the chase form, each capture but the last is an approach phase and
// a chase phase); the states are every player's position at the mesh nodes, the control is
// the pursuer's heading at the nodes and interval midpoints, and each phase's duration is
// free. Private to the optimal-control module; optimize() is its public face.
#pragma once

#include <functional>
#include <vector>

#include "smooth_model.hpp"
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
  /// The chase form (docs/optimal_control.md "Captures", for r = 0): each capture but the
  /// last is an approach phase with no capture condition, whose end (p_A, e_A) fixes
  /// X = x*(p_A, e_A), then a chase phase in which the pursuer flies straight to X (one
  /// heading for the whole phase, ending at p = X) while the chased evader, no longer a
  /// state, runs to X too; J = the one-on-one value F(p_A, e_A). The last capture is the
  /// one-on-one game from the last chase's end (no approach: F never grows along it), with
  /// J = F there; a single evader has one approach phase. Requires model radius 0.
  bool chase_captures = false;
  /// Chase form: the least distance |p − e| from which a capture is decided (each approach's
  /// end), in the problem's unit of length. At p_A = e_A, x* is undefined (for k = 1 the
  /// bisector of two coincident points may turn freely, and X with it); an approach may end
  /// anywhere along its chase's straight line, so that the bound costs nothing.
  double min_separation = 0.02;
  /// Shortest chase phase (time units).
  double min_chase = 1e-4;
  /// Weight of the approach phases' durations in the objective (chase form): the split
  /// between an approach and its chase is free along the chase's straight line, where
  /// x* stays put; this picks the earliest split and makes the optimum unique.
  double approach_weight = 1e-6;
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
  /// Collocated phases: one per capture, or in the chase form 2n − 2 (approach, chase, …,
  /// the last chase; one approach for n = 1).
  int phases() const { return static_cast<int>(phase_capture_.size()); }
  /// The capture (index into the order) a phase belongs to, and whether it is a chase.
  int phase_capture(int phase) const { return phase_capture_[static_cast<std::size_t>(phase)]; }
  bool chase_phase(int phase) const { return phase_is_chase_[static_cast<std::size_t>(phase)]; }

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
  /// Each capture's distance J (|e − d| − rs at its phase's end; in the chase form the
  /// one-on-one value F at its approach's end), in capture order.
  std::vector<double> capture_distances(const double* z) const;
  /// Chase form: where the last capture's (uncollocated) chase ends, x* at the last phase's
  /// end, and how long it takes.
  Vec2 last_chase_target(const double* z, double& duration) const;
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
  /// Whether `in` is the interval that ends with evader `evader`'s capture (never in the
  /// chase form, whose approaches end before it).
  bool captured_at_end(const Interval& in, int evader) const {
    return !problem_.chase_captures &&
           capture_phase_[static_cast<std::size_t>(evader)] == in.phase &&
           in.first_node + 1 == phase_end_node(in.phase);
  }
  /// The phase whose end node holds the state a capture is decided from: the capture's own
  /// phase; in the chase form its approach (p_A, e_A), or for the last of several captures
  /// the previous chase's end, where the last chase starts.
  int handover_phase(int q) const {
    if (!problem_.chase_captures) return q;
    return q + 1 == static_cast<int>(problem_.order.size()) && q > 0 ? 2 * q - 1 : 2 * q;
  }
  Vec2 position(const double* z, int var) const { return {z[var], z[var + 1]}; }

  Problem problem_;
  std::vector<PhaseMesh> meshes_;
  std::vector<int> capture_phase_;  ///< per evader: the last phase it is a state in
  std::vector<int> phase_capture_;  ///< per phase: its capture's index in the order
  std::vector<bool> phase_is_chase_;
  std::vector<int> phase_first_node_;
  std::vector<int> pursuer_vars_;
  std::vector<std::vector<int>> evader_vars_;  ///< [node][evader], −1 when not a variable
  std::vector<std::vector<int>> node_theta_;   ///< [phase][node in phase]
  std::vector<Interval> intervals_;
  /// Rows per capture condition: p = e (2), |p − e| = rc (1), or in the chase form p = X at
  /// each chase's end (2, none for the last capture).
  int capture_rows() const { return problem_.point_capture || problem_.chase_captures ? 2 : 1; }
  int capture_conditions() const {
    return problem_.chase_captures ? static_cast<int>(problem_.order.size()) - 1
                                   : static_cast<int>(problem_.order.size());
  }
  int variables_ = 0, constraints_ = 0, capture_row_ = 0, payoff_row_ = 0, separation_row_ = 0;
  std::vector<int> jacobian_rows_, jacobian_columns_;
};

}  // namespace sentinel::optimal_control
