// run_closed_loop(): the loop of thesis Fig. 6.2 in simulation (docs/closed-loop.md "The loop").
#include "sentinel/closed_loop.hpp"

#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <numbers>
#include <thread>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "sentinel/error.hpp"
#include "sentinel/evader_model.hpp"
#include "sentinel/finite.hpp"
#include "sentinel/format.hpp"
#include "sentinel/planner.hpp"
#include "sentinel/random.hpp"
#include "sentinel/referee.hpp"

namespace sentinel {

PolarGains ClosedLoopSettings::gains(double speed) const {
  PolarGains g;
  g.speed = speed;
  g.k_alpha = k_alpha;
  g.k_beta = k_beta;
  g.arrival_radius = arrival_radius;
  return g;
}

void ClosedLoopSettings::validate(const Scenario& scenario) const {
  require_point_pursuer(scenario, "the closed loop");
  if (!(std::isfinite(control_rate) && control_rate > 0.0 && control_rate <= 10000.0))
    throw InputError("closed_loop.control_rate", format_number(control_rate),
                     "must be a number of control periods per second > 0 and <= 10000");
  motion_capture.validate("closed_loop.motion_capture");
  // Noise beyond these is no measurement at all, and its squares overflow the Kalman filter's
  // covariances into NaN (found by the Python module's tests: --noise 1e308).
  if (motion_capture.position_noise > scenario.arena.scale())
    throw InputError(
        "closed_loop.motion_capture.position_noise", format_number(motion_capture.position_noise),
        "must be at most the arena's larger side, " + format_number(scenario.arena.scale()) + " m");
  if (motion_capture.heading_noise > std::numbers::pi)
    throw InputError("closed_loop.motion_capture.heading_noise",
                     format_number(motion_capture.heading_noise), "must be at most pi (rad)");
  kalman.validate("closed_loop.kalman");
  pursuer_robot.validate("closed_loop.pursuer_robot");
  evader_robot.validate("closed_loop.evader_robot");
  // The polar law's speed is the game's: the robot must be able to go that fast.
  const auto fast_enough = [](const RobotLimits& limits, const std::string& field, double speed,
                              const char* role) {
    if (!(limits.max_speed >= speed))
      throw InputError(field + ".max_speed", format_number(limits.max_speed),
                       std::string("must be >= ") + role + " = " + format_number(speed) +
                           " m/s, the speed the game is played at");
  };
  fast_enough(pursuer_robot, "closed_loop.pursuer_robot", scenario.pursuer.speed, "pursuer.speed");
  fast_enough(evader_robot, "closed_loop.evader_robot", scenario.evaders.max_speed(),
              scenario.evaders.speeds.empty() ? "evaders.speed" : "the fastest of evaders.speeds");
  // Every robot's law must be in the stability range (the fastest one binds arrival_radius).
  gains(std::max(scenario.pursuer.speed, scenario.evaders.max_speed())).validate("closed_loop");
  // The robots touch before a smaller capture radius is reached (thesis §6.3: with 0.35 m
  // Creates, 0.5 m was the smallest it could fly).
  const double contact = 0.5 * (pursuer_robot.diameter + evader_robot.diameter);
  if (!(scenario.pursuer.capture_radius >= contact))
    throw InputError("pursuer.capture_radius", format_number(scenario.pursuer.capture_radius),
                     "must be >= " + format_number(contact) +
                         " m for the closed loop: the robots (closed_loop.*_robot.diameter) "
                         "touch at that distance, before a capture");
  replan.validate("closed_loop.replan", control_rate);
  validate_evader_policies(scenario, evader_policies);
  // Every control period is recorded (the series): refused up front rather than run out of
  // memory (docs/hardening.md). 10^7 periods is 55 hours of game time at 50 Hz.
  constexpr double kMaxControlPeriods = 1e7;
  if (!(scenario.simulation.time_limit * control_rate <= kMaxControlPeriods))
    throw InputError(
        "simulation.time_limit", format_number(scenario.simulation.time_limit),
        "is " + format_number(scenario.simulation.time_limit * control_rate) +
            " control periods at closed_loop.control_rate = " + format_number(control_rate) +
            " Hz; the closed loop records each, and at most 1e7 are allowed "
            "(lower the time limit: the run ends when every evader is caught "
            "or home)");
}

Scenario default_robot_scenario() {
  Scenario sc = default_scenario();
  sc.pursuer.position = {4.0, 2.5};
  sc.pursuer.speed = 0.15;
  sc.pursuer.capture_radius = 0.5;
  sc.evaders.speed = 0.1;
  sc.evaders.positions = {{0.0, 1.5}, {0.0, 4.0}};
  sc.simulation.time_step = automatic_time_step(sc);
  sc.simulation.time_limit = automatic_time_limit(sc);
  return sc;
}

ClosedLoopResult run_closed_loop(const Scenario& scenario, const Result& plan,
                                 const ClosedLoopSettings& settings, const StopCondition& stop) {
  (void)validate(scenario);
  settings.validate(scenario);
  const GameConstants game(scenario);
  const std::size_t n = scenario.evader_count();
  ClosedLoopResult result;
  result.planned = fly(scenario, plan.path());

  // The parts (docs/closed-loop.md "The loop"). Robot 0 is the pursuer, robot 1 + i evader i.
  const double dt = 1.0 / settings.control_rate;
  MotionCapture sensor(settings.motion_capture, settings.seed);
  Estimator estimator(steady_state_kalman(sensor.period(), settings.kalman), n + 1);
  Referee referee(game, n);
  std::vector<EvaderGuidance> evaders;
  evaders.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::unique_ptr<EvaderPolicy> policy = EvaderPolicySpec{}.make(0, 0.0);
    for (const EvaderPolicyAssignment& a : settings.evader_policies)
      if (static_cast<std::size_t>(a.evader) == i)
        policy = a.policy.make(evader_seed(settings.seed, i), settings.arrival_radius);
    evaders.emplace_back(scenario, i, std::move(policy),
                         settings.gains(scenario.evaders.speed_of(i)));
  }
  PursuerGuidance pursuer(scenario, plan, settings.gains(scenario.pursuer.speed), settings.replan,
                          settings.seed);

