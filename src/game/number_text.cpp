// Numbers written as text (sentinel/number_text.hpp).
#include "sentinel/number_text.hpp"

#include <charconv>
#include <cmath>

#include "sentinel/error.hpp"
#include "sentinel/format.hpp"

namespace sentinel {

std::uint64_t parse_whole(const std::string& field, const std::string& text, std::uint64_t min,
                          std::uint64_t max) {
  const std::string rule =
      "must be a whole number from " + std::to_string(min) + " to " + std::to_string(max);
  // Digits only: a sign, a space, "1e3" or "0x10" is refused rather than guessed at.
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    throw InputError(field, text, rule);
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value < min || value > max)
    throw InputError(field, text, rule);
  return value;
}

double parse_real(const std::string& field, const std::string& text, const RealRule& rule) {
  std::string allowed = rule.unbounded
                            ? std::string("must be a number")
                            : "must be a number " + std::string(rule.min_inclusive ? ">= " : "> ") +
                                  format_number(rule.min);
  if (rule.infinity) allowed += " (or inf: no limit)";
  if (rule.infinity && text == "inf") return INFINITY;
  double value = 0.0;
  // from_chars takes no leading '+' or spaces and no "nan"/"inf" spelled any other way.
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() ||
      !std::isfinite(value) ||
      (!rule.unbounded && (rule.min_inclusive ? value < rule.min : value <= rule.min)))
    throw InputError(field, text, allowed);
  return value;
}

}  // namespace sentinel
