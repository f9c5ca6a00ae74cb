#include "outputs.hpp"

#include "interrupt.hpp"

#include <unistd.h>

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>

#include "sentinel/error.hpp"
#include "sentinel/io.hpp"

namespace sentinel::cli {
namespace fs = std::filesystem;

namespace {

/// Two spellings of one file ("a.png", "./a.png", "dir/../a.png") compare equal.
fs::path normalised(const std::string& path) {
  std::error_code error;
  fs::path p = fs::weakly_canonical(fs::absolute(path, error), error);
  return error ? fs::path(path).lexically_normal() : p;
}

InputError replaces_input(const std::string& flag, const std::string& path,
                          const std::string& input) {
  return InputError(flag, path,
                    "is the command's input " + input +
                        ": an output must not replace what is read; name another file");
}

}  // namespace

bool same_file(const std::string& a, const std::string& b) {
  if (normalised(a) == normalised(b)) return true;
  std::error_code error;
  return fs::equivalent(a, b, error) && !error;
}

void check_report_path(const std::string& flag, const std::string& path, bool json) {
  if (is_standard_output(path)) return;
  const std::string extension = lowercase_extension(path);
  const auto refuse = [&](const std::string& rule) { throw InputError(flag, path, rule); };
  if (extension == ".svg" || extension == ".png" || extension == ".pdf")
    refuse("ends in " + extension + ", a figure's extension: " + flag +
           " writes the report; draw the figure with --figure FILE or sentinel plot");
  if (extension == ".html" || extension == ".htm")
    refuse("ends in " + extension + ": " + flag +
           " writes the report; the animated viewer is written by --html FILE");
  if (extension == ".csv" || extension == ".tsv")
    refuse("ends in " + extension + ", but " + flag +
           " writes a text report or JSON (--json), not a table: name it .txt or .json");
  if (extension == ".yaml" || extension == ".yml")
    refuse("ends in " + extension + ", a scenario's extension, but " + flag +
           " writes a report: name it .txt, or .json with --json");
  if (!json && extension == ".json")
    refuse("ends in .json but holds the text report: add --json, or name it .txt");
}

void refuse_outputs_over_inputs(const std::vector<NamedPath>& outputs,
                                const std::vector<NamedPath>& inputs) {
  for (const auto& [flag, out] : outputs) {
    if (is_standard_output(out)) continue;
    for (const auto& [name, in] : inputs)
      if (!in.empty() && in != "-" && same_file(out, in)) throw replaces_input(flag, out, name);
  }
}

Outputs::~Outputs() {
  if (committed_) return;
  std::error_code error;
  for (const Target& t : targets_)
    if (!t.temporary.empty()) {
      fs::remove(t.temporary, error);
      unregister_temporary(t.temporary.string());
    }
}

void Outputs::claim(const std::string& flag, const std::string& path) {
  assert(!committed_);
  const bool to_stdout = is_standard_output(path);
  for (const Target& t : targets_) {
    const bool same = to_stdout
                          ? is_standard_output(t.path)
                          : !is_standard_output(t.path) && normalised(t.path) == normalised(path);
    if (same)
      throw InputError(flag, to_stdout ? "standard output" : path,
                       "is also the output of " + t.flag + "; give each output its own file");
  }
  Target t{flag, path, {}, {}, false};
  if (!to_stdout) {
    check_writable_path(flag, path);
    const fs::path target(path);
    const fs::path directory = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    // The temporary keeps the target's extension (writers pick the format by it) and lives
    // beside the target, so that the final rename stays on one file system.
    std::string name = ".sentinel-";
    name += std::to_string(getpid());
    name += '-';
    name += std::to_string(targets_.size());
    name += '-';
    name += target.filename().string();
    t.temporary = directory / name;
    // Creating it now proves the directory writable before any work is done.
    std::ofstream probe(t.temporary, std::ios::binary);
    if (!probe)
      throw InputError(flag, path, std::string("cannot be written: ") + std::strerror(errno));
    register_temporary(t.temporary.string());  // a second Ctrl-C removes it too
  }
  targets_.push_back(std::move(t));
}

Outputs::Target& Outputs::target(const std::string& flag) {
  for (Target& t : targets_)
    if (t.flag == flag) return t;
  assert(false && "output not claimed");
  std::abort();
}

void Outputs::set_text(const std::string& flag, std::string text) {
  Target& t = target(flag);
  if (!t.temporary.empty()) {
    std::ofstream out(t.temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw InputError(flag, t.path, "cannot be written (is the disk full?)");
  } else {
    t.text = std::move(text);
  }
  t.written = true;
}

void Outputs::write_file(const std::string& flag,
                         const std::function<void(const std::string&)>& write) {
  Target& t = target(flag);
  assert(!t.temporary.empty() && "a file writer needs a file, not standard output");
  write(t.temporary.string());
  t.written = true;
}

void Outputs::commit() {
  assert(!committed_);
  for (Target& t : targets_) {
    assert(t.written && "every claimed output is written before commit");
    if (t.temporary.empty()) continue;
    std::error_code error;
    fs::rename(t.temporary, t.path, error);
    if (error) throw InputError(t.flag, t.path, "cannot be written: " + error.message());
    unregister_temporary(t.temporary.string());
    t.temporary.clear();
  }
  committed_ = true;
  for (const Target& t : targets_)
    if (is_standard_output(t.path)) std::cout << t.text << std::flush;
}

}  // namespace sentinel::cli