  // Each robot starts at rest, facing its first goal (the thesis' robots were placed by hand):
  // the one time the truth reaches the guidance.
  std::vector<RobotState> robots(n + 1);
  robots[0].pose.position = scenario.pursuer.position;
  for (std::size_t i = 0; i < n; ++i) robots[1 + i].pose.position = scenario.evaders.positions[i];
  const auto face = [](RobotState& robot, const Vec2& goal) {
    const Vec2 to = goal - robot.pose.position;
    if (to.norm() > 0.0) robot.pose.heading = std::atan2(to.y(), to.x());
  };
  for (std::size_t i = 0; i < n; ++i)
    face(robots[1 + i],
         evaders[i].first_goal(scenario.pursuer.position, scenario.evaders.positions[i]));
  if (plan.legs.size() > 0 || !plan.order().empty())
    face(robots[0], pursuer.first_goal(scenario.pursuer.position, scenario.evaders.positions));

  const auto truth = [&] {
    std::vector<Pose> poses;
    for (const RobotState& r : robots) poses.push_back(r.pose);
    return poses;
  };
  const auto record = [&](double t, bool turning) {
    const std::vector<Track>& tracks = estimator.tracks();
    ClosedLoopSample s;
    s.time = t;
    s.pursuer = robots[0].pose;
    s.pursuer_speed = robots[0].speed;
    const VelocityEstimator& f0 = tracks[0].filter;
    s.pursuer_estimate = f0.started() ? f0.position(t) : robots[0].pose.position;
    s.pursuer_speed_estimate = f0.started() ? f0.speed() : 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      s.evaders.push_back(robots[1 + i].pose);
      const VelocityEstimator& f = tracks[1 + i].filter;
      s.evader_estimates.push_back(f.started() ? f.position(t) : robots[1 + i].pose.position);
      s.evader_speed_estimates.push_back(f.started() ? f.speed() : 0.0);
    }
    s.stationary_turn = turning;
    result.series.push_back(std::move(s));
  };

  Stats& stats = result.result.stats;
  stats.timed = false;  // game time is what a run measures (result.seconds)
  bool was_turning = false;
  record(0.0, false);
  const auto wall_start = std::chrono::steady_clock::now();
  for (std::size_t tick = 0;; ++tick) {
    const double t = static_cast<double>(tick) * dt;
    if (settings.real_time)
      std::this_thread::sleep_until(wall_start +
                                    std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>(t)));
    if (referee.free_count() == 0 || t >= game.time_limit) {
      result.seconds = std::min(t, game.time_limit);  // (the last period ends at the limit)
      break;
    }
    Effort effort;
    effort.iterations = tick;
    if (stop.reached(effort)) {
      stats.termination = stop.termination(effort);
      stats.message = stop.describe(effort);
      result.seconds = t;
      break;
    }
    // Sensing and estimation: every frame exposed by now, and what has been delivered.
    sensor.observe(t, truth());
    estimator.update(sensor.deliver(t));
    // Guidance, on the observations only.
    const Observations observed{t, estimator.tracks(), referee.announced()};
    std::vector<GuidanceCommand> commands(n + 1);
    commands[0] = pursuer.update(observed);
    for (std::size_t i = 0; i < n; ++i) commands[1 + i] = evaders[i].update(observed);
    const bool turning = commands[0].stationary_turn;
    if (turning && !was_turning) ++result.stationary_turns;
    was_turning = turning;
    // The robots move (a captured or escaped evader stops where it is); the last period ends
    // at the time limit. Then the referee judges the period on the true motion.
    const double h = std::min(dt, game.time_limit - t);
    const std::vector<RobotState> before = robots;
    robots[0] =
        advance(robots[0], commands[0].speed, commands[0].turn_rate, h, settings.pursuer_robot);
    for (std::size_t i = 0; i < n; ++i)
      if (referee.announced()[i].status == EvaderStatus::free)
        robots[1 + i] = advance(robots[1 + i], commands[1 + i].speed, commands[1 + i].turn_rate, h,
                                settings.evader_robot);
    referee.judge(t, h, before, robots);
    record(t + h, turning);
    stats.iterations = tick + 1;
  }
  if (stats.termination == Termination::completed) referee.end(result.seconds, robots);
  result.replans = pursuer.replans();
  result.replans_skipped = pursuer.replans_skipped();

  // The flown game, in the shape every result has.
  Result& flown = result.result;
  flown.method = plan.method;
  flown.legs = plan.legs;
  Flight& f = flown.flight;
  f.order = result.planned.order;
  f.captures = referee.captures();
  std::sort(f.captures.begin(), f.captures.end(),
            [](const CaptureEvent& a, const CaptureEvent& b) { return a.time < b.time; });
  f.escape_events = referee.escapes();
  f.value.escapes = static_cast<int>(f.escape_events.size());
  for (const CaptureEvent& c : f.captures)
    f.value.distance = std::min(f.value.distance, c.distance);
  for (const ClosedLoopSample& s : result.series) {
    f.trajectory.t.push_back(s.time);
    f.trajectory.pursuer.push_back(s.pursuer.position);
  }
  f.trajectory.evaders.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    for (const ClosedLoopSample& s : result.series)
      f.trajectory.evaders[i].push_back(s.evaders[i].position);
  f.final_state.time = result.seconds;
  f.final_state.pursuer = robots[0].pose.position;
  for (std::size_t i = 0; i < n; ++i) {
    const Announcement& a = referee.announced()[i];
    f.final_state.evaders.push_back({robots[1 + i].pose.position, a.status, a.time, false});
  }
  check_finite(FiniteCheck("run_closed_loop()", "result."), result);  // docs/numerics.md
  return result;
}

