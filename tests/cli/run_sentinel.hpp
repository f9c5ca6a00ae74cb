// Runs the sentinel tool from a test, capturing exit status, stdout and stderr.
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace sentinel_cli_test {

namespace fs = std::filesystem;

struct RunResult {
  int status = -1;  ///< exit status, or -1 when the process did not exit normally
  int signal = 0;   ///< the signal that ended it, if any
  bool timed_out = false;
  std::string out, err;
  std::string command;  ///< the command line, for failure messages

  std::string describe() const {
    std::ostringstream s;
    s << "command: " << command << "\nstatus: " << status;
    if (signal) s << " (killed by signal " << signal << ")";
    if (timed_out) s << " (timed out)";
    s << "\nstdout: <<" << out << ">>\nstderr: <<" << err << ">>";
    return s.str();
  }
};

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << "cannot write " << path;
}

/// Runs the sentinel binary with `args`, stdin from /dev/null, stdout and stderr captured in
/// files under `scratch` (which must exist). Kills the child after 60 s.
inline RunResult run_sentinel(const std::vector<std::string>& args, const fs::path& scratch) {
  RunResult result;
  const fs::path out_file = scratch / ".run.stdout";
  const fs::path err_file = scratch / ".run.stderr";
  std::vector<std::string> argv_text{SENTINEL_BINARY};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  for (const std::string& a : argv_text) {
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
    if (!result.command.empty()) result.command += ' ';
    result.command += '\'';
    result.command += a;
    result.command += '\'';
  }
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    result.err = "posix_spawn failed: " + std::string(std::strerror(rc));
    return result;
  }
  int wstatus = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  for (;;) {
    const pid_t done = waitpid(pid, &wstatus, WNOHANG);
    if (done == pid) break;
    if (done < 0) {
      result.err = "waitpid failed";
      return result;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &wstatus, 0);
      result.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (WIFEXITED(wstatus)) result.status = WEXITSTATUS(wstatus);
  if (WIFSIGNALED(wstatus)) result.signal = WTERMSIG(wstatus);
  result.out = read_text(out_file);
  result.err = read_text(err_file);
  fs::remove(out_file);
  fs::remove(err_file);
  return result;
}

}  // namespace sentinel_cli_test
