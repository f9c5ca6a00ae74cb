// Fuzz target: the command line. The input's bytes, split at newlines and NULs, are the
// arguments after "sentinel"; the tool's own commands parse them. A bad command line is a
// CLI11 parse error or an InputError (both status 2 in main), never a crash. The commands are
// not run: running them is what the other targets and the CLI tests cover.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "fuzz/fuzz_support.hpp"
#include "sentinel/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args;
  std::string arg;
  for (std::size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\n' || c == '\0') {
      args.push_back(arg);
      arg.clear();
    } else {
      arg += c;
    }
  }
  if (!arg.empty()) args.push_back(arg);
  if (args.size() > 64) return 0;  // a shell's command line, not a stress of CLI11
  // One App for the whole run, cleared before each parse: the commands register their runners
  // once per process (cli::register_commands), as in main().
  static CLI::App& app = []() -> CLI::App& {
    static CLI::App built{"sentinel"};
    built.require_subcommand(1);
    built.set_version_flag("--version", "sentinel");
    sentinel::cli::register_commands(built);
    return built;
  }();
  app.clear();
  std::vector<char*> argv{const_cast<char*>("sentinel")};
  for (std::string& a : args) argv.push_back(a.data());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::Error&) {
  } catch (const sentinel::InputError&) {
  }
  return 0;
}
