// The closed loop (docs/closed-loop.md): a plan flown by simulated robots that see each other
// only through motion capture, its parts apart — the sensor (motion_capture.hpp), the
// estimator (estimation.hpp), the guidance (guidance.hpp: the pursuer's plan and replanning,
// each evader's policy), the robots (robot.hpp) and the referee (referee.hpp) — and
// run_closed_loop the short driver that steps them in turn (thesis Fig. 6.2).
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sentinel/estimation.hpp"
#include "sentinel/evader_policy.hpp"
#include "sentinel/flight.hpp"
#include "sentinel/guidance.hpp"
#include "sentinel/motion_capture.hpp"
#include "sentinel/polar_controller.hpp"
#include "sentinel/result_reader.hpp"
#include "sentinel/robot.hpp"

namespace sentinel {

/// How the loop is flown. The robots' forward speeds are the scenario's vP and vE (the polar
/// law's constant kcρ); everything else is here. validate() names `closed_loop.<field>`.
struct ClosedLoopSettings {
  /// Control periods per second: guidance and control run, and the robots are integrated
  /// (exactly, as arcs), once per period. > 0, at most 10000.
  double control_rate = 50.0;
  MotionCaptureSettings motion_capture;
  KalmanSettings kalman;
  RobotLimits pursuer_robot;  ///< a Create by default
  RobotLimits evader_robot;   ///< a Create by default
  /// The polar law's gains (its speed comes from the scenario): kα, kβ and the arrival radius
  /// (PolarGains), the same for every robot.
  double k_alpha = 3.0;
  double k_beta = -0.5;
  double arrival_radius = 0.05;
  ReplanSettings replan;
  /// Evaders not listed follow the Isaacs model; each evader at most once.
  std::vector<EvaderPolicyAssignment> evader_policies;
  /// Pace the loop to the wall clock, a control period per period of real time, as a vehicle
  /// lives it (with replan.background, the replans then race the loop as they would on board).
  /// Off: the loop runs as fast as it computes.
  bool real_time = false;
  /// Every random choice (the motion capture's noise, noisy evaders, replans' trees) flows
  /// from it.
  std::uint64_t seed = 1;

