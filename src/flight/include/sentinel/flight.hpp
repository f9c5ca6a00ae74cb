// Flying a path (docs/model.md §6), the one way every part of Sentinel does it: the pursuer
// flies legs of waypoints (at full speed or on a schedule, each maybe ending in a one-on-one
// chase), then captures the evaders one by one in an order. Plan replay, the optimiser's honest
// value, `sentinel simulate`, maps and the closed loop's guidance all follow the same program
// (PursuitProgram); `fly` flies it in the exact model.
//
// Also here: what every method produces (Result) and the interface a planning method
// implements (Planner), so that a new method drops in beside the tree planner and the
// collocation optimiser.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "sentinel/evader_policy.hpp"
#include "sentinel/simulation.hpp"
#include "sentinel/stop_condition.hpp"
#include "sentinel/value.hpp"

namespace sentinel {

/// A stretch of a pursuer's open-loop path: fly `waypoints` at full speed — or, when `times`
/// is given, as a timed trajectory — then, when `chase` names an evader, pursue it one-on-one
/// (the minimax pursuit) until it is no longer free. The chase makes a capture certain where
/// flying cannot: with r = 0 an open-loop capture is a coincidence (docs/model.md §2), so a
/// path that captures evaders along the way and then flies on is written as legs.
struct PursuerLeg {
  PursuerLeg() = default;
  PursuerLeg(std::vector<Vec2> waypoints_, int chase_ = -1, std::vector<double> times_ = {})
      : waypoints(std::move(waypoints_)), chase(chase_), times(std::move(times_)) {}

  std::vector<Vec2> waypoints;
  /// A vehicle's leg (docs/model.md §7): one heading per waypoint (rad), each reached as a
  /// pose by the shortest Dubins path from the one before. Empty for a point pursuer.
  std::vector<double> headings;
  int chase = -1;
  /// Empty: the waypoints are flown at full speed. Otherwise one time per waypoint, seconds
  /// after the leg starts, increasing from > 0: the pursuer is at waypoints[k] at times[k],
  /// moving straight and evenly in between (from where the leg starts before the first), at
  /// no more than vP. A solver's path flown on its own schedule, not only along its shape.
  std::vector<double> times;
};

/// Every leg's waypoints, one after the other (what a figure marks and the JSON lists as a
/// path's "waypoints").
std::vector<Vec2> all_waypoints(const std::vector<PursuerLeg>& legs);

/// What the pursuer is told to do: its legs, then the one-by-one policy in `order` (every
/// evader index once; evaders no longer free at their turn are skipped), or in V's best order
/// at the end of the legs when `order` is empty.
struct PursuerPath {
  PursuerPath() = default;
  PursuerPath(std::vector<PursuerLeg> legs_, std::vector<int> order_ = {})
      : legs(std::move(legs_)), order(std::move(order_)) {}
  /// One leg of waypoints flown at full speed, without a chase.
  PursuerPath(std::vector<Vec2> waypoints, std::vector<int> order_ = {})
      : legs{PursuerLeg(std::move(waypoints))}, order(std::move(order_)) {}

  std::vector<PursuerLeg> legs;
  std::vector<int> order;
};

/// The program a path stands for, step by step: each leg's waypoints (timed or not), its
/// chase, then one chase per evader of the order. The simulator's driver (fly) and a vehicle's
/// guidance (the closed loop) follow the same steps by the same rules: a chase step is passed
/// over once its evader is out of the game or can escape (the one-by-one policy abandons it).
class PursuitProgram {
 public:
  struct Step {
    enum class Kind { waypoint, chase };
    Kind kind = Kind::waypoint;
    Vec2 point{0.0, 0.0};  ///< waypoint: where to fly
    /// waypoint of a timed leg: when to be there, seconds after the leg starts; else NaN.
    double time = std::numeric_limits<double>::quiet_NaN();
    /// waypoint of a vehicle's leg: the heading to arrive with (a pose); else NaN.
    double heading = std::numeric_limits<double>::quiet_NaN();
    int evader = -1;      ///< chase: whom to pursue
    std::size_t leg = 0;  ///< the leg it belongs to (legs.size(): the final policy)
    bool timed() const { return !std::isnan(time); }
  };

  PursuitProgram() = default;
  /// The legs' steps, then a chase per evader of `order` (none when it is empty).
  PursuitProgram(const std::vector<PursuerLeg>& legs, const std::vector<int>& order);
  /// Appends the one-by-one policy's chases in `order`.
  void append_policy(const std::vector<int>& order);

  const std::vector<Step>& steps() const { return steps_; }
  std::size_t size() const { return steps_.size(); }
  const Step& operator[](std::size_t k) const { return steps_[k]; }
  /// Whether step k is a chase to pass over: its evader is no longer free, or it can escape.
  static bool passed_over(const Step& step, bool evader_free, bool evader_escaping) {
    return step.kind == Step::Kind::chase && (!evader_free || evader_escaping);
  }
  /// The waypoints from step `from` up to the first chase: what is still to fly of the path,
  /// for a replan's warm start (TreePlanner::warm_start).
  std::vector<Vec2> waypoints_ahead(std::size_t from) const;

 private:
  std::vector<Step> steps_;
};

/// What flying a path gives: the game played to its end, in the exact model.
struct Flight {
  Outcome value;  ///< of the finished game (docs/model.md §2 ranking)
  /// Whether the policy's order is proven the best one for the state where the policy starts
  /// (ValueResult::exact of the V that chose it); empty when the order was given.
  std::optional<bool> exact;
  /// The chase order: every evader once, those out of the game when the policy starts by event
  /// time, then the policy's order (what a replay follows; capture_order() is who was caught
  /// when).
  std::vector<int> order;
  std::vector<CaptureEvent> captures;      ///< by time
  std::vector<EscapeEvent> escape_events;  ///< by time
  Trajectory trajectory;                   ///< every player at every simulation step
  GameState final_state;

