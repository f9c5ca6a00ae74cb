// The one progress line of every long command: on a terminal's stderr only, and not with
// --quiet; shown once the work has lasted a second, erased before anything else is printed.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace sentinel::cli {

/// --quiet (a flag of every command): no progress line, even on a terminal.
void set_quiet(bool quiet);
/// True when a progress line may be drawn: standard error is a terminal and --quiet is off.
bool progress_wanted();

/// "[#####      ] 12/40 cells, 3.2 s, ETA 9 s, best 0 escapes": done of total `unit`s, the
/// time so far, the time left at the rate since the start (from `first_done` on, for work
/// resumed part-way) and a detail of the caller's.
class ProgressLine {
 public:
  ProgressLine(std::size_t total, std::string unit, std::size_t first_done = 0,
               bool shown_here = true);
  ~ProgressLine() { clear(); }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  void update(std::size_t done, const std::string& detail = "");
  /// A new total (work whose size is known only once it has begun, e.g. the orders to solve).
  void set_total(std::size_t total, std::string unit);
  /// Erases the line, so that what follows starts on a clean line.
  void clear();

 private:
  std::size_t total_, first_done_;
  std::string unit_;
  bool enabled_, shown_ = false;
  std::chrono::steady_clock::time_point start_, rate_start_, last_;
};

}  // namespace sentinel::cli
