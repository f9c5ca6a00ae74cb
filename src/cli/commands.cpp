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
#include <thread>
#include <vector>

#include "outputs.hpp"
#include "progress.hpp"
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

template <class Read>
Scenario scenario_or_result_hint(const std::string& path, Read read) {
  try {
    return read();
  } catch (const InputError& e) {
    if (e.rule().rfind(kResultNotScenario, 0) != 0) throw;
    // Where this kind of document goes instead: a game's path is replayed, flown or drawn; a
    // map is drawn; a check's scenario is under "scenario" (the library's own words say so).
    const std::string kind = [&] {
      const std::size_t at = e.rule().find("(kind ");
      return at == std::string::npos ? std::string()
                                     : e.rule().substr(at + 6, e.rule().find(')', at) - at - 6);
    }();
    std::string hint;
    if (kind == "value" || kind == "simulation" || kind == "plan" || kind == "optimization" ||
        kind == "run")
      hint = ": replay it with sentinel simulate --waypoints " + path +
             ", fly it with sentinel run --plan " + path + ", draw it with sentinel plot " + path;
    else if (kind == "map")
      hint = ": draw it with sentinel plot " + path;
    throw InputError::plain(e.field(), e.rule() + hint);
  }
}

}  // namespace

std::size_t parse_threads(const std::string& text) {
  const std::size_t threads = parse_whole("--threads", text, 0, 1024);
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  if (threads <= cores) return threads;
  std::cerr << "sentinel: warning: --threads " << threads << " is more than this machine's "
            << cores << (cores == 1 ? " core" : " cores") << "; using " << cores
            << " (the results are the same)\n";
  return cores;
}

Scenario read_scenario(const std::string& path) {
  if (path.empty()) return default_scenario();
  return scenario_or_result_hint(path, [&] { return load_scenario(path); });
}

Scenario read_scenario_text(const std::string& text, const std::string& path) {
  return scenario_or_result_hint(path, [&] { return parse_scenario(text, path); });
}

