// What every fuzz target shares: the input as text, and the rule that whatever a reader
// accepts holds only finite numbers.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

namespace sentinel::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// A broken promise of the reader: libFuzzer keeps the input that caused it as a crash.
[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what.c_str());
  std::abort();
}

/// Every number in `j` is finite (what a reader accepted, or what Sentinel wrote).
inline void require_finite(const nlohmann::json& j, const std::string& where) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) fail(where + " holds " + j.dump());
  if (j.is_structured())
    for (const auto& item : j) require_finite(item, where);
}

}  // namespace sentinel::fuzz
