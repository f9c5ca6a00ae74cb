// A pursuer that moves on arcs (PursuerCommand::turn_rate, docs/dubins.md "Motion"): its
// positions are the arc's closed form at every step however many steps it takes; a capture
// inside a step on an arc is where dense sampling of the two closed-form motions puts it;
// refining the step moves no capture of Isaacs' evaders; and a point pursuer's runs are
// unchanged (the whole suite and scripts/compare-outputs check that bit for bit).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include "sentinel/dubins.hpp"
#include "sentinel/evader_policy.hpp"
#include "sentinel/simulation.hpp"
#include "simulation_test_support.hpp"

namespace sentinel {
// Named, not anonymous: unit tests are compiled in unity batches.
namespace arc_motion_test {

/// Turns at a constant rate for ever: an arc of radius vP / |ω| from the state's pose.
class CircleDriver final : public PursuerDriver {
 public:
  explicit CircleDriver(double turn_rate) : turn_rate_(turn_rate) {}
  bool command(const GameConstants& game, const GameState& state, std::span<const EvaderIntent>,
               PursuerCommand& out) override {
    out.velocity =
        game.pursuer_speed * Vec2(std::cos(state.pursuer_heading), std::sin(state.pursuer_heading));
    out.turn_rate = turn_rate_;
    out.leg = 1;
    return true;
  }

 private:
  double turn_rate_;
};

Scenario far_away_game() {
  // The evaders far to the left: nothing happens in the first two seconds.
  Scenario sc = simulation_test::thesis_scenario({3.0, 2.5}, {{0.0, 0.2}, {0.0, 4.8}}, 1.2, 0.0);
  sc.simulation.time_limit = 2.0;
  return sc;
}

/// A circle of radius ρ ∈ [0.3, 0.8] m inside the arena (so that no clamp to the arena bends
/// it): the pursuer's start on it, its heading, and the turn rate ±vP/ρ.
struct Circle {
  Vec2 start;
  double heading, turn_rate;
};
Circle random_circle(std::mt19937_64& rng, double pursuer_speed) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double rho = 0.3 + 0.5 * u(rng), side = u(rng) < 0.5 ? 1.0 : -1.0;
  // (Braces: their draws are made left to right by every compiler, unlike a call's arguments.)
  const Vec2 centre{1.0 + 2.2 * u(rng), 1.0 + 3.0 * u(rng)};
  const double heading = 2.0 * std::numbers::pi * u(rng);
  // The centre lies ρ to the left (ω > 0) or the right of the pose.
  const Vec2 normal(-std::sin(heading), std::cos(heading));
  return {centre - side * rho * normal, heading, side * pursuer_speed / rho};
}

TEST(ArcMotion, EveryStepIsOnTheArcsClosedForm) {
  for (const double omega : {2.0, -3.0, 1.5}) {
    const Scenario sc = far_away_game();
    const GameConstants game(sc);
    GameState state = GameState::initial(sc, game);
    state.pursuer_heading = 0.4;
    const Pose start{state.pursuer, state.pursuer_heading};
    Trajectory trajectory;
    RunOptions options;
    options.trajectory = &trajectory;
    CircleDriver driver(omega);
    Simulator(game).run(state, driver, options);
    ASSERT_GT(trajectory.t.size(), 20u);
    const double rho = game.pursuer_speed / std::abs(omega);
    const Turn turn = omega > 0.0 ? Turn::left : Turn::right;
    for (std::size_t j = 0; j < trajectory.t.size(); ++j) {
      const Pose expected = advance(start, turn, game.pursuer_speed * trajectory.t[j], rho);
      ASSERT_LT((trajectory.pursuer[j] - expected.position).norm(), 1e-9)
          << "ω " << omega << ", sample " << j << " at t = " << trajectory.t[j];
    }
    const Pose end = advance(start, turn, game.pursuer_speed * state.time, rho);
    EXPECT_LT(std::abs(wrap_angle(state.pursuer_heading - end.heading)), 1e-9);
  }
}

// An evader that runs straight for the safe house (the "straight" policy) against a pursuer on
// a circle: both motions have closed forms, so the capture's instant is found by dense sampling
// of them, independently of the simulator, and polished by bisection.
TEST(ArcMotion, ACaptureInsideAStepOnAnArcIsWhereDenseSamplingPutsIt) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int captures = 0, misses = 0;
  for (int k = 0; k < 120; ++k) {
    const double vp = 2.0 + u(rng);
    const Circle circle = random_circle(rng, vp);
    Scenario sc = simulation_test::thesis_scenario(circle.start, {{0.0, 5.0 * u(rng)}}, vp, 0.0);
    sc.pursuer.capture_radius = 0.3 * u(rng);
    sc.simulation.time_limit = 6.0;
    const GameConstants game(sc);
    GameState state = GameState::initial(sc, game);
    if (state.free_count() == 0) continue;
    state.pursuer_heading = circle.heading;
    const double omega = circle.turn_rate;
    const Pose start{state.pursuer, state.pursuer_heading};
    const Vec2 e0 = state.evaders[0].position;
    const Vec2 ve = game.one_on_one(0).evader_speed * (game.safe_center - e0).normalized();
    auto straight =
        parse_evader_policy("0=straight", "test").second.make(1, 1e-6 * sc.arena.scale());
    Simulator simulator(game);
    simulator.set_evader_policies({straight.get()});
    CircleDriver driver(omega);
    simulator.run(state, driver);

    const double rho = game.pursuer_speed / std::abs(omega);
    const Turn turn = omega > 0.0 ? Turn::left : Turn::right;
    const double reach = game.capture_radius + game.epsilon;
    const double to_house =
        ((game.safe_center - e0).norm() - game.safe_radius) / game.one_on_one(0).evader_speed;
    const auto gap = [&](double t) {
      return (advance(start, turn, game.pursuer_speed * t, rho).position - (e0 + t * ve)).norm() -
             reach;
    };
    // The first of 600,000 samples over the game within reach, polished between samples.
    const double horizon = std::min(to_house, sc.simulation.time_limit);
    constexpr int kSamples = 600000;
    double expected = -1.0;
    for (int j = 1; j <= kSamples && expected < 0.0; ++j) {
      const double t = horizon * j / kSamples;
      if (gap(t) <= 0.0) {
        double lo = horizon * (j - 1) / kSamples, hi = t;
        for (int b = 0; b < 80; ++b) (gap(0.5 * (lo + hi)) <= 0.0 ? hi : lo) = 0.5 * (lo + hi);
        expected = hi;
      }
    }
    const EvaderState& ev = state.evaders[0];
    SCOPED_TRACE("case " + std::to_string(k) + ", ω " + std::to_string(omega));
    if (expected >= 0.0) {
      ASSERT_EQ(ev.status, EvaderStatus::captured) << "sampling finds a capture at " << expected;
      EXPECT_NEAR(ev.event_time, expected, 1e-9);
      ++captures;
    } else {
      EXPECT_NE(ev.status, EvaderStatus::captured) << "at t = " << ev.event_time;
      ++misses;
    }
  }
  EXPECT_GT(captures, 15);
  EXPECT_GT(misses, 10);
}