namespace {

Scenario scenario_or_default(const std::string& path) {
  return read_scenario(path);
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
  out << "\n" << order_lines(report) << "\n";
  print_events(out, scenario, report);
}

void add_check(CLI::App& app) {
  auto* cmd = app.add_subcommand("check", "Validate a scenario and print a summary");
  static std::string path;
  static bool json = false;
  cmd->add_option("scenario", path, "Scenario file (YAML or JSON)")->required();
  cmd->add_flag("--json", json,
                "Print the scenario as read, every default filled in, as JSON (kind check)");
  commands().push_back(
      {cmd, [] {
         const Scenario sc = read_scenario(path);
         if (json) {
           // What a script needs: the scenario with its derived step and time
           // limit, and the warnings, in the members every document has
           // (docs/json.md).
           const nlohmann::json j = {{"format", kJsonFormat},
                                     {"kind", "check"},
                                     {"scenario", scenario_to_json(sc)},
                                     {"warnings", validate(sc)}};
           std::cout << j.dump() << "\n";
           print_warnings(validate(sc));
           return 0;
         }
         std::ostringstream out;
         out << "scenario " << path << ": valid\n"
             << "arena      " << rounded(sc.arena.width) << " x " << rounded(sc.arena.height)
             << " m\n"
             << "safe house center " << rounded_point(sc.safe_house.center) << ", radius "
             << rounded(sc.safe_house.radius) << " m\n"
             << "pursuer    at " << rounded_point(sc.pursuer.position) << ", speed "
             << rounded(sc.pursuer.speed) << " m/s, capture radius "
             << rounded(sc.pursuer.capture_radius) << " m\n";
         // docs/model.md §7: a vehicle's pose and turn radius.
         if (sc.pursuer.turn_radius)
           out << "           a vehicle: heading " << rounded(*sc.pursuer.heading)
               << " rad, turn radius " << rounded(*sc.pursuer.turn_radius) << " m\n";
         else if (sc.pursuer.heading)
           out << "           heading " << rounded(*sc.pursuer.heading)
               << " rad (turns on the spot: no turn radius)\n";
         out << "evaders    " << sc.evader_count();
         if (sc.evaders.speeds.empty())
           out << ", speed " << rounded(sc.evaders.speed)
               << " m/s, k = " << rounded(sc.speed_ratio()) << "\n";
         else
           out << ", a speed each (k = vP / vE_i from " << rounded(sc.speed_ratio()) << ")\n";
         for (std::size_t i = 0; i < sc.evader_count(); ++i) {
           out << "  evader " << i << " at " << rounded_point(sc.evaders.positions[i]);
           if (!sc.evaders.speeds.empty())
             out << ", speed " << rounded(sc.evaders.speeds[i])
                 << " m/s, k = " << rounded(sc.speed_ratio(i));
           out << "\n";
         }
         out << "simulation step " << rounded(sc.simulation.time_step) << " s, time limit "
             << rounded(sc.simulation.time_limit) << " s\n";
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
                          refuse_outputs_over_inputs({{"--out", out_path}}, {{"scenario", path}});
                          check_report_path("--out", out_path, json);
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
         refuse_outputs_over_inputs({{"--out", out_path}},
                                    {{"scenario", path}, {"--waypoints", waypoints_path}});
         check_report_path("--out", out_path, json);
         Outputs outputs;
         outputs.claim("--out", out_path);
         if (override_scenario && path.empty())
           throw InputError("--scenario-override", "given",
                            "needs a SCENARIO argument to fly the waypoints on");
         const ResultDocument file = read_path_file(waypoints_path, "--waypoints");
         Scenario sc;
         std::string used;
         if (!path.empty()) {
           sc = read_scenario(path);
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
         bool noisy = false;
         for (const std::string& text : policy_texts) {
           const auto [evader, spec] = parse_evader_policy(text, "--evader-policy");
           assignments.push_back({evader, spec, "--evader-policy"});
           noisy = noisy || spec.kind == EvaderPolicySpec::Kind::noisy;
         }
         // Only a noisy evader draws random numbers: a seed without one would change nothing.
         if (!seed_text.empty() && !noisy)
           throw InputError("--seed", seed_text,
                            "has no effect without a noisy evader: add --evader-policy "
                            "I=noisy[:SIGMA[:HOLD]], or leave --seed out");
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

std::string order_lines(const Flight& report) {
  const std::vector<int> order = capture_order(report);
  std::ostringstream out;
  out << "order: ";
  for (std::size_t j = 0; j < order.size(); ++j) {
    const int i = order[j];
    out << (j ? ", " : "") << i;
    for (const CaptureEvent& c : report.captures)
      if (c.evader == i && c.incidental())
        out << " (incidental: caught chasing " << c.chasing << ")";
    for (const EscapeEvent& e : report.escape_events)
      if (e.evader == i)
        out << (e.reason == EscapeReason::time_limit ? " (free at the time limit)" : " (escapes)");
  }
  if (order == report.order) {
    out << order_note(report) << "\n";
  } else {
    out << "\nchase order: ";
    for (std::size_t j = 0; j < report.order.size(); ++j) out << (j ? ", " : "") << report.order[j];
    out << order_note(report) << "\n";
  }
  return out.str();
}

void print_events(std::ostream& out, const Scenario& /*scenario*/, const Flight& report) {
  Table table({"evader", "event", "time (s)", "point (m)", "distance (m)"});
  for (const CaptureEvent& c : report.captures)
    table.add({std::to_string(c.evader), c.incidental() ? "capture (incidental)" : "capture",
               fixed(c.time, 4), "(" + fixed(c.point.x(), 4) + ", " + fixed(c.point.y(), 4) + ")",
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
  register_export_command(app);
  // The commands that may run long draw a progress line on a terminal; --quiet turns it off.
  for (CLI::App* sub : app.get_subcommands({}))
    for (const char* name : {"plan", "optimize", "compare", "map", "run", "batch"})
      if (sub->get_name() == name)
        sub->add_flag_callback(
            "--quiet", [] { set_quiet(true); },
            "No progress line on the terminal (there is none when stderr is not one)");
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