  /// Checks every field against `scenario` (the polar law's stability range uses its speeds).
  void validate(const Scenario& scenario) const;
  PolarGains gains(double speed) const;
};

/// The scenario file's optional "closed_loop" section (docs/closed-loop.md "Settings"): every
/// field of ClosedLoopSettings but the seed, by the same names; defaults where left out (and
/// when the section is). Throws InputError naming `closed_loop.<field>` for an unknown key or
/// a value that is not a number; the rules themselves are ClosedLoopSettings::validate's.
ClosedLoopSettings read_closed_loop_settings(const std::string& text, const std::string& source);
/// The section when the text has one (even one that only restates defaults), else nothing.
std::optional<ClosedLoopSettings> read_closed_loop_section(const std::string& text,
                                                           const std::string& source);

/// The loop at one control instant: the true state, and what the estimators made of it.
struct ClosedLoopSample {
  double time = 0.0;
  Pose pursuer;                 ///< true
  std::vector<Pose> evaders;    ///< true (a captured or escaped evader stays where it ended)
  double pursuer_speed = 0.0;   ///< true forward speed
  Vec2 pursuer_estimate{0, 0};  ///< the Kalman filter's position
  double pursuer_speed_estimate = 0.0;
  std::vector<Vec2> evader_estimates;
  std::vector<double> evader_speed_estimates;
  bool stationary_turn = false;  ///< the pursuer is turning on the spot (eq. 6.9)
};

/// What the loop achieved, beside what the plan promised.
struct ClosedLoopResult {
  /// The game as flown, in the shape every method's result has: the plan's method and legs,
  /// and a flight whose value, captures (by time), escape events (as found: reached the safe
  /// house, then those free at the time limit) and trajectory (the true positions at every
  /// control instant) are the loop's; its order is the plan's, its exact empty. Stats: the
  /// control periods flown, termination completed or what stopped the run.
  Result result;
  Flight planned;  ///< the plan replayed by the simulator (the model's own outcome)
  std::vector<ClosedLoopSample> series;
  int stationary_turns = 0;  ///< how often the pursuer started a turn on the spot
  std::vector<ReplanRecord> replans;
  /// Replans not made because the estimated state was no scenario (e.g. the pursuer's
  /// estimate where no game can start): the plan in hand was flown on.
  int replans_skipped = 0;
  double seconds = 0.0;  ///< game time flown
};

/// `sentinel run`'s built-in scenario: thesis §6.3's first robot case (Fig. 6.4): the 5 m
/// arena, safe house radius 1.25 m, pursuer 0.15 m/s near the safe house, k = 1.5, r = 0.5 m
/// (the smallest the 0.35 m Creates allow), two evaders on the left.
Scenario default_robot_scenario();

/// The tree nodes of the plan `sentinel run` (and the Python module's run()) grows when it is
/// given none to fly: 200, as the thesis' robot runs.
inline constexpr std::size_t kRunPlanNodes = 200;

/// Flies `plan` (its program: the legs' waypoints and chases, then its order; timed legs are
/// flown along their waypoints) on `scenario`, the loop's parts in turn every control period:
/// the sensor measures the true poses, the estimator tracks every robot, the guidance (which
/// sees those and the referee's announcements only) commands, the robots move, the referee
/// judges. `stop` (a cancel flag, a deadline) ends it early: the result then says so, and is
/// no game to report. Throws InputError for bad settings.
ClosedLoopResult run_closed_loop(const Scenario& scenario, const Result& plan,
                                 const ClosedLoopSettings& settings,
                                 const StopCondition& stop = {});

/// Monte Carlo over the loop's noise (`sentinel run --trials`): the distribution of the achieved
/// value. Outcomes are ranked as games are (docs/model.md §2: fewer escapes first, then the
/// larger distance); a percentile is the nearest-rank one of that ranking, worst first.
struct TrialsSummary {
  std::vector<Outcome> outcomes;  ///< trial k flown with seed settings.seed + k
  /// completed, or what stopped the trials before every one was flown (then a partial summary).
  Termination termination = Termination::completed;
  Outcome median, p5, p95;
  double escape_rate = 0.0;           ///< fraction of trials in which some evader escaped
  double mean_replans = 0.0;          ///< replans per trial
  std::size_t replans_cut_short = 0;  ///< over all trials (then not reproducible by seed)
};

/// Flies `plan` `count` times (>= 1), trial k with seed settings.seed + k, on `threads` threads
/// (0: every core), until `stop` holds. The result does not depend on the number of threads.
/// `progress(done)`, when set, is told after each trial how many are flown (from the worker
/// threads, one call at a time). InputError naming `trials` for a count out of range.
TrialsSummary run_trials(const Scenario& scenario, const Result& plan,
                         const ClosedLoopSettings& settings, std::size_t count,
                         std::size_t threads = 0, const StopCondition& stop = {},
                         const std::function<void(std::size_t done)>& progress = {});

class FiniteCheck;
/// Throw NumericalError (assert without NDEBUG) naming the first number of a loop's result that
/// is NaN or infinite where it must be finite (docs/numerics.md); run_closed_loop and run_trials
/// check their results with them.
void check_finite(const FiniteCheck& check, const ClosedLoopResult& result);
void check_finite(const FiniteCheck& check, const TrialsSummary& summary);

/// The nearest-rank percentile `p` (0 < p <= 100) of `outcomes`, ranked worst first.
Outcome outcome_percentile(std::vector<Outcome> outcomes, double p);

/// A run as JSON, kind "run" (docs/json.md "Closed-loop runs"): the plan's method, legs and
/// waypoints; its model replay under "planned"; the flown game at the top level in the fields
/// every result has ("value", "captures", "escape_events", "trajectory": the true positions);
/// "comparison" (each evader's planned and achieved capture); "series" (true and estimated
/// states at every control instant); "replans"; the settings under "closed_loop"; and with
/// `trials`, the Monte-Carlo summary under "trials".
nlohmann::json run_to_json(const Scenario& scenario, const ClosedLoopSettings& settings,
                           const ClosedLoopResult& result, const TrialsSummary* trials = nullptr);
nlohmann::json trials_to_json(const TrialsSummary& trials);

/// A run's document read back (docs/json.md "run"): the members every result has (the flown
/// game, read_result) and those of a run that figures and the viewer draw — the plan's own
/// replay, and the series of true and estimated states at every control instant (its true
/// positions from the document's trajectory, sampled at the same instants). The one reader of
/// runs, beside their writer.
struct RunRecord {
  ResultDocument document;
  std::optional<Flight> planned;
  std::vector<ClosedLoopSample> series;  ///< empty when the document has none
};
/// Reads a run (or any result: its run members are then absent) at `root`; `needs` says what
/// of the common members must be there.
RunRecord read_run_record(const JsonField& root, const ResultNeeds& needs);
/// Every field of `settings` by the names of the scenario file's closed_loop section, and its
/// seed (what a run's JSON holds under "closed_loop").
nlohmann::json closed_loop_settings_to_json(const ClosedLoopSettings& settings);

}  // namespace sentinel
