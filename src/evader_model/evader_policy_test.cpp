// The closed loop's evader policies: each makes for the point its definition names, the
// spelling round-trips, and bad ones are named.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sentinel/closed_loop.hpp"
#include "sentinel/error.hpp"
#include "sentinel/evader_model.hpp"
#include "sentinel/evader_policy.hpp"

namespace sentinel {
namespace {

/// The thesis §6.3 robot case (5 m arena, k = 1.5, r = 0.5 m).
Scenario robot_scenario() {
  return default_robot_scenario();
}

EvaderPolicySpec spec(const std::string& text) {
  return parse_evader_policy("0=" + text, "f").second;
}

TEST(EvaderPolicy, IsaacsMakesForTheModelsTarget) {
  const Scenario sc = robot_scenario();
  const GameConstants game(sc);
  const Vec2 p{4.0, 2.5}, e{0.0, 1.5};
  auto policy = spec("isaacs").make(1, 0.05);
  EXPECT_NEAR(
      (policy->goal(game.one_on_one(0), 0.0, p, e) - evader_intent(game.one_on_one(0), p, e).target)
          .norm(),
      0.0, 1e-12);
  // Within the capture radius of where it sees the pursuer there is no dominance region: it
  // flees straight away.
  const Vec2 close{3.7, 2.5};
  const Vec2 goal = policy->goal(game.one_on_one(0), 0.0, p, close);
  EXPECT_LT(goal.x(), close.x());
  EXPECT_NEAR(goal.y(), 2.5, 1e-12);
}

TEST(EvaderPolicy, StraightMakesForTheNearestSafePoint) {
  const Scenario sc = robot_scenario();
  const GameConstants game(sc);
  auto policy = spec("straight").make(1, 0.05);
  const Vec2 e{1.0, 1.0};
  const Vec2 goal = policy->goal(game.one_on_one(0), 0.0, {4.0, 2.5}, e);
  // On the safe circle, on the line from its centre through e.
  EXPECT_NEAR((goal - game.safe_center).norm(), game.safe_radius, 1e-12);
  const Vec2 a = (goal - game.safe_center).normalized(), b = (e - game.safe_center).normalized();
  EXPECT_NEAR((a - b).norm(), 0.0, 1e-12);
  // Whatever the pursuer does.
  EXPECT_EQ(policy->goal(game.one_on_one(0), 1.0, {1.1, 1.0}, e), goal);
}

TEST(EvaderPolicy, ScriptedFollowsItsPathThenGoesHome) {
  const Scenario sc = robot_scenario();
  const GameConstants game(sc);
  auto policy = spec("scripted:1,1;2,0.5").make(1, 0.05);
  const Vec2 p{4.0, 2.5};
  EXPECT_EQ(policy->goal(game.one_on_one(0), 0.0, p, {0.0, 1.5}), Vec2(1.0, 1.0));
  EXPECT_EQ(policy->goal(game.one_on_one(0), 1.0, p, {0.97, 1.0}),
            Vec2(2.0, 0.5));  // within 0.05: next
  EXPECT_EQ(policy->goal(game.one_on_one(0), 2.0, p, {1.5, 0.8}), Vec2(2.0, 0.5));  // no going back
  const Vec2 home = policy->goal(game.one_on_one(0), 3.0, p, {2.0, 0.49});
  EXPECT_NEAR((home - game.safe_center).norm(), game.safe_radius, 1e-12);
}

TEST(EvaderPolicy, NoisyTurnsIsaacsByAHeldGaussianAngle) {
  const Scenario sc = robot_scenario();
  const GameConstants game(sc);
  const Vec2 p{4.0, 2.5}, e{0.0, 1.5};
  const Vec2 to = evader_intent(game.one_on_one(0), p, e).target - e;
  const auto angle_of = [&](const Vec2& goal) {
    const Vec2 d = goal - e;
    return std::atan2(to.x() * d.y() - to.y() * d.x(), to.dot(d));
  };
  auto a = spec("noisy:0.4:0.5").make(7, 0.05);
  auto b = spec("noisy:0.4:0.5").make(7, 0.05);
  auto c = spec("noisy:0.4:0.5").make(8, 0.05);
  // Held for 0.5 s, the same for the same seed, another for another.
  const double first = angle_of(a->goal(game.one_on_one(0), 0.0, p, e));
  EXPECT_DOUBLE_EQ(angle_of(a->goal(game.one_on_one(0), 0.49, p, e)), first);
  EXPECT_DOUBLE_EQ(angle_of(b->goal(game.one_on_one(0), 0.0, p, e)), first);
  EXPECT_NE(angle_of(c->goal(game.one_on_one(0), 0.0, p, e)), first);
  // Its spread is σ: over many holds, the sample deviation is within 5% of 0.4 rad.
  double sum = 0.0, squares = 0.0;
  const int holds = 4000;
  for (int k = 0; k < holds; ++k) {
    const double angle = angle_of(a->goal(game.one_on_one(0), 0.5 * k, p, e));
    sum += angle;
    squares += angle * angle;
  }
  const double mean = sum / holds;
  EXPECT_NEAR(mean, 0.0, 0.03);
  EXPECT_NEAR(std::sqrt(squares / holds - mean * mean), 0.4, 0.02);
  // σ = 0 is Isaacs itself.
  auto exact = spec("noisy:0").make(3, 0.05);
  EXPECT_NEAR(angle_of(exact->goal(game.one_on_one(0), 0.0, p, e)), 0.0, 1e-12);
}

TEST(EvaderPolicy, TheSpellingRoundTrips) {
  for (const char* text : {"isaacs", "straight", "noisy:0.3:0.5", "scripted:1,2;3.5,0.25"}) {
    const auto [evader, s] = parse_evader_policy(std::string("2=") + text, "f");
    EXPECT_EQ(evader, 2);
    EXPECT_EQ(s.text(), text);
  }
  const EvaderPolicySpec noisy = spec("noisy");
  EXPECT_EQ(noisy.kind, EvaderPolicySpec::Kind::noisy);
  EXPECT_DOUBLE_EQ(noisy.heading_noise, 0.3);
}

TEST(EvaderPolicy, BadPoliciesAreNamed) {
  const Scenario sc = robot_scenario();
  for (const char* text : {"", "0", "=straight", "-1=straight", "0=zigzag", "0=straight:1",
                           "0=noisy:x", "0=noisy:0.1:0.2:3", "0=scripted", "0=scripted:1",
                           "0=scripted:1,2;", "0=scripted:1,nan", "x=isaacs"}) {
    try {
      (void)parse_evader_policy(text, "--evader-policy");
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "--evader-policy") << text;
      EXPECT_EQ(e.value(), text);
    }
  }
  const auto rule_broken = [&](const std::string& text) {
    try {
      spec(text).validate(sc, "f");
    } catch (const InputError& e) {
      return e.field() == "f";
    }
    return false;
  };
  EXPECT_TRUE(rule_broken("noisy:-0.1"));
  EXPECT_TRUE(rule_broken("noisy:4"));  // > π
  EXPECT_TRUE(rule_broken("noisy:0.3:0"));
  EXPECT_TRUE(rule_broken("noisy:0.3:1e-300"));  // one draw per hold: it would never end
  EXPECT_FALSE(rule_broken("noisy:0.3:0.001"));
  EXPECT_TRUE(rule_broken("scripted:6,1"));  // outside the 5 m arena
  EXPECT_FALSE(rule_broken("scripted:5,1"));
  EXPECT_FALSE(rule_broken("noisy:3.14"));
}

}  // namespace
}  // namespace sentinel
