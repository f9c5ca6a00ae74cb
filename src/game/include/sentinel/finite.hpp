// The numerical boundary of the library (docs/numerics.md): every public function that returns
// numbers checks them once before returning, so that no NaN (and no infinity where a number
// must be finite) leaves Sentinel unnoticed.
#pragma once

#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>

#include "sentinel/format.hpp"
#include "sentinel/game_state.hpp"

namespace sentinel {

/// A result about to leave the library holds a number that is not finite where it must be (or
/// NaN anywhere): an internal failure, never bad input (that is InputError). The message names
/// the computation and the field: "state_value(): outcome.distance = nan". The CLI prints it
/// and exits with status 1. Release builds throw it; builds without NDEBUG assert instead.
class NumericalError : public std::runtime_error {
 public:
  NumericalError(std::string computation, std::string field, double value)
      : std::runtime_error(computation + ": " + field + " = " + format_number(value)),
        computation_(std::move(computation)),
        field_(std::move(field)),
        value_(value) {}

  const std::string& computation() const { return computation_; }
  const std::string& field() const { return field_; }
  double value() const { return value_; }

 private:
  std::string computation_, field_;
  double value_;
};

/// Checks the numbers of one result of `computation`, naming each by its path in the result
/// ("report.trajectory.pursuer[12].x"). Field names are only built when a check fails, so a
/// check costs one comparison per number.
class FiniteCheck {
 public:
  /// `computation` names the function, "state_value()": a literal (it is not copied, so that a
  /// check of an inner-loop result allocates nothing).
  explicit FiniteCheck(const char* computation, std::string prefix = {})
      : computation_(computation), prefix_(std::move(prefix)) {}

  /// The check of a member: its fields are named "<prefix><member>.<field>".
  FiniteCheck member(std::string_view name) const {
    return FiniteCheck(computation_, prefix_ + std::string(name) + ".");
  }
  FiniteCheck member(std::string_view name, std::size_t index) const {
    return FiniteCheck(computation_, prefix_ + indexed(name, index) + ".");
  }

  /// A number that must be finite.
  void number(std::string_view field, double v) const {
    if (!std::isfinite(v)) fail(std::string(field), v);
  }
  void number(std::string_view field, std::size_t index, double v) const {
    if (!std::isfinite(v)) fail(indexed(field, index), v);
  }
  /// A point whose coordinates must be finite.
  void point(std::string_view field, const Vec2& x) const {
    if (!std::isfinite(x.x())) fail(std::string(field) + ".x", x.x());
    if (!std::isfinite(x.y())) fail(std::string(field) + ".y", x.y());
  }
  void point(std::string_view field, std::size_t index, const Vec2& x) const {
    if (!std::isfinite(x.x())) fail(indexed(field, index) + ".x", x.x());
    if (!std::isfinite(x.y())) fail(indexed(field, index) + ".y", x.y());
  }
  void point(std::string_view field, std::size_t i, std::size_t j, const Vec2& x) const {
    if (!std::isfinite(x.x())) fail(indexed(indexed(field, i), j) + ".x", x.x());
    if (!std::isfinite(x.y())) fail(indexed(indexed(field, i), j) + ".y", x.y());
  }
  /// An outcome (docs/model.md §2): its distance is finite, or +∞ while no evader is captured
  /// (the JSON's null); never NaN or −∞.
  void outcome(std::string_view field, const Outcome& o) const {
    if (std::isnan(o.distance) || o.distance == -std::numeric_limits<double>::infinity())
      fail(std::string(field) + ".distance", o.distance);
  }

  const char* computation() const { return computation_; }

 private:
  static std::string indexed(std::string_view field, std::size_t index) {
    return std::string(field) + "[" + std::to_string(index) + "]";
  }
  [[noreturn]] void fail(const std::string& field, double v) const {
    NumericalError error(computation_, prefix_ + field, v);
#ifdef NDEBUG
    throw error;
#else
    // A broken invariant of the library: stop where it happened (docs/numerics.md).
    std::fprintf(stderr, "sentinel: numerical error: %s\n", error.what());
    assert(false && "a non-finite number in a result (docs/numerics.md)");
    std::abort();
#endif
  }

  const char* computation_;
  std::string prefix_;
};

/// The numbers of a game state: time, the pursuer, every evader's position and event time.
inline void check_finite(const FiniteCheck& check, const GameState& state) {
  check.number("time", state.time);
  check.point("pursuer", state.pursuer);
  for (std::size_t i = 0; i < state.evaders.size(); ++i) {
    check.point("evaders", i, state.evaders[i].position);
    check.number("evader_event_times", i, state.evaders[i].event_time);
  }
}

}  // namespace sentinel
