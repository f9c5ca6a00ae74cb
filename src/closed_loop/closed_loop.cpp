// run_closed_loop(): the loop of thesis Fig. 6.2 in simulation (docs/closed-loop.md "The loop").
#include "sentinel/closed_loop.hpp"

#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "sentinel/error.hpp"
#include "sentinel/evader_model.hpp"
#include "sentinel/finite.hpp"
#include "sentinel/format.hpp"
#include "sentinel/planner.hpp"
#include "sentinel/random.hpp"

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
  fast_enough(evader_robot, "closed_loop.evader_robot", scenario.evaders.speed, "evaders.speed");
  // Both robots' laws must be in the stability range (the faster one binds arrival_radius).
  gains(std::max(scenario.pursuer.speed, scenario.evaders.speed)).validate("closed_loop");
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

void ReplanSettings::validate(const std::string& prefix, double control_rate) const {
  if (!(std::isfinite(rate) && rate >= 0.0 && rate <= control_rate))
    throw InputError(prefix + ".rate", format_number(rate),
                     "must be a number of replans per second >= 0 (0: open loop) and <= the "
                     "control rate " +
                         format_number(control_rate));
  if (rate == 0.0) return;
  if (!(std::isfinite(budget) && budget > 0.0 && budget <= 1.0 / rate))
    throw InputError(prefix + ".budget", format_number(budget),
                     "must be a number of seconds > 0 and <= the replan period 1/rate = " +
                         format_number(1.0 / rate) + " s");
  if (nodes < 2 || nodes > 10000000)
    throw InputError(prefix + ".nodes", std::to_string(nodes),
                     "must be a node count >= 2 and <= 10000000");
}

namespace {

/// One step of the pursuer's waypoint planner: fly to a point, or chase an evader one-on-one.
struct PursuerStep {
  bool chase = false;
  Vec2 point{0.0, 0.0};
  int evader = -1;
  bool started = false;
};

std::vector<PursuerStep> pursuer_steps(const Result& plan) {
  std::vector<PursuerStep> steps;
  for (const PursuerLeg& leg : plan.legs) {
    for (const Vec2& w : leg.waypoints) steps.push_back({false, w, -1, false});
    if (leg.chase >= 0) steps.push_back({true, Vec2::Zero(), leg.chase, false});
  }
  // Then the one-by-one policy in the plan's order (thesis Fig. 6.2: "when the pursuer has
  // completed all waypoints ... the waypoint planner hands control over to the Isaacs
  // algorithm"); evaders already out of the game are skipped when their turn comes.
  for (int i : plan.order()) steps.push_back({true, Vec2::Zero(), i, false});
  return steps;
}

enum class Status { free, captured, escaped };

/// The waypoints of `steps` still ahead from `step`: the plan being flown, for a replan's warm
/// start (up to its first chase, which the tree's own chase edges stand for).
std::vector<Vec2> waypoints_ahead(const std::vector<PursuerStep>& steps, std::size_t step) {
  std::vector<Vec2> ahead;
  for (std::size_t j = step; j < steps.size() && !steps[j].chase; ++j)
    ahead.push_back(steps[j].point);
  return ahead;
}

}  // namespace

Scenario default_robot_scenario() {
  Scenario sc = default_scenario();
  sc.pursuer.position = {4.0, 2.5};
  sc.pursuer.speed = 0.15;
  sc.pursuer.capture_radius = 0.5;
  sc.evaders.speed = 0.1;
  sc.evaders.positions = {{0.0, 1.5}, {0.0, 4.0}};
  sc.simulation.time_step = automatic_time_step(sc);
  return sc;
}

