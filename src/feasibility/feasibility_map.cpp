// Capture-feasibility maps: one independent game per cell, run in parallel.
#include "sentinel/feasibility_map.hpp"
#include "sentinel/number_text.hpp"
#include "sentinel/result_json.hpp"
#include "sentinel/result_reader.hpp"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "sentinel/error.hpp"
#include "sentinel/finite.hpp"
#include "sentinel/flight.hpp"
#include "sentinel/format.hpp"
#include "sentinel/io.hpp"

namespace sentinel {

const char* parameter_symbol(ParameterRange::Name name) {
  switch (name) {
    case ParameterRange::Name::speed_ratio:
      return "k";
    case ParameterRange::Name::capture_radius:
      return "r";
    case ParameterRange::Name::turn_radius:
      return "turn_radius";
  }
  return "";
}

std::optional<ParameterRange::Name> parameter_named(const std::string& symbol) {
  for (const ParameterRange::Name name :
       {ParameterRange::Name::speed_ratio, ParameterRange::Name::capture_radius,
        ParameterRange::Name::turn_radius})
    if (symbol == parameter_symbol(name)) return name;
  return std::nullopt;
}

void check_parameter_range(const ParameterRange& p, const std::string& field,
                           const std::string& from_field) {
  const std::string range = format_number(p.from) + ":" + format_number(p.to);
  if (!std::isfinite(p.from) || !std::isfinite(p.to) || !(p.from < p.to))
    throw InputError(field, range, "must be a range FROM:TO of finite numbers, FROM < TO");
  const auto too_low = [&](const std::string& rule) {
    return from_field.empty() ? InputError(field, range, rule)
                              : InputError(from_field, format_number(p.from), rule);
  };
  if (p.name == ParameterRange::Name::speed_ratio && p.from < 1.0)
    throw too_low("k must be at least 1 (a pursuer no slower than evaders)");
  // The scenario's own limit (validate(): a k beyond it cannot be squared in the model).
  if (p.name == ParameterRange::Name::speed_ratio && p.to > 1e12)
    throw InputError(field, range, "k must be at most 1e12");
  if (p.name == ParameterRange::Name::capture_radius && p.from < 0.0)
    throw too_low("r must be at least 0");
  if (p.name == ParameterRange::Name::turn_radius && p.from < 0.0)
    throw too_low("the turn radius must be at least 0 (0: a pursuer that turns on the spot)");
}

void check_parameter_value(const Scenario& scenario, ParameterRange::Name name, double value,
                           const std::string& field) {
  if (name != ParameterRange::Name::turn_radius || value == 0.0) return;
  // The scenario's own rules, in their one place (a turn radius needs a heading, and a size).
  Scenario tried = scenario;
  apply_parameter(tried, name, value);
  try {
    (void)validate(tried);
  } catch (const InputError& e) {
    throw InputError(field, format_number(value),
                     "makes a game the scenario rules refuse (" + std::string(e.what()) + ")");
  }
}

void apply_parameter(Scenario& scenario, ParameterRange::Name name, double value) {
  switch (name) {
    case ParameterRange::Name::speed_ratio:
      scenario.pursuer.speed = value * scenario.evaders.max_speed();
      break;
    case ParameterRange::Name::capture_radius:
      scenario.pursuer.capture_radius = value;
      break;
    case ParameterRange::Name::turn_radius:
      if (value > 0.0)
        scenario.pursuer.turn_radius = value;
      else
        scenario.pursuer.turn_radius.reset();
      break;
  }
}

void MapSettings::validate(const Scenario& scenario) const {
  if (vary == MapParameter::parameters) {
    if (parameters.empty() || parameters.size() > 2)
      throw InputError("map.parameters", std::to_string(parameters.size()),
                       "must name one or two parameters (k, r, turn_radius)");
    if (parameters.size() == 2 && parameters[0].name == parameters[1].name)
      throw InputError("map.parameters", parameter_symbol(parameters[0].name),
                       "names the same parameter twice");
    for (const ParameterRange& p : parameters)
      check_parameter_range(p, std::string("map.") + parameter_symbol(p.name));
    if (parameters.size() == 1 && rows != 1)
      throw InputError("map.rows", std::to_string(rows), "must be 1 with one parameter");
  }
  // 1000 × 1000 cells is a million games: beyond it a sweep belongs on a cluster.
  constexpr std::size_t kMaxSide = 1000;
  if (columns < 2 || columns > kMaxSide)
    throw InputError("map.columns", std::to_string(columns),
                     "must be from 2 to " + std::to_string(kMaxSide));
  const bool one_row = vary == MapParameter::parameters && parameters.size() == 1;
  if (!one_row && (rows < 2 || rows > kMaxSide))
    throw InputError("map.rows", std::to_string(rows),
                     "must be from 2 to " + std::to_string(kMaxSide));
  if (vary == MapParameter::evader && evader >= scenario.evader_count())
    throw InputError("map.evader", std::to_string(evader),
                     "must be an evader index of the scenario, 0 to " +
                         std::to_string(scenario.evader_count() - 1));
  if (threads > 1024)
    throw InputError("map.threads", std::to_string(threads), "must be at most 1024 (0: all)");
  if (method == MapMethod::plan) planner.validate();
  // Every value a cell tries must make a game (a turn radius needs a heading, and a size).
  // The values rise along each axis, so the smallest positive one decides: the first cell's,
  // or the second's when the first is 0.
  if (vary == MapParameter::parameters)
    for (std::size_t j = 0; j < parameters.size(); ++j) {
      const auto value_at = [&](std::size_t i) {
        const Vec2 at = map_cell_point(scenario, *this, j == 0 ? i : 0, j == 0 ? 0 : i);
        return j == 0 ? at.x() : at.y();
      };
      const double first = value_at(0);
      check_parameter_value(scenario, parameters[j].name, first > 0.0 ? first : value_at(1),
                            std::string("map.") + parameter_symbol(parameters[j].name));
    }
}

Vec2 map_cell_point(const Scenario& scenario, const MapSettings& settings, std::size_t column,
                    std::size_t row) {
  if (settings.vary == MapParameter::parameters) {
    // Both ends included: a user asking for k = 1.1:2 wants 1.1 and 2 on the map.
    const auto along = [](const ParameterRange& p, std::size_t i, std::size_t n) {
      // (The fraction first: i·(to − from) can overflow where to − from does not.)
      return n < 2
                 ? p.from
                 : p.from + (p.to - p.from) * (static_cast<double>(i) / static_cast<double>(n - 1));
    };
    const double a = along(settings.parameters[0], column, settings.columns);
    const double b =
        settings.parameters.size() > 1 ? along(settings.parameters[1], row, settings.rows) : 0.0;
    return {a, b};
  }
  return {(static_cast<double>(column) + 0.5) * scenario.arena.width /
              static_cast<double>(settings.columns),
          (static_cast<double>(row) + 0.5) * scenario.arena.height /
              static_cast<double>(settings.rows)};
}

Scenario map_cell_scenario(const Scenario& scenario, const MapSettings& settings, const Vec2& at) {
  Scenario cell = scenario;
  switch (settings.vary) {
    case MapParameter::pursuer:
      cell.pursuer.position = at;
      break;
    case MapParameter::evader:
      cell.evaders.positions[settings.evader] = at;
      break;
    case MapParameter::parameters:
      for (std::size_t j = 0; j < settings.parameters.size(); ++j)
        apply_parameter(cell, settings.parameters[j].name, j == 0 ? at.x() : at.y());
      break;
  }
  return cell;
}

Result solve_game(const Scenario& scenario, MapMethod method, const PlannerSettings& planner,
                  const StopCondition& stop) {
  if (method == MapMethod::value) {
    Result result;  // the one-by-one policy from the start, in V's best order
    FlightOptions options;
    options.record = false;
    result.flight = fly(scenario, {}, options);
    return result;
  }
  PlannerSettings settings = planner;
  settings.threads = 1;  // the cells are the parallel work; the plan does not depend on it
  PlanOptions options;
  options.stop = stop;
  return plan(scenario, settings, options).result;
}

MapCell compute_map_cell(const Scenario& scenario, const MapSettings& settings, std::size_t index,
                         const StopCondition& stop) {
  MapCell cell;
  cell.at = map_cell_point(scenario, settings, index % settings.columns, index / settings.columns);
  const Vec2& at = cell.at;
  const Scenario sc = map_cell_scenario(scenario, settings, at);
  try {
    (void)validate(sc);  // warnings (an evader off the entry boundary) do not matter here
  } catch (const InputError& e) {
    cell.invalid_reason = e.what();  // e.g. an evader started inside the safe house
    return cell;
  }
  const Result result = solve_game(sc, settings.method, settings.planner, stop);
  cell.outcome = result.value();
  cell.time_limited = evaders_free_at_time_limit(result.flight);
  check_finite(FiniteCheck("compute_map_cell()", "cell."), cell);  // docs/numerics.md
  return cell;
}

void check_finite(const FiniteCheck& check, const MapCell& cell) {
  check.point("at", cell.at);
  if (cell.outcome) check.outcome("outcome", *cell.outcome);
}

void check_finite(const FiniteCheck& check, const FeasibilityMap& map) {
  for (std::size_t j = 0; j < map.cells.size(); ++j)
    if (!map.cells[j].at.allFinite() ||
        (map.cells[j].outcome &&
         !(map.cells[j].outcome->distance > -std::numeric_limits<double>::infinity())))
      check_finite(check.member("cells", j), map.cells[j]);
  check.number("seconds", map.seconds);
}

FeasibilityMap compute_map(const Scenario& scenario, const MapSettings& settings,
                           const StopCondition& stop) {
  (void)validate(scenario);
  settings.validate(scenario);
  const auto start = std::chrono::steady_clock::now();
  // Each cell's plan honours the map's deadline and cancel flags; a cell not started by then
  // stays empty, and the map says it stopped (a part of a map is no map to report).
  const StopCondition inner = stop.external(start);
  std::atomic<bool> stopped{false};
  FeasibilityMap map;
  map.scenario = scenario;
  map.settings = settings;
  const std::size_t count = settings.columns * settings.rows;
  map.cells.resize(count);
  tbb::task_arena arena(settings.threads > 0 ? static_cast<int>(settings.threads)
                                             : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, count, [&](std::size_t k) {
      if (stopped.load(std::memory_order_relaxed) || inner.reached({})) {
        stopped = true;
        return;
      }
      map.cells[k] = compute_map_cell(scenario, settings, k, inner);
      if (inner.reached({})) stopped = true;  // its plan may have been cut short
    });
  });
  map.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (stopped) map.termination = inner.termination({});
  check_finite(FiniteCheck("compute_map()", "map."), map);  // docs/numerics.md
  return map;
}

