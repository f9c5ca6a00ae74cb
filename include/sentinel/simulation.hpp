// The simulator (SPEC §2): simple motion for every player, captures found exactly inside a
// step, escapes, and the drivers that steer the pursuer.
#pragma once

#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "sentinel/evader_model.hpp"
#include "sentinel/game_state.hpp"

namespace sentinel {

/// What the pursuer does over the next step: a velocity held until `max_duration` has passed.
struct PursuerCommand {
  Vec2 velocity{0.0, 0.0};  ///< m/s; |v| = vP except for hold and time-sampled trajectories
  double max_duration = std::numeric_limits<double>::infinity();
  /// True when every free evader moves in a straight line for as long as the command holds
  /// (one-on-one pursuit of the last free evader): the step may then run to the event.
  bool straight_until_event = false;
  /// Where the pursuer is when max_duration elapses (a waypoint): set exactly on arrival so
  /// that a path flown leg by leg and in one run agree bit for bit.
  bool has_arrival = false;
  Vec2 arrival{0.0, 0.0};
  /// The evader this command pursues one-on-one, or -1. Both head for its x*, which then
  /// stays put (SPEC §3), so its heading needs no mid-step re-evaluation.
  int chased_evader = -1;
};

/// Steers the pursuer. Called once per step with the evaders' current intents.
class PursuerDriver {
 public:
  virtual ~PursuerDriver() = default;
  /// The command for the next step, or nothing when the driver has completed its task.
  virtual bool command(const Game& game, const GameState& state,
                       std::span<const EvaderIntent> intents, PursuerCommand& out) = 0;
  /// Told how long the last step lasted and whether it ran the command's full max_duration.
  virtual void advanced(const GameState& /*state*/, bool /*command_completed*/) {}
};

/// Flies a polyline of waypoints at full speed, then stops commanding.
class WaypointDriver final : public PursuerDriver {
 public:
  explicit WaypointDriver(std::vector<Vec2> waypoints) : waypoints_(std::move(waypoints)) {}
  bool command(const Game&, const GameState&, std::span<const EvaderIntent>,
               PursuerCommand&) override;
  void advanced(const GameState& state, bool completed) override;
  /// Number of waypoints reached so far.
  std::size_t reached() const { return next_; }

 private:
  std::vector<Vec2> waypoints_;
  std::size_t next_ = 0;
};

/// Follows a time-sampled trajectory, linear between samples (speeds must not exceed vP).
class TrajectoryDriver final : public PursuerDriver {
 public:
  /// Throws InputError when times are not increasing or a segment is faster than vP.
  TrajectoryDriver(const Game& game, std::vector<double> times, std::vector<Vec2> positions);
  bool command(const Game&, const GameState&, std::span<const EvaderIntent>,
               PursuerCommand&) override;

 private:
  std::vector<double> times_;
  std::vector<Vec2> positions_;
};

/// The one-by-one policy πS for a given order (thesis §4.2): one-on-one minimax pursuit of
/// each listed evader in turn, skipping those no longer free and abandoning those that can
/// escape (SPEC §4).
class PolicyDriver final : public PursuerDriver {
 public:
  explicit PolicyDriver(std::vector<int> order) : order_(std::move(order)) {}
  bool command(const Game&, const GameState&, std::span<const EvaderIntent>,
               PursuerCommand&) override;
  /// Evaders actually chased, in order.
  const std::vector<int>& chased() const { return chased_; }

 private:
  std::vector<int> order_;
  std::size_t next_ = 0;
  std::vector<int> chased_;
};

/// Heading of the one-on-one minimax pursuit of evader i: straight for its target x*.
PursuerCommand chase_command(const Game& game, const GameState& state,
                             std::span<const EvaderIntent> intents, int evader);

/// Players' positions sampled at every simulation step.
struct Trajectory {
  std::vector<double> t;
  std::vector<Vec2> pursuer;
  std::vector<std::vector<Vec2>> evaders;  ///< evaders[i][sample]

  void record(const GameState& state);
};

struct RunOptions {
  /// After the driver completes, keep simulating (pursuer holding still) until no evader is
  /// free, so that escaping evaders are seen to reach the safe house.
  bool until_game_over = false;
  /// Let a step run to its event while every free evader moves straight (exact, and
  /// identical up to rounding to stepping). Used by the value search, not for trajectories.
  bool fast_forward = false;
  Trajectory* trajectory = nullptr;  ///< records every step when set
};

/// Integrates the game (SPEC §2).
class Simulator {
 public:
  explicit Simulator(const Game& game) : game_(game) {}

  /// Every free evader's intent at the current state; the entry of evader `keep` (if free) is
  /// left as it is in `out`.
  void intents(const GameState& state, std::vector<EvaderIntent>& out, int keep = -1) const;

  /// One step of at most `max_duration`: all players move straight; the step ends early at
  /// the first capture, escape, or evader arrival at its target, found exactly. Returns the
  /// duration; `command_completed` tells whether the command's own max_duration was reached.
  double step(GameState& state, const PursuerCommand& command,
              std::span<const EvaderIntent> intents, double max_duration,
              bool& command_completed) const;

  /// Runs `driver` until it completes, the game is over or the time limit is reached.
  void run(GameState& state, PursuerDriver& driver, const RunOptions& options = {}) const;

  const Game& game() const { return game_; }

 private:
  const Game& game_;
};

/// First time t in [0, horizon] at which |rel + t·velocity| ≤ radius (or the closest approach
/// when it comes within radius + tolerance without crossing); +∞ when none.
double first_contact_time(const Vec2& rel, const Vec2& velocity, double radius, double tolerance,
                          double horizon);

}  // namespace sentinel
