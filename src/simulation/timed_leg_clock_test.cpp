// A timed leg that starts late in the game (after a chase, or after another leg) ends: the
// driver's clock is the game's time less the leg's start, and a step that flies a segment to
// its end can land a rounding error short of it. Before the fix the driver then asked for the
// segment's remainder, a step too small to move the game's clock, again and again: fly() never
// returned and a recorded trajectory grew until memory ran out (found when `sentinel optimize
// --time-budget 0.3` on bench/scenarios/e03_k1.5_r0.0_thesis.yaml was killed at 24 GB).
#include <gtest/gtest.h>

#include <cstddef>
#include <random>
#include <vector>

#include "sentinel/flight.hpp"
#include "sentinel/simulation.hpp"

namespace sentinel {
// Named, not anonymous: unit tests are compiled in unity batches.
namespace timed_leg_clock_test {

TEST(TimedLegClock, ALegStartingLateInTheGameEndsAtItsLastSample) {
  const Scenario sc = default_scenario();
  const GameConstants game(sc);
  const Simulator simulator(game);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> start_time(0.3, 3.0), dt(0.005, 0.03), turn(-0.3, 0.3);
  int unfinished = 0;
  for (int trial = 0; trial < 40; ++trial) {
    GameState state = GameState::initial(sc, game);
    state.time = start_time(rng);  // as after a first leg and a chase
    std::vector<double> times{0.0};
    std::vector<Vec2> points{state.pursuer};
    double heading = 3.0;
    for (int k = 0; k < 20; ++k) {
      const double step = dt(rng);
      heading += turn(rng);
      times.push_back(times.back() + step);
      // Just under full speed, as the optimiser's replays fly.
      points.push_back(points.back() + 0.999999 * game.pursuer_speed * step *
                                           Vec2(std::cos(heading), std::sin(heading)));
    }
    const double start = state.time;
    TrajectoryDriver driver(game, times, points, start);
    std::size_t steps = 0;
    RunOptions options;
    options.monitor = [&steps](const GameState&, const StepMemory&) { return ++steps < 100000; };
    simulator.run(state, driver, options);
    if (steps >= 100000) {
      ++unfinished;
      ADD_FAILURE() << "trial " << trial << ": the leg from t = " << start
                    << " s did not end in 100000 steps; stuck at t = " << state.time;
      continue;
    }
    EXPECT_NEAR(state.time - start, times.back(), 1e-9) << "trial " << trial;
    EXPECT_NEAR((state.pursuer - points.back()).norm(), 0.0, 1e-9) << "trial " << trial;
  }
  EXPECT_EQ(unfinished, 0);
}

}  // namespace timed_leg_clock_test
}  // namespace sentinel
