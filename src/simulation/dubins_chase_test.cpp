// The one-by-one policy with a pursuer of minimum turn radius ρ (PolicyDriver with a turn radius,
// docs/dubins.md "The chase") against Isaacs' evaders: every flown path is flyable (speed vP,
// turn per step at most vP·dt/ρ); no capture lies farther from the safe house than the point
// pursuer's one-on-one value from the start (Isaacs' evader guarantees itself that against
// any pursuer path: docs/model.md §3); as ρ → 0 the captures converge to the point pursuer's;
// and refining the step moves none of them.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>
#include <random>

#include "sentinel/evader_model.hpp"
#include "sentinel/simulation.hpp"
#include "simulation_test_support.hpp"

namespace sentinel {
// Named, not anonymous: unit tests are compiled in unity batches.
namespace dubins_chase_test {

/// A one-evader game of the thesis arena: the evader on the entry boundary, the pursuer in the
/// right half with a random heading.
struct Game {
  Scenario scenario;
  double heading;
};
Game random_game(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double px = 2.5 + 2.0 * u(rng), py = 0.5 + 4.0 * u(rng), ey = 5.0 * u(rng);
  // Every other evader inside the arena rather than on its entry edge: some of them escape.
  const double ex = u(rng) < 0.5 ? 0.0 : 3.0 * u(rng);
  const double k = 1.05 + u(rng), r = 0.1 + 0.3 * u(rng), heading = 2.0 * std::numbers::pi * u(rng);
  return {simulation_test::thesis_scenario({px, py}, {{ex, ey}}, k, r), heading};
}

GameState fly_dubins(Scenario sc, double heading, double rho, Trajectory* trajectory) {
  sc.pursuer.heading = heading;
  sc.pursuer.turn_radius = rho;
  const GameConstants game(sc);
  GameState state = GameState::initial(sc, game);
  PolicyDriver driver({0});
  RunOptions options;
  options.trajectory = trajectory;
  Simulator(game).run(state, driver, options);
  return state;
}

TEST(DubinsChase, EveryFlownPathIsFlyableAndNoCaptureBeatsTheOneOnOneValue) {
  std::mt19937_64 rng(31);
  int captures = 0, escapes = 0;
  for (int k = 0; k < 60; ++k) {
    const Game g = random_game(rng);
    const double rho = k % 2 ? 0.25 : 0.6;
    const GameConstants game(g.scenario);
    Trajectory tr;
    const GameState end = fly_dubins(g.scenario, g.heading, rho, &tr);
    SCOPED_TRACE("case " + std::to_string(k) + ", ρ " + std::to_string(rho));
    if (tr.t.size() < 2) continue;  // (caught where it starts)
    // Flyable: between samples the pursuer moves at vP, and its chord turns by no more than the
    // turn radius allows (a chord of an arc of angle φ turns by φ/2 from each end's tangent).
    for (std::size_t j = 1; j < tr.t.size(); ++j) {
      const double dt = tr.t[j] - tr.t[j - 1];
      const double chord = (tr.pursuer[j] - tr.pursuer[j - 1]).norm();
      ASSERT_LE(chord, game.pursuer_speed * dt * (1.0 + 1e-9) + 1e-12) << "sample " << j;
      if (j >= 2 && dt > 1e-9 && tr.t[j - 1] - tr.t[j - 2] > 1e-9) {
        const Vec2 a = tr.pursuer[j - 1] - tr.pursuer[j - 2], b = tr.pursuer[j] - tr.pursuer[j - 1];
        if (a.norm() < 1e-9 || b.norm() < 1e-9) continue;
        const double turn = std::abs(std::atan2(cross(a, b), a.dot(b)));
        const double allowed = game.pursuer_speed * (dt + tr.t[j - 1] - tr.t[j - 2]) / (2.0 * rho);
        // (+2e-6 rad: the pursuit goes straight once it faces x* to within 1e-6 rad, a heading
        // snap of at most that.)
        ASSERT_LE(turn, allowed * (1.0 + 1e-6) + 2e-6) << "sample " << j;
      }
    }
    // Isaacs' evader guarantees itself its one-on-one value against any pursuer path.
    const std::optional<double> bound = spse_value(game.one_on_one(0), g.scenario.pursuer.position,
                                                   g.scenario.evaders.positions[0]);
    const EvaderState& ev = end.evaders[0];
    if (ev.status == EvaderStatus::captured) {
      ++captures;
      ASSERT_TRUE(bound.has_value()) << "caught although the one-on-one game lets it escape";
      EXPECT_LE(game.capture_distance(ev.position), *bound + 1e-6);
    } else {
      ++escapes;
    }
  }
  EXPECT_GT(captures, 20);
  EXPECT_GT(escapes, 0);
}

TEST(DubinsChase, AsTheTurnRadiusVanishesTheCapturesAreThePointPursuers) {
  std::mt19937_64 rng(32);
  int compared = 0;
  for (int k = 0; k < 30; ++k) {
    const Game g = random_game(rng);
    const GameConstants game(g.scenario);
    GameState point = GameState::initial(g.scenario, game);
    PolicyDriver policy({0});
    Simulator(game).run(point, policy);
    // ρ = 1e-4 of the arena side.
    const GameState dubins = fly_dubins(g.scenario, g.heading, 5e-4, nullptr);
    SCOPED_TRACE("case " + std::to_string(k));
    ASSERT_EQ(point.evaders[0].status, dubins.evaders[0].status);
    if (point.evaders[0].status != EvaderStatus::captured) continue;
    const double a = game.capture_distance(point.evaders[0].position);
    const double b = game.capture_distance(dubins.evaders[0].position);
    EXPECT_NEAR(b, a, 0.005 * a);  // the 0.5 %
    EXPECT_LE(b, a + 1e-6);        // turning never helps the pursuer
    ++compared;
  }
  EXPECT_GT(compared, 10);
}

/// The one-by-one policy in `order` flown to the end of the game, every step recorded.
GameState fly_policy(const Scenario& sc, const std::vector<int>& order, Trajectory& tr) {
  const GameConstants game(sc);
  GameState state = GameState::initial(sc, game);
  PolicyDriver driver(order);
  RunOptions options;
  options.trajectory = &tr;
  options.until_game_over = true;
  Simulator(game).run(state, driver, options);
  return state;
}

// Refining the step moves no capture, escape or capture time by more than 1e-6 (of the 5 m
// arena) in games of one to three evaders and turn radii from 0.1 to 1.5 m, the pursuer turning
// out beyond the border and back in some of them (a vehicle cannot turn on the spot there).
TEST(DubinsChase, RefiningTheStepMovesNoCapture) {
  std::mt19937_64 rng(33);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int captures = 0, escapes = 0, outside = 0;
  for (int k = 0; k < 60; ++k) {
    Game g = random_game(rng);
    for (int extra = 0; extra < k % 3; ++extra)
      g.scenario.evaders.positions.push_back({u(rng) < 0.5 ? 0.0 : 2.5 * u(rng), 5.0 * u(rng)});
    const double rho = 0.1 + 1.4 * u(rng);
    const std::size_t n = g.scenario.evader_count();
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::vector<GameState> ends;
    bool left_the_arena = false;
    for (const double dt : {0.1, 0.05, 0.025}) {
      Scenario sc = g.scenario;
      sc.simulation.time_step = dt;
      sc.pursuer.heading = g.heading;
      sc.pursuer.turn_radius = rho;
      Trajectory tr;
      ends.push_back(fly_policy(sc, order, tr));
      for (const Vec2& p : tr.pursuer) left_the_arena |= !sc.arena.contains(p);
    }
    outside += left_the_arena;
    SCOPED_TRACE("case " + std::to_string(k) + ", ρ " + std::to_string(rho));
    for (std::size_t i = 0; i < n; ++i) {
      const EvaderState& a = ends[0].evaders[i];
      for (std::size_t r = 1; r < ends.size(); ++r) {
        const EvaderState& b = ends[r].evaders[i];
        ASSERT_EQ(a.status, b.status) << "evader " << i;
        if (a.status == EvaderStatus::captured) {
          EXPECT_LT((a.position - b.position).norm(), 1e-6) << "evader " << i;
          EXPECT_NEAR(a.event_time, b.event_time, 1e-6) << "evader " << i;
        }
      }
      captures += a.status == EvaderStatus::captured;
      escapes += a.status == EvaderStatus::escaped;
    }
  }
  EXPECT_GT(captures, 40);
  EXPECT_GT(escapes, 5);
  EXPECT_GT(outside, 3);
}

/// Asserts that a recorded pursuer path is flyable by a vehicle of speed vP and turn radius ρ:
/// no chord longer than vP·dt, and no two successive chords turning more than their arcs allow
/// (a chord of an arc of angle φ turns by φ/2 from each end's tangent). `snap` is the heading
/// change allowed at once where the chase goes straight (OneOnOneChase::kFacing).
void expect_flyable(const Trajectory& tr, double speed, double rho) {
  constexpr double snap = 2.0 * OneOnOneChase::kFacing;
  for (std::size_t j = 1; j < tr.t.size(); ++j) {
    const double dt = tr.t[j] - tr.t[j - 1];
    const double chord = (tr.pursuer[j] - tr.pursuer[j - 1]).norm();
    ASSERT_LE(chord, speed * dt * (1.0 + 1e-9) + 1e-12) << "sample " << j;
    if (j < 2) continue;
    const Vec2 a = tr.pursuer[j - 1] - tr.pursuer[j - 2], b = tr.pursuer[j] - tr.pursuer[j - 1];
    if (a.norm() < 1e-9 || b.norm() < 1e-9) continue;
    const double turn = std::abs(std::atan2(cross(a, b), a.dot(b)));
    // (Arc lengths vP·dt, not chords: a chord is shorter than its arc.)
    const double allowed = speed * (tr.t[j] - tr.t[j - 2]) / (2.0 * rho);
    ASSERT_LE(turn, allowed * (1.0 + 1e-6) + snap) << "sample " << j << " at t = " << tr.t[j];
  }
}

// Hundreds of games of one to three evaders, turn radii from a twentieth of the arena to half
// of it, any heading: every flown path is flyable, every game ends (the chase never stalls the
// clock), and no evader is caught farther out than the point pursuer's one-on-one value of it
// from the start (Isaacs' guarantee against any pursuer path).
TEST(DubinsChase, ManyEvadersAnyTurnRadiusFlyableBoundedAndEnding) {
  std::mt19937_64 rng(34);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int captures = 0, escapes = 0, left_arena = 0;
  for (int k = 0; k < 300; ++k) {
    const int n = 1 + k % 3;
    std::vector<Vec2> evaders;
    for (int i = 0; i < n; ++i)
      evaders.push_back({u(rng) < 0.5 ? 0.0 : 2.5 * u(rng), 5.0 * u(rng)});
    Scenario sc = simulation_test::thesis_scenario({2.0 + 2.5 * u(rng), 0.3 + 4.4 * u(rng)},
                                                   evaders, 1.1 + u(rng), 0.05 + 0.3 * u(rng));
    const double rho = 0.25 * std::pow(10.0, 2.0 * u(rng) - 1.0) * 2.0;  // 0.05 … 5 m / 10
    sc.pursuer.heading = 2.0 * std::numbers::pi * u(rng) - std::numbers::pi;
    sc.pursuer.turn_radius = std::min(rho, 2.5);
    SCOPED_TRACE("case " + std::to_string(k) + ": " + simulation_test::describe(sc));
    const GameConstants game(sc);
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    Trajectory tr;
    const GameState state = fly_policy(sc, order, tr);
    expect_flyable(tr, game.pursuer_speed, *sc.pursuer.turn_radius);
    for (const Vec2& p : tr.pursuer) left_arena += !sc.arena.contains(p, 1e-9);
    for (int i = 0; i < n; ++i) {
      const EvaderState& ev = state.evaders[i];
      ASSERT_NE(ev.status, EvaderStatus::free) << "evader " << i << " free at the end";
      if (ev.status != EvaderStatus::captured) {
        ++escapes;
        continue;
      }
      ++captures;
      const std::optional<double> bound =
          spse_value(game.one_on_one(i), sc.pursuer.position, sc.evaders.positions[i]);
      ASSERT_TRUE(bound.has_value()) << "evader " << i << " caught though it could escape";
      EXPECT_LE(game.capture_distance(ev.position), *bound + 1e-6) << "evader " << i;
    }
    ASSERT_LT(state.time, sc.simulation.time_limit) << "the game ran to the time limit";
  }
  EXPECT_GT(captures, 200);
  EXPECT_GT(escapes, 20);
  RecordProperty("pursuer samples outside the arena", left_arena);
}

}  // namespace dubins_chase_test
}  // namespace sentinel
