// The `sentinel` command-line tool. Bad input of any kind ends here as one message naming the
// field, its value and the rule, and exit status 2.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "cli/commands.hpp"
#include "sentinel/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Sentinel: plans how one pursuer captures several evaders before any reaches the safe "
      "house, as far from it as possible (G. Lau, 2012)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "sentinel 0.1.0");
  sentinel::cli::register_commands(app);
  try {
    app.parse(argc, argv);
    return sentinel::cli::run_selected(app);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // An unknown subcommand reaches CLI11 as a stray argument; name it.
    if (argc > 1 && argv[1][0] != '-' && app.get_subcommands({}).size() > 0) {
      bool known = false;
      std::string names;
      for (const CLI::App* sub : app.get_subcommands({})) {
        known = known || sub->get_name() == argv[1];
        names += (names.empty() ? "" : ", ") + sub->get_name();
      }
      if (!known) {
        std::cerr << "sentinel: command = " << argv[1] << ": unknown command; expected one of "
                  << names << "\n";
        return 2;
      }
    }
    std::cerr << "sentinel: " << e.what() << "\n";
    return 2;
  } catch (const sentinel::InputError& e) {
    std::cerr << "sentinel: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    // Not bad input but a failure of the environment (memory, a file system error): still
    // one message, never an abort.
    std::cerr << "sentinel: error: " << e.what() << "\n";
    return 1;
  }
}