ClosedLoopResult run_closed_loop(const Scenario& scenario, const Result& plan,
                                 const ClosedLoopSettings& settings) {
  (void)validate(scenario);
  settings.validate(scenario);
  const GameConstants game(scenario);
  const std::size_t n = scenario.evader_count();
  ClosedLoopResult result;
  result.planned = fly(scenario, plan.path());

  const double dt = 1.0 / settings.control_rate;
  MotionCapture capture(settings.motion_capture, settings.seed);
  const SteadyStateKalman model = steady_state_kalman(capture.period(), settings.kalman);
  std::vector<VelocityEstimator> filters(n + 1, VelocityEstimator(model));

  // Robot 0 is the pursuer, robot 1 + i evader i. Each starts at rest, facing its first goal
  // (the thesis' robots were placed by hand), which the guidance below computes from the
  // true poses this once.
  std::vector<RobotState> robots(n + 1);
  robots[0].pose.position = scenario.pursuer.position;
  for (std::size_t i = 0; i < n; ++i) robots[1 + i].pose.position = scenario.evaders.positions[i];
  std::vector<PursuerStep> steps = pursuer_steps(plan);
  const auto face = [](RobotState& robot, const Vec2& goal) {
    const Vec2 to = goal - robot.pose.position;
    if (to.norm() > 0.0) robot.pose.heading = std::atan2(to.y(), to.x());
  };
  std::vector<std::unique_ptr<EvaderPolicy>> policies(n);
  for (std::size_t i = 0; i < n; ++i) policies[i] = EvaderPolicySpec{}.make(0, 0.0);
  for (const EvaderPolicyAssignment& a : settings.evader_policies)
    policies[a.evader] = a.policy.make(
        evader_seed(settings.seed, static_cast<std::size_t>(a.evader)), settings.arrival_radius);
  for (std::size_t i = 0; i < n; ++i)
    face(robots[1 + i],
         policies[i]->goal(game, 0.0, scenario.pursuer.position, scenario.evaders.positions[i]));
  if (!steps.empty())
    face(robots[0], steps.front().chase
                        ? measured_intent(game, scenario.pursuer.position,
                                          scenario.evaders.positions[steps.front().evader])
                              .pursuer_goal
                        : steps.front().point);

  PolarController pursuer_control(settings.gains(scenario.pursuer.speed));
  std::vector<PolarController> evader_control(
      n, PolarController(settings.gains(scenario.evaders.speed)));
  std::vector<Pose> measured(n + 1);
  std::vector<bool> seen(n + 1, false);
  std::vector<Status> status(n, Status::free);
  std::size_t step = 0;
  bool was_turning = false;

  const auto truth = [&] {
    std::vector<Pose> poses;
    for (const RobotState& r : robots) poses.push_back(r.pose);
    return poses;
  };
  const auto free_count = [&] {
    return static_cast<std::size_t>(std::count(status.begin(), status.end(), Status::free));
  };
  const auto record = [&](double t, bool turning) {
    ClosedLoopSample s;
    s.time = t;
    s.pursuer = robots[0].pose;
    s.pursuer_speed = robots[0].speed;
    s.pursuer_estimate = filters[0].started() ? filters[0].position(t) : robots[0].pose.position;
    s.pursuer_speed_estimate = filters[0].started() ? filters[0].speed() : 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      s.evaders.push_back(robots[1 + i].pose);
      const VelocityEstimator& f = filters[1 + i];
      s.evader_estimates.push_back(f.started() ? f.position(t) : robots[1 + i].pose.position);
      s.evader_speed_estimates.push_back(f.started() ? f.speed() : 0.0);
    }
    s.stationary_turn = turning;
    result.series.push_back(std::move(s));
  };

  // The state as the estimators see it, and a replan from it (nothing when some player has
  // not been seen yet, or no evader is left).
  const bool replanning = settings.replan.rate > 0.0;
  double next_replan = replanning ? 1.0 / settings.replan.rate : 0.0;
  std::optional<std::vector<PursuerStep>> pending;
  double pending_at = 0.0;
  const auto inside = [&](const Vec2& x) { return clamp_to_arena(game.arena, x); };
  const auto replan_from =
      [&](double t) -> std::optional<std::pair<ReplanRecord, std::vector<PursuerStep>>> {
    for (std::size_t r = 0; r <= n; ++r)
      if (!filters[r].started() && (r == 0 || status[r - 1] == Status::free)) return std::nullopt;
    // The plan takes over `budget` from now: it is made for the state predicted for then.
    // Each evader goes on at its estimated velocity; the pursuer flies on along its current
    // goals at full speed (the last of them a chase's x*, as the guidance would).
    const double then = t + settings.replan.budget;
    GameState now;
    now.time = then;
    Vec2 pursuer = filters[0].position(t);
    double travel = scenario.pursuer.speed * settings.replan.budget;
    std::size_t ahead = step;  // the first of the plan's steps not reached by then
    for (; ahead < steps.size() && travel > 0.0; ++ahead) {
      Vec2 goal = steps[ahead].point;
      if (steps[ahead].chase) {
        const auto e = static_cast<std::size_t>(steps[ahead].evader);
        if (status[e] != Status::free) continue;
        goal = measured_intent(game, pursuer, filters[1 + e].position(t)).pursuer_goal;
      }
      const Vec2 to = goal - pursuer;
      const double leg = to.norm();
      if (steps[ahead].chase || travel < leg) {
        if (leg > 0.0) pursuer += std::min(travel, leg) / leg * to;
        break;
      }
      pursuer = goal;  // a waypoint passed by then: the warm start begins after it
      travel -= leg;
    }
    now.pursuer = inside(pursuer);
    for (std::size_t i = 0; i < n; ++i) {
      EvaderState ev;
      ev.status = status[i] == Status::captured  ? EvaderStatus::captured
                  : status[i] == Status::escaped ? EvaderStatus::escaped
                                                 : EvaderStatus::free;
      ev.position = robots[1 + i].pose.position;
      if (ev.status == EvaderStatus::free) {
        ev.position = inside(filters[1 + i].position(then));
        // An estimate inside the safe house: that evader is as good as home.
        if (game.in_safe_house(ev.position, game.epsilon)) ev.status = EvaderStatus::escaped;
      }
      now.evaders.push_back(ev);
    }
    if (now.free_count() == 0 || then >= game.time_limit) return std::nullopt;
    const Continuation rest = continuation(scenario, now);
    PlannerSettings planner;
    planner.max_nodes = settings.replan.nodes;
    planner.time_budget = settings.replan.budget;
    planner.seed = stream_seed(settings.seed, 1000 + result.replans.size());
    planner.threads = 1;  // trials run side by side (run_trials), one per core
    const auto started = std::chrono::steady_clock::now();
    try {
      (void)validate(rest.scenario);
    } catch (const InputError&) {
      ++result.replans_skipped;  // an estimate no scenario allows: fly on with the plan in hand
      return std::nullopt;
    }
    const Plan fresh = replan(rest.scenario, planner, waypoints_ahead(steps, ahead));
    ReplanRecord entry;
    entry.time = t;
    entry.applied = t + settings.replan.budget;
    entry.nodes = fresh.summary.nodes;
    entry.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    entry.cut_short = fresh.summary.termination == Termination::time_budget;
    entry.value = fresh.result.value();
    entry.evaders = rest.evaders;
    entry.waypoints = fresh.waypoints();
    std::vector<PursuerStep> next;
    for (const Vec2& w : fresh.waypoints()) next.push_back({false, w, -1, false});
    for (int j : fresh.result.order()) {
      entry.order.push_back(rest.evaders[j]);
      next.push_back({true, Vec2::Zero(), rest.evaders[j], false});
    }
    return std::pair{std::move(entry), std::move(next)};
  };

  std::size_t frame = 0;
  record(0.0, false);
  for (std::size_t tick = 0;; ++tick) {
    const double t = static_cast<double>(tick) * dt;
    if (free_count() == 0 || t >= game.time_limit) {
      result.seconds = std::min(t, game.time_limit);  // (the last period ends at the limit)
      break;
    }
    // Sensing: every frame exposed by now, and what has been delivered.
    while (static_cast<double>(frame) * capture.period() <= t + 1e-12 * (1.0 + t)) {
      capture.expose(static_cast<double>(frame) * capture.period(), truth());
      ++frame;
    }
    for (const MotionCaptureFrame& f : capture.deliver(t)) {
      for (std::size_t r = 0; r <= n; ++r) {
        if (!f.poses[r]) continue;
        measured[r] = *f.poses[r];
        seen[r] = true;
        if (!filters[r].started())
          filters[r].start(f.time, measured[r].position);
        else
          filters[r].update(f.time, measured[r].position);
      }
    }

    // Replanning (thesis §7.2), from the estimated state: its plan takes over `budget` later
    // (a plan due now takes over before the next replan starts, which warm-starts from it).
    if (pending && t + 1e-12 >= pending_at) {
      steps = std::move(*pending);
      pending.reset();
      step = 0;
      result.replans.back().taken_over = true;
    }
    if (replanning && t + 1e-12 >= next_replan) {
      // The next one a whole period after this one started (not on a fixed schedule, which
      // the control periods may lag by up to one): the budget is at most the period, so this
      // plan always takes over before the next replan starts.
      next_replan = t + 1.0 / settings.replan.rate;
      if (auto made = replan_from(t)) {
        result.replans.push_back(std::move(made->first));
        pending = std::move(made->second);
        pending_at = result.replans.back().applied;
      }
    }

    // Guidance and control, on the measured poses only.
    std::vector<PolarCommand> commands(n + 1);
    if (seen[0]) {
      while (step < steps.size()) {
        PursuerStep& s = steps[step];
        if (!s.chase) {
          if (!s.started) pursuer_control.set_goal(s.point, measured[0]), s.started = true;
          if (pursuer_control.arrived(measured[0])) {
            ++step;
            continue;
          }
          commands[0] = pursuer_control.command(measured[0]);
          break;
        }
        const auto e = static_cast<std::size_t>(s.evader);
        if (status[e] != Status::free) {
          ++step;
          continue;
        }
        if (!seen[1 + e]) break;  // not seen yet: wait
        const MeasuredIntent intent =
            measured_intent(game, measured[0].position, measured[1 + e].position);
        if (intent.escaping) {  // abandoned, as the one-by-one policy abandons it
          ++step;
          continue;
        }
        pursuer_control.set_goal(intent.pursuer_goal, measured[0]);
        commands[0] = pursuer_control.command(measured[0]);
        break;
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (status[i] != Status::free || !seen[0] || !seen[1 + i]) continue;
      evader_control[i].set_goal(
          policies[i]->goal(game, t, measured[0].position, measured[1 + i].position),
          measured[1 + i]);
      commands[1 + i] = evader_control[i].command(measured[1 + i]);
    }
    const bool turning = commands[0].stationary_turn;
    if (turning && !was_turning) ++result.stationary_turns;
    was_turning = turning;

    // The robots move (a captured or escaped evader stops where it is); the last period ends
    // at the time limit.
    const double h = std::min(dt, game.time_limit - t);
    const std::vector<RobotState> before = robots;
    robots[0] =
        advance(robots[0], commands[0].speed, commands[0].turn_rate, h, settings.pursuer_robot);
    for (std::size_t i = 0; i < n; ++i)
      if (status[i] == Status::free)
        robots[1 + i] = advance(robots[1 + i], commands[1 + i].speed, commands[1 + i].turn_rate, h,
                                settings.evader_robot);

    // Events, on the true state: a capture at the step's closest approach within r, an escape
    // on reaching the safe house.
    for (std::size_t i = 0; i < n; ++i) {
      if (status[i] != Status::free) continue;
      const auto [s, gap] =
          closest_approach(before[0].pose.position, robots[0].pose.position,
                           before[1 + i].pose.position, robots[1 + i].pose.position);
      if (gap <= game.capture_radius + game.epsilon) {
        const Vec2 at = before[1 + i].pose.position +
                        s * (robots[1 + i].pose.position - before[1 + i].pose.position);
        status[i] = Status::captured;
        result.captures.push_back(
            {static_cast<int>(i), t + s * h, at, game.capture_distance(at), false});
      } else if (game.in_safe_house(robots[1 + i].pose.position, game.epsilon)) {
        status[i] = Status::escaped;
        result.escapes.push_back(static_cast<int>(i));
        result.escape_times.push_back(t + h);  // (found at the period's end)
      }
    }
    record(t + h, turning);
  }
  // Evaders still free at the time limit count as escapes (docs/model.md §2).
  for (std::size_t i = 0; i < n; ++i)
    if (status[i] == Status::free) {
      result.escapes.push_back(static_cast<int>(i));
      result.escape_times.push_back(result.seconds);
    }
  std::sort(result.captures.begin(), result.captures.end(),
            [](const CaptureEvent& a, const CaptureEvent& b) { return a.time < b.time; });
  result.achieved.escapes = static_cast<int>(result.escapes.size());
  for (const CaptureEvent& c : result.captures)
    result.achieved.distance = std::min(result.achieved.distance, c.distance);
  check_finite(FiniteCheck("run_closed_loop()", "result."), result);  // docs/numerics.md
  return result;
}

