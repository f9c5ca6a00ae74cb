// `sentinel map`: a capture-feasibility map over a grid of pursuer (or one evader's) starts.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>

#include "commands.hpp"
#include "flags.hpp"
#include "interrupt.hpp"
#include "outputs.hpp"
#include "progress.hpp"
#include "sentinel/cluster.hpp"
#include "sentinel/error.hpp"
#include "sentinel/feasibility_map.hpp"
#include "sentinel/format.hpp"
#include "sentinel/io.hpp"
#include "sentinel/plot.hpp"
#include "table.hpp"

namespace sentinel::cli {
namespace {

/// Cells a process computes at a time: small enough that slow cells spread over processes,
/// large enough that handing them out costs nothing beside the games.
constexpr std::size_t kCellsPerChunk = 16;

struct MapArguments {
  std::string scenario, vary = "pursuer", grid = "41", method = "value", out, figure;
  std::string nodes, time_budget, seed, threads;  ///< as typed (cli/flags.hpp)
  bool json = false;
};

MapSettings settings_from(const MapArguments& o, const Scenario& sc) {
  MapSettings s;
  parse_map_layout(o.vary, o.grid, s, "--vary", "--grid");
  if (o.method != "value" && o.method != "plan")
    throw InputError("--method", o.method, "must be value (the one-by-one policy) or plan");
  s.method = o.method == "plan" ? MapMethod::plan : MapMethod::value;
  if (s.method == MapMethod::value)
    for (const auto& [flag, value] :
         {std::pair<const char*, const std::string&>{"--nodes", o.nodes},
          {"--time-budget", o.time_budget},
          {"--seed", o.seed}})
      if (!value.empty()) throw InputError(flag, value, "only applies to --method plan");
  // A budget alone: that long per cell.
  s.planner.set_limits(
      o.nodes.empty() ? std::nullopt
                      : std::optional<std::size_t>(parse_whole("--nodes", o.nodes, 1, 10'000'000)),
      o.time_budget.empty()
          ? std::nullopt
          : std::optional<double>(parse_real("--time-budget", o.time_budget, {0.0, false})));
  if (!o.seed.empty())
    s.planner.seed = parse_whole("--seed", o.seed, 0, std::numeric_limits<std::uint64_t>::max());
  if (!o.threads.empty()) s.threads = parse_threads(o.threads);
  try {
    s.validate(sc);
  } catch (const InputError& e) {
    // The library names its own fields; on the command line they are flags.
    std::string field = e.field();
    if (field == "map.evader" || field == "map.parameters") field = "--vary";
    if (field == "map.k" || field == "map.r" || field == "map.turn_radius")
      field = "--vary " + field.substr(4);
    if (field == "map.rows" || field == "map.columns") field = "--grid";
    if (field.rfind("planner.", 0) == 0) field = "--" + field.substr(8);
    throw InputError(field, e.value(), e.rule());
  }
  return s;
}

std::string summary_text(const FeasibilityMap& map) {
  const MapSettings& s = map.settings;
  std::size_t valid = 0, everyone = 0;
  const MapCell* best = nullptr;
  for (const MapCell& c : map.cells) {
    if (!c.outcome) continue;
    ++valid;
    if (c.outcome->escapes == 0) ++everyone;
    if (!best || c.outcome->better_than(*best->outcome)) best = &c;
  }
  std::ostringstream out;
  std::string varied;
  if (s.vary == MapParameter::parameters) {
    for (const ParameterRange& p : s.parameters)
      varied += std::string(varied.empty() ? "" : " and ") + parameter_symbol(p.name) + " from " +
                format_number(p.from) + " to " + format_number(p.to);
  } else {
    varied = s.vary == MapParameter::pursuer ? "pursuer start"
                                             : "evader " + std::to_string(s.evader) + " start";
  }
  out << "map: " << varied << " varied over " << s.columns << " x " << s.rows << " cells ("
      << (s.method == MapMethod::value ? "one-by-one policy" : "tree planner") << ") in "
      << fixed(map.seconds, 2) << " s\n";
  const char* what = s.vary == MapParameter::parameters ? "settings" : "starts";
  out << "everyone captured from " << everyone << " of " << valid << " " << what;
  if (valid > 0) out << " (" << fixed(100.0 * everyone / valid, 1) << "%)";
  out << "\n";
  if (valid < map.cells.size())
    out << map.cells.size() - valid << " " << what << " are outside the model (left blank)\n";
  if (best) {
    out << "best " << (s.vary == MapParameter::parameters ? "setting " : "start ")
        << rounded_point(best->at) << ": " << best->outcome->escapes << " escape"
        << (best->outcome->escapes == 1 ? "" : "s");
    if (std::isfinite(best->outcome->distance))
      out << ", closest capture " << fixed(best->outcome->distance, 5) << " m";
    out << "\n";
  }
  return out.str();
}

int run_map(const MapArguments& o) {
  refuse_outputs_over_inputs({{"--out", o.out}, {"--figure", o.figure}},
                             {{"scenario", o.scenario}});
  const Scenario sc = read_scenario(o.scenario);
  const MapSettings settings = settings_from(o, sc);
  std::string format = "text";
  if (!o.out.empty() && o.out != "-") {
    const std::string extension = std::filesystem::path(o.out).extension().string();
    if (extension == ".json")
      format = "json";
    else if (extension == ".csv")
      format = "csv";
    else
      throw InputError("--out", o.out,
                       "must end in .json or .csv (the extension picks the format)");
  } else if (o.json) {
    format = "json";
  }
  if (o.json && format == "csv")
    throw InputError("--json", "given", "conflicts with --out " + o.out + " (CSV); drop one");
  if (!o.figure.empty()) check_figure_path("--figure", o.figure);
  (void)validate(sc);
  // Under mpirun the root alone writes: only it claims (and so checks) the outputs, before
  // any process starts on the cells.
  Cluster& cluster = Cluster::current();
  std::optional<Outputs> outputs;
  if (cluster.root()) {
    outputs.emplace();
    outputs->claim("--out", o.out);
    if (!o.figure.empty()) outputs->claim("--figure", o.figure);
  }
  cluster.start();

  const auto start = std::chrono::steady_clock::now();
  FeasibilityMap map;
  map.scenario = sc;
  map.settings = settings;
  map.cells.resize(settings.columns * settings.rows);
  ProgressLine progress(map.cells.size(), "cells", 0, cluster.root());
  const Cluster::Share share = cluster.run_cases(
      0, map.cells.size(), kCellsPerChunk, settings.threads,
      [&](std::size_t k) {
        return encode_map_cell(compute_map_cell(sc, settings, k, interrupted()));
      },
      [&](std::size_t begin, std::vector<std::string>& cells) {
        for (std::size_t k = 0; k < cells.size(); ++k)
          map.cells[begin + k] = decode_map_cell(cells[k]);
        progress.update(begin + cells.size());
      },
      interrupted());
  progress.clear();
  if (!cluster.root()) return 0;
  if (was_interrupted()) return interrupted_status();  // a part of a map is no map: nothing written
  map.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const nlohmann::json j = map_to_json(map);
  if (format == "json")
    outputs->set_text("--out", j.dump() + "\n");
  else if (format == "csv")
    outputs->set_text("--out", map_to_csv(map));
  else
    outputs->set_text("--out", summary_text(map) + processes_line(share));
  if (!o.figure.empty()) {
    FigureOptions figure;
    figure.kind = FigureKind::feasibility;
    figure.output_field = "--figure";
    outputs->write_file("--figure",
                        [&](const std::string& temporary) { render_figure(j, temporary, figure); });
  }
  outputs->commit();
  print_warnings(j["warnings"].get<std::vector<std::string>>());
  return 0;
}

}  // namespace

void register_map_command(CLI::App& app) {
  static MapArguments o;
  auto* cmd = app.add_subcommand(
      "map", "Capture feasibility over a grid of pursuer (or one evader's) starts (docs/maps.md)");
  cmd->add_option("scenario", o.scenario, "Scenario file (the built-in one when left out)");
  cmd->add_option(
      "--vary", o.vary,
      "What the grid varies: pursuer, evader:I (their start over the arena), or "
      "one or two of k=FROM:TO, r=FROM:TO and turn_radius=FROM:TO (e.g. k=1.1:2,r=0:0.5; "
      "turn_radius=0:1, 0 the pursuer that turns on the spot) (default: pursuer)");
  cmd->add_option("--grid", o.grid,
                  "Cells: N or NxM, columns x rows, 2 to 1000 each (default: 41)");
  cmd->add_option("--method", o.method,
                  "value: the one-by-one policy in V's best order, as sentinel value (default); "
                  "plan: the tree planner, as sentinel plan");
  cmd->add_option("--nodes", o.nodes,
                  "With --method plan: nodes per cell (default: the planner's)");
  cmd->add_option("--time-budget", o.time_budget, "With --method plan: seconds per cell");
  cmd->add_option("--seed", o.seed, "With --method plan: the seed of every cell's plan");
  cmd->add_option("--threads", o.threads, "Threads (0: every core; the map is the same)");
  cmd->add_flag("--json", o.json, "Print the map as JSON (docs/json.md)");
  cmd->add_option("--out", o.out,
                  "Write the map to F.json or F.csv instead of a summary on stdout");
  cmd->add_option("--figure", o.figure, "Draw the map to this file (.svg, .png or .pdf)");
  add_command(cmd, [] { return run_map(o); });
}

}  // namespace sentinel::cli
