// Flying a path in the exact model (sentinel/flight.hpp).
#include "sentinel/flight.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "sentinel/error.hpp"
#include "sentinel/finite.hpp"
#include "sentinel/format.hpp"
#include "sentinel/random.hpp"

namespace sentinel {

void validate_order(const std::vector<int>& order, std::size_t evader_count,
                    const std::string& field) {
  std::string text = "[";
  for (std::size_t j = 0; j < order.size(); ++j) {
    if (j) text += ',';
    text += std::to_string(order[j]);
  }
  text += "]";
  const std::string rule =
      "must list every evader index 0.." + std::to_string(evader_count - 1) + " exactly once";
  if (order.size() != evader_count) throw InputError(field, text, rule);
  std::vector<bool> seen(evader_count, false);
  for (int i : order) {
    if (i < 0 || static_cast<std::size_t>(i) >= evader_count || seen[i])
      throw InputError(field, text, rule);
    seen[i] = true;
  }
}

PursuitProgram::PursuitProgram(const std::vector<PursuerLeg>& legs, const std::vector<int>& order) {
  for (std::size_t j = 0; j < legs.size(); ++j) {
    const PursuerLeg& leg = legs[j];
    for (std::size_t k = 0; k < leg.waypoints.size(); ++k) {
      Step step;
      step.point = leg.waypoints[k];
      if (!leg.times.empty() && k < leg.times.size()) step.time = leg.times[k];
      if (k < leg.headings.size()) step.heading = leg.headings[k];
      step.leg = j;
      steps_.push_back(step);
    }
    if (leg.chase >= 0) {
      Step step;
      step.kind = Step::Kind::chase;
      step.evader = leg.chase;
      step.leg = j;
      steps_.push_back(step);
    }
  }
  append_policy(order);
}

void PursuitProgram::append_policy(const std::vector<int>& order) {
  // The one-by-one policy (thesis Fig. 6.2: "when the pursuer has completed all waypoints ...
  // the waypoint planner hands control over to the Isaacs algorithm").
  const std::size_t policy_leg = steps_.empty() ? 0 : steps_.back().leg + 1;
  for (int i : order) {
    Step step;
    step.kind = Step::Kind::chase;
    step.evader = i;
    step.leg = policy_leg;
    steps_.push_back(step);
  }
}

std::vector<Vec2> PursuitProgram::waypoints_ahead(std::size_t from) const {
  std::vector<Vec2> ahead;
  for (std::size_t j = from; j < steps_.size() && steps_[j].kind == Step::Kind::waypoint; ++j)
    ahead.push_back(steps_[j].point);
  return ahead;
}

namespace {

/// The program's steps [begin, end) that share one leg and one kind: what one driver flies.
struct Stretch {
  std::size_t begin, end;
};

std::vector<Stretch> stretches(const PursuitProgram& program) {
  std::vector<Stretch> out;
  for (std::size_t k = 0; k < program.size();) {
    const auto& first = program[k];
    std::size_t e = k + 1;
    while (e < program.size() && program[e].leg == first.leg && program[e].kind == first.kind) ++e;
    out.push_back({k, e});
    k = e;
  }
  return out;
}

void check_legs(const Scenario& scenario, const std::vector<PursuerLeg>& legs) {
  for (std::size_t j = 0; j < legs.size(); ++j) {
    // A vehicle reaches poses (docs/model.md §7): a heading per waypoint, and no schedule; a
    // point pursuer has no heading to reach.
    const std::string name = "legs[" + std::to_string(j) + "]";
    if (scenario.pursuer.is_vehicle()) {
      if (legs[j].headings.size() != legs[j].waypoints.size())
        throw InputError(name + ".headings", std::to_string(legs[j].headings.size()) + " headings",
                         "a pursuer with a turn radius flies poses: one heading per waypoint (" +
                             std::to_string(legs[j].waypoints.size()) +
                             "; in a list of waypoints, [x, y, heading] each)");
      if (!legs[j].times.empty())
        throw InputError(name + ".t", "given",
                         "a timed leg is flown straight between samples, which a pursuer with a "
                         "turn radius cannot; give waypoints with headings");
      for (std::size_t k = 0; k < legs[j].headings.size(); ++k)
        if (!std::isfinite(legs[j].headings[k]))
          throw InputError(name + ".headings[" + std::to_string(k) + "]",
                           format_number(legs[j].headings[k]), "must be a finite number (rad)");
    } else if (!legs[j].headings.empty()) {
      const Vec2 first = legs[j].waypoints.empty() ? Vec2::Zero() : legs[j].waypoints[0];
      throw InputError(name + ".waypoints[0]",
                       "[" + format_number(first.x()) + ", " + format_number(first.y()) + ", " +
                           format_number(legs[j].headings[0]) + "]",
                       "is a pose [x, y, heading]: only a pursuer with a turn radius "
                       "(pursuer.turn_radius) reaches headings; give points [x, y]");
    }
    if (legs[j].chase < -1 || legs[j].chase >= static_cast<int>(scenario.evader_count()))
      throw InputError("legs[" + std::to_string(j) + "].chase", std::to_string(legs[j].chase),
                       "must be an evader index of the scenario, 0 to " +
                           std::to_string(scenario.evader_count() - 1) + ", or none");
    if (!legs[j].times.empty() && legs[j].times.size() != legs[j].waypoints.size())
      throw InputError(
          "legs[" + std::to_string(j) + "].t", std::to_string(legs[j].times.size()) + " times",
          "needs one time per waypoint (" + std::to_string(legs[j].waypoints.size()) + ")");
  }
}

}  // namespace

Flight fly(const Scenario& scenario, const PursuerPath& path, const FlightOptions& options) {
  if (!path.order.empty()) validate_order(path.order, scenario.evader_count(), "order");
  check_legs(scenario, path.legs);
  validate_evader_policies(scenario, options.evader_policies);
  const GameConstants game(scenario);
  // Each deviating evader's randomness from its own stream of the one seed.
  std::vector<std::unique_ptr<EvaderPolicy>> owned;
  std::vector<EvaderPolicy*> policies(scenario.evader_count(), nullptr);
  for (const EvaderPolicyAssignment& a : options.evader_policies) {
    owned.push_back(a.policy.make(evader_seed(options.seed, static_cast<std::size_t>(a.evader)),
                                  1e-6 * scenario.arena.scale()));
    policies[static_cast<std::size_t>(a.evader)] = owned.back().get();
  }
  for (std::size_t i = 0; i < options.policies.size() && i < policies.size(); ++i)
    if (options.policies[i]) {
      require_point_pursuer(scenario, "an evader policy");
      policies[i] = options.policies[i];
    }
  Simulator simulator(game);
  simulator.set_evader_policies(policies);
  Flight flight;
  GameState state = GameState::initial(scenario, game);

  RunOptions recording;
  if (options.record) recording.trajectory = &flight.trajectory;
  // The legs, stretch by stretch: the waypoints of a leg (at full speed, or on its schedule),
  // then its chase. Each stretch is one run of the simulator, whose step control restarts with
  // it, so that a path flown in legs and the same path flown leg by leg agree bit for bit.
  const PursuitProgram legs(path.legs, {});
  // Who was chased from when (each driver's own record: an evader that can escape is passed
  // over), so that each capture is told whether it was the chase's or incidental.
  std::vector<PolicyDriver::ChaseStart> chases;
  const auto record_chases = [&](const PolicyDriver& driver, double until) {
    for (const PolicyDriver::ChaseStart& c : driver.chase_starts()) chases.push_back(c);
    chases.push_back({until, -1});  // after the stretch: waypoints, or the next chase
  };
  for (const Stretch& s : stretches(legs)) {
    const PursuitProgram::Step& first = legs[s.begin];
    if (first.kind == PursuitProgram::Step::Kind::chase) {
      // The one-by-one policy for one evader: the minimax pursuit until it is caught (or
      // abandoned, when it can escape).
      PolicyDriver chase({first.evader});
      simulator.run(state, chase, recording);
      record_chases(chase, state.time);
      continue;
    }
    std::vector<Vec2> points;
    for (std::size_t k = s.begin; k < s.end; ++k) points.push_back(legs[k].point);
    if (first.timed()) {
      // The leg starts where the pursuer is, now: that sample is its own, not the user's.
      const std::string name = "legs[" + std::to_string(first.leg) + "]";
      std::vector<double> times{0.0};
      for (std::size_t k = s.begin; k < s.end; ++k) times.push_back(legs[k].time);
      points.insert(points.begin(), state.pursuer);
      TrajectoryDriver trajectory_driver(game, std::move(times), std::move(points), state.time,
                                         {name + ".t", name + ".waypoints", 1});
      simulator.run(state, trajectory_driver, recording);
    } else if (game.turn_radius > 0.0) {
      std::vector<Pose> poses;
      for (std::size_t k = s.begin; k < s.end; ++k)
        poses.push_back({legs[k].point, legs[k].heading});
      PosePathDriver pose_driver(std::move(poses));
      simulator.run(state, pose_driver, recording);
    } else {
      WaypointDriver waypoint_driver(std::move(points));
      simulator.run(state, waypoint_driver, recording);
    }
  }

  // Then the one-by-one policy: evaders already out of the game lead the order, by the time
  // they left it; an order left empty is V's at this state.
  const std::vector<int> gone = evaders_out_of_game(state);
  if (path.order.empty()) {
    flight.order = gone;
    if (!state.over()) {
      const ValueResult best = state_value(game, state);
      flight.order.insert(flight.order.end(), best.order.begin(), best.order.end());
      flight.exact = best.exact;
    } else {
      flight.exact = true;  // nothing left to choose
    }
  } else {
    flight.order = path.order;
  }

  RunOptions to_the_end = recording;
  to_the_end.until_game_over = true;
  PolicyDriver policy(flight.order);
  simulator.run(state, policy, to_the_end);
  record_chases(policy, state.time);

  flight.value = outcome_of(game, state);
  flight.captures = captures_of(game, state);
  flight.escape_events = escape_events_of(game, state);
  // A capture inside a step belongs to the chase that step began: the last change of target
  // strictly before it (the step after a capture may already chase the next evader).
  for (CaptureEvent& c : flight.captures) {
    const PolicyDriver::ChaseStart* during = nullptr;
    for (const PolicyDriver::ChaseStart& start : chases)
      if (start.time < c.time || (start.time == c.time && during == nullptr)) during = &start;
    c.chasing = during ? during->evader : -1;
  }
  flight.final_state = state;
  check_finite(FiniteCheck("fly()", "flight."), flight);  // docs/numerics.md
  return flight;
}

std::vector<int> capture_order(const Flight& flight) {
  struct Event {
    double time;
    int evader;
  };
  std::vector<Event> events;
  for (const CaptureEvent& c : flight.captures) events.push_back({c.time, c.evader});
  for (const EscapeEvent& e : flight.escape_events) events.push_back({e.time, e.evader});
  std::sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
    return a.time != b.time ? a.time < b.time : a.evader < b.evader;
  });
  std::vector<int> order;
  for (const Event& e : events) order.push_back(e.evader);
  for (int i : flight.order)
    if (std::find(order.begin(), order.end(), i) == order.end()) order.push_back(i);
  return order;
}

