#include "commands.hpp"
#include "flags.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include "outputs.hpp"
#include "sentinel/error.hpp"
#include "sentinel/evader_policy.hpp"
#include "sentinel/flight.hpp"
#include "sentinel/format.hpp"
#include "sentinel/io.hpp"
#include "sentinel/result_json.hpp"
#include "table.hpp"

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

}  // namespace

ResultDocument read_path_file(const std::string& path, const std::string& flag) {
  const std::string source = flag + " " + path;
  return read_path_document(parse_json_text(read_file_text(path, flag), source), source);
}

namespace {

std::vector<int> parse_order(const std::string& text) {
  const std::vector<std::size_t> items =
      parse_index_list(text, "--order", "must be comma-separated evader indices, e.g. 1,0,2");
  return {items.begin(), items.end()};
}

void print_report(std::ostream& out, const Scenario& scenario, const Flight& report) {
  out << "value: " << report.value.escapes << " escape" << (report.value.escapes == 1 ? "" : "s");
  if (std::isfinite(report.value.distance))
    out << ", closest capture distance " << fixed(report.value.distance, 5) << " m";
  out << "\norder: ";
  for (std::size_t j = 0; j < report.order.size(); ++j) out << (j ? ", " : "") << report.order[j];
  out << order_note(report) << "\n\n";
  print_events(out, scenario, report);
}

void add_check(CLI::App& app) {
  auto* cmd = app.add_subcommand("check", "Validate a scenario and print a summary");
  static std::string path;
  cmd->add_option("scenario", path, "Scenario file (YAML or JSON)")->required();
  commands().push_back(
      {cmd, [] {
         const Scenario sc = load_scenario(path);
         std::ostringstream out;
         out << "scenario " << path << ": valid\n"
             << "arena      " << format_number(sc.arena.width) << " x "
             << format_number(sc.arena.height) << " m\n"
             << "safe house center " << format_point(sc.safe_house.center) << ", radius "
             << format_number(sc.safe_house.radius) << " m\n"
             << "pursuer    at " << format_point(sc.pursuer.position) << ", speed "
             << format_number(sc.pursuer.speed) << " m/s, capture radius "
             << format_number(sc.pursuer.capture_radius) << " m\n"
             << "evaders    " << sc.evader_count();
         if (sc.evaders.speeds.empty())
           out << ", speed " << format_number(sc.evaders.speed)
               << " m/s, k = " << format_number(sc.speed_ratio()) << "\n";
         else
           out << ", a speed each (k = vP / vE_i from " << format_number(sc.speed_ratio()) << ")\n";
         for (std::size_t i = 0; i < sc.evader_count(); ++i) {
           out << "  evader " << i << " at " << format_point(sc.evaders.positions[i]);
           if (!sc.evaders.speeds.empty())
             out << ", speed " << format_number(sc.evaders.speeds[i])
                 << " m/s, k = " << format_number(sc.speed_ratio(i));
           out << "\n";
         }
         out << "simulation step " << format_number(sc.simulation.time_step) << " s, time limit "
             << format_number(sc.simulation.time_limit) << " s\n";
         std::cout << out.str();
         print_warnings(validate(sc));
         return 0;
       }});
}

void add_value(CLI::App& app) {
  auto* cmd = app.add_subcommand("value", "V of the initial state: best order and its captures");
  static std::string path, out_path;
  static bool json = false;
  cmd->add_option("scenario", path, "Scenario file (the built-in one when left out)");
  cmd->add_flag("--json", json, "Print JSON (docs/json.md)");
  cmd->add_option("--out", out_path, "Write to this file instead of standard output");
  commands().push_back({cmd, [] {
                          Outputs outputs;
                          outputs.claim("--out", out_path);
                          const Scenario sc = scenario_or_default(path);
                          const Result result = policy_result(sc);
                          const Flight& report = result.flight;
                          std::ostringstream out;
                          if (json)
                            out << result_to_json(sc, result, "value").dump() << "\n";
                          else
                            print_report(out, sc, report);
                          outputs.set_text("--out", out.str());
                          outputs.commit();
                          print_warnings(flight_warnings(sc, report));
                          return 0;
                        }});
}

void add_simulate(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "simulate", "Fly waypoints, then the one-by-one policy in the given (or best) order");
  static std::string path, waypoints_path, order_text, out_path;
  static bool json = false, override_scenario = false;
  cmd->add_option("scenario", path,
                  "Scenario file (default: the --waypoints file's own scenario, else the "
                  "built-in one)");
  cmd->add_option("--waypoints", waypoints_path,
                  "JSON list of [x, y], or a Sentinel result (plan or simulate --json): then its "
                  "own scenario and order are replayed")
      ->required();
  static bool order_given = false;
  cmd->add_option("--order", order_text,
                  "Capture order, e.g. 1,0 (every evader once; default: the --waypoints "
                  "file's own \"order\", else the best order)")
      ->each([](const std::string&) { order_given = true; });
  cmd->add_flag("--scenario-override", override_scenario,
                "Fly a result's waypoints on the SCENARIO given instead of the result's own");
  static std::vector<std::string> policy_texts;
  static std::string seed_text;
  cmd->add_option("--evader-policy", policy_texts,
                  "I=KIND: evader I deviates from the model: straight, noisy[:SIGMA[:HOLD]] or "
                  "scripted:X,Y;X,Y;... (repeatable; docs/closed-loop.md)");
  cmd->add_option("--seed", seed_text, "Seed of the noisy evaders (default 1)");
  cmd->add_flag("--json", json, "Print JSON (docs/json.md)");
  cmd->add_option("--out", out_path, "Write to this file instead of standard output");
  commands().push_back(
      {cmd, [] {
         Outputs outputs;
         outputs.claim("--out", out_path);
         if (override_scenario && path.empty())
           throw InputError("--scenario-override", "given",
                            "needs a SCENARIO argument to fly the waypoints on");
         const ResultDocument file = read_path_file(waypoints_path, "--waypoints");
         Scenario sc;
         std::string used;
         if (!path.empty()) {
           sc = load_scenario(path);
           used = path;
           if (file.scenario && !override_scenario &&
               scenario_to_json(sc) != scenario_to_json(*file.scenario))
             throw InputError("scenario", path,
                              "differs from the scenario of --waypoints " + waypoints_path +
                                  " (the one it was made for); leave SCENARIO out to replay "
                                  "it as made, or add --scenario-override to fly its "
                                  "waypoints on " +
                                  path);
         } else if (file.scenario) {
           sc = *file.scenario;
           used = "the one in " + waypoints_path;
         } else {
           sc = default_scenario();
           used = "built-in";
         }
         std::vector<int> order = file.result.flight.order;
         if (order_given) {
           order = parse_order(order_text);
           validate_order(order, sc.evader_count(), "--order");
         } else if (!order.empty()) {
           validate_order(order, sc.evader_count(), "--waypoints order");
         }
         // A result in legs is flown leg by leg, each chase included.
         const std::vector<PursuerLeg> legs = legs_in_arena(file, sc.arena, "");
         // Evaders that deviate from the model: each steered by its policy.
         std::uint64_t seed = 1;
         if (!seed_text.empty())
           seed = parse_whole("--seed", seed_text, 0, std::numeric_limits<std::uint64_t>::max());
         std::vector<EvaderPolicyAssignment> assignments;
         for (const std::string& text : policy_texts) {
           const auto [evader, spec] = parse_evader_policy(text, "--evader-policy");
           assignments.push_back({evader, spec, "--evader-policy"});
         }
         FlightOptions options;
         options.evader_policies = assignments;
         options.seed = seed;
         const Result result =
             flown_result(sc, file.result.method.empty() ? "file" : file.result.method,
                          PursuerPath(legs, order), options);
         const Flight& report = result.flight;
         std::ostringstream out;
         if (json) {
           out << simulation_to_json(sc, result, assignments).dump() << "\n";
         } else {
           out << "scenario: " << used << "\n";
           print_report(out, sc, report);
         }
         outputs.set_text("--out", out.str());
         outputs.commit();
         print_warnings(flight_warnings(sc, report));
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

std::string order_note(const Flight& report) {
  if (!report.exact) return "";
  return *report.exact ? " (proven best of all orders)"
                       : " (best order found by the anytime search; not proven optimal)";
}

void print_events(std::ostream& out, const Scenario& /*scenario*/, const Flight& report) {
  Table table({"evader", "event", "time (s)", "point (m)", "distance (m)"});
  for (const CaptureEvent& c : report.captures)
    table.add({std::to_string(c.evader), "capture", fixed(c.time, 4),
               "(" + fixed(c.point.x(), 4) + ", " + fixed(c.point.y(), 4) + ")",
               fixed(c.distance, 5)});
  for (const EscapeEvent& e : report.escape_events) {
    // Still free when the time limit ended the game: counted as an escape (docs/model.md §2),
    // but it is nowhere near the safe house, and the table says so.
    const bool timed_out = e.reason == EscapeReason::time_limit;
    table.add({std::to_string(e.evader), timed_out ? "time limit" : "escape", fixed(e.time, 4),
               "(" + fixed(e.point.x(), 4) + ", " + fixed(e.point.y(), 4) + ")", "-"});
  }
  table.print(out);
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::cerr << "sentinel: warning: " << w << "\n";
}

std::string read_file_text(const std::string& path, const std::string& flag) {
  return read_text_file(path, flag, kMaxResultBytes);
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
  register_map_command(app);
  register_batch_commands(app);
  register_optimize_command(app);
  register_compare_command(app);
  register_run_command(app);
}

std::string outcome_text(const Outcome& o) {
  std::string text = std::to_string(o.escapes) + " escape" + (o.escapes == 1 ? "" : "s");
  if (std::isfinite(o.distance)) text += ", closest capture " + fixed(o.distance, 5) + " m";
  return text;
}

std::string processes_line(const Cluster::Share& share) {
  if (share.cases_by_rank.size() < 2) return "";
  std::string line = "cases per process:";
  for (std::size_t rank = 0; rank < share.cases_by_rank.size(); ++rank)
    line +=
        (rank ? ", " : " ") + std::to_string(share.cases_by_rank[rank]) + (rank ? "" : " (root)");
  return line + "\n";
}

int run_selected(CLI::App& app) {
  for (const Command& c : commands())
    if (c.app->parsed()) return c.run();
  std::cerr << app.help();
  return 2;
}

}  // namespace sentinel::cli
