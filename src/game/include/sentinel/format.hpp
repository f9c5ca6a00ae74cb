// Number formatting shared by messages and reports: shortest round-trip decimal form.
#pragma once

#include <string>

#include "sentinel/geometry.hpp"

namespace sentinel {

/// The shortest decimal text that reads back as exactly `value` ("nan", "inf" as such).
std::string format_number(double value);
/// Six significant digits ("5e-06"): a bound the code derived, not a value the user wrote.
std::string format_significant(double value);
/// "[x, y]" with both coordinates in shortest round-trip form.
std::string format_point(const Vec2& x);

}  // namespace sentinel
