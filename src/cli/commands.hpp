// Subcommands of the `sentinel` tool.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <vector>

#include <string>

#include "sentinel/cluster.hpp"
#include "sentinel/flight.hpp"
#include "sentinel/result_reader.hpp"

namespace sentinel::cli {

/// Adds every subcommand to `app`.
void register_commands(CLI::App& app);
/// Runs the subcommand that was parsed; returns the exit status.
int run_selected(CLI::App& app);

/// Splits "1,0,2" into numbers; anything but plain decimal items is InputError(field, text, rule).
std::vector<std::size_t> parse_index_list(const std::string& text, const std::string& field,
                                          const std::string& rule);

/// The table of captures and escapes (evader, event, time, point, distance); an evader still
/// free at the time limit is listed as "time limit".
void print_events(std::ostream& out, const Scenario& scenario, const Flight& report);
/// "0 escapes, closest capture 0.60540 m": an outcome in the tool's text.
std::string outcome_text(const Outcome& o);
/// Each warning on stderr, as "sentinel: warning: ...".
void print_warnings(const std::vector<std::string>& warnings);
/// " (proven best of all orders)" or the anytime search's caveat, when V chose the order.
std::string order_note(const Flight& report);
/// "order: 2 (incidental: caught chasing 3), 3, 0, 1\n": who left the game when, each
/// incidental capture and each escape marked; then, when it differs, the chase order a replay
/// follows ("chase order: 3, 0, 1, 2\n"), which the order note is about.
std::string order_lines(const Flight& report);

/// "cases per process: 120 (root), 100\n" after a run on several processes; "" on one.
std::string processes_line(const Cluster::Share& share);

/// load_scenario (or parse_scenario of a file's text) for a command's SCENARIO argument ("": the
/// built-in one); a Sentinel result given there is refused with the flags that take one.
Scenario read_scenario(const std::string& path);
Scenario read_scenario_text(const std::string& text, const std::string& path);

/// --threads N: 0 (every core) to 1024. More than the machine's cores is clamped to them with
/// one warning of ours (results are the same for any thread count; TBB would print its own).
std::size_t parse_threads(const std::string& text);

/// read_text_file with the result files' limit (kMaxResultBytes).
std::string read_file_text(const std::string& path, const std::string& flag);
/// Reading results back as paths (sentinel/result_reader.hpp), as every command does.
using sentinel::parse_json_text;

/// Reads the file that `flag` names: a JSON list of points, or a Sentinel result.
ResultDocument read_path_file(const std::string& path, const std::string& flag);

}  // namespace sentinel::cli

namespace sentinel::cli {
/// `sentinel plan` (cli/plan_command.cpp).
void register_plan_command(CLI::App& app);
/// Refuses a figure path (named by `flag`) that does not end in .svg, .png or .pdf.
void check_figure_path(const std::string& flag, const std::string& path);
/// `sentinel plot` (cli/plot_command.cpp).
void register_plot_command(CLI::App& app);
/// `sentinel map` (cli/map_command.cpp).
void register_map_command(CLI::App& app);
/// `sentinel batch` and `sentinel merge` (cli/batch_command.cpp).
void register_batch_commands(CLI::App& app);
/// `sentinel optimize` (cli/optimize_command.cpp).
void register_optimize_command(CLI::App& app);
/// `sentinel compare` (cli/compare_command.cpp).
void register_compare_command(CLI::App& app);
/// `sentinel run` (cli/run_command.cpp).
void register_run_command(CLI::App& app);
/// `sentinel export` (cli/export_command.cpp).
void register_export_command(CLI::App& app);
/// Registers a subcommand's runner; `run_selected` calls it when `app` was parsed.
void add_command(CLI::App* app, std::function<int()> run);
}  // namespace sentinel::cli