std::vector<Vec2> all_waypoints(const std::vector<PursuerLeg>& legs) {
  std::vector<Vec2> out;
  for (const PursuerLeg& leg : legs)
    out.insert(out.end(), leg.waypoints.begin(), leg.waypoints.end());
  return out;
}

void check_finite(const FiniteCheck& check, const Trajectory& trajectory) {
  for (std::size_t j = 0; j < trajectory.t.size(); ++j) check.number("t", j, trajectory.t[j]);
  for (std::size_t j = 0; j < trajectory.pursuer.size(); ++j)
    check.point("pursuer", j, trajectory.pursuer[j]);
  for (std::size_t i = 0; i < trajectory.evaders.size(); ++i)
    for (std::size_t j = 0; j < trajectory.evaders[i].size(); ++j)
      check.point("evaders", i, j, trajectory.evaders[i][j]);
}

void check_finite(const FiniteCheck& check, const std::vector<CaptureEvent>& captures) {
  for (std::size_t j = 0; j < captures.size(); ++j) {
    const FiniteCheck event = check.member("captures", j);
    event.number("time", captures[j].time);
    event.point("point", captures[j].point);
    event.number("distance", captures[j].distance);
  }
}

void check_finite(const FiniteCheck& check, const Flight& flight) {
  check.outcome("value", flight.value);
  check_finite(check, flight.captures);
  check_finite(check.member("trajectory"), flight.trajectory);
  check_finite(check.member("final_state"), flight.final_state);
}

