// Subcommands of the `sentinel` tool.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include <string>
#include "sentinel/report.hpp"

namespace sentinel::cli {

/// Adds every subcommand to `app`.
void register_commands(CLI::App& app);
/// Runs the subcommand that was parsed; returns the exit status.
int run_selected(CLI::App& app);

/// Splits "1,0,2" into numbers; anything but plain decimal items is InputError(field, text, rule).
std::vector<std::size_t> parse_index_list(const std::string& text, const std::string& field,
                                          const std::string& rule);

/// The table of captures and escapes (evader, event, time, point, distance), and a warning
/// for every knife-edge capture.
void print_events(std::ostream& out, const GameReport& report);
/// " (proven best of all orders)" or the anytime search's caveat, when V chose the order.
std::string order_note(const GameReport& report);

/// Writes `text` to `path` all at once (a temporary file renamed into place), or to stdout
/// when path is empty or "-": nothing is ever half-written.
void write_output(const std::string& path, const std::string& text);

}  // namespace sentinel::cli

namespace sentinel::cli {
/// `sentinel plan` (cli/plan_command.cpp).
void register_plan_command(CLI::App& app);
/// Refuses a --figure path without .svg/.png/.pdf or an unknown --kind, before any work.
void check_figure_options(const std::string& figure, const std::string& kind,
                          const std::string& html);
/// Draws `result` to --figure (as --kind) and writes the viewer to --html, when given.
void render_requested_figures(const nlohmann::json& result, const std::string& figure,
                              const std::string& kind, const std::string& html);
/// `sentinel plot` (cli/plot_command.cpp).
void register_plot_command(CLI::App& app);
/// Registers a subcommand's runner; `run_selected` calls it when `app` was parsed.
void add_command(CLI::App* app, std::function<int()> run);
}  // namespace sentinel::cli
