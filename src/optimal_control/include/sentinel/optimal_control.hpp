// The optimal-control benchmark and plan polishing (thesis chapter 5, docs/optimal_control.md):
// the game for a fixed capture order as a multi-phase optimal-control problem, transcribed by
// Hermite–Simpson collocation and solved with Ipopt, from a Sentinel plan or a naive guess.
// Every solution is re-simulated with the exact model, and that outcome is what is reported.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sentinel/flight.hpp"
#include "sentinel/planner.hpp"
#include "sentinel/scenario.hpp"

namespace sentinel {

/// Where the solver starts: from a tree plan (its order and trajectory; polishing), or from
/// the straight one-by-one chase in each order tried (the one-by-one policy's trajectory: a
/// naive guess, with which a local optimum like the thesis' Fig. 5.6b can be met).
enum class InitialGuess { plan, straight };

/// Every setting of `optimize`, defaulted and documented here; `validate()` names the field,
/// its value and the rule of a bad one.
struct OptimizeSettings {
  InitialGuess init = InitialGuess::plan;
  /// The planner that makes the plan (`init == plan`), and whose value the result never
  /// falls below.
  PlannerSettings planner;
  /// ζ: sharpness of the sigmoid that smooths the evader's switch between "run to x*" and
  /// "run to the safe house" (thesis eq. 5.3), applied to the one-on-one value F measured in
  /// arena scales L (the arena's longer side): the switch is about L/ζ wide, 1 cm on a 5 m
  /// arena by default. Larger is closer to the exact model and harder to solve. > 0.
  double sharpness = 500.0;
  /// Collocation intervals per phase on the first mesh; refinement bisects the intervals
  /// whose error exceeds `mesh_tolerance`. 2 to 1000.
  std::size_t intervals = 10;
  /// Largest transcription error allowed in any interval (the distance between the
  /// collocated state and the smoothed dynamics integrated across the interval), in arena
  /// scales L: 2e-7 is 1 µm on a 5 m arena, 0.4 mm on a 2 km one. > 0.
  double mesh_tolerance = 2e-7;
  /// Mesh refinement passes after the first solve (0: the first mesh only). At most 20.
  std::size_t max_refinements = 4;
  /// Ipopt's iteration limit per solve (≥ 1) and its convergence tolerance (> 0).
  std::size_t max_iterations = 3000;
  double tolerance = 1e-8;
  /// Every capture order is solved when the evaders are at most this many; beyond, only the
  /// plan's order and V's (1 to 5: 5! = 120 solves).
  std::size_t all_orders_up_to = 3;
  /// Weight of the heading's smoothness (sum of squared changes between collocation points,
  /// rad²) subtracted from the objective: it makes the optimum unique where the payoff does
  /// not care (a phase that does not decide min J). ≥ 0.
  double regularization = 1e-6;
  /// Seconds the whole optimisation may take, the starting plan and every solve included (0:
  /// no limit): when it is spent, the solve under way stops at its best feasible iterate and
  /// the best result so far is reported, termination time_budget. ≥ 0.
  double time_budget = 0.0;

