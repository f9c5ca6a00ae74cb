// Random numbers that are the same on every platform, for everything seeded in Sentinel.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <random>

namespace sentinel {

/// Independent seeds for the random streams of one computation, all from its one seed
/// (SplitMix64's output mixer, Steele, Lea & Flood 2014): stream s of seed S. Every random choice
/// in Sentinel flows from a user's seed through this, so that results depend on the seed alone.
/// The streams in use: 1 + i, evader i's policy (evader_seed); 1000 + j, a closed loop's replan j.
inline std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// Evader i's stream: the randomness of its policy when it deviates from the model.
inline std::uint64_t evader_seed(std::uint64_t seed, std::size_t evader) {
  return stream_seed(seed, 1 + static_cast<std::uint64_t>(evader));
}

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
