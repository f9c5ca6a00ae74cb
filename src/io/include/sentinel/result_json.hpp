// Results as JSON (docs/json.md): the members every result has — whichever method made it —
// written by one writer, result_to_json; each method's codec adds its own members to it.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sentinel/flight.hpp"
#include "sentinel/scenario.hpp"

namespace sentinel {

/// The version every Sentinel JSON this build writes declares in its "format" member
/// (docs/json.md). Readers take it and the one before, "sentinel/1".
inline constexpr const char* kJsonFormat = "sentinel/2";
inline constexpr const char* kJsonFormatPrevious = "sentinel/1";

/// [x, y]
nlohmann::json point_to_json(const Vec2& x);
/// [[x, y], ...]
nlohmann::json points_to_json(const std::vector<Vec2>& points);
/// {"escapes": n, "distance": JP or null when no evader is captured}
nlohmann::json outcome_to_json(const Outcome& outcome);
/// [{"waypoints": [...], "chase": i or null, "t": [...] when timed}, ...]
nlohmann::json legs_to_json(const std::vector<PursuerLeg>& legs);
/// {"t": [...], "pursuer": [[x, y], ...], "evaders": [[[x, y], ...], ...]}
nlohmann::json trajectory_to_json(const Trajectory& trajectory);
/// {"termination": "node_limit", "message": "...", "iterations": n, "seconds": s (when timed)}
nlohmann::json stats_to_json(const Stats& stats);

/// The game's members of a result (docs/json.md "Every result"): value, exact, order, captures,
/// escape_events and trajectory — what result_to_json writes of its flight, and a run's
/// "planned".
nlohmann::json flight_to_json(const Flight& flight);

/// Every result's members (docs/json.md "Every result"): format, kind, scenario, warnings,
/// method, legs, waypoints (every leg's points in one list), value, exact, order, captures,
/// escape_events, trajectory and stats. `kind` names the command's document: "value",
/// "simulation", "plan", "optimization" or "run".
nlohmann::json result_to_json(const Scenario& scenario, const Result& result,
                              const std::string& kind);

/// `sentinel simulate --json` (kind "simulation"): result_to_json, and "evader_policies" (each
/// assignment as "I=KIND...") when some evader deviated from the model.
nlohmann::json simulation_to_json(const Scenario& scenario, const Result& result,
                                  const std::vector<EvaderPolicyAssignment>& assignments = {});

}  // namespace sentinel
