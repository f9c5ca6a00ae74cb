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

/// Refuses, by `flag` and `path`, a report file whose extension names a format the command does
/// not write there: the report is text, or JSON with --json (`json`), so .json goes with --json
/// and a figure's, a viewer's, a table's or a scenario's extension with neither. Other names
/// (none, .txt, .log, ...) take either.
void check_report_path(const std::string& flag, const std::string& path, bool json);

/// A (flag or argument name, path) pair as the user typed it.
using NamedPath = std::pair<std::string, std::string>;

/// Throws InputError naming the output when any of `outputs` is one of `inputs` however spelled
/// (./a.yaml, a/../a.yaml, a symbolic or a hard link): an output must not replace what the
/// command reads. Called first, so that this is what the user hears of it. Standard input and
/// output ("-"), and "" (not given, or the built-in scenario), are no file.
void refuse_outputs_over_inputs(const std::vector<NamedPath>& outputs,
                                const std::vector<NamedPath>& inputs);

/// True when the two paths name one file: one spelling, or one file under two names.
bool same_file(const std::string& a, const std::string& b);

/// True when `path` means standard output ("" or "-").
inline bool is_standard_output(const std::string& path) {
  return path.empty() || path == "-";
}

}  // namespace sentinel::cli
