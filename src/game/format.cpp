#include "sentinel/format.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace sentinel {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string format_significant(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::string format_point(const Vec2& x) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
  std::string text(1, '[');
  text += format_number(x.x());
  text += ", ";
  text += format_number(x.y());
  text += ']';
  return text;
}

}  // namespace sentinel
