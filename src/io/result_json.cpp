// Results as JSON: everything needed to replay a game with another simulator.
#include "sentinel/result_json.hpp"

#include <cmath>

#include "sentinel/error.hpp"
#include "sentinel/io.hpp"

namespace sentinel {

nlohmann::json point_to_json(const Vec2& x) {
  return nlohmann::json::array({x.x(), x.y()});
}

nlohmann::json points_to_json(const std::vector<Vec2>& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const Vec2& w : points) out.push_back(point_to_json(w));
  return out;
}

nlohmann::json outcome_to_json(const Outcome& outcome) {
  nlohmann::json j = {{"escapes", outcome.escapes}};
  j["distance"] = std::isfinite(outcome.distance) ? nlohmann::json(outcome.distance) : nullptr;
  return j;
}

nlohmann::json legs_to_json(const std::vector<PursuerLeg>& legs) {
  nlohmann::json out = nlohmann::json::array();
  for (const PursuerLeg& leg : legs) {
    nlohmann::json j = {{"waypoints", points_to_json(leg.waypoints)},
                        {"chase", leg.chase >= 0 ? nlohmann::json(leg.chase) : nullptr}};
    if (!leg.times.empty()) j["t"] = leg.times;
    if (!leg.headings.empty()) j["headings"] = leg.headings;  // a vehicle's poses
    out.push_back(std::move(j));
  }
  return out;
}

nlohmann::json trajectory_to_json(const Trajectory& trajectory) {
  nlohmann::json evaders = nlohmann::json::array();
  for (const auto& path : trajectory.evaders) evaders.push_back(points_to_json(path));
  nlohmann::json out = {
      {"t", trajectory.t}, {"pursuer", points_to_json(trajectory.pursuer)}, {"evaders", evaders}};
  if (!trajectory.heading.empty()) out["heading"] = trajectory.heading;  // a vehicle's
  return out;
}

nlohmann::json stats_to_json(const Stats& stats) {
  nlohmann::json j = {{"termination", termination_name(stats.termination)},
                      {"message", stats.message},
                      {"iterations", stats.iterations}};
  if (stats.timed) j["seconds"] = stats.seconds;
  return j;
}

nlohmann::json flight_to_json(const Flight& flight) {
  nlohmann::json captures = nlohmann::json::array();
  for (const CaptureEvent& c : flight.captures)
    captures.push_back({{"evader", c.evader},
                        {"time", c.time},
                        {"point", point_to_json(c.point)},
                        {"distance", c.distance},
                        {"knife_edge", c.knife_edge},
                        {"chasing", c.chasing >= 0 ? nlohmann::json(c.chasing) : nullptr},
                        {"incidental", c.incidental()}});
  nlohmann::json escapes = nlohmann::json::array();
  for (const EscapeEvent& e : flight.escape_events)
    escapes.push_back({{"evader", e.evader},
                       {"time", e.time},
                       {"point", point_to_json(e.point)},
                       {"reason", escape_reason_name(e.reason)}});
  return {
      {"value", outcome_to_json(flight.value)},
      {"exact", flight.exact ? nlohmann::json(*flight.exact) : nlohmann::json(nullptr)},
      {"order", flight.order},
      {"capture_order", capture_order(flight)},
      {"captures", captures},
      {"escape_events", escapes},
      {"trajectory", trajectory_to_json(flight.trajectory)},
  };
}

nlohmann::json result_to_json(const Scenario& scenario, const Result& result,
                              const std::string& kind) {
  nlohmann::json j = flight_to_json(result.flight);
  j["format"] = kJsonFormat;
  j["kind"] = kind;
  j["scenario"] = scenario_to_json(scenario);
  j["warnings"] = flight_warnings(scenario, result.flight);
  j["method"] = result.method;
  j["legs"] = legs_to_json(result.legs);
  j["waypoints"] = points_to_json(all_waypoints(result.legs));
  j["stats"] = stats_to_json(result.stats);
  return j;
}

nlohmann::json simulation_to_json(const Scenario& scenario, const Result& result,
                                  const std::vector<EvaderPolicyAssignment>& assignments) {
  nlohmann::json j = result_to_json(scenario, result, "simulation");
  if (!assignments.empty()) {
    nlohmann::json names = nlohmann::json::array();
    for (const EvaderPolicyAssignment& a : assignments)
      names.push_back(std::to_string(a.evader) + "=" + a.policy.text());
    j["evader_policies"] = names;
  }
  return j;
}

}  // namespace sentinel