namespace {
template <typename T>
void put(std::string& out, const T& v) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));
  out.append(bytes, sizeof(T));
}
template <typename T>
T get(const std::string& in, std::size_t& at) {
  assert(at + sizeof(T) <= in.size());
  T v;
  std::memcpy(&v, in.data() + at, sizeof(T));
  at += sizeof(T);
  return v;
}
}  // namespace

// Layout: x, y, a flag for the outcome, then escapes and distance or the reason's bytes.
std::vector<std::string> map_warnings(const FeasibilityMap& map) {
  std::vector<std::string> warnings = validate(map.scenario);
  std::size_t cells = 0;
  for (const MapCell& cell : map.cells) cells += cell.time_limited > 0;
  if (cells > 0)
    warnings.push_back(std::to_string(cells) + " of " + std::to_string(map.cells.size()) +
                       " cells ended at the time limit with an evader still free "
                       "(simulation.time_limit = " +
                       format_number(map.scenario.simulation.time_limit) +
                       " s): their escapes are the clock's; give a longer simulation.time_limit "
                       "(docs/model.md §2)");
  return warnings;
}

std::string encode_map_cell(const MapCell& cell) {
  std::string out;
  put(out, cell.at.x());
  put(out, cell.at.y());
  put(out, static_cast<char>(cell.outcome ? 1 : 0));
  if (cell.outcome) {
    put(out, cell.outcome->escapes);
    put(out, cell.outcome->distance);
    put(out, cell.time_limited);
  } else {
    out += cell.invalid_reason;
  }
  return out;
}

