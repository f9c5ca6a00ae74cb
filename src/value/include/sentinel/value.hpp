// The value of a state (docs/model.md §5, thesis §4.2–4.3.3): the outcome of the one-by-one policy
// πS, best over every capture order.
#pragma once

#include <chrono>
#include <cstddef>
#include <optional>
#include <vector>

#include "sentinel/game_state.hpp"

namespace sentinel {

struct ValueResult {
  Outcome outcome;
  /// The best order: the evaders chased, in order, then the other evaders free in the state
  /// (those that could no longer be caught when their turn came) by ascending index.
  /// Among orders with equal outcomes the lexicographically smallest is reported.
  std::vector<int> order;
  std::size_t orders_evaluated = 0;  ///< leaves of the order search that were simulated to the end
  /// True when the search covered every order (up to branches its admissible bound proved
  /// could not win): `outcome` is then V exactly. False when a deadline or the anytime
  /// budget stopped it first; `outcome` is then the best order found.
  bool exact = true;
};

/// How far the order search may go (docs/model.md, "When V is exact").
struct ValueOptions {
  /// Stop at this instant (after at least one complete order) and return the best so far.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  /// Up to this many free evaders every order is searched (unless the deadline comes first).
  std::size_t exhaustive_free_limit = 7;
  /// Beyond it, the limited-discrepancy search stops once it has simulated this many evaders
  /// through chases in all (a measure of work, so that the result does not depend on the
  /// machine: about 10–25 µs each), or at the deadline if sooner, but only after a first complete
  /// order, and unless it has covered every order by then.
  std::size_t anytime_work = 3200;
  /// Rank an order whose one-by-one policy captures an evader only by a knife-edge (an
  /// incidental capture grazing r, EvaderState::knife_edge) as worse than any game, so that
  /// the best order found is one whose every capture the continuous game keeps under a small
  /// perturbation. The planner sets it (docs/planner.md); V as docs/model.md §5 defines it does
  /// not.
  bool robust_only = false;
};

/// V(x) by depth-first search over capture orders, sharing every common prefix and pruning a
/// branch whose optimistic bound is strictly worse than the best order found so far. The
/// bound is exact-safe: the evader chased next is caught at its own x* (its one-on-one
/// value), the others never get farther from the safe house, and one that can escape now
/// always will (docs/model.md §3). Returns the same outcome and order as `state_value_exhaustive`.
ValueResult state_value(const GameConstants& game, const GameState& state,
                        const ValueOptions& options = {});

/// V(x) when it is strictly better than `threshold`, else nothing — found with the threshold
/// as an extra bound, so much faster when it does not beat it (the planner's common case).
std::optional<ValueResult> state_value_above(const GameConstants& game, const GameState& state,
                                             const Outcome& threshold,
                                             const ValueOptions& options = {});

/// V(x) by simulating every permutation of the free evaders from scratch (the reference the
/// pruned search is tested against).
ValueResult state_value_exhaustive(const GameConstants& game, const GameState& state);

/// Runs the one-on-one minimax pursuit of `evader` from `state` until it is captured, leaves
/// the game, or can escape (docs/model.md §5; thesis SpawnNode). Exact fast-forward when it is the
/// last free evader.
void chase(const GameConstants& game, GameState& state, int evader);

class FiniteCheck;
/// Throws NumericalError (asserts without NDEBUG) when the value's outcome holds a NaN or −∞
/// (docs/numerics.md); every function above checks its result with it before returning.
void check_finite(const FiniteCheck& check, const ValueResult& value);

}  // namespace sentinel
