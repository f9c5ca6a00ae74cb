// Subcommands of the `sentinel` tool.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace sentinel::cli {

/// Adds every subcommand to `app`.
void register_commands(CLI::App& app);
/// Runs the subcommand that was parsed; returns the exit status.
int run_selected(CLI::App& app);

/// Writes `text` to `path` all at once (a temporary file renamed into place), or to stdout
/// when path is empty or "-": nothing is ever half-written.
void write_output(const std::string& path, const std::string& text);

}  // namespace sentinel::cli

namespace sentinel::cli {
/// `sentinel plot` (cli/plot_command.cpp).
void register_plot_command(CLI::App& app);
/// Registers a subcommand's runner; `run_selected` calls it when `app` was parsed.
void add_command(CLI::App* app, std::function<int()> run);
}  // namespace sentinel::cli
