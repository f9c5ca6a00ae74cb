// Flying a path (docs/model.md §6): the pursuer flies legs of waypoints, then the one-by-one
// policy; the replayable account of the game that results.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sentinel/simulation.hpp"
#include "sentinel/value.hpp"

namespace sentinel {

struct GameReport {
  Outcome value;  ///< of the finished game (docs/model.md §2 ranking)
  /// Every evader once: those out of the game when the policy starts, by event time, then
  /// the policy's order.
  std::vector<int> order;
  std::vector<CaptureEvent> captures;
  std::vector<int> escapes;
  Trajectory trajectory;  ///< every player at every simulation step
  GameState final_state;
  /// Whether the policy's order is proven the best one for the state where the policy starts
  /// (ValueResult::exact of the V that chose it); empty when the caller gave the order.
  std::optional<bool> exact;
};

/// Plays the game (docs/model.md §2, §4): the pursuer flies `waypoints` at full speed, then
/// captures the evaders one by one in `order` (a permutation of all evader indices; evaders no
/// longer free at their turn are skipped), or in the best order V finds when `order` is empty.
/// Throws InputError when `order` is not a permutation of 0..n-1.
GameReport play(const Scenario& scenario, const std::vector<Vec2>& waypoints,
                const std::vector<int>& order = {});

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

/// What every method produces, whichever made it (the tree planner, the collocation solver):
/// the pursuer's open-loop path as legs, and the exact model's replay of it, `report` ==
/// play_legs(scenario, legs, report.order). `sentinel simulate`, `plot` and the viewer read
/// it from the JSON of any of them (docs/json.md).
struct Solution {
  /// "tree", "collocation", or "policy" (the one-by-one policy from the start, when no
  /// method produced a path).
  std::string method;
  std::vector<PursuerLeg> legs;
  GameReport report;
};

/// The solution's path flown again: play_legs(scenario, solution.legs, solution.report.order).
GameReport replay(const Scenario& scenario, const Solution& solution);

/// play() of a path in legs: each leg flown (and its chase run) in turn, then the one-by-one
/// policy. One leg without a chase is play(scenario, waypoints, order), bit for bit.
GameReport play_legs(const Scenario& scenario, const std::vector<PursuerLeg>& legs,
                     const std::vector<int>& order);
/// play_legs against evaders that may deviate from the model: `policies[i]`, when set, steers
/// evader i (Simulator::set_evader_policies); the pursuer's path and policy are unchanged, and
/// an order left empty is still V's, the model's.
GameReport play_legs(const Scenario& scenario, const std::vector<PursuerLeg>& legs,
                     const std::vector<int>& order, const std::vector<EvaderPolicy*>& policies);

/// What `sentinel simulate` flies: play_legs with the evaders of `assignments` steered by their
/// policies (validated against `scenario` first; InputError naming the assignment's field),
/// each one's randomness drawn from `seed` + its evader index. The CLI and the Python module
/// both call it, so that they replay the same game.
GameReport simulate_legs(const Scenario& scenario, const std::vector<PursuerLeg>& legs,
                         const std::vector<int>& order,
                         const std::vector<EvaderPolicyAssignment>& assignments = {},
                         std::uint64_t seed = 1);

class FiniteCheck;
/// Throws NumericalError (asserts without NDEBUG) naming the first number of `report` that is
/// NaN or infinite (only an outcome's distance may be +∞: no capture), docs/numerics.md. play,
/// play_legs and replay check their reports with it before returning.
void check_finite(const FiniteCheck& check, const Trajectory& trajectory);
/// Each capture's time, point and distance, named "captures[j].…".
void check_finite(const FiniteCheck& check, const std::vector<CaptureEvent>& captures);
void check_finite(const FiniteCheck& check, const GameReport& report);
void check_finite(const FiniteCheck& check, const std::vector<PursuerLeg>& legs);

/// Checks that `order` lists every evader index exactly once; `field` names it in messages.
void validate_order(const std::vector<int>& order, std::size_t evader_count,
                    const std::string& field);

/// Why an escaped evader is out of the game: it reached the safe house, or it was still free
/// when the time limit ended the game (docs/model.md §2 counts both as escapes).
enum class EscapeReason { safe_house, time_limit };
EscapeReason escape_reason(const Scenario& scenario, const EvaderState& evader);

/// What a user should know about a result: the scenario's warnings (validate()) and every
/// knife-edge capture. The CLI prints them on stderr; the JSON carries them as "warnings".
std::vector<std::string> report_warnings(const Scenario& scenario, const GameReport& report);

}  // namespace sentinel
