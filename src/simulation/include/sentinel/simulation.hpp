// The simulator (docs/model.md §2): simple motion for every player, captures found exactly inside a
// step, escapes, and the drivers that steer the pursuer.
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sentinel/dubins.hpp"
#include "sentinel/evader_model.hpp"
#include "sentinel/evader_policy.hpp"
#include "sentinel/game_state.hpp"

namespace sentinel {

/// What the pursuer does over the next step: a velocity held until `max_duration` has passed.
struct PursuerCommand {
  Vec2 velocity{0.0, 0.0};  ///< m/s; |v| = vP except for hold and time-sampled trajectories
  /// rad/s, counter-clockwise positive: the pursuer moves on an arc of radius |v| / |turn_rate|
  /// that leaves the state's position along `velocity` (docs/dubins.md "Motion"); 0, a line.
  double turn_rate = 0.0;
  /// On an arc of the Dubins chase (docs/model.md §7): the evader whose x* ends the turn, and
  /// how. The event is located on the step's continuous extension, so that the turn ends when
  /// it should, whatever the step.
  int turn_target = -1;
  enum class TurnEnd {
    /// The pursuer heads straight for x* (x* crosses from the turning side to dead ahead), or
    /// x* sinks deeper than `clearance` into the turning circle (it cannot be faced from there).
    facing,
    /// x* lies `clearance` outside the turning circle on the other side (the circle the turn
    /// leaves behind), from where a turn towards it and a line reach it.
    clear,
  };
  TurnEnd turn_end = TurnEnd::facing;
  double clearance = 0.0;  ///< metres: the chase's hysteresis margin μ (docs/model.md §7)
  double max_duration = std::numeric_limits<double>::infinity();
  /// True when every free evader moves in a straight line for as long as the command holds
  /// (one-on-one pursuit of the last free evader): the step may then run to the event.
  bool straight_until_event = false;
  /// Where the pursuer is when max_duration elapses (a waypoint): set exactly on arrival so
  /// that a path flown leg by leg and in one run agree bit for bit.
  bool has_arrival = false;
  Vec2 arrival{0.0, 0.0};
  /// With has_arrival, a vehicle's heading there (a pose of a Dubins path), else NaN.
  double arrival_heading = std::numeric_limits<double>::quiet_NaN();
  /// The evader this command pursues one-on-one, or -1. Both head for its x*, which then
  /// stays put (docs/model.md §3), so its heading needs no mid-step re-evaluation.
  int chased_evader = -1;
  /// Names the leg this command belongs to (a waypoint, a chase, a trajectory segment): the
  /// integrator restarts its step size with every new leg, so that a path flown leg by leg
  /// and in one run take the very same steps.
  std::uint64_t leg = 0;
};

/// Steers the pursuer. Called once per step, with the evaders' current intents after every
/// capture, escape or change of pursuit and the held intent of the evader pursued one-on-one;
/// between those events the other entries may be stale (no driver decides on them then).
class PursuerDriver {
 public:
  virtual ~PursuerDriver() = default;
  /// The command for the next step, or nothing when the driver has completed its task.
  virtual bool command(const GameConstants& game, const GameState& state,
                       std::span<const EvaderIntent> intents, PursuerCommand& out) = 0;
  /// Told how long the last step lasted and whether it ran the command's full max_duration.
  virtual void advanced(const GameState& /*state*/, bool /*command_completed*/) {}
};

/// Flies a polyline of waypoints at full speed, then stops commanding.
class WaypointDriver final : public PursuerDriver {
 public:
  explicit WaypointDriver(std::vector<Vec2> waypoints) : waypoints_(std::move(waypoints)) {}
  bool command(const GameConstants&, const GameState&, std::span<const EvaderIntent>,
               PursuerCommand&) override;
  void advanced(const GameState& state, bool completed) override;
  /// Number of waypoints reached so far.
  std::size_t reached() const { return next_; }

 private:
  std::vector<Vec2> waypoints_;
  std::size_t next_ = 0;
};

/// Flies a vehicle (GameConstants::turn_radius > 0) through a list of poses, each reached by the
/// shortest Dubins path from the one before (docs/dubins.md), then stops commanding: segment by
/// segment, an arc or a line in closed form, each ending exactly on its end pose.
class PosePathDriver final : public PursuerDriver {
 public:
  explicit PosePathDriver(std::vector<Pose> poses) : poses_(std::move(poses)) {}
  bool command(const GameConstants&, const GameState&, std::span<const EvaderIntent>,
               PursuerCommand&) override;
  /// Number of poses reached so far.
  std::size_t reached() const { return next_; }