// Isaacs' evaders against a circling pursuer: their integration and the capture on the
// continuous extension with an arc in it; halving and quartering the step changes no capture
// or escape and moves no capture by more than 1e-6 m (docs/model.md §4's invariance).
TEST(ArcMotion, RefiningTheStepMovesNoCaptureOfIsaacsEvaders) {
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int captures = 0;
  for (int k = 0; k < 40; ++k) {
    const double vp = 1.5 + u(rng);
    const Circle circle = random_circle(rng, vp);
    // One evader within 1.2 m of the pursuer's start, one on the bottom edge.
    const Vec2 near =
        clamp_to_arena(Arena{}, circle.start + Vec2{2.4 * u(rng) - 1.2, 2.4 * u(rng) - 1.2});
    Scenario sc =
        simulation_test::thesis_scenario(circle.start, {near, {5.0 * u(rng), 0.0}}, vp, 0.0);
    sc.pursuer.capture_radius = 0.2 + 0.3 * u(rng);
    sc.simulation.time_limit = 8.0;
    const double heading = circle.heading, omega = circle.turn_rate;
    std::vector<GameState> ends;
    for (const double dt : {0.1, 0.05, 0.025}) {
      sc.simulation.time_step = dt;
      const GameConstants game(sc);
      GameState state = GameState::initial(sc, game);
      state.pursuer_heading = heading;
      CircleDriver driver(omega);
      Simulator(game).run(state, driver);
      ends.push_back(state);
    }
    for (std::size_t i = 0; i < 2; ++i) {
      const EvaderState& a = ends[0].evaders[i];
      SCOPED_TRACE("case " + std::to_string(k) + ", evader " + std::to_string(i));
      for (std::size_t r = 1; r < ends.size(); ++r) {
        const EvaderState& b = ends[r].evaders[i];
        ASSERT_EQ(a.status, b.status);
        if (a.status == EvaderStatus::captured) {
          EXPECT_LT((a.position - b.position).norm(), 1e-6);
          EXPECT_NEAR(a.event_time, b.event_time, 1e-6);
        }
      }
      captures += a.status == EvaderStatus::captured;
    }
  }
  EXPECT_GT(captures, 8);
}