MapCell decode_map_cell(const std::string& bytes) {
  MapCell cell;
  std::size_t at = 0;
  const double x = get<double>(bytes, at), y = get<double>(bytes, at);
  cell.at = {x, y};
  if (get<char>(bytes, at)) {
    Outcome o;
    o.escapes = get<int>(bytes, at);
    o.distance = get<double>(bytes, at);
    cell.outcome = o;
    cell.time_limited = get<int>(bytes, at);
  } else {
    cell.invalid_reason = bytes.substr(at);
  }
  return cell;
}

nlohmann::json map_to_json(const FeasibilityMap& map) {
  const MapSettings& s = map.settings;
  nlohmann::json cells = nlohmann::json::array();
  for (std::size_t k = 0; k < map.cells.size(); ++k) {
    const MapCell& c = map.cells[k];
    nlohmann::json cell = {{"column", k % s.columns},
                           {"row", k / s.columns},
                           {"at", nlohmann::json::array({c.at.x(), c.at.y()})}};
    if (c.outcome) {
      cell["value"] = outcome_to_json(*c.outcome);
    } else {
      cell["value"] = nullptr;
      cell["invalid"] = c.invalid_reason;
    }
    cells.push_back(std::move(cell));
  }
  nlohmann::json parameters = nlohmann::json::array();
  for (const ParameterRange& p : s.parameters)
    parameters.push_back({{"name", parameter_symbol(p.name)}, {"from", p.from}, {"to", p.to}});
  const char* vary = s.vary == MapParameter::pursuer  ? "pursuer"
                     : s.vary == MapParameter::evader ? "evader"
                                                      : "parameters";
  nlohmann::json j = {
      {"format", kJsonFormat},
      {"kind", "map"},
      {"scenario", scenario_to_json(map.scenario)},
      {"warnings", map_warnings(map)},
      {"map",
       {{"vary", vary},
        {"parameters", parameters},
        {"evader", s.vary == MapParameter::evader ? nlohmann::json(s.evader) : nullptr},
        {"method", s.method == MapMethod::value ? "value" : "plan"},
        {"columns", s.columns},
        {"rows", s.rows},
        {"seconds", map.seconds},
        {"cells", cells}}},
  };
  if (s.method == MapMethod::plan)
    j["map"]["planner"] = {{"max_nodes", s.planner.max_nodes},
                           {"time_budget", s.planner.time_budget},
                           {"seed", s.planner.seed}};
  return j;
}

