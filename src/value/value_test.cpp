// Oracle tests of the value of a state (docs/model.md §5): the pruned order search against trying
// every order, the one-evader value against the closed-form SPSE value, the two-evader value
// against both orders simulated separately, and the ranking of docs/model.md §2.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "sentinel/evader_model.hpp"
#include "sentinel/format.hpp"
#include "sentinel/scenario.hpp"
#include "sentinel/simulation.hpp"
#include "sentinel/value.hpp"
#include "testing/failure_messages.hpp"

namespace sentinel {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Shortest round-trip decimals: a failure message reproduces its case exactly.
using test_support::fmt;
std::string fmt(const std::vector<int>& order) {
  std::string s = "[";
  for (std::size_t j = 0; j < order.size(); ++j) {
    if (j) s += ',';  // piece by piece: GCC 12 warns falsely on "literal" + std::string
    s += std::to_string(order[j]);
  }
  return s + "]";
}
std::string fmt(const Outcome& o) {
  return "{escapes " + std::to_string(o.escapes) + ", distance " + fmt(o.distance) + "}";
}

std::string describe_state(const Scenario& sc) {
  std::string s = "p = " + fmt(sc.pursuer.position) + ", k = " + fmt(sc.speed_ratio()) +
                  ", r = " + fmt(sc.pursuer.capture_radius) +
                  ", dt = " + fmt(sc.simulation.time_step) + ", evaders";
  for (const Vec2& e : sc.evaders.positions) {
    s += ' ';
    s += fmt(e);
  }
  if (sc.pursuer.turn_radius) {
    s += ", heading ";
    s += fmt(sc.pursuer.heading.value_or(0.0));
    s += ", ρ ";
    s += fmt(*sc.pursuer.turn_radius);
  }
  return s;
}

/// A random state in the thesis arena: k in [1, 2] (sometimes exactly 1), r = 0 or up to 0.5;
/// either (every other draw) pursuer and evaders anywhere in X, evaders outside the safe house
/// and the capture radius, or thesis-like: evaders on the entry boundary, pursuer in the right
/// half.
Scenario random_scenario(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const bool anywhere = u(rng) < 0.5;
  Scenario sc = default_scenario();
  sc.evaders.speed = 1.0;
  sc.pursuer.speed = u(rng) < 0.15 ? 1.0 : 1.0 + u(rng);
  sc.pursuer.capture_radius = u(rng) < 0.5 ? 0.0 : 0.5 * u(rng);
  sc.pursuer.position = {anywhere ? 5.0 * u(rng) : 2.5 + 2.5 * u(rng), 5.0 * u(rng)};
  sc.evaders.positions.clear();
  while (static_cast<int>(sc.evaders.positions.size()) < n) {
    Vec2 e(5.0 * u(rng), 5.0 * u(rng));
    if (!anywhere) {
      const double t = 10.0 * u(rng);  // left edge, then left halves of bottom and top
      e = t < 5.0 ? Vec2(0.0, t) : t < 7.5 ? Vec2(t - 5.0, 0.0) : Vec2(t - 7.5, 5.0);
    }
    if ((e - sc.safe_house.center).norm() <= sc.safe_house.radius + 1e-3) continue;
    if ((e - sc.pursuer.position).norm() <= sc.pursuer.capture_radius + 1e-3) continue;
    sc.evaders.positions.push_back(e);
  }
  return sc;
}

std::size_t factorial(std::size_t n) {
  return n <= 1 ? 1 : n * factorial(n - 1);
}

/// The outcome and canonical order of one order simulated with the policy driver.
struct OrderRun {
  Outcome outcome;
  std::vector<int> order;
};
OrderRun run_order(const GameConstants& game, const GameState& start, const std::vector<int>& order,
                   bool fast_forward = false, bool settle_escapes = false) {
  GameState state = start;
  PolicyDriver driver(order);
  RunOptions options;
  // Stepping to the end of the game; or the exact fast-forward of the last one-on-one chase,
  // stopping when the policy is done (free evaders left then can no longer be caught).
  options.until_game_over = !fast_forward;
  options.fast_forward = fast_forward;
  options.settle_escapes = settle_escapes;
  Simulator(game).run(state, driver, options);
  OrderRun out{outcome_of(game, state, static_cast<int>(state.free_count())), driver.chased()};
  for (int i : order)
    if (start.evaders[i].status == EvaderStatus::free &&
        std::find(out.order.begin(), out.order.end(), i) == out.order.end())
      out.order.push_back(i);
  // ValueResult lists the evaders never chased by ascending index.
  std::sort(out.order.begin() + static_cast<long>(driver.chased().size()), out.order.end());
  return out;
}

// ----- Pruned search = exhaustive search ------------------------------------------------

void check_pruned_equals_exhaustive(std::uint64_t seed, int n, int states, double time_step,
                                    double turn_radius = 0.0) {
  std::mt19937_64 rng(seed);
  int with_escape = 0, with_radius = 0, mismatches = 0, decision_flips = 0;
  std::size_t pruned_leaves = 0, all_leaves = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int s = 0; s < states; ++s) {
    Scenario sc = random_scenario(rng, n);
    if (time_step > 0) sc.simulation.time_step = time_step;
    if (turn_radius > 0.0) {  // a vehicle (docs/model.md §7), any heading
      sc.pursuer.heading = std::uniform_real_distribution<double>(-3.14, 3.14)(rng);
      sc.pursuer.turn_radius = turn_radius;
    }
    ASSERT_NO_THROW(validate(sc)) << describe_state(sc);
    const GameConstants game(sc);
    const GameState state = GameState::initial(sc, game);
    ASSERT_EQ(state.free_count(), static_cast<std::size_t>(n));
    bool escaping = false;
    for (const Vec2& e : sc.evaders.positions)
      escaping = escaping || evader_intent(game.one_on_one(0), sc.pursuer.position, e).escaping;
    with_escape += escaping;
    with_radius += sc.pursuer.capture_radius > 0;

    const ValueResult pruned = state_value(game, state);
    const ValueResult exhaustive = state_value_exhaustive(game, state);
    pruned_leaves += pruned.orders_evaluated;
    all_leaves += exhaustive.orders_evaluated;
    EXPECT_EQ(exhaustive.orders_evaluated, factorial(n));
    EXPECT_LE(pruned.orders_evaluated, factorial(n));
    // The exhaustive search flies each order in one run, the pruned one chase by chase from
    // stored states: their integration steps differ, so distances agree to the integration's
    // global error (measured ≤ 6e-8 m at 1e-9 of the arena per step), not to the last bit;
    // and where two orders tie that closely, either may be reported.
    const bool close = std::abs(pruned.outcome.distance - exhaustive.outcome.distance) <= 1e-6 ||
                       pruned.outcome.distance == exhaustive.outcome.distance;
    const bool same = pruned.outcome.escapes == exhaustive.outcome.escapes && close &&
                      (pruned.order == exhaustive.order ||
                       std::abs(run_order(game, state, pruned.order, true).outcome.distance -
                                exhaustive.outcome.distance) <= 1e-6);
    // A vehicle's chase decides between facing x* and first clearing its turning circle with
    // a hysteresis margin μ (docs/model.md §7): where x* sits on that decision's edge, the two
    // searches' different steps may decide it differently, and the capture moves by O(μ).
    // Seen once in 130 states, under clang only; allowed as such (same order, same escapes,
    // within 3μ), in at most one state in fifty.
    const bool flipped = !same && turn_radius > 0.0 && pruned.order == exhaustive.order &&
                         pruned.outcome.escapes == exhaustive.outcome.escapes &&
                         std::abs(pruned.outcome.distance - exhaustive.outcome.distance) <=
                             3.0 * OneOnOneChase::kClearance * turn_radius;
    if (flipped) {
      ++decision_flips;
      continue;
    }
    if (!same && ++mismatches <= 10)
      ADD_FAILURE() << "n = " << n << ", state " << s << ": pruned " << fmt(pruned.outcome)
                    << " order " << fmt(pruned.order) << ", exhaustive " << fmt(exhaustive.outcome)
                    << " order " << fmt(exhaustive.order) << "; " << describe_state(sc);
    ASSERT_EQ(pruned.order.size(), static_cast<std::size_t>(n));
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(mismatches, 0);
  EXPECT_LE(decision_flips, std::max(1, states / 50));
  EXPECT_GT(with_escape, 0) << "no state with an escaping evader";
  EXPECT_GT(with_radius, 0);
  std::printf(
      "[ value    ] n = %d: %d states (%d with an evader able to escape), leaves %zu "
      "pruned vs %zu exhaustive, %.2f s\n",
      n, states, with_escape, pruned_leaves, all_leaves, seconds);
}

TEST(ValuePrunedSearch, EqualsExhaustiveTwoEvaders) {
  check_pruned_equals_exhaustive(0x2e2ULL, 2, 200, 0.0);
}
TEST(ValuePrunedSearch, EqualsExhaustiveThreeEvaders) {
  check_pruned_equals_exhaustive(0x3e3ULL, 3, 150, 0.0);
}
TEST(ValuePrunedSearch, EqualsExhaustiveFourEvaders) {
  check_pruned_equals_exhaustive(0x4e4ULL, 4, 50, 0.0);
}
TEST(ValuePrunedSearch, EqualsExhaustiveFiveEvaders) {
  check_pruned_equals_exhaustive(0x5e5ULL, 5, 12, 0.0);
}

// With a Dubins pursuer the order search is the same search over the vehicle's chases, and its
// bound (each evader caught no farther out than its one-on-one value: Isaacs' guarantee against
// any pursuer path) stays admissible: the pruned search still equals every order flown.
TEST(ValuePrunedSearch, EqualsExhaustiveWithATurnRadius) {
  check_pruned_equals_exhaustive(0xd2ULL, 2, 80, 0.0, 0.4);
  check_pruned_equals_exhaustive(0xd3ULL, 3, 40, 0.0, 0.25);
  check_pruned_equals_exhaustive(0xd4ULL, 4, 10, 0.0, 0.6);
}

// As ρ → 0 the vehicle's V converges to the point pursuer's, to first order in ρ (each turn
// the point makes on the spot costs the vehicle at most a half circle, πρ/vP): from ρ = 1e-4 to
// 1e-5 of the arena side the gap shrinks tenfold, and at 1e-4 it is within the 0.5 %
// wherever V is at least a tenth of the arena and k > 1.05 (measured: up to 11ρ absolute, near
// k = 1 where V is most sensitive to a delay). Games of two and three evaders.
TEST(ValueTurnRadius, VanishingTurnRadiusGivesThePointPursuersValue) {
  std::mt19937_64 rng(0xd0ULL);
  int compared = 0;
  for (int s = 0; s < 60; ++s) {
    Scenario sc = random_scenario(rng, 2 + s % 2);
    const GameConstants point_game(sc);
    const ValueResult point = state_value(point_game, GameState::initial(sc, point_game));
    sc.pursuer.heading = std::uniform_real_distribution<double>(-3.14, 3.14)(rng);
    const auto vehicle_value = [&](double rho) {
      sc.pursuer.turn_radius = rho;
      const GameConstants game(sc);
      return state_value(game, GameState::initial(sc, game)).outcome;
    };
    const double rho = 1e-4 * sc.arena.scale();
    const Outcome coarse = vehicle_value(rho), fine = vehicle_value(0.1 * rho);
    SCOPED_TRACE("state " + std::to_string(s) + ": " + describe_state(sc));
    ASSERT_EQ(coarse.escapes, point.outcome.escapes);
    ASSERT_EQ(fine.escapes, point.outcome.escapes);
    if (!std::isfinite(point.outcome.distance)) continue;
    const double gap = std::abs(coarse.distance - point.outcome.distance);
    const double fine_gap = std::abs(fine.distance - point.outcome.distance);
    EXPECT_LE(fine_gap, 0.15 * gap + 1e-7) << "gaps " << fmt(gap) << ", " << fmt(fine_gap);
    EXPECT_LE(gap, 20.0 * rho);
    // (At k = 1 a delay costs most: one state of V = 0.70 m is 0.7 % off, at 10ρ.)
    if (point.outcome.distance >= 0.1 * sc.arena.scale() && sc.speed_ratio() > 1.05) {
      EXPECT_LE(gap, 0.005 * point.outcome.distance);
    }
    ++compared;
  }
  EXPECT_GT(compared, 30);
}

TEST(ValuePrunedSearch, MirrorSymmetricStatesTieToTheSmallestOrder) {
  // Evaders mirrored about y = 2.5 (dyadic coordinates, so the mirror image is exact) with the
  // pursuer on the axis: orders of mirror evaders tie or nearly so. Pruning must not cut a tie,
  // and the lexicographically smallest of equal orders is reported.
  const std::vector<std::vector<Vec2>> layouts{
      {{0.0, 1.25}, {0.0, 3.75}},
      {{0.0, 0.5}, {0.0, 4.5}},
      {{1.0, 0.0}, {1.0, 5.0}},
      {{0.0, 1.0}, {0.0, 4.0}, {0.0, 2.5}},
      {{0.0, 2.5}, {0.5, 0.0}, {0.5, 5.0}},
      {{0.0, 0.75}, {0.0, 4.25}, {1.5, 0.0}, {1.5, 5.0}},
  };
  int ties = 0;
  for (const auto& layout : layouts)
    for (double k : {1.0, 1.25, 1.5, 2.0})
      for (double r : {0.0, 0.25}) {
        Scenario sc = default_scenario();
        sc.pursuer.position = {3.5, 2.5};
        sc.pursuer.speed = k;
        sc.pursuer.capture_radius = r;
        sc.evaders.positions = layout;
        const GameConstants game(sc);
        const GameState state = GameState::initial(sc, game);
        const ValueResult pruned = state_value(game, state);
        const ValueResult exhaustive = state_value_exhaustive(game, state);
        SCOPED_TRACE(describe_state(sc));
        EXPECT_EQ(pruned.outcome.escapes, exhaustive.outcome.escapes);
        if (std::isfinite(exhaustive.outcome.distance)) {
          EXPECT_NEAR(pruned.outcome.distance, exhaustive.outcome.distance, 1e-6);
        }
        // Replaying the reported order gives the reported outcome.
        const OrderRun best = run_order(game, state, exhaustive.order);
        EXPECT_EQ(best.outcome.escapes, exhaustive.outcome.escapes);
        if (std::isfinite(best.outcome.distance)) {
          EXPECT_NEAR(best.outcome.distance, exhaustive.outcome.distance, 1e-6);
        }
        // Every order simulated on its own, as the searches simulate it (fast-forward, an
        // evader that can escape settled at once), that ties the reported outcome is
        // lexicographically larger; none is better.
        std::vector<int> free(layout.size());
        for (std::size_t i = 0; i < free.size(); ++i) free[i] = static_cast<int>(i);
        do {
          const OrderRun other =
              run_order(game, state, free, /*fast_forward=*/true, /*settle_escapes=*/true);
          const bool tied =
              other.outcome.escapes == exhaustive.outcome.escapes &&
              (other.outcome.distance == exhaustive.outcome.distance ||
               std::abs(other.outcome.distance - exhaustive.outcome.distance) <= 1e-9);
          EXPECT_TRUE(tied || !other.outcome.better_than(exhaustive.outcome))
              << fmt(other.order) << " gives " << fmt(other.outcome);
          // Exact ties go to the lexicographically smallest order; near ties either way.
          if (other.outcome == exhaustive.outcome && other.order != exhaustive.order) {
            ++ties;
            EXPECT_LT(exhaustive.order, other.order) << "tie with " << fmt(other.order);
          }
        } while (std::next_permutation(free.begin(), free.end()));
      }
  std::printf("[ value    ] symmetric layouts: %d exactly tied alternative orders\n", ties);
}

TEST(ValuePrunedSearch, ThresholdedSearchAgrees) {
  std::mt19937_64 rng(0x7e7ULL);
  for (int s = 0; s < 20; ++s) {
    const Scenario sc = random_scenario(rng, 3);
    const GameConstants game(sc);
    const GameState state = GameState::initial(sc, game);
    const ValueResult v = state_value(game, state);
    SCOPED_TRACE(describe_state(sc) + ", V = " + fmt(v.outcome));
    // Not strictly better than itself.
    EXPECT_FALSE(state_value_above(game, state, v.outcome).has_value());
    // Strictly better than a worse threshold: the very same result.
    const Outcome worse =
        v.outcome.escapes < 3 ? Outcome{v.outcome.escapes + 1, 10.0} : Outcome{4, kInf};
    const auto above = state_value_above(game, state, worse);
    ASSERT_TRUE(above.has_value());
    EXPECT_EQ(above->outcome, v.outcome);
    EXPECT_EQ(above->order, v.order);
    if (std::isfinite(v.outcome.distance)) {
      const auto slightly =
          state_value_above(game, state, {v.outcome.escapes, v.outcome.distance - 1e-3});
      ASSERT_TRUE(slightly.has_value());
      EXPECT_EQ(slightly->order, v.order);
      EXPECT_FALSE(state_value_above(game, state, {v.outcome.escapes, v.outcome.distance + 1e-3})
                       .has_value());
    }
    if (v.outcome.escapes > 0) {
      EXPECT_FALSE(state_value_above(game, state, {v.outcome.escapes - 1, -kInf}).has_value());
    }
  }
}

// ----- One evader: the closed form ---------------------------------------------------------

TEST(ValueOneEvader, EqualsSpseValue) {
  std::mt19937_64 rng(0x1e1ULL);
  int caught = 0, escaped = 0, closed_form = 0;
  for (int s = 0; s < 300; ++s) {
    const Scenario sc = random_scenario(rng, 1);
    const GameConstants game(sc);
    const GameState state = GameState::initial(sc, game);
    const Vec2 p = sc.pursuer.position, e = sc.evaders.positions[0];
    const ValueResult v = state_value(game, state);
    SCOPED_TRACE(describe_state(sc));
    EXPECT_EQ(v.order, std::vector<int>{0});
    const std::optional<double> spse = spse_value(game.one_on_one(0), p, e);
    if (spse) {
      ++caught;
      EXPECT_EQ(v.outcome.escapes, 0);
      EXPECT_NEAR(v.outcome.distance, *spse, 1e-6);
    } else {
      ++escaped;
      EXPECT_EQ(v.outcome.escapes, 1);
      EXPECT_EQ(v.outcome.distance, kInf);
    }
    // Independent closed form for r = 0, k > 1 (docs/model.md §3): Apollonius circle c, R.
    const double k = game.one_on_one(0).k;
    if (sc.pursuer.capture_radius == 0.0 && k > 1.01) {
      const Vec2 c = (k * k * e - p) / (k * k - 1.0);
      const double R = k * (e - p).norm() / (k * k - 1.0);
      const Vec2 d = sc.safe_house.center;
      const double dc = (d - c).norm();
      if (dc < R - 1e-9) {  // d itself is inside D: the evader escapes
        EXPECT_EQ(v.outcome.escapes, 1);
        ++closed_form;
      } else if (dc > R + sc.safe_house.radius + 1e-9) {  // D and the safe disk are apart
        const Vec2 x = c + R * (d - c) / dc;
        if (sc.arena.contains(x, -1e-9)) {
          EXPECT_EQ(v.outcome.escapes, 0);
          EXPECT_NEAR(v.outcome.distance, dc - R - sc.safe_house.radius, 1e-6);
          ++closed_form;
        }
      }
    }
  }
  EXPECT_GT(caught, 50);
  EXPECT_GT(escaped, 20);
  EXPECT_GT(closed_form, 30);
}

// ----- Two evaders: the better of the two orders ---------------------------------------------

TEST(ValueTwoEvaders, IsTheBetterOfBothOrdersSimulatedSeparately) {
  std::mt19937_64 rng(0x2e22ULL);
  int decided = 0, escapes_differ = 0;
  for (int s = 0; s < 300; ++s) {
    const Scenario sc = random_scenario(rng, 2);
    const GameConstants game(sc);
    const GameState state = GameState::initial(sc, game);
    const ValueResult v = state_value(game, state);
    const OrderRun a = run_order(game, state, {0, 1});
    const OrderRun b = run_order(game, state, {1, 0});
    const OrderRun& best = b.outcome.better_than(a.outcome) ? b : a;
    SCOPED_TRACE(describe_state(sc) + ": [0,1] gives " + fmt(a.outcome) + ", [1,0] gives " +
                 fmt(b.outcome) + ", V = " + fmt(v.outcome) + " order " + fmt(v.order));
    EXPECT_EQ(v.outcome.escapes, best.outcome.escapes);
    if (std::isfinite(best.outcome.distance)) {
      EXPECT_NEAR(v.outcome.distance, best.outcome.distance, 1e-6);
    } else {
      EXPECT_EQ(v.outcome.distance, kInf);
    }
    escapes_differ += a.outcome.escapes != b.outcome.escapes;
    const bool clear = a.outcome.escapes != b.outcome.escapes ||
                       std::abs(a.outcome.distance - b.outcome.distance) > 1e-6;
    if (clear) {
      ++decided;
      EXPECT_EQ(v.order, best.order);
    }
  }
  EXPECT_GT(decided, 100);
  EXPECT_GT(escapes_differ, 5);
  std::printf(
      "[ value    ] two evaders: 300 states, %d with one order strictly better, %d where "
      "the orders differ in escapes\n",
      decided, escapes_differ);
}

// ----- Ranking -------------------------------------------------------------------------------

TEST(ValueRanking, FewerEscapesBeatLargerDistance) {
  EXPECT_TRUE((Outcome{0, 0.01}.better_than(Outcome{1, 4.0})));
  EXPECT_FALSE((Outcome{1, 4.0}.better_than(Outcome{0, 0.01})));
  EXPECT_TRUE((Outcome{0, 0.01}.better_than(Outcome{1, kInf})));
  EXPECT_TRUE((Outcome{1, 0.5}.better_than(Outcome{2, kInf})));
  EXPECT_TRUE((Outcome{1, 0.6}.better_than(Outcome{1, 0.5})));
  EXPECT_FALSE((Outcome{1, 0.5}.better_than(Outcome{1, 0.5})));
  EXPECT_FALSE((Outcome{0, -0.2}.better_than(Outcome{0, 0.1})));
}

TEST(ValueRanking, ValuePrefersTheOrderWithFewerEscapes) {
  // Search two-evader states where one order catches both at a small JP while the other
  // catches one far out but lets the second escape: V must choose the first.
  std::mt19937_64 rng(0xfe5ULL);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int found = 0;
  for (int s = 0; s < 3000 && found < 8; ++s) {
    Scenario sc = default_scenario();
    sc.pursuer.speed = 1.2 + 0.8 * u(rng);
    sc.pursuer.capture_radius = u(rng) < 0.5 ? 0.0 : 0.3 * u(rng);
    sc.pursuer.position = {2.5 + 2.5 * u(rng), 5.0 * u(rng)};
    sc.evaders.positions = {{0.0, 5.0 * u(rng)}, {2.0 + 1.5 * u(rng), 5.0 * u(rng)}};
    bool ok = true;
    for (const Vec2& e : sc.evaders.positions)
      ok = ok && (e - sc.safe_house.center).norm() > sc.safe_house.radius &&
           (e - sc.pursuer.position).norm() > sc.pursuer.capture_radius + 1e-3;
    if (!ok) continue;
    const GameConstants game(sc);
    const GameState state = GameState::initial(sc, game);
    const OrderRun a = run_order(game, state, {0, 1});
    const OrderRun b = run_order(game, state, {1, 0});
    const OrderRun* fewer = nullptr;
    const OrderRun* farther = nullptr;
    if (a.outcome.escapes < b.outcome.escapes && a.outcome.distance < b.outcome.distance - 1e-3) {
      fewer = &a;
      farther = &b;
    } else if (b.outcome.escapes < a.outcome.escapes &&
               b.outcome.distance < a.outcome.distance - 1e-3) {
      fewer = &b;
      farther = &a;
    }
    if (!fewer || !std::isfinite(farther->outcome.distance)) continue;
    ++found;
    const ValueResult v = state_value(game, state);
    EXPECT_EQ(v.outcome.escapes, fewer->outcome.escapes) << describe_state(sc);
    EXPECT_NEAR(v.outcome.distance, fewer->outcome.distance, 1e-6) << describe_state(sc);
    EXPECT_EQ(v.order, fewer->order) << describe_state(sc);
    EXPECT_TRUE(fewer->outcome.better_than(farther->outcome));
  }
  EXPECT_GE(found, 3) << "setup: too few states where the two orders trade escapes for distance";
}

}  // namespace
}  // namespace sentinel

