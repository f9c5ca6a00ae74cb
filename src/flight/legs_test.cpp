// A path in legs (waypoints, then a one-on-one chase): the chase is the one-by-one policy's
// own pursuit, so a leg that chases evader i equals the policy taking i first; one leg without a
// chase is a path of waypoints. The program a path stands for, step by step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sentinel/error.hpp"
#include "sentinel/flight.hpp"

namespace sentinel {
namespace {

TEST(FlyLegs, OneLegWithoutAChaseIsAPathOfWaypointsBitForBit) {
  const Scenario sc = default_scenario();
  const std::vector<Vec2> waypoints{{3.0, 3.0}, {2.0, 2.0}};
  const Flight a = fly(sc, PursuerPath(waypoints, {1, 0}));
  const Flight b = fly(sc, PursuerPath(std::vector<PursuerLeg>{{waypoints, -1}}, {1, 0}));
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.trajectory.t, b.trajectory.t);
  ASSERT_EQ(a.captures.size(), b.captures.size());
  for (std::size_t k = 0; k < a.captures.size(); ++k) {
    EXPECT_EQ(a.captures[k].time, b.captures[k].time);
    EXPECT_EQ(a.captures[k].point, b.captures[k].point);
  }
}

TEST(FlyLegs, AChaseIsThePolicysPursuitOfThatEvader) {
  for (double r : {0.0, 0.2}) {
    Scenario sc = default_scenario();
    sc.pursuer.capture_radius = r;
    const std::vector<Vec2> waypoints{{3.0, 2.0}};
    for (int first : {0, 1}) {
      const std::vector<int> order{first, 1 - first};
      // Chase `first` after the waypoint, then the policy: the same game as the policy taking
      // `first` first, to the integrator's tolerance (the runs are split differently).
      const Flight legs = fly(sc, PursuerPath(std::vector<PursuerLeg>{{waypoints, first}}, order));
      const Flight policy = fly(sc, PursuerPath(waypoints, order));
      ASSERT_EQ(legs.captures.size(), 2u);
      EXPECT_EQ(legs.captures[0].evader, first);
      EXPECT_EQ(legs.value.escapes, policy.value.escapes);
      EXPECT_NEAR(legs.value.distance, policy.value.distance, 1e-7) << "r " << r;
      EXPECT_NEAR(legs.captures[0].time, policy.captures[0].time, 1e-7);
    }
  }
}

TEST(FlyLegs, ChasesOnAfterACaptureAndFliesTheNextLeg) {
  // r = 0: capture evader 1 by a chase, fly to a point, then chase evader 0.
  const Scenario sc = default_scenario();
  const Flight report =
      fly(sc, PursuerPath(std::vector<PursuerLeg>{{{{3.0, 2.0}}, 1}, {{{2.5, 3.5}}, 0}}, {1, 0}));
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

TEST(FlyLegs, AChaseOfNoEvaderIsRefusedByName) {
  const Scenario sc = default_scenario();
  try {
    (void)fly(sc, PursuerPath(std::vector<PursuerLeg>{{{}, 5}}, {}));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "legs[0].chase");
  }
}

// A timed leg (PursuerLeg::times): the pursuer is at each waypoint at its time. At full speed
// that is the untimed leg's flight; slower, the same path later; faster than vP, refused.
TEST(FlyLegs, ATimedLegAtFullSpeedFliesLikeItsWaypoints) {
  const Scenario sc = default_scenario();
  const std::vector<Vec2> waypoints{{3.0, 3.0}, {2.0, 2.0}};
  const double vp = sc.pursuer.speed;
  const double t1 = (waypoints[0] - sc.pursuer.position).norm() / vp,
               t2 = t1 + (waypoints[1] - waypoints[0]).norm() / vp;
  const Flight untimed = fly(sc, PursuerPath(std::vector<PursuerLeg>{{waypoints, 1}}, {1, 0}));
  const Flight timed =
      fly(sc, PursuerPath(std::vector<PursuerLeg>{{waypoints, 1, {t1, t2}}}, {1, 0}));
  ASSERT_EQ(timed.captures.size(), untimed.captures.size());
  ASSERT_FALSE(timed.captures.empty());
  EXPECT_EQ(timed.value.escapes, untimed.value.escapes);
  EXPECT_NEAR(timed.value.distance, untimed.value.distance, 1e-9);
  ASSERT_EQ(timed.trajectory.t.size(), untimed.trajectory.t.size());
  for (std::size_t k = 0; k < timed.trajectory.t.size(); ++k)
    EXPECT_LT((timed.trajectory.pursuer[k] - untimed.trajectory.pursuer[k]).norm(), 1e-7);
  for (std::size_t k = 0; k < timed.captures.size(); ++k)
    EXPECT_NEAR(timed.captures[k].time, untimed.captures[k].time, 1e-9);
}

TEST(FlyLegs, ATimedLegIsFlownOnItsSchedule) {
  const Scenario sc = default_scenario();
  const Vec2 w{3.0, 3.0};
  const double at = 2.0 * (w - sc.pursuer.position).norm() / sc.pursuer.speed;  // half speed
  const Flight report = fly(
      sc, PursuerPath(std::vector<PursuerLeg>{{{w}, -1, {at}}, {{{2.5, 2.0}}, -1, {at}}}, {1, 0}));
  // At `at` the pursuer is at w, on the way at the fraction t / at of it before (straight and
  // even in between).
  const auto position_at = [&](double t) {
    const auto& tr = report.trajectory;
    const auto it = std::lower_bound(tr.t.begin(), tr.t.end(), t - 1e-12);
    EXPECT_NE(it, tr.t.end());
    const std::size_t k = static_cast<std::size_t>(it - tr.t.begin());
    EXPECT_NEAR(tr.t[k], t, 1e-9);
    return tr.pursuer[k];
  };
  EXPECT_LT((position_at(at) - w).norm(), 1e-9);
  // The second leg's clock starts where the first one ends.
  EXPECT_LT((position_at(2.0 * at) - Vec2(2.5, 2.0)).norm(), 1e-9);
  const auto& tr = report.trajectory;
  int between = 0;
  for (std::size_t k = 0; k < tr.t.size() && tr.t[k] < at; ++k, ++between) {
    const Vec2 expected = sc.pursuer.position + (tr.t[k] / at) * (w - sc.pursuer.position);
    EXPECT_LT((tr.pursuer[k] - expected).norm(), 1e-9) << "t = " << tr.t[k];
  }
  EXPECT_GT(between, 3);
}

TEST(FlyLegs, BadTimesAreRefusedByName) {
  const Scenario sc = default_scenario();
  const auto field_of = [&](const std::vector<PursuerLeg>& legs) {
    try {
      (void)fly(sc, PursuerPath(legs, {}));
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("no error");
  };
  const std::vector<Vec2> two{{3.0, 3.0}, {2.0, 2.0}};
  EXPECT_EQ(field_of({{two, -1, {5.0}}}), "legs[0].t");
  EXPECT_EQ(field_of({{two, -1, {5.0, 5.0}}}), "legs[0].t[1]");
  EXPECT_EQ(field_of({{two, -1, {-1.0, 5.0}}}), "legs[0].t[0]");
  EXPECT_EQ(field_of({{two, -1, {5.0, std::nan("")}}}), "legs[0].t[1]");
  // A hair faster than vP on the first segment; a later leg is timed from where it starts.
  const double first = (two[0] - sc.pursuer.position).norm() / sc.pursuer.speed;
  EXPECT_EQ(field_of({{two, -1, {first * 0.999, 100.0}}}), "legs[0].waypoints[0]");
  EXPECT_EQ(field_of({{{}, -1, {}}, {two, -1, {first, first + 0.1}}}), "legs[1].waypoints[1]");
  EXPECT_EQ(field_of({{two, -1, {first, 100.0}}}), "no error");
}

TEST(PursuitProgram, IsEachLegsWaypointsAndChaseThenThePolicysChasesInOrder) {
  const std::vector<PursuerLeg> legs{PursuerLeg({{1.0, 1.0}, {2.0, 1.0}}, 1, {0.5, 1.5}),
                                     PursuerLeg({{3.0, 3.0}})};
  const PursuitProgram program(legs, {0, 2, 1});
  using Kind = PursuitProgram::Step::Kind;
  struct Expected {
    Kind kind;
    double x, y, time;
    int evader;
    std::size_t leg;
  };
  const double untimed = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Expected> expected{
      {Kind::waypoint, 1.0, 1.0, 0.5, -1, 0}, {Kind::waypoint, 2.0, 1.0, 1.5, -1, 0},
      {Kind::chase, 0, 0, untimed, 1, 0},     {Kind::waypoint, 3.0, 3.0, untimed, -1, 1},
      {Kind::chase, 0, 0, untimed, 0, 2},     {Kind::chase, 0, 0, untimed, 2, 2},
      {Kind::chase, 0, 0, untimed, 1, 2}};
  ASSERT_EQ(program.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const PursuitProgram::Step& s = program[k];
    EXPECT_EQ(s.kind, expected[k].kind) << k;
    EXPECT_EQ(s.leg, expected[k].leg) << k;
    EXPECT_EQ(s.timed(), !std::isnan(expected[k].time)) << k;
    if (s.timed()) {
      EXPECT_EQ(s.time, expected[k].time) << k;
    }
    if (s.kind == Kind::waypoint) {
      EXPECT_EQ(s.point, Vec2(expected[k].x, expected[k].y)) << k;
    }
    if (s.kind == Kind::chase) {
      EXPECT_EQ(s.evader, expected[k].evader) << k;
    }
  }
  // What is still to fly of the path: up to the first chase from there.
  EXPECT_EQ(program.waypoints_ahead(0), (std::vector<Vec2>{{1.0, 1.0}, {2.0, 1.0}}));
  EXPECT_EQ(program.waypoints_ahead(1), (std::vector<Vec2>{{2.0, 1.0}}));
  EXPECT_TRUE(program.waypoints_ahead(2).empty());
  EXPECT_EQ(program.waypoints_ahead(3), (std::vector<Vec2>{{3.0, 3.0}}));
  EXPECT_TRUE(program.waypoints_ahead(7).empty());
  // A chase is passed over once its evader is out, or can escape; a waypoint never is.
  EXPECT_FALSE(PursuitProgram::passed_over(program[2], true, false));
  EXPECT_TRUE(PursuitProgram::passed_over(program[2], false, false));
  EXPECT_TRUE(PursuitProgram::passed_over(program[2], true, true));
  EXPECT_FALSE(PursuitProgram::passed_over(program[0], false, true));
}

TEST(PursuitProgram, WithoutAnOrderFlyEndsWithVsBestOrderAndSaysSo) {
  // docs/model.md: an empty order flies V's best order at the end of the legs; the flight
  // records the order it flew, and flying that order explicitly is the same game.
  const Scenario sc = default_scenario();
  const std::vector<PursuerLeg> legs{PursuerLeg({{3.0, 3.0}})};
  const Flight implicit = fly(sc, PursuerPath(legs));
  ASSERT_EQ(implicit.order.size(), sc.evader_count());
  const Flight explicit_order = fly(sc, PursuerPath(legs, implicit.order));
  EXPECT_EQ(implicit.value, explicit_order.value);
  EXPECT_EQ(implicit.trajectory.t, explicit_order.trajectory.t);
}

}  // namespace
}  // namespace sentinel
