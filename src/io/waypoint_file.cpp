// Results read back as paths (sentinel/waypoint_file.hpp).
#include "sentinel/waypoint_file.hpp"

#include <algorithm>
#include <cmath>

#include "sentinel/error.hpp"
#include "sentinel/format.hpp"
#include "sentinel/io.hpp"

namespace sentinel {

WaypointFile parse_waypoint_text(const std::string& text, const std::string& source) {
  nlohmann::json j = parse_json_text(text, source);
  WaypointFile file;
  if (j.is_object()) {
    check_json_format(j, source);
    if (!j.contains("waypoints"))
      throw InputError::plain(source, "has no \"waypoints\" (a plan or simulation result has)");
    if (j.contains("method") && j["method"].is_string())
      file.method = j["method"].get<std::string>();
    if (j.contains("scenario"))
      file.scenario = parse_scenario(j["scenario"].dump(), source + ": scenario");
    if (j.contains("order") && j["order"].is_array()) {
      for (const auto& i : j["order"])
        // (Checked as a wide integer first: a huge one must not wrap into a valid index.)
        if (i.is_number_integer() && i.get<long long>() >= 0 && i.get<long long>() < 64)
          file.order.push_back(i.get<int>());
        else
          throw InputError(source + ": order", i.dump(), "must list evader indices");
    }
    if (j.contains("legs")) {
      if (!j["legs"].is_array())
        throw InputError(source + ": legs", j["legs"].dump().substr(0, 60), "must be a list");
      for (std::size_t k = 0; k < j["legs"].size(); ++k) {
        const nlohmann::json& leg = j["legs"][k];
        const std::string field = source + ": legs[" + std::to_string(k) + "]";
        if (!leg.is_object() || !leg.contains("waypoints") || !leg["waypoints"].is_array() ||
            !leg.contains("chase") ||
            !(leg["chase"].is_null() ||
              (leg["chase"].is_number_integer() && leg["chase"].get<long long>() >= -1 &&
               leg["chase"].get<long long>() < 64)))
          throw InputError(field, leg.dump().substr(0, 60),
                           "must be {\"waypoints\": [[x, y], ...], \"chase\": i or null} "
                           "and maybe \"t\": [seconds, ...]");
        std::vector<double> times;
        if (leg.contains("t")) {
          if (!leg["t"].is_array())
            throw InputError(field + ".t", leg["t"].dump().substr(0, 60),
                             "must be a list of seconds");
          for (std::size_t q = 0; q < leg["t"].size(); ++q) {
            if (!leg["t"][q].is_number())
              throw InputError(field + ".t[" + std::to_string(q) + "]", leg["t"][q].dump(),
                               "must be a number of seconds");
            times.push_back(leg["t"][q].get<double>());
          }
        }
        file.legs.push_back(
            {std::vector<nlohmann::json>(leg["waypoints"].begin(), leg["waypoints"].end()),
             leg["chase"], std::move(times)});
      }
    }
    j = j["waypoints"];
  }
  if (!j.is_array())
    throw InputError(source, j.dump().substr(0, 60),
                     "must be a JSON list of points [x, y], or a Sentinel result");
  file.points.assign(j.begin(), j.end());
  return file;
}

std::vector<PursuerLeg> waypoint_file_legs(const WaypointFile& file, const Arena& arena,
                                           const std::string& prefix) {
  std::vector<PursuerLeg> legs;
  if (file.legs.empty()) {
    legs.push_back({checked_waypoints(file.points, arena, prefix + "waypoints"), -1, {}});
    return legs;
  }
  for (std::size_t k = 0; k < file.legs.size(); ++k) {
    const WaypointFile::Leg& leg = file.legs[k];
    legs.push_back(
        {checked_waypoints(leg.points, arena, prefix + "legs[" + std::to_string(k) + "].waypoints"),
         leg.chase.is_null() ? -1 : leg.chase.get<int>(), leg.times});
  }
  return legs;
}

std::vector<Vec2> checked_waypoints(const std::vector<nlohmann::json>& points, const Arena& arena,
                                    const std::string& name) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string field = name + "[" + std::to_string(i) + "]";
    const auto& w = points[i];
    if (!w.is_array() || w.size() != 2 || !w[0].is_number() || !w[1].is_number())
      throw InputError(field, w.dump(), "must be a point [x, y] of two numbers");
    const Vec2 x{w[0].get<double>(), w[1].get<double>()};
    // Points a hair outside (rounding in a written plan) are within the capture tolerance.
    if (!std::isfinite(x.x()) || !std::isfinite(x.y()) || !arena.contains(x, 1e-9 * arena.scale()))
      throw InputError(field, format_point(x), "must be a finite point inside the arena");
    out.push_back({std::clamp(x.x(), 0.0, arena.width), std::clamp(x.y(), 0.0, arena.height)});
  }
  return out;
}

nlohmann::json parse_json_text(const std::string& text, const std::string& source) {
  // Sentinel's documents nest a few levels deep; writing or converting a value nested 10^5
  // deep recurses once per level and overflowed the stack (found by the Python module's
  // tests: from_json("[" * 100000 + "]" * 100000)). Deeper input is refused as it is read.
  struct TooDeep {};
  const auto limit_depth = [](int depth, nlohmann::json::parse_event_t event, nlohmann::json&) {
    if (depth > kMaxJsonDepth && (event == nlohmann::json::parse_event_t::object_start ||
                                  event == nlohmann::json::parse_event_t::array_start))
      throw TooDeep{};
    return true;
  };
  try {
    return nlohmann::json::parse(text, limit_depth);
  } catch (const TooDeep&) {
    throw InputError::plain(source, "is not a Sentinel document: nested more than " +
                                        std::to_string(kMaxJsonDepth) + " levels deep");
  } catch (const nlohmann::json::exception& e) {
    // A syntax error, or a number too large for a double (out_of_range.406, found by the
    // result_reader fuzz target; fuzz/corpus/*/regression-number-overflow.json).
    // nlohmann's text starts "[json.exception.parse_error.101] parse error at line 1, column
    // 2: ..."; the user needs the place and the reason only.
    std::string reason = e.what();
    const std::size_t at = reason.find("parse error at ");
    if (at != std::string::npos)
      reason = reason.substr(at + 15);
    else if (const std::size_t bracket = reason.find("] "); bracket != std::string::npos)
      reason = reason.substr(bracket + 2);
    throw InputError::plain(source, "is not valid JSON: " + reason);
  }
}

Result waypoint_file_solution(const Scenario& scenario, const WaypointFile& file,
                              const std::string& prefix) {
  Result solution;
  solution.method = "file";
  solution.legs = waypoint_file_legs(file, scenario.arena, prefix);
  if (!file.order.empty()) validate_order(file.order, scenario.evader_count(), prefix + "order");
  solution.flight = fly(scenario, PursuerPath(solution.legs, file.order));
  return solution;
}

}  // namespace sentinel
