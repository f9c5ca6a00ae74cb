// Capture-feasibility maps (thesis §7.2, "the region in which the pursuer is able to catch all
// evaders"): the outcome of a scenario over a grid of pursuer starts, or of one evader's
// starts, each cell a game of its own (docs/maps.md).
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sentinel/planner.hpp"
#include "sentinel/scenario.hpp"
#include "sentinel/value.hpp"

namespace sentinel {

/// What a map varies: the pursuer's start, evader `MapSettings::evader`'s start (both over the
/// arena), or one or two of the game's parameters over ranges (`MapSettings::parameters`).
enum class MapParameter { pursuer, evader, parameters };

/// A game parameter a map or a sweep can vary over a range, both ends included: the speed
/// ratio k = vP/vE (the pursuer's speed changes), the capture radius r, or a vehicle's turn
/// radius ρ (docs/model.md §7; 0 is the pursuer that turns on the spot).
struct ParameterRange {
  enum class Name { speed_ratio, capture_radius, turn_radius };
  Name name = Name::speed_ratio;
  double from = 1.0, to = 2.0;
};
/// "k", "r" or "turn_radius": how maps, sweeps and their files name it.
const char* parameter_symbol(ParameterRange::Name name);
/// The parameter a symbol names, if any.
std::optional<ParameterRange::Name> parameter_named(const std::string& symbol);
/// The range's own rules (finite, from < to; k ≥ 1, k ≤ 1e12; r ≥ 0; ρ ≥ 0); InputError naming
/// `field` otherwise, or `from_field` (when given) with the range's start for a start too low.
void check_parameter_range(const ParameterRange& range, const std::string& field,
                           const std::string& from_field = "");
/// Whether `value` of `name` makes a game of `scenario` by the scenario's own rules (validate():
/// a turn radius > 0 needs pursuer.heading and at least 1e-6 of the arena's larger side).
/// InputError naming `field` otherwise.
void check_parameter_value(const Scenario& scenario, ParameterRange::Name name, double value,
                           const std::string& field);
/// `scenario` with the parameter set: k sets the pursuer's speed to k times the fastest
/// evader's, r the capture radius, ρ the turn radius (0: none, a pursuer that turns on the spot).
void apply_parameter(Scenario& scenario, ParameterRange::Name name, double value);
/// How a cell is judged: `value` plays the one-by-one policy in V's best order (what
/// `sentinel value` reports: fast); `plan` runs the tree planner (what `sentinel plan` reports).
enum class MapMethod { value, plan };

/// Every setting of a map, defaulted and documented here; `validate()` names the field, its
/// value and the rule of a bad one.
struct MapSettings {
  MapParameter vary = MapParameter::pursuer;
  /// The evader whose start is varied (with `vary == evader`).
  std::size_t evader = 0;
  /// With `vary == parameters`: the first varies across the columns, the second (if any) across
  /// the rows; with one parameter the map is a single row.
  std::vector<ParameterRange> parameters;
  /// Cells across the arena's width and height (cell centres are the starts tried), or values
  /// of the parameters, evenly spaced from `from` to `to`.
  std::size_t columns = 41, rows = 41;
  MapMethod method = MapMethod::value;
  /// The planner's settings for `method == plan` (its seed is used for every cell, so that a
  /// cell equals `sentinel plan --seed S` on that cell's scenario).
  PlannerSettings planner;
  /// Threads (0: every core). Cells are independent and each lands in its own slot, so the
  /// map is the same for any number.
  std::size_t threads = 0;

  /// Throws InputError for a setting out of range for `scenario` (an evader index it lacks).
  void validate(const Scenario& scenario) const;
};

/// One cell: where it lies on the map's axes and the outcome of the game there.
struct MapCell {
  /// The start tried (x, y in metres), or the parameter values (the second 0 for one).
  Vec2 at;
  /// Empty when the start is outside the model (an evader inside the safe house): then
  /// `invalid_reason` says why, and the figure leaves the cell blank.
  std::optional<Outcome> outcome;
  std::string invalid_reason;
  /// Evaders still free when the time limit ended the cell's game (among its escapes): the
  /// map's warnings count the cells with any.
  int time_limited = 0;
};

struct FeasibilityMap;
/// What a user should know about a map: the scenario's warnings, and how many cells the time
/// limit ended with an evader still free. map_to_json writes them as "warnings".
std::vector<std::string> map_warnings(const FeasibilityMap& map);

struct FeasibilityMap {
  Scenario scenario;
  MapSettings settings;
  /// Row-major from the bottom-left: cells[row * columns + column].
  std::vector<MapCell> cells;
  double seconds = 0.0;
  /// completed, or what stopped it before every cell was computed (its cells then partly
  /// empty: no map to report).
  Termination termination = Termination::completed;

