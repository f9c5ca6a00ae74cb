// Results as JSON (docs/json.md): the members every result has, one writer for them.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sentinel/flight.hpp"
#include "sentinel/scenario.hpp"

namespace sentinel {

/// The version every Sentinel JSON declares in its "format" member (docs/json.md).
inline constexpr const char* kJsonFormat = "sentinel/1";
/// Checks that `j` is a Sentinel JSON object of a version this build reads; throws
/// InputError naming `source` otherwise.
void check_json_format(const nlohmann::json& j, const std::string& source);

/// `sentinel simulate --json`: report_to_json of kind "simulation", plus "waypoints" (every
/// leg's points), "legs" when `write_legs` (the path was given in legs), and "evader_policies"
/// ("I=KIND" of each assignment) when there are any.
nlohmann::json simulation_to_json(const Scenario& scenario, const GameReport& report,
                                  const std::vector<PursuerLeg>& legs, bool write_legs,
                                  const std::vector<EvaderPolicyAssignment>& assignments = {});

/// {"escapes": n, "distance": JP or null when no evader is captured}
nlohmann::json outcome_to_json(const Outcome& outcome);
/// format, kind, scenario, warnings, value, exact, order, captures, escape_events and the
/// trajectory (docs/json.md). `kind` is "value", "simulation" or "plan".
nlohmann::json report_to_json(const Scenario& scenario, const GameReport& report,
                              const std::string& kind = "value");


/// [{"waypoints": [...], "chase": i or null, "t": [...] when timed}, ...]
nlohmann::json legs_to_json(const std::vector<PursuerLeg>& legs);
/// Any method's result (a plan's, a solver's): the fields of report_to_json (its replay) with
/// `kind`, plus "method", "legs" (what `sentinel simulate --waypoints` flies) and "waypoints"
/// (all the legs' points in one list).
nlohmann::json solution_to_json(const Scenario& scenario, const Solution& solution,
                                const std::string& kind);

}  // namespace sentinel
