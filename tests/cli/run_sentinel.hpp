// Runs the sentinel tool from a test, capturing exit status, stdout and stderr.
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace sentinel_cli_test {

namespace fs = std::filesystem;

/// A scenario other than the built-in one: another pursuer start, three evaders (so that the
/// planner spawns capture nodes) and a capture radius.
inline const char* const kThreeEvaders = R"(
arena: {width: 5.0, height: 5.0}
pursuer: {position: [4.0, 2.5], speed: 1.7, capture_radius: 0.2}
evaders:
  speed: 1.0
  positions: [[0.0, 4.5], [0.0, 2.5], [0.0, 0.5]]
)";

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

/// The null-terminated argv of `text` (which must outlive it), as posix_spawn takes it.
inline std::vector<char*> argv_pointers(std::vector<std::string>& text) {
  std::vector<char*> argv;
  for (std::string& a : text) argv.push_back(a.data());
  argv.push_back(nullptr);
  return argv;
}

/// A program running in the background, stdin from /dev/null, stdout and stderr captured in
/// files under `scratch` (".run.stdout", ".run.stderr": ScratchTest::files() passes over them):
/// start it, watch its stderr, send it a signal, wait for its end. The destructor kills a
/// process still running, so that a failed test leaves none behind.
class BackgroundProgram {
 public:
  BackgroundProgram(const std::string& program, const std::vector<std::string>& args,
                    const fs::path& scratch)
      : out_file_(scratch / ".run.stdout"), err_file_(scratch / ".run.stderr") {
    std::vector<std::string> argv_text{program};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    for (const std::string& a : argv_text) {
      // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
      if (!command_.empty()) command_ += ' ';
      command_ += '\'';
      command_ += a;
      command_ += '\'';
    }
    std::vector<char*> argv = argv_pointers(argv_text);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_file_.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_file_.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    spawn_error_ = posix_spawnp(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
    if (spawn_error_ != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  BackgroundProgram(const BackgroundProgram&) = delete;
  BackgroundProgram& operator=(const BackgroundProgram&) = delete;
  ~BackgroundProgram() {
    if (pid_ > 0 && !reaped_) {
      kill(pid_, SIGKILL);
      int ignored = 0;
      waitpid(pid_, &ignored, 0);
    }
  }

  bool started() const { return pid_ > 0; }
  /// Whether the process is still running (it has not exited yet).
  bool running() {
    if (pid_ <= 0 || reaped_) return false;
    const pid_t done = waitpid(pid_, &wstatus_, WNOHANG);
    if (done == pid_) reaped_ = true;
    return !reaped_;
  }
  /// What it has written to stderr so far.
  std::string err_so_far() const { return read_text(err_file_); }
  /// Polls every 10 ms until `ready()` holds or the process has ended or `limit` has passed;
  /// returns whether `ready()` held.
  template <class Ready>
  bool wait_until(Ready&& ready, std::chrono::seconds limit = std::chrono::seconds(30)) {
    const auto deadline = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < deadline) {
      if (ready()) return true;
      if (!running()) return ready();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }
  /// Sends `signal` (SIGINT, SIGTERM); false when the process is already gone.
  bool send(int signal) { return running() && kill(pid_, signal) == 0; }
  /// Waits for the process to end (SIGKILL after `limit`) and returns how it ended, with its
  /// stdout and stderr.
  RunResult wait(std::chrono::seconds limit = std::chrono::seconds(60)) {
    RunResult result;
    result.command = command_;
    if (pid_ <= 0) {
      result.err = "posix_spawn failed: " + std::string(std::strerror(spawn_error_));
      return result;
    }
    const auto deadline = std::chrono::steady_clock::now() + limit;
    while (running()) {
      if (std::chrono::steady_clock::now() > deadline) {
        kill(pid_, SIGKILL);
        waitpid(pid_, &wstatus_, 0);
        reaped_ = true;
        result.timed_out = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (WIFEXITED(wstatus_)) result.status = WEXITSTATUS(wstatus_);
    if (WIFSIGNALED(wstatus_)) result.signal = WTERMSIG(wstatus_);
    result.out = read_text(out_file_);
    result.err = read_text(err_file_);
    fs::remove(out_file_);
    fs::remove(err_file_);
    return result;
  }

 private:
  fs::path out_file_, err_file_;
  std::string command_;
  pid_t pid_ = -1;
  int spawn_error_ = 0;
  int wstatus_ = 0;
  bool reaped_ = false;
};

/// The sentinel binary in the background (see BackgroundProgram).
class BackgroundSentinel : public BackgroundProgram {
 public:
  BackgroundSentinel(const std::vector<std::string>& args, const fs::path& scratch)
      : BackgroundProgram(SENTINEL_BINARY, args, scratch) {}
};

/// Runs `program` with `args`, stdin from /dev/null, stdout and stderr captured in files
/// under `scratch` (which must exist). Kills the child after 60 s.
inline RunResult run_program(const std::string& program, const std::vector<std::string>& args,
                             const fs::path& scratch) {
  return BackgroundProgram(program, args, scratch).wait();
}

/// Runs the sentinel binary (see run_program).
inline RunResult run_sentinel(const std::vector<std::string>& args, const fs::path& scratch) {
  return run_program(SENTINEL_BINARY, args, scratch);
}

/// Starts the sentinel binary without waiting for it (stdin, stdout and stderr on /dev/null);
/// returns its process id, or -1.
inline pid_t start_sentinel(const std::vector<std::string>& args) {
  std::vector<std::string> argv_text{SENTINEL_BINARY};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv = argv_pointers(argv_text);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

/// Runs the sentinel binary with stdout and stderr on one pseudo-terminal, as a user at a
/// terminal sees it; `out` is everything the terminal received, escape sequences and all.
inline RunResult run_sentinel_on_terminal(const std::vector<std::string>& args) {
  RunResult result;
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0 || grantpt(master) != 0 || unlockpt(master) != 0) {
    result.err = "no pseudo-terminal";
    return result;
  }
  const std::string slave = ptsname(master);
  std::vector<std::string> argv_text{SENTINEL_BINARY};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv = argv_pointers(argv_text);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, slave.c_str(), O_RDWR, 0);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    close(master);
    result.err = "posix_spawn failed: " + std::string(std::strerror(rc));
    return result;
  }
  // Read until the child has exited and the terminal is drained (EIO once no slave is open).
  fcntl(master, F_SETFL, O_NONBLOCK);
  int wstatus = 0;
  bool exited = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  for (;;) {
    char buffer[4096];
    const ssize_t n = read(master, buffer, sizeof buffer);
    if (n > 0) {
      result.out.append(buffer, static_cast<std::size_t>(n));
      continue;
    }
    if (!exited && waitpid(pid, &wstatus, WNOHANG) == pid) exited = true;
    if (exited && (n == 0 || (n < 0 && errno != EAGAIN))) break;
    if (exited && n < 0 && errno == EAGAIN) {
      // The child is gone; one more short wait lets the last bytes arrive.
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (read(master, buffer, sizeof buffer) <= 0) break;
      continue;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &wstatus, 0);
      result.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  close(master);
  if (WIFEXITED(wstatus)) result.status = WEXITSTATUS(wstatus);
  if (WIFSIGNALED(wstatus)) result.signal = WTERMSIG(wstatus);
  return result;
}

/// A per-test scratch directory, removed afterwards, and the tool run inside it.
class ScratchTest : public testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::path(testing::TempDir()) / "sentinel_cli_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr) << "mkdtemp " << pattern;
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  RunResult run(const std::vector<std::string>& args) { return run_sentinel(args, dir_); }
  /// Runs `args`, expecting exit status 0 and a JSON document on stdout.
  nlohmann::json run_json(const std::vector<std::string>& args) {
    const RunResult r = run(args);
    EXPECT_EQ(r.status, 0) << r.describe();
    const nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
    EXPECT_FALSE(j.is_discarded()) << r.describe();
    return j;
  }
  /// Writes `text` to a file in the scratch directory; returns its path.
  std::string file(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    write_text(path, text);
    return path.string();
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  /// Files the tool left in the scratch directory (the harness' own capture files aside).
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) {
      const std::string name = entry.path().filename().string();
      if (name != ".run.stdout" && name != ".run.stderr") names.push_back(name);
    }
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path dir_;
};

}  // namespace sentinel_cli_test
