// Failure-message helpers shared by the tests: every number printed with the shortest
// decimals that read back to it, so that a failing case can be rebuilt from its message.
#pragma once

#include <string>

#include "sentinel/format.hpp"
#include "sentinel/geometry.hpp"

namespace sentinel::test_support {

inline std::string fmt(double v) {
  return format_number(v);
}
inline std::string fmt(const Vec2& v) {
  return format_point(v);
}

}  // namespace sentinel::test_support
