// Random numbers that are the same on every platform, for everything seeded in Sentinel.
#pragma once

#include <cmath>
#include <numbers>
#include <random>

namespace sentinel {

/// A normal deviate from a 64-bit Mersenne Twister by the Box–Muller transform: the same
/// numbers on every platform (std::normal_distribution is implementation-defined).
inline double standard_normal(std::mt19937_64& rng) {
  // Two uniforms in (0, 1] and [0, 1) from the top 53 bits; one of the pair is used, so that
  // each call consumes exactly two draws.
  const double u1 = (static_cast<double>(rng() >> 11) + 1.0) * 0x1.0p-53;
  const double u2 = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace sentinel
