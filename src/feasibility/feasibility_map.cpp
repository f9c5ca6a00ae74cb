// Capture-feasibility maps: one independent game per cell, run in parallel.
#include "sentinel/feasibility_map.hpp"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <cmath>
#include <sstream>

#include "sentinel/error.hpp"
#include "sentinel/format.hpp"
#include "sentinel/io.hpp"
#include "sentinel/report.hpp"

namespace sentinel {

void MapSettings::validate(const Scenario& scenario) const {
  // 1000 × 1000 cells is a million games: beyond it a sweep belongs on a cluster.
  constexpr std::size_t kMaxSide = 1000;
  if (columns < 2 || columns > kMaxSide)
    throw InputError("map.columns", std::to_string(columns),
                     "must be from 2 to " + std::to_string(kMaxSide));
  if (rows < 2 || rows > kMaxSide)
    throw InputError("map.rows", std::to_string(rows),
                     "must be from 2 to " + std::to_string(kMaxSide));
  if (vary == MapParameter::evader && evader >= scenario.evader_count())
    throw InputError("map.evader", std::to_string(evader),
                     "must be an evader index of the scenario, 0 to " +
                         std::to_string(scenario.evader_count() - 1));
  if (threads > 1024)
    throw InputError("map.threads", std::to_string(threads), "must be at most 1024 (0: all)");
  if (method == MapMethod::plan) planner.validate();
}

Vec2 map_cell_centre(const Scenario& scenario, const MapSettings& settings, std::size_t column,
                     std::size_t row) {
  return {(static_cast<double>(column) + 0.5) * scenario.arena.width /
              static_cast<double>(settings.columns),
          (static_cast<double>(row) + 0.5) * scenario.arena.height /
              static_cast<double>(settings.rows)};
}

Scenario map_cell_scenario(const Scenario& scenario, const MapSettings& settings,
                           const Vec2& start) {
  Scenario cell = scenario;
  if (settings.vary == MapParameter::pursuer)
    cell.pursuer.position = start;
  else
    cell.evaders.positions[settings.evader] = start;
  return cell;
}

namespace {

MapCell compute_cell(const Scenario& scenario, const MapSettings& settings, const Vec2& start) {
  MapCell cell;
  cell.start = start;
  const Scenario sc = map_cell_scenario(scenario, settings, start);
  try {
    (void)validate(sc);  // warnings (an evader off the entry boundary) do not matter here
  } catch (const InputError& e) {
    cell.invalid_reason = e.what();  // e.g. an evader started inside the safe house
    return cell;
  }
  if (settings.method == MapMethod::value) {
    cell.outcome = play(sc, {}).value;
  } else {
    PlannerSettings planner = settings.planner;
    planner.threads = 1;  // the cells are the parallel work; the plan does not depend on it
    cell.outcome = plan(sc, planner).report.value;
  }
  return cell;
}

}  // namespace

FeasibilityMap compute_map(const Scenario& scenario, const MapSettings& settings) {
  (void)validate(scenario);
  settings.validate(scenario);
  const auto start = std::chrono::steady_clock::now();
  FeasibilityMap map;
  map.scenario = scenario;
  map.settings = settings;
  const std::size_t count = settings.columns * settings.rows;
  map.cells.resize(count);
  tbb::task_arena arena(settings.threads > 0 ? static_cast<int>(settings.threads)
                                             : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, count, [&](std::size_t k) {
      const Vec2 centre =
          map_cell_centre(scenario, settings, k % settings.columns, k / settings.columns);
      map.cells[k] = compute_cell(scenario, settings, centre);
    });
  });
  map.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return map;
}

nlohmann::json map_to_json(const FeasibilityMap& map) {
  const MapSettings& s = map.settings;
  nlohmann::json cells = nlohmann::json::array();
  for (std::size_t k = 0; k < map.cells.size(); ++k) {
    const MapCell& c = map.cells[k];
    nlohmann::json cell = {{"column", k % s.columns},
                           {"row", k / s.columns},
                           {"start", nlohmann::json::array({c.start.x(), c.start.y()})}};
    if (c.outcome) {
      cell["value"] = outcome_to_json(*c.outcome);
    } else {
      cell["value"] = nullptr;
      cell["invalid"] = c.invalid_reason;
    }
    cells.push_back(std::move(cell));
  }
  nlohmann::json j = {
      {"format", kJsonFormat},
      {"kind", "map"},
      {"scenario", scenario_to_json(map.scenario)},
      {"warnings", validate(map.scenario)},
      {"map",
       {{"vary", s.vary == MapParameter::pursuer ? "pursuer" : "evader"},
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

std::string map_to_csv(const FeasibilityMap& map) {
  std::ostringstream out;
  out << "column,row,x,y,escapes,distance,invalid\n";
  for (std::size_t k = 0; k < map.cells.size(); ++k) {
    const MapCell& c = map.cells[k];
    out << k % map.settings.columns << ',' << k / map.settings.columns << ','
        << format_number(c.start.x()) << ',' << format_number(c.start.y()) << ',';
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

}  // namespace sentinel
