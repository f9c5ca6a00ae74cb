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

/// A set of evader indices (those captured, those escaped), for any number of evaders: the
/// "capture set" that names a planner subtree (thesis §4.4). Bits in 64-bit words, one word held
/// inline, so that a game of up to 64 evaders allocates nothing.
class EvaderSet {
 public:
  bool contains(std::size_t evader) const {
    const std::size_t w = evader / 64;
    return w < words_.size() && (words_[w] >> (evader % 64) & 1u);
  }
  void insert(std::size_t evader) {
    const std::size_t w = evader / 64;
    if (w >= words_.size()) words_.resize(w + 1, 0);
    words_[w] |= std::uint64_t{1} << (evader % 64);
  }
  /// This set with `evader` added.
  EvaderSet with(std::size_t evader) const {
    EvaderSet out = *this;
    out.insert(evader);
    return out;
  }
  /// The number of evaders in the set.
  std::size_t size() const;
  bool empty() const { return words_.empty(); }
  /// The members, ascending.
  std::vector<int> indices() const;
  /// Equal members (the words hold no trailing zeros: insert only ever sets bits).
  bool operator==(const EvaderSet& other) const { return words_ == other.words_; }
  struct Hash {
    std::size_t operator()(const EvaderSet& set) const;
  };

 private:
  boost::container::small_vector<std::uint64_t, 1> words_;
};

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
  /// The pursuer's heading (rad, (−π, π]) as its last arc left it: a vehicle flies its lines
  /// along it (docs/dubins.md). A point pursuer turns on the spot; its heading is not kept.
  double pursuer_heading = 0.0;
  boost::container::small_vector<EvaderState, 6> evaders;
  /// Not part of the game: the integration step the run that reached this state would have
  /// tried next, a good first step for a run that starts here (0: none yet).
  double step_hint = 0.0;

  /// The scenario's initial state, with evaders already within the capture radius captured.
  static GameState initial(const Scenario& scenario, const GameConstants& game);

  std::size_t free_count() const;
  /// The evaders captured: the "capture set" that names a planner subtree.
  EvaderSet captured_set() const;
  EvaderSet escaped_set() const;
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
Outcome outcome_of(const GameConstants& game, const GameState& state, int doomed_free = 0);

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
  /// The evader the pursuer was chasing when this one was caught (the one-by-one policy's, or a
  /// leg's chase); -1 while it flew waypoints, or when nobody recorded it (the closed loop).
  int chasing = -1;
  /// Caught while the pursuer chased another evader: a capture on the way, not of the chase.
  bool incidental() const { return chasing >= 0 && chasing != evader; }
};

/// Why an escaped evader is out of the game: it reached the safe house, or it was still free
/// when the time limit ended the game (docs/model.md §2 counts both as escapes).
enum class EscapeReason { safe_house, time_limit };
/// "safe_house" or "time_limit", as the JSON spells it.
const char* escape_reason_name(EscapeReason reason);

/// One escape as reported: evader index, time, where it was then, and why.
struct EscapeEvent {
  int evader;
  double time;
  Vec2 point;
  EscapeReason reason;
};

/// Captures sorted by time, then evader index.
std::vector<CaptureEvent> captures_of(const GameConstants& game, const GameState& state);
/// Escapes sorted by time, then evader index. An escaped evader on the safe circle (to within
/// 1e-6 of the arena) reached the safe house; anywhere else the time limit stopped it.
std::vector<EscapeEvent> escape_events_of(const GameConstants& game, const GameState& state);
/// Escaped evaders sorted by escape time, then index.
std::vector<int> escapes_of(const GameState& state);
/// Evaders no longer free (captured or escaped), by the time they left the game, then index.
std::vector<int> evaders_out_of_game(const GameState& state);

}  // namespace sentinel
