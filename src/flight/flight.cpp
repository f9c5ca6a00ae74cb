#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "sentinel/error.hpp"
#include "sentinel/finite.hpp"
#include "sentinel/format.hpp"
#include "sentinel/flight.hpp"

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

GameReport play(const Scenario& scenario, const std::vector<Vec2>& waypoints,
                const std::vector<int>& order) {
  return play_legs(scenario, {{waypoints, -1}}, order);
}

GameReport play_legs(const Scenario& scenario, const std::vector<PursuerLeg>& legs,
                     const std::vector<int>& order) {
  return play_legs(scenario, legs, order, {});
}

GameReport simulate_legs(const Scenario& scenario, const std::vector<PursuerLeg>& legs,
                         const std::vector<int>& order,
                         const std::vector<EvaderPolicyAssignment>& assignments,
                         std::uint64_t seed) {
  validate_evader_policies(scenario, assignments);
  std::vector<std::unique_ptr<EvaderPolicy>> owned;
  std::vector<EvaderPolicy*> policies(scenario.evader_count(), nullptr);
  for (const EvaderPolicyAssignment& a : assignments) {
    owned.push_back(
        a.policy.make(seed + static_cast<std::uint64_t>(a.evader), 1e-6 * scenario.arena.scale()));
    policies[static_cast<std::size_t>(a.evader)] = owned.back().get();
  }
  return play_legs(scenario, legs, order, policies);
}

GameReport play_legs(const Scenario& scenario, const std::vector<PursuerLeg>& legs,
                     const std::vector<int>& order, const std::vector<EvaderPolicy*>& policies) {
  if (!order.empty()) validate_order(order, scenario.evader_count(), "order");
  for (std::size_t j = 0; j < legs.size(); ++j)
    if (legs[j].chase < -1 || legs[j].chase >= static_cast<int>(scenario.evader_count()))
      throw InputError("legs[" + std::to_string(j) + "].chase", std::to_string(legs[j].chase),
                       "must be an evader index of the scenario, 0 to " +
                           std::to_string(scenario.evader_count() - 1) + ", or none");
  const Game game(scenario);
  Simulator simulator(game);
  simulator.set_evader_policies(policies);
  GameReport report;
  GameState state = GameState::initial(scenario, game);

  RunOptions recording;
  recording.trajectory = &report.trajectory;
  for (std::size_t j = 0; j < legs.size(); ++j) {
    const PursuerLeg& leg = legs[j];
    if (!leg.times.empty()) {
      // The leg starts where the pursuer is, now: that sample is its own, not the user's.
      const std::string name = "legs[" + std::to_string(j) + "]";
      if (leg.times.size() != leg.waypoints.size())
        throw InputError(
            name + ".t", std::to_string(leg.times.size()) + " times",
            "needs one time per waypoint (" + std::to_string(leg.waypoints.size()) + ")");
      std::vector<double> times{0.0};
      times.insert(times.end(), leg.times.begin(), leg.times.end());
      std::vector<Vec2> points{state.pursuer};
      points.insert(points.end(), leg.waypoints.begin(), leg.waypoints.end());
      TrajectoryDriver trajectory_driver(game, std::move(times), std::move(points), state.time,
                                         {name + ".t", name + ".waypoints", 1});
      simulator.run(state, trajectory_driver, recording);
    } else {
      WaypointDriver waypoint_driver(leg.waypoints);
      simulator.run(state, waypoint_driver, recording);
    }
    if (leg.chase >= 0) {
      // The one-by-one policy for one evader: the minimax pursuit until it is caught (or
      // abandoned, when it can escape).
      PolicyDriver chase({leg.chase});
      simulator.run(state, chase, recording);
    }
  }

  // Evaders already out of the game lead the order, by the time they left it.
  const std::vector<int> gone = evaders_out_of_game(state);

  if (order.empty()) {
    report.order = gone;
    if (!state.over()) {
      const ValueResult best = state_value(game, state);
      report.order.insert(report.order.end(), best.order.begin(), best.order.end());
      report.exact = best.exact;
    } else {
      report.exact = true;  // nothing left to choose
    }
  } else {
    report.order = order;
  }

  RunOptions to_the_end = recording;
  to_the_end.until_game_over = true;
  PolicyDriver policy(report.order);
  simulator.run(state, policy, to_the_end);

  report.value = outcome_of(game, state);
  report.captures = captures_of(game, state);
  report.escapes = escapes_of(state);
  report.final_state = state;
  check_finite(FiniteCheck("play_legs()", "report."), report);  // docs/numerics.md
  return report;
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

void check_finite(const FiniteCheck& check, const GameReport& report) {
  check.outcome("value", report.value);
  check_finite(check, report.captures);
  check_finite(check.member("trajectory"), report.trajectory);
  check_finite(check.member("final_state"), report.final_state);
}

void check_finite(const FiniteCheck& check, const std::vector<PursuerLeg>& legs) {
  for (std::size_t j = 0; j < legs.size(); ++j) {
    const FiniteCheck leg = check.member("legs", j);
    for (std::size_t w = 0; w < legs[j].waypoints.size(); ++w)
      leg.point("waypoints", w, legs[j].waypoints[w]);
    for (std::size_t w = 0; w < legs[j].times.size(); ++w) leg.number("t", w, legs[j].times[w]);
  }
}

GameReport replay(const Scenario& scenario, const Solution& solution) {
  return play_legs(scenario, solution.legs, solution.report.order);
}

EscapeReason escape_reason(const Scenario& scenario, const EvaderState& evader) {
  // The simulator stops an escaping evader on the safe circle (to within its event
  // tolerance); an evader anywhere else was stopped by the time limit.
  const double tolerance = 1e-6 * scenario.arena.scale();
  return (evader.position - scenario.safe_house.center).norm() <=
                 scenario.safe_house.radius + tolerance
             ? EscapeReason::safe_house
             : EscapeReason::time_limit;
}

}  // namespace sentinel
