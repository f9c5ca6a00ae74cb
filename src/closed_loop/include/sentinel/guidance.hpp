// The guidance of the closed loop (docs/closed-loop.md "The loop", thesis Fig. 6.2), one
// control cycle at a time (Ruckig's update() idea): what a vehicle integration calls once per
// period. Its input is Observations — the estimator's tracks and what the referee announced —
// and nothing else: no type here can reach the true state of the game.
//
// The pursuer's guidance flies its plan's program (PursuitProgram: the legs' waypoints, their
// chases, then the one-by-one policy) with the polar law, abandoning a chase as the policy
// does, and replans from the estimated state while it flies (thesis §7.2). Each evader's
// guidance steers it by its policy (Isaacs' model by default) on the measured poses.
#pragma once

#include <atomic>
#include <cstdint>
#include <future>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sentinel/estimation.hpp"
#include "sentinel/evader_policy.hpp"
#include "sentinel/flight.hpp"
#include "sentinel/planner.hpp"
#include "sentinel/polar_controller.hpp"

namespace sentinel {

/// What the referee has announced of one evader: free until it is caught or home, then when and
/// where that happened. An announcement is an observation (a tagged evader leaves the game).
struct Announcement {
  EvaderStatus status = EvaderStatus::free;
  double time = 0.0;
  Vec2 point{0.0, 0.0};
};

/// Everything the guidance may use at one control instant: the time, every robot's track (0 the
/// pursuer, 1 + i evader i: its last measured pose and its Kalman estimate), and the
/// announcements. A view: the estimator and the referee own what it shows.
struct Observations {
  double time = 0.0;
  std::span<const Track> tracks;
  std::span<const Announcement> announced;

  const Track& pursuer() const { return tracks[0]; }
  const Track& evader(std::size_t i) const { return tracks[1 + i]; }
  bool free(std::size_t evader) const { return announced[evader].status == EvaderStatus::free; }
};

/// Replanning while the pursuer moves (thesis §7.2, docs/closed-loop.md "Replanning"): every
/// 1/rate seconds of game time the tree planner starts afresh from the state estimated for
/// `budget` seconds ahead (the game's continuation from then), warm-started with the waypoints
/// of the plan being flown that are still ahead, and its plan replaces that one then.
struct ReplanSettings {
  /// Replans per second of game time; 0 flies the plan open loop, as the thesis did. <= the
  /// control rate.
  double rate = 0.0;
  /// Seconds each replan may take: its planner's wall-clock limit, and the latency with which
  /// its plan takes over (the plan made from what was seen at t is flown from t + budget, as
  /// on a vehicle whose planner runs for its budget). > 0 and <= 1/rate.
  double budget = 0.5;
  /// Node limit of each replan's tree (the tree planner's max_nodes); >= 2. With a budget that
  /// the planner does not use up, the loop is reproducible from its seed.
  std::size_t nodes = 150;
  /// Plan on a thread of its own (a vehicle's planner runs beside its control loop): the plan
  /// takes over at the first control instant at or after `budget` once it is ready, and a
  /// replan still running when the next is due is cancelled. Off in the simulated loop, which
  /// plans in step so that a run is reproducible from its seed.
  bool background = false;

  void validate(const std::string& prefix, double control_rate) const;
};

/// One replan of the loop.
struct ReplanRecord {
  double time = 0.0;     ///< game time it started (from the estimates then)
  double applied = 0.0;  ///< game time its plan took over (time + budget), and planned from
  std::size_t nodes = 0;
  double seconds = 0.0;     ///< wall-clock time it took
  bool cut_short = false;   ///< the budget stopped it before its node limit
  bool taken_over = false;  ///< its plan replaced the one being flown (false: the game ended first)
  /// The control instant its plan took over: `applied` when planned in step; in the background
  /// the first instant at or after `applied` at which it was ready. None unless taken over.
  std::optional<double> taken_over_at;
  bool cancelled = false;    ///< a background replan overtaken by the next one
  Outcome value;             ///< its plan's value from that state, under the model (these evaders)
  std::vector<int> evaders;  ///< the evaders it planned for (free then)
  /// The state it planned from: the pursuer and each of `evaders` as predicted for `applied`
  /// (not as estimated at `time`: the plan is flown from then).
  Vec2 pursuer_start{0, 0};
  std::vector<Vec2> evader_starts;
  std::vector<Vec2> waypoints;  ///< its plan's path
  std::vector<int> order;       ///< then the one-by-one policy, in this order
};

/// What a robot is told to do for the next control period: the polar law's speed and turn rate.
using GuidanceCommand = PolarCommand;

/// The pursuer's guidance: its plan's program flown with the polar law, and replanning.
class PursuerGuidance {
 public:
  /// `plan`: the path to fly (its legs, then its order). `seed` seeds every replan's tree (each
  /// its own stream). The scenario gives the game's constants and the replans' scenarios.
  PursuerGuidance(const Scenario& scenario, const Result& plan, const PolarGains& gains,
                  const ReplanSettings& replan, std::uint64_t seed);
  ~PursuerGuidance();
  PursuerGuidance(const PursuerGuidance&) = delete;
  PursuerGuidance& operator=(const PursuerGuidance&) = delete;

  /// The first goal of the program as seen from the start (the robot is placed facing it).
  Vec2 first_goal(const Vec2& pursuer, std::span<const Vec2> evaders) const;

  /// One control cycle: takes over a replanned path that is due, starts a replan that is due,
  /// then walks the program from the observations and returns the command (a zero command while
  /// the pursuer has not been seen, or has nothing left to do).
  GuidanceCommand update(const Observations& observations);

  const std::vector<ReplanRecord>& replans() const { return replans_; }
  /// Replans not made because the estimated state was no scenario (the plan in hand was flown).
  int replans_skipped() const { return replans_skipped_; }

 private:
  struct Pending;  // a replan under way or done, not yet taken over
  std::optional<std::pair<ReplanRecord, PursuitProgram>> replan_from(const Observations& o);
  void take_over_if_due(double t);

  Scenario scenario_;
  GameConstants game_;
  ReplanSettings settings_;
  std::uint64_t seed_;
  PolarController control_;
  PursuitProgram program_;
  std::size_t step_ = 0;
  bool step_started_ = false;  ///< the current waypoint step has set the controller's goal
  double next_replan_ = 0.0;
  std::unique_ptr<Pending> pending_;
  std::vector<ReplanRecord> replans_;
  int replans_skipped_ = 0;
};

/// One evader's guidance: its policy's goal on the measured poses, flown with the polar law.
class EvaderGuidance {
 public:
  EvaderGuidance(const Scenario& scenario, std::size_t evader, std::unique_ptr<EvaderPolicy> policy,
                 const PolarGains& gains);
  /// The policy's goal from the true start (the robot is placed facing it).
  Vec2 first_goal(const Vec2& pursuer, const Vec2& evader);
  /// One control cycle: a zero command once it is out of the game, or until both it and the
  /// pursuer have been seen.
  GuidanceCommand update(const Observations& observations);

 private:
  GameConstants game_;
  std::size_t evader_;
  std::unique_ptr<EvaderPolicy> policy_;
  PolarController control_;
};

}  // namespace sentinel
