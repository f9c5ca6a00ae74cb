// Results read back (docs/json.md): the one reader of the members every result has, whichever
// kind it is. `sentinel simulate --waypoints` and `run --plan` fly the path it reads, `plot` and
// the viewer draw its game, and the Python module's Result exposes it; the members only one kind
// has are read by that kind's own reader, beside its writer (read_plan_record,
// read_run_record, read_map). Format sentinel/2 and sentinel/1 are both read.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sentinel/flight.hpp"
#include "sentinel/json_reader.hpp"
#include "sentinel/scenario.hpp"

namespace sentinel {

/// A result as read: its kind, its scenario, and the Result it records — the path (method,
/// legs), the game (value, exact, order, captures, escape events, trajectory) and the stats.
struct ResultDocument {
  std::string
      kind;  ///< "value", "simulation", "plan", "optimization", "run"; "" for a list of points
  std::optional<Scenario> scenario;
  std::vector<std::string> warnings;
  /// What it records: its method ("" when the document names none), legs, flight and stats.
  Result result;
  bool has_flight = false;  ///< value, captures, escape_events and trajectory were all read
  bool has_path = false;    ///< legs or waypoints were read
  /// Where the path came from: "legs" (legs of waypoints and chases), "waypoints" (one list of
  /// points: a sentinel/1 result without legs, or a bare list), for messages.
  std::string path_member;
  std::optional<Stats> stats;
};

/// What a reader needs of a result; a member needed and missing is an InputError naming it.
struct ResultNeeds {
  bool scenario = false;
  bool flight = false;  ///< the game: value, captures, escape_events, trajectory
  bool path = false;    ///< legs or waypoints
};

/// Checks that `j` is a Sentinel JSON object of a version this build reads; throws InputError
/// naming `source` otherwise.
void check_json_format(const nlohmann::json& j, const std::string& source);

/// Reads a Sentinel result (format checked first). Every member present is read and checked
/// whether needed or not, so that a malformed document is refused whole; the flight's final
/// state is rebuilt from the trajectory's last sample and the events.
ResultDocument read_result(const JsonField& root, const ResultNeeds& needs);

/// The game's members of `holder` — value, exact, order, captures, escape_events, trajectory —
/// as a Flight of a game of `evaders` evaders (its final state rebuilt from the last sample and
/// the events): read_result's own, and a run's "planned".
Flight read_flight(const JsonField& holder, std::size_t evaders);

/// A path to fly (`simulate --waypoints`, `run --plan`, the Python module's waypoints=): a
/// Sentinel result, with its scenario and order, or a bare JSON list of points [x, y].
ResultDocument read_path_document(const nlohmann::json& document, const std::string& source);

/// `legs`, each point checked to be inside `arena` (a hair outside is rounding in a written
/// plan: moved onto the edge); InputError naming `prefix` + "legs[k].waypoints[i]" (or
/// "waypoints[i]" when the document gave one list of points) otherwise.
std::vector<PursuerLeg> legs_in_arena(const ResultDocument& document, const Arena& arena,
                                      const std::string& prefix);

/// A path document as the result `run --plan` flies (method "file", or the result's own
/// method): its legs in the arena (legs_in_arena, names starting with `prefix`), flown in the
/// document's order, which is checked first (named `prefix` + "order").
Result path_result(const Scenario& scenario, const ResultDocument& document,
                   const std::string& prefix);

}  // namespace sentinel
