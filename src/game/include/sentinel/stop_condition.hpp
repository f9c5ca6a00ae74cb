// When a long computation stops (OMPL's PlannerTerminationCondition idea): a node or iteration
// count, its own running time, an absolute deadline, a value it has reached, cancel flags and
// user predicates, composed with || and &&. Every method that can run long takes one — the
// tree planner, replanning, the optimiser, maps, closed-loop trials, sweeps — and reports which
// part of it ended the run as its Termination (docs/architecture.md "Stopping").
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "sentinel/game_state.hpp"

namespace sentinel {

/// How far a computation has come, as a stop condition judges it.
struct Effort {
  /// Units of work done: tree nodes, solver iterations, map cells, trials, cases.
  std::size_t iterations = 0;
  /// The computation's own running time, seconds (cumulative over resumed runs).
  double seconds = 0.0;
  /// The best outcome found so far, when the computation ranks one.
  std::optional<Outcome> best;
  /// The instant deadlines are judged at (none: now). A computation that stops starting work a
  /// grace period before its deadline judges them that much later.
  std::optional<std::chrono::steady_clock::time_point> now;
};

/// Why a computation ended (Ceres' Solver::Summary::termination_type idea).
enum class Termination {
  completed,           ///< it ran to its natural end (every order, cell, trial or case)
  node_limit,          ///< StopCondition::nodes
  time_budget,         ///< StopCondition::seconds or ::deadline
  value_reached,       ///< StopCondition::value_at_least
  cancelled,           ///< a cancel flag was set (Ctrl-C, another thread, a callback)
  stopped,             ///< a user predicate (StopCondition::when) asked to stop
  game_over_at_start,  ///< nothing to compute: no evader is free at the start
};
/// "completed", "node_limit", "time_budget", "value_reached", "cancelled", "stopped",
/// "game_over_at_start": the names the JSON writes (docs/json.md "stats").
const char* termination_name(Termination termination);

class StopCondition {
 public:
  using Clock = std::chrono::steady_clock;

  /// Never stops by itself: a computation under it runs to its natural end.
  StopCondition();

  /// Once `count` iterations are done (tree nodes for the planner). 0: never.
  static StopCondition nodes(std::size_t count);
  /// Once the computation has run `budget` seconds (its own clock, Effort::seconds). 0: never.
  static StopCondition seconds(double budget);
  /// At the instant `when` (an absolute time on the steady clock): a budget shared by nested
  /// computations, which each measure their own time from a different start.
  static StopCondition deadline(Clock::time_point when);
  /// Once the best outcome has no escape and its closest capture is at least `distance`
  /// metres from the safe house ("stop once every evader is caught at least X m out").
  static StopCondition value_at_least(double distance);
  /// Once `flag` is set (by a signal handler, another thread, a progress callback). The flag
  /// must outlive every condition made from it.
  static StopCondition cancelled(const std::atomic<bool>& flag);
  /// Once `predicate` returns true. It is called as often as the computation checks (once per
  /// tree node, per solver iteration, per map cell...), possibly from several threads at
  /// once: it must be cheap and thread-safe. `name` says what it is in messages.
  static StopCondition when(std::function<bool(const Effort&)> predicate, std::string name);

  /// Stops when either does.
  friend StopCondition operator||(const StopCondition& a, const StopCondition& b);
  /// Stops when both do.
  friend StopCondition operator&&(const StopCondition& a, const StopCondition& b);

  /// Whether the computation should stop now.
  bool reached(const Effort& effort) const;
  /// Which part stops it at `effort` (the first that holds, left to right; of `a && b`, which
  /// holds only when both do, the part of `b` that holds: the guard goes left, as in
  /// `nodes(100) && cancelled(newer_plan)`); `completed` when none does.
  Termination termination(const Effort& effort) const;
  /// The same in words: "node limit reached (300 >= 300)", "time budget spent (2 s)" (also for
  /// a deadline external() made of a budget), "deadline reached", "cancelled", "value reached
  /// (0.6 m >= 0.5 m, no escape)", "stopped (NAME)" for a predicate, or "running".
  std::string describe(const Effort& effort) const;

  /// The running time after which the condition holds whatever else happens (the shortest
  /// `seconds` of an || chain): what a computation's inner searches may treat as their own
  /// deadline. None when time alone never stops it.
  std::optional<double> time_limit() const;
  /// The same for absolute deadlines.
  std::optional<Clock::time_point> deadline_limit() const;
  /// The smallest node count that stops it whatever else happens (none: no such count).
  std::optional<std::size_t> node_limit() const;
  /// Whether some cancel flag that stops it on its own (in an || chain) is set now.
  bool cancel_requested() const;

  /// What a nested computation must honour of this condition: its deadlines, cancel flags and
  /// predicates, without the limits that count this computation's own work (nodes, seconds,
  /// value), which mean nothing to the inner one. Relative `seconds` budgets are turned into
  /// deadlines from `start` first, so that the inner computation ends when this one must. An
  /// `a && b` half of which counts only this computation's work is dropped whole: the inner
  /// computation cannot judge that half, and this one still checks it between its parts.
  StopCondition external(Clock::time_point start) const;

  /// Whether the condition can ever hold (false for the default, never-stopping one).
  bool can_stop() const;

  struct Node;  ///< the expression tree (stop_condition.cpp)

 private:
  explicit StopCondition(std::shared_ptr<const Node> node) : node_(std::move(node)) {}
  std::shared_ptr<const Node> node_;  // null: never
};

/// Seconds since `start` on the steady clock.
double seconds_since(StopCondition::Clock::time_point start);

}  // namespace sentinel
