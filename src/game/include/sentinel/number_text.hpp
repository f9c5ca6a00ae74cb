// Numbers written as text: the command line's flags, and the map settings that the CLI and the
// Python module spell the same way ("k=1.1:2"). CLI11 would wrap "-5" into a huge unsigned
// count and report its own wording; Sentinel reads every number as text and converts it here,
// so that an error names the field as given, its value and the rule (exit status 2).
#pragma once

#include <cstdint>
#include <string>

namespace sentinel {

/// A whole number from `min` to `max`, written in plain decimal digits.
std::uint64_t parse_whole(const std::string& field, const std::string& text, std::uint64_t min,
                          std::uint64_t max);

/// Which real numbers a field takes.
struct RealRule {
  double min = 0.0;
  bool min_inclusive = true;  ///< whether `min` itself is allowed
  bool infinity = false;      ///< whether "inf" is allowed (e.g. "no limit")
  bool unbounded = false;     ///< any finite number (the caller checks the range itself)
};

/// A real number (decimal or scientific notation) that satisfies `rule`.
double parse_real(const std::string& field, const std::string& text, const RealRule& rule);

}  // namespace sentinel