namespace sentinel {
namespace {

// Beyond exhaustive_free_limit V is an anytime search (greedy, insertion repair, limited
// discrepancy), exact or not: whatever it reports must be what its order achieves, replayed
// from scratch by the policy (a leaf that left an evader unchased would claim an outcome no
// order has).
TEST(ValueAnytime, ReportedOrderReplaysToTheReportedValue) {
  std::mt19937_64 rng(0x5eedULL);
  int inexact = 0, repaired = 0;
  for (int n = 0; n < 12; ++n) {
    const Scenario sc = random_scenario(rng, 8 + n % 5);
    const GameConstants game(sc);
    const GameState state = GameState::initial(sc, game);
    SCOPED_TRACE(describe_state(sc));
    for (const bool robust : {false, true}) {
      ValueOptions options;
      options.robust_only = robust;
      const ValueResult v = state_value(game, state, options);
      inexact += !v.exact;
      repaired += v.orders_evaluated > 1;
      const OrderRun replay =
          run_order(game, state, v.order, /*fast_forward=*/true, /*settle_escapes=*/true);
      const int n_evaders = static_cast<int>(sc.evader_count());
      // (A robust search ranks an order that grazes below any game: n + 1 more escapes.)
      const int escapes =
          v.outcome.escapes > n_evaders ? v.outcome.escapes - n_evaders - 1 : v.outcome.escapes;
      EXPECT_EQ(replay.outcome.escapes, escapes) << "order " << fmt(v.order);
      if (std::isfinite(replay.outcome.distance) || std::isfinite(v.outcome.distance)) {
        EXPECT_NEAR(replay.outcome.distance, v.outcome.distance, 1e-6) << "order " << fmt(v.order);
      }
      EXPECT_EQ(replay.order, v.order);
    }
  }
  EXPECT_GT(repaired, 0);
  std::printf("[ value    ] anytime: 12 states x 2 searches, %d not proven optimal\n", inexact);
}

TEST(ValueAnytime, ClaimsProvenOnlyWhenItIsTheExhaustiveOptimum) {
  // Beyond 7 free evaders the search is anytime: `exact` ("proven best of all orders") may be
  // claimed only when every order was covered. The oracle is the same branch and bound with
  // its exhaustive limit raised past the state's evaders, which searches every order.
  std::mt19937_64 rng(0xe8a7ULL);
  int claimed = 0, unclaimed = 0, greedy_loses = 0;
  for (int n = 0; n < 24; ++n) {
    const Scenario sc = random_scenario(rng, 8 + n % 2);
    const GameConstants game(sc);
    const GameState state = GameState::initial(sc, game);
    SCOPED_TRACE(describe_state(sc));
    const ValueResult anytime = state_value(game, state);
    ValueOptions everything;
    everything.exhaustive_free_limit = 9;
    const ValueResult best = state_value(game, state, everything);
    ASSERT_TRUE(best.exact);
    // The first order the search completes (nearest first): a claim made after it alone
    // would be false wherever it is not the best.
    ValueOptions first_only;
    first_only.anytime_work = 1;
    greedy_loses += best.outcome.better_than(state_value(game, state, first_only).outcome);
    // Never better than every order; proven only when it is the best.
    EXPECT_FALSE(anytime.outcome.better_than(best.outcome));
    if (anytime.exact) {
      ++claimed;
      EXPECT_EQ(anytime.outcome.escapes, best.outcome.escapes);
      if (std::isfinite(best.outcome.distance)) {
        EXPECT_NEAR(anytime.outcome.distance, best.outcome.distance, 1e-9);
      }
    } else {
      ++unclaimed;
    }
  }
  std::printf("[ value    ] anytime vs every order: %d proven, %d not\n", claimed, unclaimed);
  EXPECT_GT(claimed, 0) << "no state was proven: the claim is never exercised";
  // The guard that keeps the test meaningful: states where stopping early would be wrong.
  EXPECT_GE(greedy_loses, 3) << "the first order is best almost everywhere: a false claim "
                                "would go unseen";
}

}  // namespace
}  // namespace sentinel
