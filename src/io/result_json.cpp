// Results as JSON: everything needed to replay a game with another simulator.
#include <cmath>

#include "sentinel/error.hpp"
#include "sentinel/io.hpp"
#include "sentinel/result_json.hpp"

namespace sentinel {
namespace {
nlohmann::json point(const Vec2& x) {
  return nlohmann::json::array({x.x(), x.y()});
}
}  // namespace

std::vector<std::string> report_warnings(const Scenario& scenario, const GameReport& report) {
  std::vector<std::string> warnings = validate(scenario);
  for (const CaptureEvent& c : report.captures)
    if (c.knife_edge)
      warnings.push_back("evader " + std::to_string(c.evader) +
                         " is caught on an open-loop leg that comes no closer than the capture "
                         "radius allows by a hair (a knife-edge): the continuous game may not "
                         "have this capture (docs/model.md, \"Knife-edge captures\")");
  return warnings;
}

void check_json_format(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object() || !j.contains("format"))
    throw InputError::plain(
        source, std::string("is not a Sentinel JSON: it has no \"format\": \"") + kJsonFormat +
                    "\" member (docs/json.md)");
  if (j["format"] != kJsonFormat)
    throw InputError(source + ": format", j["format"].dump(),
                     std::string("this build reads \"") + kJsonFormat + "\" only");
}

nlohmann::json outcome_to_json(const Outcome& outcome) {
  nlohmann::json j = {{"escapes", outcome.escapes}};
  j["distance"] = std::isfinite(outcome.distance) ? nlohmann::json(outcome.distance) : nullptr;
  return j;
}

nlohmann::json report_to_json(const Scenario& scenario, const GameReport& report,
                              const std::string& kind) {
  nlohmann::json captures = nlohmann::json::array();
  for (const CaptureEvent& c : report.captures)
    captures.push_back({{"evader", c.evader},
                        {"time", c.time},
                        {"point", point(c.point)},
                        {"distance", c.distance},
                        {"knife_edge", c.knife_edge}});
  nlohmann::json escapes = nlohmann::json::array();
  for (int i : report.escapes) {
    const EvaderState& ev = report.final_state.evaders[i];
    escapes.push_back(
        {{"evader", i},
         {"time", ev.event_time},
         {"point", point(ev.position)},
         {"reason",
          escape_reason(scenario, ev) == EscapeReason::safe_house ? "safe_house" : "time_limit"}});
  }
  nlohmann::json pursuer = nlohmann::json::array();
  for (const Vec2& x : report.trajectory.pursuer) pursuer.push_back(point(x));
  nlohmann::json evaders = nlohmann::json::array();
  for (const auto& path : report.trajectory.evaders) {
    nlohmann::json samples = nlohmann::json::array();
    for (const Vec2& x : path) samples.push_back(point(x));
    evaders.push_back(std::move(samples));
  }
  return {
      {"format", kJsonFormat},
      {"kind", kind},
      {"scenario", scenario_to_json(scenario)},
      {"warnings", report_warnings(scenario, report)},
      {"value", outcome_to_json(report.value)},
      {"exact", report.exact ? nlohmann::json(*report.exact) : nlohmann::json(nullptr)},
      {"order", report.order},
      {"captures", captures},
      {"escape_events", escapes},
      {"trajectory", {{"t", report.trajectory.t}, {"pursuer", pursuer}, {"evaders", evaders}}},
  };
}

}  // namespace sentinel

namespace sentinel {
namespace {
nlohmann::json points_json(const std::vector<Vec2>& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const Vec2& w : points) out.push_back(point(w));
  return out;
}
}  // namespace

nlohmann::json legs_to_json(const std::vector<PursuerLeg>& legs) {
  nlohmann::json out = nlohmann::json::array();
  for (const PursuerLeg& leg : legs) {
    nlohmann::json j = {{"waypoints", points_json(leg.waypoints)},
                        {"chase", leg.chase >= 0 ? nlohmann::json(leg.chase) : nullptr}};
    if (!leg.times.empty()) j["t"] = leg.times;
    out.push_back(std::move(j));
  }
  return out;
}

nlohmann::json simulation_to_json(const Scenario& scenario, const GameReport& report,
                                  const std::vector<PursuerLeg>& legs, bool write_legs,
                                  const std::vector<EvaderPolicyAssignment>& assignments) {
  nlohmann::json j = report_to_json(scenario, report, "simulation");
  j["waypoints"] = points_json(all_waypoints(legs));
  if (write_legs) j["legs"] = legs_to_json(legs);
  if (!assignments.empty()) {
    nlohmann::json names = nlohmann::json::array();
    for (const EvaderPolicyAssignment& a : assignments)
      names.push_back(std::to_string(a.evader) + "=" + a.policy.text());
    j["evader_policies"] = names;
  }
  return j;
}

nlohmann::json solution_to_json(const Scenario& scenario, const Solution& solution,
                                const std::string& kind) {
  nlohmann::json j = report_to_json(scenario, solution.report, kind);
  j["method"] = solution.method;
  j["waypoints"] = points_json(all_waypoints(solution.legs));
  j["legs"] = legs_to_json(solution.legs);
  return j;
}

}  // namespace sentinel
