#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <iostream>

#include "table.hpp"

namespace sentinel::cli {
namespace {
bool quiet_flag = false;
}  // namespace

void set_quiet(bool quiet) {
  quiet_flag = quiet;
}

bool progress_wanted() {
  return !quiet_flag && isatty(STDERR_FILENO);
}

ProgressLine::ProgressLine(std::size_t total, std::string unit, std::size_t first_done,
                           bool shown_here)
    : total_(total),
      first_done_(first_done),
      unit_(std::move(unit)),
      enabled_(shown_here && progress_wanted()),
      start_(std::chrono::steady_clock::now()),
      rate_start_(start_),
      last_(start_) {}

void ProgressLine::set_total(std::size_t total, std::string unit) {
  total_ = total;
  unit_ = std::move(unit);
  first_done_ = 0;
  rate_start_ = std::chrono::steady_clock::now();  // the rate of the new work only
}

void ProgressLine::update(std::size_t done, const std::string& detail) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(now - start_).count();
  // Silent for the first second (a quick run prints nothing), then at most ten times a second.
  if (seconds < 1.0 || (shown_ && now - last_ < std::chrono::milliseconds(100))) return;
  last_ = now;
  shown_ = true;
  done = std::min(done, total_);
  const double rate = static_cast<double>(done - std::min(done, first_done_)) /
                      std::max(1e-9, std::chrono::duration<double>(now - rate_start_).count());
  const int width = 30;
  const int filled = static_cast<int>(width * static_cast<double>(done) /
                                      static_cast<double>(std::max<std::size_t>(total_, 1)));
  std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << done
            << "/" << total_ << " " << unit_ << ", " << fixed(seconds, 1) << " s";
  if (rate > 0.0 && done < total_)
    std::cerr << ", ETA " << fixed(static_cast<double>(total_ - done) / rate, 0) << " s";
  if (!detail.empty()) std::cerr << ", " << detail;
  std::cerr << "\033[K" << std::flush;
}

void ProgressLine::clear() {
  if (shown_) std::cerr << "\r\033[K" << std::flush;
  shown_ = false;
}

}  // namespace sentinel::cli