FeasibilityMap read_map(const nlohmann::json& document, const std::string& source,
                        const std::string& purpose) {
  const JsonField root = JsonField::root(document, source, purpose);
  check_json_format(document, source.empty() ? "result" : source);
  if (root.at("kind").string() != "map") root.at("kind").fail("must be \"map\"");
  // The members every document has (the scenario, warnings) by their one reader, so that a bad
  // one is named as in any result ("scenario.arena.width").
  ResultDocument common = read_result(root, {.scenario = true});
  FeasibilityMap map;
  map.scenario = std::move(*common.scenario);
  const JsonField m = root.at("map");
  MapSettings& s = map.settings;
  const std::string vary = m.at("vary").string();
  if (vary == "pursuer")
    s.vary = MapParameter::pursuer;
  else if (vary == "evader")
    s.vary = MapParameter::evader;
  else if (vary == "parameters")
    s.vary = MapParameter::parameters;
  else
    m.at("vary").fail("must be \"pursuer\", \"evader\" or \"parameters\"");
  const long long last = static_cast<long long>(map.scenario.evader_count()) - 1;
  if (s.vary == MapParameter::evader)
    s.evader = static_cast<std::size_t>(m.at("evader").integer(0, last));
  const JsonField parameters = m.at("parameters");
  for (std::size_t j = 0; j < parameters.size(); ++j) {
    const JsonField p = parameters.at(j);
    ParameterRange range;
    const std::optional<ParameterRange::Name> named = parameter_named(p.at("name").string());
    if (!named) p.at("name").fail("must be k, r or turn_radius");
    range.name = *named;
    range.from = p.at("from").number();
    range.to = p.at("to").number();
    // As MapSettings::validate has it: the axis of a map runs from `from` up to `to`.
    if (!(range.from < range.to)) p.fail("must have from < to");
    s.parameters.push_back(range);
  }
  if (s.vary == MapParameter::parameters && (parameters.size() < 1 || parameters.size() > 2))
    parameters.fail("must name one or two parameters");
  const std::string method = m.at("method").string();
  if (method == "value")
    s.method = MapMethod::value;
  else if (method == "plan")
    s.method = MapMethod::plan;
  else
    m.at("method").fail("must be \"value\" or \"plan\"");
  if (m.has("planner")) {
    const JsonField planner = m.at("planner");
    s.planner.max_nodes = static_cast<std::size_t>(planner.at("max_nodes").integer(0, 10'000'000));
    s.planner.time_budget = planner.at("time_budget").number();
    s.planner.seed = planner.at("seed").json().is_number_unsigned()
                         ? planner.at("seed").json().get<std::uint64_t>()
                         : static_cast<std::uint64_t>(planner.at("seed").integer(0, 1LL << 62));
  }
  const bool one_row = s.vary == MapParameter::parameters && s.parameters.size() == 1;
  s.columns = static_cast<std::size_t>(m.at("columns").integer(2, 1000));
  s.rows = static_cast<std::size_t>(m.at("rows").integer(one_row ? 1 : 2, one_row ? 1 : 1000));
  if (m.has("seconds")) map.seconds = m.at("seconds").number();
  const JsonField cells = m.at("cells");
  if (cells.size() != s.columns * s.rows)
    cells.fail("must hold map.columns x map.rows = " + std::to_string(s.columns * s.rows) +
               " cells");
  const std::size_t most = map.scenario.evader_count();
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const JsonField c = cells.at(k);
    if (c.at("column").integer(0, static_cast<long long>(s.columns) - 1) !=
            static_cast<long long>(k % s.columns) ||
        c.at("row").integer(0, static_cast<long long>(s.rows) - 1) !=
            static_cast<long long>(k / s.columns))
      c.fail("must be cell (" + std::to_string(k % s.columns) + ", " +
             std::to_string(k / s.columns) + "): the cells are row-major from the bottom-left");
    MapCell cell;
    cell.at = c.at("at").point();
    if (c.at("value").is_null())
      cell.invalid_reason = c.has("invalid") ? c.at("invalid").string() : "outside the model";
    else
      cell.outcome = c.at("value").outcome(most);
    map.cells.push_back(std::move(cell));
  }
  return map;
}

