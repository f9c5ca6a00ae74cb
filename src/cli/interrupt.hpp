// Ctrl-C and SIGTERM for every command (docs/architecture.md "Stopping"). The first signal asks
// the computation under way to stop: every command composes `interrupted()` into the stop
// condition it hands the library, which ends the planner, the optimiser's solve, a map, the
// closed loop, trials or a sweep within a second with the best result so far. The command then
// writes what it has where one exists (a plan or an optimisation, termination "cancelled"),
// removes every temporary file and exits 130 (SIGINT) or 143 (SIGTERM). A second signal ends
// the process at once, its temporary files removed first.
#pragma once

#include <atomic>
#include <string>

#include "sentinel/stop_condition.hpp"

namespace sentinel::cli {

/// Installs the handlers of SIGINT and SIGTERM (once; main() does it first thing).
void install_interrupt_handlers();
/// Set by the first signal.
const std::atomic<bool>& interrupt_flag();
/// The stop condition of the signal: compose it into every long computation's.
StopCondition interrupted();
/// True once a signal came.
bool was_interrupted();
/// 130 after SIGINT, 143 after SIGTERM.
int interrupted_status();
/// "interrupted (SIGINT)" or "interrupted (SIGTERM)".
std::string interrupt_name();

/// Temporary files a second signal must remove before the process ends (the output files'
/// temporaries, Outputs): registered while they exist. Safe to call from one thread at a time.
void register_temporary(const std::string& path);
void unregister_temporary(const std::string& path);

}  // namespace sentinel::cli
