// The simulator with evaders that deviate from the model (Simulator::set_evader_policies):
// each moves as its policy says, exactly where the policy's path has a closed form, and an
// Isaacs evader driven through the policy interface converges to the model's own game as the
// time step shrinks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sentinel/evader_policy.hpp"
#include "sentinel/flight.hpp"

namespace sentinel {
namespace {

FlightOptions with_policies(std::vector<EvaderPolicy*> policies) {
  FlightOptions options;
  options.policies = std::move(policies);
  return options;
}

Scenario one_evader(double r) {
  Scenario sc = default_scenario();
  sc.pursuer.capture_radius = r;
  sc.evaders.positions = {{0.0, 1.0}};
  return sc;
}

std::unique_ptr<EvaderPolicy> policy(const std::string& text, const Scenario& sc) {
  return parse_evader_policy("0=" + text, "test").second.make(1, 1e-6 * sc.arena.scale());
}

TEST(EvaderPolicies, AStraightEvaderRunsTheLineToTheSafeHouseAtFullSpeed) {
  // The pursuer flies away to the top-left corner and holds there: the evader's path is the
  // segment from e0 to the nearest safe point, |x(t) − e0| = vE·t, home at (|e0 − d| − rs)/vE.
  const Scenario sc = one_evader(0.0);
  const GameConstants game(sc);
  auto straight = policy("straight", sc);
  Simulator simulator(game);
  simulator.set_evader_policies({straight.get()});
  GameState state = GameState::initial(sc, game);
  WaypointDriver driver({{0.0, 5.0}});
  Trajectory trajectory;
  RunOptions options;
  options.trajectory = &trajectory;
  options.until_game_over = true;
  simulator.run(state, driver, options);
  const Vec2 e0 = sc.evaders.positions[0];
  const Vec2 u = (game.safe_center - e0).normalized();
  const double home =
      ((game.safe_center - e0).norm() - game.safe_radius) / game.one_on_one(0).evader_speed;
  ASSERT_EQ(state.evaders[0].status, EvaderStatus::escaped);
  EXPECT_NEAR(state.evaders[0].event_time, home, 1e-9);
  ASSERT_GT(trajectory.t.size(), 10u);
  for (std::size_t k = 0; k < trajectory.t.size(); ++k) {
    const Vec2 expected = e0 + game.one_on_one(0).evader_speed * trajectory.t[k] * u;
    EXPECT_NEAR((trajectory.evaders[0][k] - expected).norm(), 0.0, 1e-9) << trajectory.t[k];
  }
}

TEST(EvaderPolicies, AScriptedEvaderPassesThroughItsPointsAndIsChased) {
  const Scenario sc = one_evader(0.2);
  auto scripted = policy("scripted:1,0.5;2,0.5", sc);
  const Flight report =
      fly(sc, PursuerPath(std::vector<PursuerLeg>{}, {0}), with_policies({scripted.get()}));
  // The pursuer, re-aiming every step, catches it (vP = 1.5 vE), after it has reached its
  // first point (1.118 s away): that point is a sample of its path (the step ends on arrival),
  // and until then it ran the straight line there.
  ASSERT_EQ(report.captures.size(), 1u);
  const double arrival = std::hypot(1.0, 0.5);
  ASSERT_GT(report.captures[0].time, arrival);
  const Vec2 e0 = sc.evaders.positions[0], w{1.0, 0.5};
  double closest = 1e9;
  for (std::size_t k = 0; k < report.trajectory.t.size(); ++k) {
    const Vec2& x = report.trajectory.evaders[0][k];
    closest = std::min(closest, (x - w).norm());
    const double t = report.trajectory.t[k];
    if (t <= arrival) {
      EXPECT_NEAR((x - (e0 + t * (w - e0) / arrival)).norm(), 0.0, 1e-9) << t;
    }
  }
  EXPECT_LT(closest, 1e-9);
  EXPECT_EQ(report.value.escapes, 0);
  // And it is not the model's game: the model's evader goes elsewhere.
  const Flight model = fly(sc, PursuerPath(std::vector<PursuerLeg>{}, {0}));
  EXPECT_GT((report.captures[0].point - model.captures[0].point).norm(), 0.1);
}

TEST(EvaderPolicies, IsaacsThroughThePolicyInterfaceConvergesToTheModelsGame) {
  // Through the interface an Isaacs evader is sampled (its heading held over each step); as
  // the step shrinks its capture distance converges to the model's exact one.
  Scenario sc = default_scenario();
  sc.pursuer.capture_radius = 0.2;
  const Flight exact =
      fly(sc, PursuerPath(std::vector<PursuerLeg>{{{{3.0, 3.5}}, -1, {}}}, {1, 0}));
  double previous = 1e9;
  for (double step : {0.1, 0.025, 0.00625}) {
    sc.simulation.time_step = step;
    auto a = policy("isaacs", sc), b = policy("isaacs", sc);
    const Flight sampled =
        fly(sc, PursuerPath(std::vector<PursuerLeg>{{{{3.0, 3.5}}, -1, {}}}, {1, 0}),
            with_policies({a.get(), b.get()}));
    ASSERT_EQ(sampled.captures.size(), exact.captures.size());
    const double error = std::abs(sampled.value.distance - exact.value.distance);
    // First order: a quarter of the step, a quarter of the error (measured: 7.0e-3, 1.6e-3,
    // 3.9e-4 m at 0.1, 0.025, 0.00625 s).
    EXPECT_LT(error, 0.35 * previous) << step;
    EXPECT_LT(error, 0.1 * step) << step;
    std::printf("step %g error %.3e\n", step, error);
    previous = error;
  }
  EXPECT_LT(previous, 0.01);
}

TEST(EvaderPolicies, NoPoliciesIsTheModelBitForBit) {
  const Scenario sc = default_scenario();
  const Flight a = fly(sc, PursuerPath(std::vector<PursuerLeg>{{{{3.0, 3.0}}, -1, {}}}, {1, 0}));
  const Flight b = fly(sc, PursuerPath(std::vector<PursuerLeg>{{{{3.0, 3.0}}, -1, {}}}, {1, 0}),
                       with_policies({nullptr, nullptr}));
  EXPECT_EQ(a.trajectory.t, b.trajectory.t);
  EXPECT_EQ(a.value, b.value);
}

}  // namespace
}  // namespace sentinel
