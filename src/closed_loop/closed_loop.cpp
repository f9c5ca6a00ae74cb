// run_closed_loop(): the loop of thesis Fig. 6.2 in simulation (docs/closed-loop.md "The loop").
#include "sentinel/closed_loop.hpp"

#include <cmath>
#include <limits>

#include "sentinel/error.hpp"
#include "sentinel/evader_model.hpp"
#include "sentinel/format.hpp"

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
}

namespace {

/// One step of the pursuer's waypoint planner: fly to a point, or chase an evader one-on-one.
struct PursuerStep {
  bool chase = false;
  Vec2 point{0.0, 0.0};
  int evader = -1;
  bool started = false;
};

std::vector<PursuerStep> pursuer_steps(const Solution& plan) {
  std::vector<PursuerStep> steps;
  for (const PursuerLeg& leg : plan.legs) {
    for (const Vec2& w : leg.waypoints) steps.push_back({false, w, -1, false});
    if (leg.chase >= 0) steps.push_back({true, Vec2::Zero(), leg.chase, false});
  }
  // Then the one-by-one policy in the plan's order (thesis Fig. 6.2: "when the pursuer has
  // completed all waypoints ... the waypoint planner hands control over to the Isaacs
  // algorithm"); evaders already out of the game are skipped when their turn comes.
  for (int i : plan.report.order) steps.push_back({true, Vec2::Zero(), i, false});
  return steps;
}

/// The closest approach of two points moving evenly from a0, b0 to a1, b1 over a step: the
/// fraction of the step at which it happens, and the distance then.
std::pair<double, double> closest_approach(const Vec2& a0, const Vec2& a1, const Vec2& b0,
                                           const Vec2& b1) {
  const Vec2 d0 = b0 - a0, dd = (b1 - a1) - d0;
  const double s =
      dd.squaredNorm() > 0.0 ? std::clamp(-d0.dot(dd) / dd.squaredNorm(), 0.0, 1.0) : 0.0;
  return {s, (d0 + s * dd).norm()};
}

enum class Status { free, captured, escaped };

/// What the guidance of both sides makes of a measured pair. The evader model needs
/// |e − p| > r; noise or latency can put the measured pair within r while the true one is
/// not (yet) a capture, and then there is no dominance region: the evader flees straight away
/// from where it sees the pursuer, and the pursuer makes for where it sees the evader.
struct MeasuredIntent {
  Vec2 evader_goal, pursuer_goal;
  bool escaping = false;
};
MeasuredIntent measured_intent(const Game& game, const Vec2& p, const Vec2& e) {
  const Vec2 away = e - p;
  if (away.norm() > game.capture_radius + game.epsilon) {
    const EvaderIntent intent = evader_intent(game, p, e);
    return {intent.target, intent.target, intent.escaping};
  }
  const Vec2 direction = away.norm() > 0.0 ? Vec2(away.normalized()) : Vec2(-1.0, 0.0);
  return {e + game.arena.scale() * direction, e, false};
}

}  // namespace

ClosedLoopResult run_closed_loop(const Scenario& scenario, const Solution& plan,
                                 const ClosedLoopSettings& settings) {
  (void)validate(scenario);
  settings.validate(scenario);
  const Game game(scenario);
  const std::size_t n = scenario.evader_count();
  ClosedLoopResult result;
  result.planned = replay(scenario, plan);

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
  for (std::size_t i = 0; i < n; ++i)
    face(robots[1 + i],
         measured_intent(game, scenario.pursuer.position, scenario.evaders.positions[i])
             .evader_goal);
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

  std::size_t frame = 0;
  record(0.0, false);
  for (std::size_t tick = 0;; ++tick) {
    const double t = static_cast<double>(tick) * dt;
    if (free_count() == 0 || t >= game.time_limit) {
      result.seconds = t;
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
      const MeasuredIntent intent =
          measured_intent(game, measured[0].position, measured[1 + i].position);
      evader_control[i].set_goal(intent.evader_goal, measured[1 + i]);
      commands[1 + i] = evader_control[i].command(measured[1 + i]);
    }
    const bool turning = commands[0].stationary_turn;
    if (turning && !was_turning) ++result.stationary_turns;
    was_turning = turning;

    // The robots move (a captured or escaped evader stops where it is).
    const std::vector<RobotState> before = robots;
    robots[0] =
        advance(robots[0], commands[0].speed, commands[0].turn_rate, dt, settings.pursuer_robot);
    for (std::size_t i = 0; i < n; ++i)
      if (status[i] == Status::free)
        robots[1 + i] = advance(robots[1 + i], commands[1 + i].speed, commands[1 + i].turn_rate, dt,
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
            {static_cast<int>(i), t + s * dt, at, game.capture_distance(at), false});
      } else if (game.in_safe_house(robots[1 + i].pose.position, game.epsilon)) {
        status[i] = Status::escaped;
        result.escapes.push_back(static_cast<int>(i));
      }
    }
    record(t + dt, turning);
  }
  // Evaders still free at the time limit count as escapes (docs/model.md §2).
  for (std::size_t i = 0; i < n; ++i)
    if (status[i] == Status::free) result.escapes.push_back(static_cast<int>(i));
  std::sort(result.captures.begin(), result.captures.end(),
            [](const CaptureEvent& a, const CaptureEvent& b) { return a.time < b.time; });
  result.achieved.escapes = static_cast<int>(result.escapes.size());
  for (const CaptureEvent& c : result.captures)
    result.achieved.distance = std::min(result.achieved.distance, c.distance);
  return result;
}

}  // namespace sentinel
