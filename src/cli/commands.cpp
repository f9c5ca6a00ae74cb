#include "cli/commands.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <vector>

#include "cli/table.hpp"
#include "sentinel/error.hpp"
#include "sentinel/format.hpp"
#include "sentinel/io.hpp"
#include "sentinel/report.hpp"

namespace sentinel::cli {
namespace {

struct Command {
  CLI::App* app;
  std::function<int()> run;
};
std::vector<Command>& commands() {
  static std::vector<Command> list;
  return list;
}

Scenario scenario_or_default(const std::string& path) {
  return path.empty() ? default_scenario() : load_scenario(path);
}

/// The waypoints of a file: a bare JSON list of points, or a Sentinel result with "waypoints"
/// (then its "order", when it has one, is returned in `order` so that a plan replays as is).
std::vector<Vec2> load_waypoints(const std::string& path, const Arena& arena,
                                 std::vector<int>& order) {
  std::ifstream in(path);
  if (!in) throw InputError("--waypoints", path, "cannot be read");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw InputError::plain("--waypoints " + path, std::string("is not valid JSON: ") + e.what());
  }
  if (j.is_object() && j.contains("waypoints")) {
    if (j.contains("order") && j["order"].is_array()) {
      for (const auto& i : j["order"])
        if (i.is_number_integer())
          order.push_back(i.get<int>());
        else
          throw InputError("--waypoints " + path + ": order", i.dump(), "must list evader indices");
    }
    j = j["waypoints"];
  }
  if (!j.is_array())
    throw InputError("--waypoints " + path, j.dump().substr(0, 60),
                     "must be a JSON list of points [x, y]");
  std::vector<Vec2> points;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string field = "waypoints[" + std::to_string(i) + "]";
    const auto& w = j[i];
    if (!w.is_array() || w.size() != 2 || !w[0].is_number() || !w[1].is_number())
      throw InputError(field, w.dump(), "must be a point [x, y] of two numbers");
    const Vec2 x{w[0].get<double>(), w[1].get<double>()};
    // Points a hair outside (rounding in a written plan) are within the capture tolerance.
    if (!std::isfinite(x.x()) || !std::isfinite(x.y()) || !arena.contains(x, 1e-9 * arena.scale()))
      throw InputError(field, format_point(x), "must be a finite point inside the arena");
    points.push_back({std::clamp(x.x(), 0.0, arena.width), std::clamp(x.y(), 0.0, arena.height)});
  }
  return points;
}

std::vector<int> parse_order(const std::string& text) {
  const std::vector<std::size_t> items =
      parse_index_list(text, "--order", "must be comma-separated evader indices, e.g. 1,0,2");
  return {items.begin(), items.end()};
}

void print_report(std::ostream& out, const GameReport& report) {
  out << "value: " << report.value.escapes << " escape" << (report.value.escapes == 1 ? "" : "s");
  if (std::isfinite(report.value.distance))
    out << ", closest capture distance " << fixed(report.value.distance, 5) << " m";
  out << "\norder: ";
  for (std::size_t j = 0; j < report.order.size(); ++j) out << (j ? ", " : "") << report.order[j];
  out << order_note(report) << "\n\n";
  print_events(out, report);
}

void add_check(CLI::App& app) {
  auto* cmd = app.add_subcommand("check", "Validate a scenario and print a summary");
  static std::string path;
  cmd->add_option("scenario", path, "Scenario file (YAML or JSON)")->required();
  commands().push_back(
      {cmd, [] {
         const Scenario sc = load_scenario(path);
         const std::vector<std::string> warnings = validate(sc);
         std::ostringstream out;
         out << "scenario " << path << ": valid\n"
             << "arena      " << format_number(sc.arena.width) << " x "
             << format_number(sc.arena.height) << " m\n"
             << "safe house center " << format_point(sc.safe_house.center) << ", radius "
             << format_number(sc.safe_house.radius) << " m\n"
             << "pursuer    at " << format_point(sc.pursuer.position) << ", speed "
             << format_number(sc.pursuer.speed) << " m/s, capture radius "
             << format_number(sc.pursuer.capture_radius) << " m\n"
             << "evaders    " << sc.evader_count() << ", speed " << format_number(sc.evaders.speed)
             << " m/s, k = " << format_number(sc.speed_ratio()) << "\n";
         for (std::size_t i = 0; i < sc.evader_count(); ++i)
           out << "  evader " << i << " at " << format_point(sc.evaders.positions[i]) << "\n";
         out << "simulation step " << format_number(sc.simulation.time_step) << " s, time limit "
             << format_number(sc.simulation.time_limit) << " s\n";
         for (const std::string& w : warnings) out << "warning: " << w << "\n";
         std::cout << out.str();
         return 0;
       }});
}

void add_value(CLI::App& app) {
  auto* cmd = app.add_subcommand("value", "V of the initial state: best order and its captures");
  static std::string path, out_path;
  static bool json = false;
  cmd->add_option("scenario", path, "Scenario file (the built-in one when left out)");
  cmd->add_flag("--json", json, "Print JSON (value, order, captures, escapes, trajectory)");
  cmd->add_option("--out", out_path, "Write to this file instead of standard output");
  commands().push_back({cmd, [] {
                          const Scenario sc = scenario_or_default(path);
                          const GameReport report = play(sc, {});
                          std::ostringstream out;
                          if (json)
                            out << report_to_json(sc, report).dump() << "\n";
                          else
                            print_report(out, report);
                          write_output(out_path, out.str());
                          return 0;
                        }});
}

