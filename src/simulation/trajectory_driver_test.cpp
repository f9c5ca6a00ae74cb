// The time-sampled pursuer trajectory (used to re-simulate optimal-control solutions).
#include <gtest/gtest.h>

#include <cmath>

#include "sentinel/error.hpp"
#include "sentinel/simulation.hpp"

namespace sentinel {
namespace {

TEST(TrajectoryDriver, FullSpeedSamplesFlyLikeWaypoints) {
  const Scenario sc = default_scenario();
  const GameConstants game(sc);
  const Simulator simulator(game);
  const std::vector<Vec2> corners{{3.5, 2.5}, {2.5, 3.0}, {1.5, 2.0}};
  std::vector<double> times{0.0};
  for (std::size_t j = 1; j < corners.size(); ++j)
    times.push_back(times.back() + (corners[j] - corners[j - 1]).norm() / game.pursuer_speed);

  GameState by_waypoints = GameState::initial(sc, game), by_samples = by_waypoints;
  WaypointDriver waypoints({corners.begin() + 1, corners.end()});
  TrajectoryDriver samples(game, times, corners);
  simulator.run(by_waypoints, waypoints);
  simulator.run(by_samples, samples);
  EXPECT_NEAR(by_samples.time, by_waypoints.time, 1e-9);
  EXPECT_NEAR((by_samples.pursuer - by_waypoints.pursuer).norm(), 0.0, 1e-9);
  for (std::size_t i = 0; i < by_samples.evaders.size(); ++i) {
    EXPECT_EQ(by_samples.evaders[i].status, by_waypoints.evaders[i].status);
    EXPECT_NEAR((by_samples.evaders[i].position - by_waypoints.evaders[i].position).norm(), 0.0,
                1e-9);
  }
}

TEST(TrajectoryDriver, SlowerSamplesTakeLonger) {
  const Scenario sc = default_scenario();
  const GameConstants game(sc);
  GameState state = GameState::initial(sc, game);
  TrajectoryDriver slow(game, {0.0, 2.0}, {{3.5, 2.5}, {3.5, 3.5}});  // 0.5 m/s < vP
  Simulator(game).run(state, slow);
  EXPECT_NEAR(state.time, 2.0, 1e-12);
  EXPECT_NEAR((state.pursuer - Vec2(3.5, 3.5)).norm(), 0.0, 1e-12);
}

TEST(TrajectoryDriver, RefusesImpossibleSamples) {
  const GameConstants game(default_scenario());
  EXPECT_THROW(TrajectoryDriver(game, {0.0, 0.1}, {{3.5, 2.5}, {3.5, 4.5}}), InputError);  // 20 m/s
  EXPECT_THROW(TrajectoryDriver(game, {0.0, 0.0}, {{3.5, 2.5}, {3.5, 2.6}}), InputError);
  EXPECT_THROW(TrajectoryDriver(game, {0.0, 1.0}, {{3.5, 2.5}, {std::nan(""), 2.6}}), InputError);
  EXPECT_THROW(TrajectoryDriver(game, {0.0, 9.0}, {{3.5, 2.5}, {6.0, 2.5}}), InputError);
  EXPECT_THROW(TrajectoryDriver(game, {0.0}, {{3.5, 2.5}}), InputError);
}

TEST(TrajectoryDriver, ASampleWithinTheClocksResolutionIsReached) {
  // A leg that starts at s (a chase's end) reaches its sample T at the game time A = s + T,
  // rounded; then T − (A − s) may be a remainder d > 0 with A + d == A: a step of no length.
  // Found, deterministically, among the doubles next to 0.0142 s after s = 1.6021... s.
  const GameConstants game(default_scenario());
  const double s = 1.602117290599522;
  double sample = 0.0142, remainder = 0.0;
  bool found = false;
  for (int k = 0; k < 100000 && !found; ++k) {
    sample = std::nextafter(sample, 1.0);
    const double at = s + sample;
    remainder = sample - (at - s);
    found = remainder > 0.0 && at + remainder == at;
  }
  ASSERT_TRUE(found);
  const Vec2 p{3.0, 2.5}, q{2.9, 2.5};
  TrajectoryDriver driver(game, {0.0, sample, sample + 1.0}, {p, p, q}, s);
  GameState state = GameState::initial(default_scenario(), game);
  state.time = s + sample;
  state.pursuer = p;
  PursuerCommand command;
  ASSERT_TRUE(driver.command(game, state, {}, command));
  // The next segment, and a step that moves the clock.
  EXPECT_EQ(command.leg, 2u);
  EXPECT_GT(state.time + command.max_duration, state.time);
}

}  // namespace
}  // namespace sentinel
