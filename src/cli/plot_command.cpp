// `sentinel plot` (stub: being written).
#include "cli/commands.hpp"

namespace sentinel::cli {
void register_plot_command(CLI::App&) {}
}  // namespace sentinel::cli