std::string map_to_csv(const FeasibilityMap& map) {
  std::ostringstream out;
  // The two coordinates are named after the map's axes: x,y (m) for starts, else k and/or r.
  std::string a = "x", b = "y";
  if (map.settings.vary == MapParameter::parameters) {
    a = parameter_symbol(map.settings.parameters[0].name);
    b = map.settings.parameters.size() > 1 ? parameter_symbol(map.settings.parameters[1].name)
                                           : "unused";
  }
  out << "column,row," << a << ',' << b << ",escapes,distance,invalid\n";
  for (std::size_t k = 0; k < map.cells.size(); ++k) {
    const MapCell& c = map.cells[k];
    out << k % map.settings.columns << ',' << k / map.settings.columns << ','
        << format_number(c.at.x()) << ',' << format_number(c.at.y()) << ',';
    if (c.outcome) {
      out << c.outcome->escapes << ','
          << (std::isfinite(c.outcome->distance) ? format_number(c.outcome->distance) : "")
          << ",\n";
    } else {
      // Quoted, doubled quotes inside: the reason is free text with commas.
      std::string reason = c.invalid_reason;
      for (std::size_t at = 0; (at = reason.find('"', at)) != std::string::npos; at += 2)
        reason.insert(at, 1, '"');
      out << ",,\"" << reason << "\"\n";
    }
  }
  return out.str();
}