void check_finite(const FiniteCheck& check, const ClosedLoopResult& result) {
  check_finite(check.member("planned"), result.planned);
  check_finite(check.member("result.flight"), result.result.flight);
  for (std::size_t j = 0; j < result.result.flight.escape_events.size(); ++j)
    check.number("result.flight.escape_events[" + std::to_string(j) + "].time",
                 result.result.flight.escape_events[j].time);
  for (std::size_t j = 0; j < result.series.size(); ++j) {
    const ClosedLoopSample& s = result.series[j];
    bool finite = std::isfinite(s.time) && std::isfinite(s.pursuer_speed) &&
                  std::isfinite(s.pursuer_speed_estimate) && s.pursuer.position.allFinite() &&
                  std::isfinite(s.pursuer.heading) && s.pursuer_estimate.allFinite();
    for (const Pose& e : s.evaders)
      finite = finite && e.position.allFinite() && std::isfinite(e.heading);
    for (const Vec2& e : s.evader_estimates) finite = finite && e.allFinite();
    for (double v : s.evader_speed_estimates) finite = finite && std::isfinite(v);
    if (finite) continue;
    // Named only for the sample that fails (one comparison per number otherwise).
    const FiniteCheck sample = check.member("series", j);
    sample.number("time", s.time);
    sample.point("pursuer.position", s.pursuer.position);
    sample.number("pursuer.heading", s.pursuer.heading);
    sample.number("pursuer_speed", s.pursuer_speed);
    sample.point("pursuer_estimate", s.pursuer_estimate);
    sample.number("pursuer_speed_estimate", s.pursuer_speed_estimate);
    for (std::size_t i = 0; i < s.evaders.size(); ++i) {
      sample.point("evaders", i, s.evaders[i].position);
      sample.number("evader_headings", i, s.evaders[i].heading);
    }
    for (std::size_t i = 0; i < s.evader_estimates.size(); ++i)
      sample.point("evader_estimates", i, s.evader_estimates[i]);
    for (std::size_t i = 0; i < s.evader_speed_estimates.size(); ++i)
      sample.number("evader_speed_estimates", i, s.evader_speed_estimates[i]);
  }
  for (std::size_t j = 0; j < result.replans.size(); ++j) {
    const ReplanRecord& r = result.replans[j];
    const FiniteCheck replan = check.member("replans", j);
    replan.number("time", r.time);
    replan.number("applied", r.applied);
    replan.number("seconds", r.seconds);
    replan.outcome("value", r.value);
    for (std::size_t w = 0; w < r.waypoints.size(); ++w)
      replan.point("waypoints", w, r.waypoints[w]);
  }
  check.number("seconds", result.seconds);
}

