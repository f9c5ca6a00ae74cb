// The state of a game in progress and the outcome it leads to (docs/model.md §2, §4).
#pragma once

#include <boost/container/small_vector.hpp>
#include <cstdint>
#include <limits>
#include <vector>

#include "sentinel/geometry.hpp"
#include "sentinel/scenario.hpp"

namespace sentinel {

enum class EvaderStatus : std::uint8_t { free, captured, escaped };

struct EvaderState {
  Vec2 position;  ///< frozen at the capture point once captured
  EvaderStatus status = EvaderStatus::free;
  double event_time = 0.0;  ///< time of capture or escape
  /// Captured on an open-loop leg (not by the one-on-one pursuit of this evader) with a
  /// closest approach within robust_capture_depth of r: a capture that the continuous game
  /// may not have. With r = 0 every such capture is one (coincidence). The planner never
  /// ranks a node by one; reports flag it.
  bool knife_edge = false;
};

/// Positions and statuses of every player at one instant: the state x of docs/model.md §5.
struct GameState {
  double time = 0.0;
  Vec2 pursuer{0.0, 0.0};
  boost::container::small_vector<EvaderState, 6> evaders;
  /// Not part of the game: the integration step the run that reached this state would have
  /// tried next, a good first step for a run that starts here (0: none yet).
  double step_hint = 0.0;

  /// The scenario's initial state, with evaders already within the capture radius captured.
  static GameState initial(const Scenario& scenario, const Game& game);

  std::size_t free_count() const;
  /// Bit i set when evader i is captured: the "capture set" that names a planner subtree.
  std::uint64_t captured_mask() const;
  std::uint64_t escaped_mask() const;
  bool over() const { return free_count() == 0; }
};

/// The ranking of docs/model.md §2: fewer escapes first, then the larger smallest capture distance
/// JP = min_i J_i over the captured evaders (+∞ while none is captured).
struct Outcome {
  int escapes = 0;
  double distance = std::numeric_limits<double>::infinity();

  /// Strictly better in the ranking.
  bool better_than(const Outcome& other) const {
    if (escapes != other.escapes) return escapes < other.escapes;
    return distance > other.distance;
  }
  bool operator==(const Outcome&) const = default;
};

/// The outcome of a finished (or abandoned) game: escaped evaders count as escapes, and so do
/// the free ones listed in `doomed_free` (those that can no longer be caught).
Outcome outcome_of(const Game& game, const GameState& state, int doomed_free = 0);

/// The game from a mid-game state on, as a scenario of its own: the planner's root when it
/// replans while the pursuer moves (thesis §7.2). The game is Markov in the positions, so the
/// rest of it is the scenario with the pursuer where it is, the free evaders only and the time
/// limit less the time gone; captured and escaped evaders keep the outcome they have.
struct Continuation {
  Scenario scenario;
  std::vector<int> evaders;  ///< the original index of each of its evaders
};
/// Needs a free evader and time left (asserted); positions must be in the arena and outside
/// the safe house, as any scenario's.
Continuation continuation(const Scenario& scenario, const GameState& state);

/// One capture as reported: evader index, time, point and capture distance J.
struct CaptureEvent {
  int evader;
  double time;
  Vec2 point;
  double distance;
  bool knife_edge = false;  ///< see EvaderState::knife_edge
};

/// Captures sorted by time, then evader index.
std::vector<CaptureEvent> captures_of(const Game& game, const GameState& state);
/// Escaped evaders sorted by escape time, then index.
std::vector<int> escapes_of(const GameState& state);
/// Evaders no longer free (captured or escaped), by the time they left the game, then index.
std::vector<int> evaders_out_of_game(const GameState& state);

}  // namespace sentinel
