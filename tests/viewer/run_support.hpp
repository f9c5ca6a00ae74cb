// Running programs from the tests: the sentinel tool and Chromium, with their output kept in
// files of a fresh temporary directory.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace sentinel::viewer_test {

namespace fs = std::filesystem;

/// A fresh directory, removed with everything in it at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "sentinel_viewer_XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

/// Single-quotes `text` for /bin/sh.
inline std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

struct RunResult {
  int status = -1;  ///< exit status, or -1 when the program did not exit normally
  std::string out, err;
};

/// Runs a shell command line with stdout and stderr captured in `dir`.
inline RunResult run(const std::string& command, const TempDir& dir) {
  static int counter = 0;
  const std::string out = dir.file("run" + std::to_string(++counter) + ".out");
  const std::string err = dir.file("run" + std::to_string(counter) + ".err");
  const int raw = std::system((command + " >" + quoted(out) + " 2>" + quoted(err)).c_str());
  RunResult result;
  result.status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  result.out = read_text(out);
  result.err = read_text(err);
  return result;
}

/// `sentinel ARGS` (ARGS already quoted as needed).
inline RunResult sentinel(const std::string& args, const TempDir& dir) {
  return run(quoted(SENTINEL_BINARY) + " " + args, dir);
}

}  // namespace sentinel::viewer_test