Outcome outcome_percentile(std::vector<Outcome> outcomes, double p) {
  assert(!outcomes.empty() && p > 0.0 && p <= 100.0);
  std::sort(outcomes.begin(), outcomes.end(),
            [](const Outcome& a, const Outcome& b) { return b.better_than(a); });
  const auto rank =
      static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(outcomes.size())));
  return outcomes[std::clamp<std::size_t>(rank, 1, outcomes.size()) - 1];
}

TrialsSummary run_trials(const Scenario& scenario, const Result& plan,
                         const ClosedLoopSettings& settings, std::size_t count, std::size_t threads,
                         const StopCondition& stop,
                         const std::function<void(std::size_t done)>& progress) {
  if (count < 1 || count > 1000000)
    throw InputError("trials", std::to_string(count),
                     "must be a number of runs >= 1 and <= 1000000");
  (void)validate(scenario);
  settings.validate(scenario);
  const StopCondition inner = stop.external(std::chrono::steady_clock::now());
  std::vector<std::optional<ClosedLoopResult>> runs(count);
  std::mutex progress_mutex;
  std::size_t flown = 0;
  tbb::task_arena arena(threads > 0 ? static_cast<int>(threads) : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, count, [&](std::size_t k) {
      if (inner.reached({})) return;
      ClosedLoopSettings trial = settings;
      trial.seed = settings.seed + k;
      ClosedLoopResult run = run_closed_loop(scenario, plan, trial, inner);
      if (run.result.stats.termination != Termination::completed) return;  // cut short: no trial
      // (Only the outcome is kept: a long run's series and trajectory are large.)
      run.series = {};
      run.result.flight.trajectory = {};
      runs[k] = std::move(run);
      if (progress) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        progress(++flown);
      }
    });
  });
  TrialsSummary summary;
  std::size_t escaped = 0, replans = 0;
  for (const std::optional<ClosedLoopResult>& r : runs) {
    if (!r) {
      summary.termination = inner.termination({});
      continue;
    }
    summary.outcomes.push_back(r->result.value());
    if (r->result.value().escapes > 0) ++escaped;
    replans += r->replans.size();
    for (const ReplanRecord& record : r->replans) summary.replans_cut_short += record.cut_short;
  }
  if (summary.outcomes.empty()) {
    if (summary.termination == Termination::completed) summary.termination = Termination::stopped;
    return summary;  // stopped before any trial was flown: nothing to sum up
  }
  count = summary.outcomes.size();
  summary.median = outcome_percentile(summary.outcomes, 50.0);
  summary.p5 = outcome_percentile(summary.outcomes, 5.0);
  summary.p95 = outcome_percentile(summary.outcomes, 95.0);
  summary.escape_rate = static_cast<double>(escaped) / static_cast<double>(count);
  summary.mean_replans = static_cast<double>(replans) / static_cast<double>(count);
  check_finite(FiniteCheck("run_trials()", "summary."), summary);  // docs/numerics.md
  return summary;
}

void check_finite(const FiniteCheck& check, const TrialsSummary& summary) {
  for (std::size_t j = 0; j < summary.outcomes.size(); ++j)
    if (!(summary.outcomes[j].distance > -std::numeric_limits<double>::infinity()))
      check.outcome("outcomes[" + std::to_string(j) + "]", summary.outcomes[j]);
  check.outcome("median", summary.median);
  check.outcome("p5", summary.p5);
  check.outcome("p95", summary.p95);
  check.number("escape_rate", summary.escape_rate);
  check.number("mean_replans", summary.mean_replans);
}

}  // namespace sentinel