void add_simulate(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "simulate", "Fly waypoints, then the one-by-one policy in the given (or best) order");
  static std::string path, waypoints_path, order_text, out_path;
  static bool json = false;
  cmd->add_option("scenario", path, "Scenario file (the built-in one when left out)");
  cmd->add_option("--waypoints", waypoints_path,
                  "JSON list of [x, y] (or a Sentinel plan with \"waypoints\")")
      ->required();
  static bool order_given = false;
  cmd->add_option("--order", order_text,
                  "Capture order, e.g. 1,0 (every evader once; default: the --waypoints "
                  "file's own \"order\", else the best order)")
      ->each([](const std::string&) { order_given = true; });
  cmd->add_flag("--json", json, "Print JSON (value, order, captures, escapes, trajectory)");
  cmd->add_option("--out", out_path, "Write to this file instead of standard output");
  commands().push_back({cmd, [] {
                          const Scenario sc = scenario_or_default(path);
                          std::vector<int> order;
                          const std::vector<Vec2> waypoints =
                              load_waypoints(waypoints_path, sc.arena, order);
                          if (order_given) {
                            order = parse_order(order_text);
                            validate_order(order, sc.evader_count(), "--order");
                          } else if (!order.empty()) {
                            validate_order(order, sc.evader_count(), "--waypoints order");
                          }
                          const GameReport report = play(sc, waypoints, order);
                          std::ostringstream out;
                          if (json) {
                            nlohmann::json j = report_to_json(sc, report);
                            j["waypoints"] = nlohmann::json::array();
                            for (const Vec2& w : waypoints)
                              j["waypoints"].push_back({w.x(), w.y()});
                            out << j.dump() << "\n";
                          } else {
                            print_report(out, report);
                          }
                          write_output(out_path, out.str());
                          return 0;
                        }});
}

}  // namespace

std::vector<std::size_t> parse_index_list(const std::string& text, const std::string& field,
                                          const std::string& rule) {
  // Every item must be a plain decimal number: "1,0," or "+1" are refused, not guessed at.
  std::vector<std::size_t> items;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? comma : comma - start);
    if (item.empty() || item.size() > 9 ||
        item.find_first_not_of("0123456789") != std::string::npos)
      throw InputError(field, text, rule);
    items.push_back(std::stoul(item));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return items;
}

std::string order_note(const GameReport& report) {
  if (!report.exact) return "";
  return *report.exact ? " (proven best of all orders)"
                       : " (best order found by the anytime search; not proven optimal)";
}

void print_events(std::ostream& out, const GameReport& report) {
  Table table({"evader", "event", "time (s)", "point (m)", "distance (m)"});
  for (const CaptureEvent& c : report.captures)
    table.add({std::to_string(c.evader), "capture", fixed(c.time, 4),
               "(" + fixed(c.point.x(), 4) + ", " + fixed(c.point.y(), 4) + ")",
               fixed(c.distance, 5)});
  for (int i : report.escapes) {
    const EvaderState& ev = report.final_state.evaders[i];
    table.add({std::to_string(i), "escape", fixed(ev.event_time, 4),
               "(" + fixed(ev.position.x(), 4) + ", " + fixed(ev.position.y(), 4) + ")", "-"});
  }
  table.print(out);
  for (const CaptureEvent& c : report.captures)
    if (c.knife_edge)
      out << "warning: evader " << c.evader
          << " is caught on an open-loop leg that comes no closer than the capture radius "
             "allows by a hair (a knife-edge): the continuous game may not have this capture "
             "(docs/model.md, \"Knife-edge captures\")\n";
}

void write_output(const std::string& path, const std::string& text) {
  if (path.empty() || path == "-") {
    std::cout << text << std::flush;
    return;
  }
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::string name = ".";  // built up piece by piece: GCC 12 -Wrestrict misfires on "." + string
  name += target.filename().string();
  name += ".tmp";
  name += std::to_string(getpid());
  const fs::path temporary = target.parent_path() / name;
  std::error_code error;
  if (fs::is_directory(target, error))
    throw InputError("--out", path, "is a directory, not a file");
  {
    std::ofstream out(temporary, std::ios::binary);
    if (!out)
      throw InputError("--out", path, "cannot be written (no such directory, or no permission)");
    out << text;
    if (!out) {
      fs::remove(temporary, error);
      throw InputError("--out", path, "cannot be written");
    }
  }
  fs::rename(temporary, target, error);
  if (error) {
    fs::remove(temporary, error);
    throw InputError("--out", path, "cannot be written: " + error.message());
  }
}

void add_command(CLI::App* app, std::function<int()> run) {
  commands().push_back({app, std::move(run)});
}

void register_commands(CLI::App& app) {
  add_check(app);
  add_value(app);
  add_simulate(app);
  register_plan_command(app);
  register_plot_command(app);
}

int run_selected(CLI::App& app) {
  for (const Command& c : commands())
    if (c.app->parsed()) return c.run();
  std::cerr << app.help();
  return 2;
}

}  // namespace sentinel::cli
