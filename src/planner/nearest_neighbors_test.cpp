// The k-d tree against a linear scan (nanoflann's own kdtree L2_vs_bruteforce idea).
#include <gtest/gtest.h>

#include <random>

#include "sentinel/nearest_neighbors.hpp"

namespace sentinel {
namespace {

TEST(NearestNeighbors, KdTreeMatchesBruteForceWhilePointsMove) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 5.0);
  auto kd = make_kd_tree_neighbors();
  auto linear = make_linear_neighbors();
  std::vector<int> a, b;
  for (int step = 0; step < 3000; ++step) {
    const int id = step % 7 == 3 && step > 10 ? static_cast<int>(rng() % step) / 2 : step;
    const Vec2 x{u(rng), u(rng)};
    kd->set(id, x);
    linear->set(id, x);
    ASSERT_EQ(kd->size(), linear->size());
    if (step % 10 != 0) continue;
    const Vec2 q{u(rng), u(rng)};
    double da = 0, db = 0;
    const int na = kd->nearest(q, da), nb = linear->nearest(q, db);
    EXPECT_DOUBLE_EQ(da, db);
    EXPECT_EQ(na, nb);
    const double radius = 0.05 + 0.5 * u(rng) / 5.0;
    kd->within(q, radius, a);
    linear->within(q, radius, b);
    EXPECT_EQ(a, b) << "step " << step;
  }
}

TEST(NearestNeighbors, EmptyHasNoNearest) {
  auto kd = make_kd_tree_neighbors();
  double d = 0;
  EXPECT_EQ(kd->nearest({1.0, 1.0}, d), -1);
}

}  // namespace
}  // namespace sentinel