// One Isaacs evader against a circling pursuer, integrated the plain way with the pursuer at
// its closed-form arc position at every stage: classical RK4 at 2e-4 s, the evader heading
// for the nearest point of its dominance region while it is catchable and straight for its
// escape point once it can escape (docs/model.md §3; evader_model is oracle-tested on its
// own), the capture found on each step's chord. The library must capture where and when it
// does, to 1e-7 s (measured: a few 1e-9 s; with the pursuer seen on the step's tangent
// instead of its arc at the stages, up to 3.2e-6 s off).
TEST(ArcMotion, AnIsaacsEvaderIsCaughtWhereAPlainIntegrationCatchesIt) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int captures = 0;
  for (int k = 0; k < 100; ++k) {
    const double vp = 1.5 + u(rng);
    const Circle circle = random_circle(rng, vp);
    // The evader within 1.2 m of the pursuer's start: caught in some games, escaping in others.
    const Vec2 e0 =
        clamp_to_arena(Arena{}, circle.start + Vec2{2.4 * u(rng) - 1.2, 2.4 * u(rng) - 1.2});
    Scenario sc = simulation_test::thesis_scenario(circle.start, {e0}, vp, 0.2 + 0.3 * u(rng));
    sc.simulation.time_limit = 6.0;
    const GameConstants game(sc);
    GameState state = GameState::initial(sc, game);
    if (state.free_count() == 0 || game.in_safe_house(state.evaders[0].position)) continue;
    state.pursuer_heading = circle.heading;
    CircleDriver driver(circle.turn_rate);
    Simulator(game).run(state, driver);

    // The reference.
    const OneOnOne& duel = game.one_on_one(0);
    const double rho = vp / std::abs(circle.turn_rate);
    const Turn turn = circle.turn_rate > 0.0 ? Turn::left : Turn::right;
    const Pose start{circle.start, circle.heading};
    const auto pursuer = [&](double t) { return advance(start, turn, vp * t, rho).position; };
    const double reach = game.capture_radius + game.epsilon;
    const auto field = [&](double t, const Vec2& e) {
      Vec2 p = pursuer(t);
      const Vec2 away = e - p;
      if (away.norm() <= reach + game.epsilon)  // (the field needs |e − p| > r)
        p = e - (reach + 2.0 * game.epsilon) / away.norm() * away;
      return EvaderIntent(evader_intent(duel, p, e));
    };
    Vec2 e = sc.evaders.positions[0];
    double t = 0.0, caught_at = -1.0;
    bool escaping = false;
    Vec2 escape_target;
    constexpr double h = 2e-4;
    while (t < sc.simulation.time_limit && caught_at < 0.0) {
      if (!escaping) {
        const EvaderIntent now = field(t, e);
        if (now.escaping) {
          escaping = true;
          escape_target = now.target;
        }
      }
      Vec2 next;
      if (escaping) {
        const Vec2 to = escape_target - e;
        next = to.norm() <= duel.evader_speed * h
                   ? escape_target
                   : Vec2(e + duel.evader_speed * h * to.normalized());
      } else {
        const auto f = [&](double s, const Vec2& x) {
          return Vec2(duel.evader_speed * field(s, x).nearest_heading);
        };
        const Vec2 k1 = f(t, e), k2 = f(t + 0.5 * h, e + 0.5 * h * k1),
                   k3 = f(t + 0.5 * h, e + 0.5 * h * k2), k4 = f(t + h, e + h * k3);
        next = e + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      }
      // The capture on the step's chord (both motions all but straight over 2e-4 s).
      const auto gap = [&](double f) {
        return (pursuer(t + f * h) - (e + f * (next - e))).norm() - reach;
      };
      if (gap(1.0) <= 0.0) {
        double lo = 0.0, hi = 1.0;
        for (int b = 0; b < 60; ++b) (gap(0.5 * (lo + hi)) <= 0.0 ? hi : lo) = 0.5 * (lo + hi);
        caught_at = t + hi * h;
        break;
      }
      if (escaping && next == escape_target) break;  // in the safe house: out of reach
      e = next;
      t += h;
    }
    const EvaderState& ev = state.evaders[0];
    SCOPED_TRACE("case " + std::to_string(k));
    if (caught_at >= 0.0) {
      ASSERT_EQ(ev.status, EvaderStatus::captured) << "the reference catches it at " << caught_at;
      EXPECT_NEAR(ev.event_time, caught_at, 1e-7);
      ++captures;
    } else {
      EXPECT_NE(ev.status, EvaderStatus::captured) << "at t = " << ev.event_time;
    }
  }
  EXPECT_GT(captures, 10);
}

}  // namespace arc_motion_test
}  // namespace sentinel