namespace {

void parse_vary(const std::string& text, MapSettings& s, const std::string& vary_field) {
  const std::string rule =
      "must be pursuer, evader:I (I an evader index, e.g. evader:0), or one or two parameter "
      "ranges k=FROM:TO, r=FROM:TO and turn_radius=FROM:TO (e.g. k=1.1:2,r=0:0.5)";
  if (text == "pursuer") {
    s.vary = MapParameter::pursuer;
    return;
  }
  const std::size_t equals = text.find('=');
  if (equals != std::string::npos && parameter_named(text.substr(0, equals))) {
    s.vary = MapParameter::parameters;
    std::size_t begin = 0;
    while (begin <= text.size()) {
      const std::size_t comma = std::min(text.find(',', begin), text.size());
      const std::string item = text.substr(begin, comma - begin);
      const std::size_t is = item.find('='), colon = item.find(':');
      const std::optional<ParameterRange::Name> name =
          is == std::string::npos ? std::nullopt : parameter_named(item.substr(0, is));
      if (!name || colon == std::string::npos || colon < is || colon == is + 1 ||
          colon + 1 == item.size())
        throw InputError(vary_field, text, rule);
      ParameterRange p;
      p.name = *name;
      const std::string field = vary_field + " " + parameter_symbol(*name);
      RealRule any;
      any.unbounded = true;
      p.from = parse_real(field, item.substr(is + 1, colon - is - 1), any);
      p.to = parse_real(field, item.substr(colon + 1), any);
      s.parameters.push_back(p);
      begin = comma + 1;
    }
    return;
  }
  if (text.rfind("evader:", 0) != 0) throw InputError(vary_field, text, rule);
  s.vary = MapParameter::evader;
  const std::string index = text.substr(7);
  if (index.empty() || index.size() > 2 ||
      index.find_first_not_of("0123456789") != std::string::npos)
    throw InputError(vary_field, text, rule);
  s.evader = std::stoul(index);
}

void parse_grid(const std::string& text, MapSettings& s, const std::string& grid_field) {
  const std::string rule = "must be N or NxM cells (columns x rows), each from 2 to 1000";
  const std::size_t x = text.find('x');
  const std::string first = text.substr(0, x),
                    second = x == std::string::npos ? first : text.substr(x + 1);
  for (const std::string& part : {first, second})
    if (part.empty() || part.size() > 4 ||
        part.find_first_not_of("0123456789") != std::string::npos)
      throw InputError(grid_field, text, rule);
  s.columns = std::stoul(first);
  s.rows = std::stoul(second);
  if (s.columns < 2 || s.columns > 1000 || s.rows < 2 || s.rows > 1000)
    throw InputError(grid_field, text, rule);
}

}  // namespace

void parse_map_layout(const std::string& vary, const std::string& grid, MapSettings& settings,
                      const std::string& vary_field, const std::string& grid_field) {
  parse_vary(vary, settings, vary_field);
  parse_grid(grid, settings, grid_field);
  if (settings.vary == MapParameter::parameters && settings.parameters.size() == 1) {
    // One parameter: a single row of values.
    if (grid.find('x') != std::string::npos)
      throw InputError(grid_field, grid, "must be one number N with one parameter to vary");
    settings.rows = 1;
  }
}

}  // namespace sentinel