 private:
  std::vector<Pose> poses_;
  std::size_t next_ = 0;  ///< the pose flown to
  bool planned_ = false;  ///< the path to poses_[next_] is in path_, flying segment_
  int segment_ = 0;
  Pose path_start_, segment_end_;
  double segment_end_time_ = 0.0;  ///< game time at which the segment ends
  DubinsPath path_;
};

/// How the samples of a trajectory are named in errors: `<times>[k]` and `<points>[k]`, with k
/// the sample's index minus `skipped` (a leg's first sample, where it starts, is not the
/// user's).
struct TrajectoryNames {
  std::string times = "trajectory.t";
  std::string points = "trajectory.pursuer";
  std::size_t skipped = 0;
};

/// Follows a time-sampled trajectory, linear between samples (speeds must not exceed vP).
class TrajectoryDriver final : public PursuerDriver {
 public:
  /// `times` are seconds after `start` (game time). Throws InputError, naming the sample by
  /// `names`, when times are not finite and increasing, a point is outside the arena, or a
  /// segment is faster than vP.
  TrajectoryDriver(const GameConstants& game, std::vector<double> times,
                   std::vector<Vec2> positions, double start = 0.0,
                   const TrajectoryNames& names = {});
  bool command(const GameConstants&, const GameState&, std::span<const EvaderIntent>,
               PursuerCommand&) override;

 private:
  std::vector<double> times_;
  std::vector<Vec2> positions_;
  double start_ = 0.0;
};

/// The one-on-one pursuit of one evader by the game's pursuer, command by command: the point
/// pursuer heads straight for x* (chase_command); a Dubins vehicle (GameConstants::turn_radius)
/// flies the chase of docs/model.md §7 — turn at the full rate towards x* until it is dead
/// ahead, then straight; when x* lies inside the turning circle on its side, first the other
/// turn until x* is clear of that circle by μ = 1 % of ρ. The phase is kept between commands
/// (that margin is a hysteresis), so one object serves one chase from its start.
class OneOnOneChase {
 public:
  explicit OneOnOneChase(int evader) : evader_(evader) {}
  int evader() const { return evader_; }
  /// The next command; intents[evader] must be the evader model at `state`.
  PursuerCommand command(const GameConstants& game, const GameState& state,
                         std::span<const EvaderIntent> intents);
  /// Told whether the last command was completed: a turn that reached its end takes the next
  /// phase whatever a rounding of the next state says (else the two could disagree for ever).
  void advanced(bool command_completed);

  /// μ / ρ: how far outside a turning circle the chase takes x* before it turns towards it.
  static constexpr double kClearance = 0.01;
  /// Within this of dead ahead (rad) x* is faced: the pursuit goes straight, its heading
  /// snapped by at most this (the turn's end is located to rounding, not exactly).
  static constexpr double kFacing = 1e-6;

 private:
  enum class Phase { start, face, faced, clear, straight };
  int evader_;
  Phase phase_ = Phase::start;
};

/// The one-by-one policy πS for a given order (thesis §4.2): one-on-one minimax pursuit of
/// each listed evader in turn, skipping those no longer free and abandoning those that can
/// escape (docs/model.md §5).
class PolicyDriver final : public PursuerDriver {
 public:
  explicit PolicyDriver(std::vector<int> order) : order_(std::move(order)) {}
  bool command(const GameConstants&, const GameState&, std::span<const EvaderIntent>,
               PursuerCommand&) override;
  void advanced(const GameState&, bool completed) override;
  /// Evaders actually chased, in order.
  const std::vector<int>& chased() const { return chased_; }
  /// From when it chased whom: one entry per change of target, the time of the step that began
  /// the chase; evader -1 once it chases nobody (every evader left is out or escaping). An
  /// evader that can escape is passed over, so this, not the order, says who was chased.
  struct ChaseStart {
    double time;
    int evader;
  };
  const std::vector<ChaseStart>& chase_starts() const { return starts_; }

 private:
  std::vector<int> order_;
  std::size_t next_ = 0;
  std::vector<int> chased_;
  std::vector<ChaseStart> starts_;
  std::optional<OneOnOneChase> chase_;
};

/// Heading of the one-on-one minimax pursuit of evader i: straight for its target x*.
PursuerCommand chase_command(const GameConstants& game, const GameState& state,
                             std::span<const EvaderIntent> intents, int evader);

/// The waypoint that captures `evader` robustly with an open-loop straight flight: the
/// one-on-one minimax pursuit (straight for x*) flown on past the capture until the pursuer is
/// 2·robust_capture_depth inside r of the captured evader, so that a replay from a slightly
/// different state still captures it. Nothing when the evader is not free, can escape, r = 0
/// (a capture is then a coincidence, never robust), or the line never comes that close.
std::optional<Vec2> chase_waypoint(const GameConstants& game, const GameState& state, int evader);

/// Players' positions sampled at every simulation step.
struct Trajectory {
  std::vector<double> t;
  std::vector<Vec2> pursuer;
  /// A vehicle's heading at each sample (rad, (−π, π]); empty for a point pursuer, whose
  /// heading is not kept (docs/model.md §7).
  std::vector<double> heading;
  std::vector<std::vector<Vec2>> evaders;  ///< evaders[i][sample]

