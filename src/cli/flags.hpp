// Numbers given on the command line: read as text and converted by the library
// (sentinel/number_text.hpp), so that an error names the flag as typed.
#pragma once

#include "sentinel/number_text.hpp"

namespace sentinel::cli {
using sentinel::parse_real;
using sentinel::parse_whole;
using sentinel::RealRule;
}  // namespace sentinel::cli
