// Results read back as paths: what `sentinel simulate --waypoints`, `sentinel run --plan` and
// the Python module's simulate() and run() fly from a Sentinel result (or a plain list of
// points), with the result's own scenario and capture order (docs/json.md).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sentinel/flight.hpp"
#include "sentinel/scenario.hpp"

namespace sentinel {

/// How deep a JSON document Sentinel reads may nest (its own nest about six levels).
inline constexpr int kMaxJsonDepth = 256;
/// Parses JSON; InputError naming `source` with the line, column and reason when it is not,
/// or when it nests deeper than kMaxJsonDepth.
nlohmann::json parse_json_text(const std::string& text, const std::string& source);

/// What `simulate --waypoints FILE` (and `run --plan FILE`) flies: the points, and from a Sentinel
/// result its own scenario and capture order, so that a plan replays as it was made.
struct WaypointFile {
  std::vector<nlohmann::json> points;  ///< checked against the arena once the scenario is known
  /// A result's "legs" (waypoints, maybe timed, then a chase), when it has them: then they
  /// are flown.
  struct Leg {
    std::vector<nlohmann::json> points;
    nlohmann::json chase;
    std::vector<double> times;
  };
  std::vector<Leg> legs;
  std::optional<Scenario> scenario;
  std::vector<int> order;
  std::string method;  ///< a result's "method" ("" for a plain list of points)
};

/// Reads a JSON list of points, or a Sentinel result, from `text`; `source` names it in
/// messages ("--waypoints plan.json").
WaypointFile parse_waypoint_text(const std::string& text, const std::string& source);
/// The points as waypoints, each checked to be a finite point inside the arena (a hair outside
/// is rounding in a written plan); InputError naming `name`[k] otherwise.
std::vector<Vec2> checked_waypoints(const std::vector<nlohmann::json>& points, const Arena& arena,
                                    const std::string& name);

/// The legs a waypoint file flies in `arena`: its own legs, or one leg of its points with no
/// chase. Each point checked as checked_waypoints does; `prefix` starts the names in messages
/// ("" for `simulate`, "--plan " for `run`).
std::vector<PursuerLeg> waypoint_file_legs(const WaypointFile& file, const Arena& arena,
                                           const std::string& prefix);

/// A waypoint file as the solution `sentinel run --plan FILE` flies (method "file"): its legs
/// (checked as waypoint_file_legs does, names starting with `prefix`) and their replay in the
/// file's order, which is checked first (named `prefix` + "order").
Result waypoint_file_solution(const Scenario& scenario, const WaypointFile& file,
                              const std::string& prefix);

}  // namespace sentinel