void check_finite(const FiniteCheck& check, const ClosedLoopResult& result) {
  check_finite(check.member("planned"), result.planned);
  check.outcome("achieved", result.achieved);
  check_finite(check, result.captures);
  for (std::size_t j = 0; j < result.escape_times.size(); ++j)
    check.number("escape_times", j, result.escape_times[j]);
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
                         const ClosedLoopSettings& settings, std::size_t count,
                         std::size_t threads) {
  if (count < 1 || count > 1000000)
    throw InputError("--trials", std::to_string(count),
                     "must be a number of runs >= 1 and <= 1000000");
  (void)validate(scenario);
  settings.validate(scenario);
  std::vector<ClosedLoopResult> runs(count);
  tbb::task_arena arena(threads > 0 ? static_cast<int>(threads) : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, count, [&](std::size_t k) {
      ClosedLoopSettings trial = settings;
      trial.seed = settings.seed + k;
      runs[k] = run_closed_loop(scenario, plan, trial);
      runs[k].series.clear();  // (only the outcome is kept: a long run's series is large)
      runs[k].series.shrink_to_fit();
    });
  });
  TrialsSummary summary;
  std::size_t escaped = 0, replans = 0;
  for (const ClosedLoopResult& r : runs) {
    summary.outcomes.push_back(r.achieved);
    if (r.achieved.escapes > 0) ++escaped;
    replans += r.replans.size();
    for (const ReplanRecord& record : r.replans) summary.replans_cut_short += record.cut_short;
  }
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