  void validate() const;
};

/// One collocation solve: a capture order from a guess.
struct CollocationSolve {
  std::vector<int> order;
  InitialGuess guess = InitialGuess::straight;
  /// Ipopt's verdict ("solved", "acceptable", "iteration limit", "infeasible", ...), its
  /// iterations (all passes) and the wall time of all passes and replays.
  std::string status;
  std::size_t iterations = 0;
  double seconds = 0.0;
  /// The NLP's own value: s = min J over its captures (smoothed model).
  double objective = 0.0;
  /// The largest interval error of the final mesh (metres) and its intervals per phase.
  double collocation_error = 0.0;
  std::vector<std::size_t> mesh;
  /// The exact model's outcome of the solution's pursuer path (the re-simulation): what
  /// counts. Empty when the solver produced no usable path.
  std::optional<Outcome> replayed;
  /// The replayed path: legs of waypoints, each maybe ending in a chase (a point capture made
  /// certain).
  std::vector<PursuerLeg> legs;
};

/// What `optimize` reports: the best re-simulated solution (or the plan it started from).
struct OptimizeResult {
  OptimizeSettings settings;
  /// The reported path and its flight in the exact model: method "collocation" for a solve's
  /// path, "tree" when the plan was kept, "policy" when no method gave a path; its stats are
  /// the whole call's.
  Result result;
  std::vector<CollocationSolve> solves;  ///< every order tried
  /// The solve reported (index into `solves`), or −1 when none beat the plan it started
  /// from (`init == plan`): the plan's own path is reported, and `kept_plan` says so.
  int best_solve = -1;
  bool kept_plan = false;
  /// The starting plan's replayed value and its planning time (`init == plan`).
  std::optional<Outcome> plan_value;
  double plan_seconds = 0.0;
  std::vector<Vec2> plan_waypoints;
  /// The best solve's collocated trajectory (smoothed model), for drawing beside the replay.
  Trajectory collocation;
};

class FiniteCheck;
/// Throws NumericalError (asserts without NDEBUG) naming the first number of `result` that is
/// NaN or infinite where it must be finite (docs/numerics.md); optimize checks its result.
void check_finite(const FiniteCheck& check, const OptimizeResult& result);

/// Where a run of the optimiser is, for a progress line: growing its starting plan (`nodes` of
/// the plan's node limit), then solving the capture orders (`done` of `total`), with the best
/// replayed outcome so far.
struct OptimizeProgress {
  enum class Phase { plan, orders } phase = Phase::plan;
  std::size_t done = 0, total = 0;
  std::optional<Outcome> best;
};
using OptimizeProgressCallback = std::function<void(const OptimizeProgress&)>;

/// The collocation optimiser as a Planner (docs/optimal_control.md): setup() checks the
/// scenario and the settings; solve(stop) makes the starting plan (init == plan) and solves the
/// capture orders one after the other until `stop` holds (a deadline and cancel flags end the
/// Ipopt solve under way at its best feasible iterate) — called again, it goes on with the
/// orders left; result() is the best replayed path so far, never worse than the starting plan.
class CollocationOptimizer final : public Planner {
 public:
  CollocationOptimizer(const Scenario& scenario, const OptimizeSettings& settings);
  ~CollocationOptimizer() override;
  CollocationOptimizer(const CollocationOptimizer&) = delete;
  CollocationOptimizer& operator=(const CollocationOptimizer&) = delete;

  void setup() override;
  Stats solve(const StopCondition& stop) override;
  /// Told where solve() is: during the plan, and after each capture order.
  void set_progress(OptimizeProgressCallback progress);
  Result result() const override;
  void clear() override;
  std::string method() const override { return "collocation"; }
  /// What optimize() reports: the result, the starting plan, every solve, the collocation.
  OptimizeResult report() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// Solves the game (docs/optimal_control.md): setup, then solve until every order is solved,
/// settings.time_budget is spent or `stop` holds. Throws InputError for an invalid scenario or
/// settings; NumericalError if its result would hold a NaN (docs/numerics.md).
OptimizeResult optimize(const Scenario& scenario, const OptimizeSettings& settings,
                        const StopCondition& stop = {},
                        const OptimizeProgressCallback& progress = {});

/// One scenario of `sentinel compare`: the tree planner against the collocation from its plan
/// (polishing) and from the straight chase (the thesis' GPOPS check, chapter 5).
struct Comparison {
  std::string scenario;  ///< as the user named it
  OptimizeResult from_plan, from_straight;
};
/// b − a in metres when both outcomes capture everyone (else nothing): a comparison's gaps.
std::optional<double> capture_gap(const Outcome& a, const Outcome& b);
/// `sentinel compare --json` (kind "comparison", docs/json.md): per scenario the plan's value
/// and time, both solves' values and times, the polish gain and plan − straight.
nlohmann::json comparison_to_json(const std::vector<Comparison>& rows,
                                  const OptimizeSettings& settings);

/// "plan" or "straight".
inline const char* initial_guess_name(InitialGuess guess) {
  return guess == InitialGuess::plan ? "plan" : "straight";
}

/// An optimize() result as JSON, kind "optimization" (docs/json.md): the members every result
/// has (the replayed game, its "method", "legs" and "waypoints") and "optimization": settings,
/// the starting plan, every solve and the collocated trajectory.
nlohmann::json optimization_to_json(const Scenario& scenario, const OptimizeResult& result);

}  // namespace sentinel
