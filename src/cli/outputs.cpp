#include "outputs.hpp"

#include "interrupt.hpp"

#include <unistd.h>

#include <cassert>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>

#include "sentinel/error.hpp"

namespace sentinel::cli {
namespace fs = std::filesystem;

namespace {

/// Two spellings of one file ("a.png", "./a.png", "dir/../a.png") compare equal.
fs::path normalised(const std::string& path) {
  std::error_code error;
  fs::path p = fs::weakly_canonical(fs::absolute(path, error), error);
  return error ? fs::path(path).lexically_normal() : p;
}

}  // namespace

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
    const fs::path target(path);
    std::error_code error;
    if (target.filename().empty() || fs::is_directory(target, error))
      throw InputError(flag, path, "is a directory; name a file");
    const fs::path directory = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    if (!fs::is_directory(directory, error))
      throw InputError(flag, path,
                       "cannot be written: directory " + directory.string() + " does not exist");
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
