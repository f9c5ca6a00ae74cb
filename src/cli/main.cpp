// The `sentinel` command-line tool. Bad input of any kind ends here as one message naming the
// field, its value and the rule, and exit status 2. Under mpirun every process runs this; the
// root alone prints and writes (sentinel/cluster.hpp).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "interrupt.hpp"
#include "sentinel/cluster.hpp"
#include "sentinel/error.hpp"
#include "sentinel/finite.hpp"

namespace {

/// A command failed with `status`: tell the other processes, and print `message` where the
/// job wants it printed (once, not once per process).
int fail(int status, const std::string& message) {
  sentinel::Cluster& cluster = sentinel::Cluster::current();
  if (cluster.running()) {
    // The others are mid-work and waiting on this process: the whole job ends here.
    std::cerr << message << std::flush;
    cluster.abort(status);
  }
  if (cluster.agreement_pending()) cluster.agree(status);
  if (cluster.should_report_failure()) std::cerr << message;
  return status;
}

/// Under mpirun only the commands that spread their cases over processes make sense: any
/// other would run once per process, each writing the same outputs.
void refuse_single_process_commands(const CLI::App& app) {
  if (sentinel::Cluster::current().size() == 1) return;
  for (const CLI::App* sub : app.get_subcommands())
    if (sub->get_name() != "batch" && sub->get_name() != "map")
      throw sentinel::InputError(
          "command", sub->get_name(),
          "runs on one process; of the commands only batch and map run under mpirun "
          "(start it without mpirun)");
}

int run(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    refuse_single_process_commands(app);
    const int status = sentinel::cli::run_selected(app);
    if (sentinel::cli::was_interrupted()) {
      // The command stopped early and wrote what it had (or nothing); say so once.
      const int code = sentinel::cli::interrupted_status();
      return fail(code, "sentinel: " + sentinel::cli::interrupt_name() + "\n");
    }
    if (status != 0) return fail(status, "");
    if (sentinel::Cluster::current().agreement_pending()) sentinel::Cluster::current().agree(0);
    return 0;
  } catch (const CLI::Success& e) {
    if (sentinel::Cluster::current().agreement_pending()) sentinel::Cluster::current().agree(0);
    return sentinel::Cluster::current().root() ? app.exit(e) : 0;
  } catch (const CLI::ParseError& e) {
    // An unknown subcommand reaches CLI11 as a stray argument; name it.
    if (argc > 1 && argv[1][0] != '-' && app.get_subcommands({}).size() > 0) {
      bool known = false;
      std::string names;
      for (const CLI::App* sub : app.get_subcommands({})) {
        known = known || sub->get_name() == argv[1];
        names += (names.empty() ? "" : ", ") + sub->get_name();
      }
      if (!known)
        return fail(2, std::string("sentinel: command = ") + argv[1] +
                           ": unknown command; expected one of " + names + "\n");
    }
    return fail(2, std::string("sentinel: ") + e.what() + "\n");
  } catch (const sentinel::InputError& e) {
    return fail(2, std::string("sentinel: ") + e.what() + "\n");
  } catch (const sentinel::ClusterStopped& stopped) {
    // Another process failed before the work began and said why; the root adds one line.
    if (sentinel::Cluster::current().root())
      std::cerr << "sentinel: stopped: another process of the job failed (its message is "
                   "above); nothing was written\n";
    return stopped.status;
  } catch (const sentinel::NumericalError& e) {
    // A result held a NaN (docs/numerics.md): an internal failure, not bad input.
    return fail(1, std::string("sentinel: error: ") + e.what() + "\n");
  } catch (const std::exception& e) {
    // Not bad input but a failure of the environment (memory, a file system error): still
    // one message, never an abort.
    return fail(1, std::string("sentinel: error: ") + e.what() + "\n");
  }
}

}  // namespace

int main(int argc, char** argv) {
  sentinel::cli::install_interrupt_handlers();
  std::optional<sentinel::Cluster> cluster;
  try {
    cluster.emplace(argc, argv);
  } catch (const sentinel::InputError& e) {
    std::cerr << "sentinel: " << e.what() << "\n";
    return 2;
  }
  CLI::App app{
      "Sentinel: plans how one pursuer captures several evaders before any reaches the safe "
      "house, as far from it as possible (G. Lau, 2012)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "sentinel 0.1.0");
  sentinel::cli::register_commands(app);
  return run(app, argc, argv);
}
