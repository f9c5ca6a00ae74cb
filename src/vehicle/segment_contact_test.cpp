// The first contact along a line or an arc against dense sampling of the same motion, on random
// segments and moving points, many of them grazing (docs/dubins.md "Motion"). Fixed seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "sentinel/segment_contact.hpp"

namespace sentinel {
// Named, not anonymous: unit tests are compiled in unity batches.
namespace segment_contact_test {

struct Case {
  Pose from;
  Turn turn;
  double length, rho, radius;
  MovingPoint point;
};

double gap(const Case& c, double s) {
  return (advance(c.from, c.turn, s, c.rho).position - (c.point.start + s * c.point.drift)).norm() -
         c.radius;
}

/// A random case: the point placed near the segment's path (so that contacts, misses and
/// grazes all occur), drifting at up to 0.9 of the pursuer's speed.
Case random_case(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Case c;
  c.from = {{5.0 * u(rng), 5.0 * u(rng)}, 2.0 * std::numbers::pi * u(rng)};
  const double pick = u(rng);
  c.turn = pick < 0.4 ? Turn::left : pick < 0.8 ? Turn::right : Turn::straight;
  c.rho = 0.2 + u(rng);
  c.length = 0.5 + 6.0 * u(rng);  // arcs of up to a few turns
  c.radius = u(rng) < 0.2 ? 0.0 : 0.3 * u(rng);
  // A point of the path, moved off it a little, and a drift.
  const Vec2 on_path = advance(c.from, c.turn, c.length * u(rng), c.rho).position;
  const double angle = 2.0 * std::numbers::pi * u(rng), speed = 0.9 * u(rng);
  c.point.drift = speed * Vec2(std::cos(angle), std::sin(angle));
  const double off = 0.5 * (u(rng) - 0.5), back = 2.0 * u(rng);  // (drawn in this order)
  c.point.start = on_path + off * Vec2(1.0, 1.0) - back * c.point.drift;
  return c;
}

TEST(SegmentContact, TheFirstContactIsDenseSamplingsFirst) {
  std::mt19937_64 rng(7);
  constexpr double kTolerance = 1e-9;
  int contacts = 0, misses = 0, at_start = 0;
  for (int k = 0; k < 400; ++k) {
    const Case c = random_case(rng);
    const std::optional<double> found =
        first_contact(c.from, c.turn, c.length, c.rho, c.point, c.radius, kTolerance);
    // Dense sampling: the first of 200,001 samples within reach.
    constexpr int kSamples = 200000;
    std::optional<double> dense;
    for (int j = 0; j <= kSamples && !dense; ++j) {
      const double s = c.length * j / kSamples;
      if (gap(c, s) <= 0.0) dense = s;
    }
    const double spacing = c.length / kSamples;
    SCOPED_TRACE("case " + std::to_string(k));
    if (dense) {
      ASSERT_TRUE(found.has_value()) << "dense sampling touches at s = " << *dense;
      // Not later than the first touching sample, and not earlier than the sample before it
      // (which did not touch) but for a graze between samples.
      EXPECT_LE(*found, *dense + kTolerance);
      EXPECT_GE(*found, *dense - spacing - kTolerance);
      ++contacts;
      at_start += *found == 0.0;
    } else if (found) {
      // A graze the samples stepped over: it must be a real contact, briefer than a spacing.
      EXPECT_LE(gap(c, *found), 1e-9) << "s = " << *found;
    } else {
      ++misses;
    }
    if (found) {
      EXPECT_LE(gap(c, *found), 1e-9) << "s = " << *found;
    }
  }
  EXPECT_GT(contacts, 100);
  EXPECT_GT(misses, 50);
  EXPECT_GT(at_start, 0);
}

TEST(SegmentContact, AGrazeShorterThanAnySampleIsFound) {
  // A fixed point r − 1e-9 beyond the far side of the left turning circle: the arc comes
  // within r of it for some 9e-5 m of its length only, around the half-turn.
  const double rho = 1.0, r = 0.1;
  const Pose from{{0.0, 0.0}, 0.0};  // left circle centred at (0, 1)
  const MovingPoint point{{0.0, 2.0 + r - 1e-9}, {0.0, 0.0}};
  const std::optional<double> s = first_contact(from, Turn::left, 5.0, rho, point, r, 1e-12);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(*s, std::numbers::pi * rho, 1e-4);
  // Moved 1e-6 farther out, it is never reached.
  const MovingPoint farther{{0.0, 2.0 + r + 1e-6}, {0.0, 0.0}};
  EXPECT_FALSE(first_contact(from, Turn::left, 5.0, rho, farther, r, 1e-12).has_value());
}

TEST(SegmentContact, OnALineItIsTheClosedFormOfTwoStraightMovers) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const Pose from{{5.0 * u(rng), 5.0 * u(rng)}, 2.0 * std::numbers::pi * u(rng)};
    const MovingPoint point{{5.0 * u(rng), 5.0 * u(rng)}, {u(rng) - 0.5, u(rng) - 0.5}};
    const double r = 0.5 * u(rng), length = 8.0;
    // |d0 + s·w| = r with d0 = start − p, w = drift − u(θ): the smaller root of a quadratic.
    const Vec2 d0 = point.start - from.position;
    const Vec2 w = point.drift - Vec2(std::cos(from.heading), std::sin(from.heading));
    const double a = w.squaredNorm(), b = d0.dot(w), cc = d0.squaredNorm() - r * r;
    const double disc = b * b - a * cc;
    std::optional<double> expected;
    if (cc <= 0.0) {
      expected = 0.0;
    } else if (disc >= 0.0 && b < 0.0) {
      const double s = (-b - std::sqrt(disc)) / a;
      if (s <= length) expected = s;
    }
    const std::optional<double> found =
        first_contact(from, Turn::straight, length, 1.0, point, r, 1e-12);
    ASSERT_EQ(found.has_value(), expected.has_value()) << "case " << k;
    if (found) {
      EXPECT_NEAR(*found, *expected, 1e-9) << "case " << k;
    }
  }
}

}  // namespace segment_contact_test
}  // namespace sentinel