  const MapCell& at(std::size_t column, std::size_t row) const {
    return cells[row * settings.columns + column];
  }
};

/// What a map varies and its grid, as `sentinel map --vary V --grid G` and the Python module's
/// map(vary=V, grid=G) spell them, into `settings` (vary, evader, parameters, columns, rows):
/// V is pursuer, evader:I, or one or two ranges k=FROM:TO and r=FROM:TO (comma-separated); G
/// is N or NxM, 2 to 1000 each (one number N, a single row, with one parameter). InputError
/// naming `vary_field` or `grid_field` otherwise; the ranges' own rules are validate()'s.
void parse_map_layout(const std::string& vary, const std::string& grid, MapSettings& settings,
                      const std::string& vary_field, const std::string& grid_field);

/// Where cell (column, row) lies: for starts its centre ((column + ½)·W/columns, (row + ½)·H/rows);
/// for parameters from + column·(to − from)/(columns − 1), and likewise by row.
Vec2 map_cell_point(const Scenario& scenario, const MapSettings& settings, std::size_t column,
                    std::size_t row);

/// The scenario of one cell: `scenario` with the varied start moved to `at`, or with the
/// varied parameters set to `at` (k through the pursuer's speed, vP = k·vE).
Scenario map_cell_scenario(const Scenario& scenario, const MapSettings& settings, const Vec2& at);

/// One game judged as a map cell or a sweep's case is: `value`, the one-by-one policy in V's
/// best order (its trajectory not recorded); `plan`, the tree planner with `planner` on one
/// thread (the cells are the parallel work), stopped early by `stop` too.
Result solve_game(const Scenario& scenario, MapMethod method, const PlannerSettings& planner,
                  const StopCondition& stop = {});

/// Computes cell `index` (row-major, as `FeasibilityMap::cells`) of a map whose settings are
/// valid: the game of `map_cell_scenario` at `map_cell_point` (a plan stopped early by `stop`).
MapCell compute_map_cell(const Scenario& scenario, const MapSettings& settings, std::size_t index,
                         const StopCondition& stop = {});
/// Computes every cell (validating the settings first), in parallel on `settings.threads`,
/// until `stop` holds (its deadlines and cancel flags: termination says it stopped).
FeasibilityMap compute_map(const Scenario& scenario, const MapSettings& settings,
                           const StopCondition& stop = {});

class FiniteCheck;
/// Throw NumericalError (assert without NDEBUG) naming the first number of a cell or a map that
/// is NaN or infinite where it must be finite (docs/numerics.md); compute_map_cell and
/// compute_map check their results with them.
void check_finite(const FiniteCheck& check, const MapCell& cell);
void check_finite(const FiniteCheck& check, const FeasibilityMap& map);

/// A cell as bytes, to send it between processes (sentinel/cluster.hpp), and back: exact, so
/// that a map computed by several processes equals one computed by one.
std::string encode_map_cell(const MapCell& cell);
MapCell decode_map_cell(const std::string& bytes);

/// A map as JSON (kind "map"; docs/json.md).
nlohmann::json map_to_json(const FeasibilityMap& map);
/// A map's document read back, every member checked (the grid complete, each cell where its
/// column and row put it): the one reader of maps, beside their writer. `source` names the
/// document in messages.
FeasibilityMap read_map(const nlohmann::json& document, const std::string& source,
                        const std::string& purpose);
/// A map as CSV: one row per cell, "column,row,x,y,escapes,distance" ("" for an undefined
/// value), then the invalid cells' reason in a last column.
std::string map_to_csv(const FeasibilityMap& map);

}  // namespace sentinel
