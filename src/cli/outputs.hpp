// The files a command writes, all or none.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace sentinel::cli {

/// Every output of one command. Each target is claimed before any work (so that a path in a
/// missing directory, a directory, or two outputs to one path fail at once), written to a
/// temporary file beside it, and renamed into place only by `commit()` once every output has
/// been written. A command that fails on the way leaves no file behind: the destructor removes
/// whatever was not committed. Standard output (an empty path or "-") is printed last.
class Outputs {
 public:
  Outputs() = default;
  Outputs(const Outputs&) = delete;
  Outputs& operator=(const Outputs&) = delete;
  ~Outputs();

  /// Claims `path` for the output that `flag` (as typed, e.g. "--figure") names. Throws
  /// InputError when the path is a directory, its directory does not exist or cannot be
  /// written, or another output already claimed it. Standard output may be claimed once.
  void claim(const std::string& flag, const std::string& path);

  /// The text for a claimed output (a file or standard output).
  void set_text(const std::string& flag, std::string text);
  /// Lets `write` produce a claimed file at the temporary path it is given (which keeps the
  /// target's extension, for writers that pick a format by it).
  void write_file(const std::string& flag, const std::function<void(const std::string&)>& write);

  /// Moves every written file into place, then prints standard output's text.
  void commit();

 private:
  struct Target {
    std::string flag, path;
    std::filesystem::path temporary;  ///< empty for standard output
    std::string text;
    bool written = false;
  };
  Target& target(const std::string& flag);

  std::vector<Target> targets_;
  bool committed_ = false;
};

/// True when `path` means standard output ("" or "-").
inline bool is_standard_output(const std::string& path) {
  return path.empty() || path == "-";
}

}  // namespace sentinel::cli