  void record(const GameState& state, bool with_heading = false);
};

/// What the integrator carries from one step to the next within a leg: the step length to try
/// and the intents already computed at the current state (the last stage of a step is the
/// first of the next).
struct StepMemory {
  double hint = 0.0;
  bool settle_escapes = false;  ///< see RunOptions::settle_escapes
  double last_ratio = 0.0;      ///< error / tolerance of the last accepted step (0: none)
  std::vector<EvaderIntent> intents;
  std::vector<bool> fresh;
  std::vector<IntentWarmStart> warm;  ///< each evader's x* search, carried from step to step
};

struct RunOptions {
  /// After the driver completes, keep simulating (pursuer holding still) until no evader is
  /// free, so that escaping evaders are seen to reach the safe house.
  bool until_game_over = false;
  /// Let steps grow past the scenario's time_step (the error control alone bounds them).
  /// Used by the value search; trajectories are sampled at time_step at least.
  bool fast_forward = false;
  /// Mark an evader escaped as soon as it can escape, instead of flying it to the safe house:
  /// it can be neither caught nor stopped (docs/model.md §3), so outcomes are the same and only its
  /// escape time differs. Used by the value search, never for reported games.
  bool settle_escapes = false;
  Trajectory* trajectory = nullptr;  ///< records every step when set
  /// Called after every step with the state and the step memory (whose fresh intents are the
  /// evader model at that state); returning false ends the run there.
  std::function<bool(const GameState&, const StepMemory&)>
      monitor;  ///< records every step when set
};

/// Integrates the game (docs/model.md §2).
class Simulator {
 public:
  explicit Simulator(const GameConstants& game) : game_(game) {}

  /// Evaders that deviate from the model (docs/closed-loop.md "Evaders that deviate"): entry i,
  /// when set, steers evader i instead of Isaacs' target. Such an evader runs straight for its
  /// policy's goal over each step (exact captures, escapes and arrivals, as for any straight
  /// mover), its goal asked again at every step of at most the scenario's time step; the
  /// pursuer's drivers still assume the model and re-aim every step. The policies must outlive
  /// the simulator; an empty list (the default) is the model's game.
  void set_evader_policies(std::vector<EvaderPolicy*> policies) { policies_ = std::move(policies); }
  bool has_evader_policies() const;

  /// Every free evader's intent at the current state; the entry of evader `keep` (if free) is
  /// left as it is in `out`.
  void intents(const GameState& state, std::vector<EvaderIntent>& out, int keep = -1) const;

  /// One integration step of at most `max_duration` (docs/model.md, "Simulation in continuous
  /// time"): the pursuer moves straight; the evader chased one-on-one (`command.chased_evader`,
  /// whose intent `intents` holds) and evaders whose target does not move run straight; every
  /// other free evader is integrated under error control, its intent computed here. The step
  /// ends early at the first capture, escape, or arrival of a straight mover at its target,
  /// found exactly (straight movers) or on the step's continuous extension. Returns the
  /// duration; `command_completed` tells whether the command's own max_duration was reached.
  /// `memory`, when given, carries the step size and stage intents to the next step.
  double step(GameState& state, const PursuerCommand& command,
              std::span<const EvaderIntent> intents, double max_duration, bool& command_completed,
              StepMemory* memory = nullptr) const;

  /// Runs `driver` until it completes, the game is over or the time limit is reached.
  void run(GameState& state, PursuerDriver& driver, const RunOptions& options = {}) const;

  const GameConstants& game() const { return game_; }

 private:
  EvaderPolicy* policy_of(std::size_t evader) const {
    return evader < policies_.size() ? policies_[evader] : nullptr;
  }

  const GameConstants& game_;
  std::vector<EvaderPolicy*> policies_;
};

/// How deep inside the capture radius an open-loop capture must go to count as robust: a
/// capture on a waypoint leg whose closest approach stays within this of r is a knife-edge
/// (EvaderState::knife_edge), which the continuous game may decide either way. It is
/// GameConstants::robust_depth.
double robust_capture_depth(const GameConstants& game);

/// First time t in [0, horizon] at which |rel + t·velocity| ≤ radius (or the closest approach
/// when it comes within radius + tolerance without crossing); +∞ when none.
double first_contact_time(const Vec2& rel, const Vec2& velocity, double radius, double tolerance,
                          double horizon);

}  // namespace sentinel