  /// The evaders that escaped, by the time they did.
  std::vector<int> escaped() const {
    std::vector<int> out;
    for (const EscapeEvent& e : escape_events) out.push_back(e.evader);
    return out;
  }
};

/// The evaders in the order they left the game (captures and escapes by time, then index);
/// those still free at the end last. `order` is the chase order instead (what a replay follows).
std::vector<int> capture_order(const Flight& flight);

/// How to fly: evaders that deviate from the model (docs/closed-loop.md "Evaders that
/// deviate"), their randomness drawn from `seed` (each evader's own stream, evader_seed).
struct FlightOptions {
  std::vector<EvaderPolicyAssignment> evader_policies;
  std::uint64_t seed = 1;
  /// Policies of your own (an EvaderPolicy of any kind): entry i, when set, steers evader i in
  /// place of its evader_policies entry. They must outlive the call.
  std::vector<EvaderPolicy*> policies;
  /// Record the trajectory (a map cell needs only the outcome).
  bool record = true;
};

/// Flies `path` in `scenario` (docs/model.md §2, §6): every leg, then the one-by-one policy.
/// Throws InputError when the order is not a permutation of 0..n-1, a chase names no evader,
/// a timed leg is malformed or too fast, or an evader policy is invalid.
Flight fly(const Scenario& scenario, const PursuerPath& path = {},
           const FlightOptions& options = {});

/// Why an escaped evader is out of the game: it reached the safe house, or it was still free
/// when the time limit ended the game (docs/model.md §2 counts both as escapes).
EscapeReason escape_reason(const Scenario& scenario, const EvaderState& evader);

/// Checks that `order` lists every evader index exactly once; `field` names it in messages.
void validate_order(const std::vector<int>& order, std::size_t evader_count,
                    const std::string& field);

/// How a method's run went (Ceres' Solver::Summary idea): why it ended, in a code and in
/// words, its wall time and its iterations (tree nodes, solver iterations, control periods).
struct Stats {
  Termination termination = Termination::completed;
  std::string message = "completed";
  double seconds = 0.0;
  std::size_t iterations = 0;
  /// Whether `seconds` was measured: false for a flight alone (`sentinel value`, `simulate`),
  /// whose documents stay deterministic, byte for byte.
  bool timed = true;
};

/// What every method produces, whichever made it (the tree planner, the collocation optimiser,
/// a path read from a file, the closed loop, a map cell): the pursuer's path as legs, and the
/// flight of it (for the closed loop, the game as flown), with how the run went. For every
/// method but the closed loop, `flight` == fly(scenario, {legs, flight.order}).
struct Result {
  /// "tree", "collocation", "policy" (the one-by-one policy from the start, when no method
  /// gave a path), "file" (a path read from a file).
  std::string method = "policy";
  std::vector<PursuerLeg> legs;
  Flight flight;
  Stats stats;

  const std::vector<int>& order() const { return flight.order; }
  const Outcome& value() const { return flight.value; }
  /// The path to fly again: the legs, then the order flown.
  PursuerPath path() const { return {legs, flight.order}; }
};

/// A method that plans a pursuit (OMPL's base::Planner idea): set up once, solve until a stop
/// condition holds (again and again, resuming), read the best result so far, clear to start
/// over. The tree planner and the collocation optimiser implement it.
class Planner {
 public:
  virtual ~Planner() = default;
  /// Prepares the first solve (the tree's root, the optimiser's starting plan).
  virtual void setup() = 0;
  /// Works until `stop` holds or the method has nothing left to do; returns how it went.
  virtual Stats solve(const StopCondition& stop) = 0;
  /// The best result so far: its path, flown in the exact model.
  virtual Result result() const = 0;
  /// Forgets everything solved (setup() again before solving).
  virtual void clear() = 0;
  /// The method's name, as Result::method spells it.
  virtual std::string method() const = 0;
};

/// `sentinel value`: the one-by-one policy from the start, in V's best order (method "policy",
/// no legs), untimed (Stats::timed).
Result policy_result(const Scenario& scenario);
/// `sentinel simulate`: `path` flown with `options`, as a result of `method` (the method that
/// made the path, or "file" for one written by hand), untimed.
Result flown_result(const Scenario& scenario, const std::string& method, const PursuerPath& path,
                    const FlightOptions& options = {});

/// What a user should know about a flight: the scenario's warnings (validate()) and every
/// knife-edge capture. The CLI prints them on stderr; the JSON carries them as "warnings".
std::vector<std::string> flight_warnings(const Scenario& scenario, const Flight& flight);
/// How many evaders were still free when the time limit ended the flight (counted as escapes).
int evaders_free_at_time_limit(const Flight& flight);
/// One warning per evader still free when the time limit ended the flight (it counts as
/// escaped, but the game did not end): part of flight_warnings.
std::vector<std::string> time_limit_warnings(const Scenario& scenario, const Flight& flight);

class FiniteCheck;
/// Throws NumericalError (asserts without NDEBUG) naming the first number of `flight` that is
/// NaN or infinite (only an outcome's distance may be +∞: no capture), docs/numerics.md. fly
/// checks its flights with it before returning.
void check_finite(const FiniteCheck& check, const Trajectory& trajectory);
/// Each capture's time, point and distance, named "captures[j].…".
void check_finite(const FiniteCheck& check, const std::vector<CaptureEvent>& captures);
void check_finite(const FiniteCheck& check, const Flight& flight);
void check_finite(const FiniteCheck& check, const std::vector<PursuerLeg>& legs);

}  // namespace sentinel
