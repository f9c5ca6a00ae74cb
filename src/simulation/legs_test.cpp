// A path in legs (waypoints, then a one-on-one chase): the chase is the one-by-one policy's
// own pursuit, so a leg that chases evader i equals the policy taking i first; one leg without a
// chase is play() itself.
#include <gtest/gtest.h>

#include "sentinel/error.hpp"
#include "sentinel/report.hpp"

namespace sentinel {
namespace {

TEST(PlayLegs, OneLegWithoutAChaseIsPlayBitForBit) {
  const Scenario sc = default_scenario();
  const std::vector<Vec2> waypoints{{3.0, 3.0}, {2.0, 2.0}};
  const GameReport a = play(sc, waypoints, {1, 0});
  const GameReport b = play_legs(sc, {{waypoints, -1}}, {1, 0});
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.trajectory.t, b.trajectory.t);
  ASSERT_EQ(a.captures.size(), b.captures.size());
  for (std::size_t k = 0; k < a.captures.size(); ++k) {
    EXPECT_EQ(a.captures[k].time, b.captures[k].time);
    EXPECT_EQ(a.captures[k].point, b.captures[k].point);
  }
}

TEST(PlayLegs, AChaseIsThePolicysPursuitOfThatEvader) {
  for (double r : {0.0, 0.2}) {
    Scenario sc = default_scenario();
    sc.pursuer.capture_radius = r;
    const std::vector<Vec2> waypoints{{3.0, 2.0}};
    for (int first : {0, 1}) {
      const std::vector<int> order{first, 1 - first};
      // Chase `first` after the waypoint, then the policy: the same game as the policy taking
      // `first` first, to the integrator's tolerance (the runs are split differently).
      const GameReport legs = play_legs(sc, {{waypoints, first}}, order);
      const GameReport policy = play(sc, waypoints, order);
      ASSERT_EQ(legs.captures.size(), 2u);
      EXPECT_EQ(legs.captures[0].evader, first);
      EXPECT_EQ(legs.value.escapes, policy.value.escapes);
      EXPECT_NEAR(legs.value.distance, policy.value.distance, 1e-7) << "r " << r;
      EXPECT_NEAR(legs.captures[0].time, policy.captures[0].time, 1e-7);
    }
  }
}

TEST(PlayLegs, ChasesOnAfterACaptureAndFliesTheNextLeg) {
  // r = 0: capture evader 1 by a chase, fly to a point, then chase evader 0.
  const Scenario sc = default_scenario();
  const GameReport report = play_legs(sc, {{{{3.0, 2.0}}, 1}, {{{2.5, 3.5}}, 0}}, {1, 0});
  ASSERT_EQ(report.captures.size(), 2u);
  EXPECT_EQ(report.captures[0].evader, 1);
  EXPECT_EQ(report.captures[1].evader, 0);
  EXPECT_FALSE(report.captures[0].knife_edge);
  EXPECT_FALSE(report.captures[1].knife_edge);
  // The pursuer passed the second leg's waypoint between the captures.
  bool passed = false;
  for (std::size_t k = 0; k < report.trajectory.t.size(); ++k)
    if (report.trajectory.t[k] > report.captures[0].time &&
        report.trajectory.t[k] < report.captures[1].time &&
        (report.trajectory.pursuer[k] - Vec2(2.5, 3.5)).norm() < 1e-9)
      passed = true;
  EXPECT_TRUE(passed);
}

TEST(PlayLegs, AChaseOfNoEvaderIsRefusedByName) {
  const Scenario sc = default_scenario();
  try {
    (void)play_legs(sc, {{{}, 5}}, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "legs[0].chase");
  }
}

}  // namespace
}  // namespace sentinel
