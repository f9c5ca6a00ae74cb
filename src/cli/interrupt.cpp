// Ctrl-C and SIGTERM (interrupt.hpp). The handlers only touch lock-free atomics, a fixed table of
// paths, unlink(), write() and _exit(): all async-signal-safe.
#include "interrupt.hpp"

#include <unistd.h>

#include <array>
#include <csignal>
#include <cstring>

namespace sentinel::cli {
namespace {

std::atomic<bool> g_flag{false};
std::atomic<int> g_signal{0};

// Paths of temporary files, for the second signal. A fixed table: the handler may not
// allocate. An output command claims at most a handful of files.
constexpr std::size_t kSlots = 16, kLength = 4096;
std::array<std::array<char, kLength>, kSlots> g_paths{};
std::array<std::atomic<bool>, kSlots> g_used{};

void handle(int signal) {
  if (!g_flag.exchange(true)) {
    g_signal.store(signal);
    return;  // the computation stops at its next check, and the command ends cleanly
  }
  // A second signal: no more waiting. Remove the temporaries, then end.
  for (std::size_t i = 0; i < kSlots; ++i)
    if (g_used[i].load()) unlink(g_paths[i].data());
  const char message[] = "sentinel: stopped at once (second signal); nothing was written\n";
  ssize_t ignored = write(STDERR_FILENO, message, sizeof message - 1);
  (void)ignored;
  _exit(128 + g_signal.load());
}

}  // namespace

void install_interrupt_handlers() {
  struct sigaction action {};
  action.sa_handler = handle;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

const std::atomic<bool>& interrupt_flag() {
  return g_flag;
}

StopCondition interrupted() {
  return StopCondition::cancelled(g_flag);
}

bool was_interrupted() {
  return g_flag.load();
}

int interrupted_status() {
  return 128 + (g_signal.load() ? g_signal.load() : SIGINT);
}

std::string interrupt_name() {
  return g_signal.load() == SIGTERM ? "interrupted (SIGTERM)" : "interrupted (SIGINT)";
}

void register_temporary(const std::string& path) {
  if (path.size() + 1 > kLength) return;  // (too long to remove from the handler: rare)
  for (std::size_t i = 0; i < kSlots; ++i)
    if (!g_used[i].load()) {
      std::memcpy(g_paths[i].data(), path.c_str(), path.size() + 1);
      g_used[i].store(true);
      return;
    }
}

void unregister_temporary(const std::string& path) {
  for (std::size_t i = 0; i < kSlots; ++i)
    if (g_used[i].load() && path == g_paths[i].data()) g_used[i].store(false);
}

}  // namespace sentinel::cli
