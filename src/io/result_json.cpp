// Results as JSON: everything needed to replay a game with another simulator.
#include <cmath>

#include "sentinel/io.hpp"
#include "sentinel/report.hpp"

namespace sentinel {
namespace {
nlohmann::json point(const Vec2& x) { return nlohmann::json::array({x.x(), x.y()}); }
}  // namespace

nlohmann::json outcome_to_json(const Outcome& outcome) {
  nlohmann::json j = {{"escapes", outcome.escapes}};
  j["distance"] = std::isfinite(outcome.distance) ? nlohmann::json(outcome.distance) : nullptr;
  return j;
}

nlohmann::json report_to_json(const Scenario& scenario, const GameReport& report) {
  nlohmann::json captures = nlohmann::json::array();
  for (const CaptureEvent& c : report.captures)
    captures.push_back(
        {{"evader", c.evader}, {"time", c.time}, {"point", point(c.point)}, {"distance", c.distance}});
  nlohmann::json pursuer = nlohmann::json::array();
  for (const Vec2& x : report.trajectory.pursuer) pursuer.push_back(point(x));
  nlohmann::json evaders = nlohmann::json::array();
  for (const auto& path : report.trajectory.evaders) {
    nlohmann::json samples = nlohmann::json::array();
    for (const Vec2& x : path) samples.push_back(point(x));
    evaders.push_back(std::move(samples));
  }
  return {
      {"scenario", scenario_to_json(scenario)},
      {"value", outcome_to_json(report.value)},
      {"order", report.order},
      {"captures", captures},
      {"escapes", report.escapes},
      {"trajectory", {{"t", report.trajectory.t}, {"pursuer", pursuer}, {"evaders", evaders}}},
  };
}

}  // namespace sentinel