void check_finite(const FiniteCheck& check, const std::vector<PursuerLeg>& legs) {
  for (std::size_t j = 0; j < legs.size(); ++j) {
    const FiniteCheck leg = check.member("legs", j);
    for (std::size_t w = 0; w < legs[j].waypoints.size(); ++w)
      leg.point("waypoints", w, legs[j].waypoints[w]);
    for (std::size_t w = 0; w < legs[j].times.size(); ++w) leg.number("t", w, legs[j].times[w]);
  }
}

EscapeReason escape_reason(const Scenario& scenario, const EvaderState& evader) {
  // As escape_events_of decides it.
  const double tolerance = 1e-6 * scenario.arena.scale();
  return (evader.position - scenario.safe_house.center).norm() <=
                 scenario.safe_house.radius + tolerance
             ? EscapeReason::safe_house
             : EscapeReason::time_limit;
}

std::vector<std::string> flight_warnings(const Scenario& scenario, const Flight& flight) {
  std::vector<std::string> warnings = validate(scenario);
  for (const CaptureEvent& c : flight.captures)
    if (c.knife_edge)
      warnings.push_back("evader " + std::to_string(c.evader) +
                         " is caught on an open-loop leg that comes no closer than the capture "
                         "radius allows by a hair (a knife-edge): the continuous game may not "
                         "have this capture (docs/model.md, \"Knife-edge captures\")");
  for (std::string& w : time_limit_warnings(scenario, flight)) warnings.push_back(std::move(w));
  return warnings;
}

int evaders_free_at_time_limit(const Flight& flight) {
  return static_cast<int>(
      std::count_if(flight.escape_events.begin(), flight.escape_events.end(),
                    [](const EscapeEvent& e) { return e.reason == EscapeReason::time_limit; }));
}

std::vector<std::string> time_limit_warnings(const Scenario& scenario, const Flight& flight) {
  std::vector<std::string> warnings;
  for (const EscapeEvent& e : flight.escape_events)
    if (e.reason == EscapeReason::time_limit)
      warnings.push_back("evader " + std::to_string(e.evader) +
                         " is still free at the time limit (simulation.time_limit = " +
                         format_number(scenario.simulation.time_limit) +
                         " s) and counts as escaped: the game did not end; give a longer "
                         "simulation.time_limit (docs/model.md §2)");
  return warnings;
}

Result policy_result(const Scenario& scenario) {
  return flown_result(scenario, "policy", {});
}

Result flown_result(const Scenario& scenario, const std::string& method, const PursuerPath& path,
                    const FlightOptions& options) {
  Result result;
  result.method = method;
  result.legs = path.legs;
  result.flight = fly(scenario, path, options);
  result.stats.timed = false;
  return result;
}

}  // namespace sentinel
