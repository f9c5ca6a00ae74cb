// A speed per evader (docs/model.md §1: `evaders.speeds`, k_i = vP / vE_i) across the layers:
// the reader and the writer of scenarios, the validator's messages, equal speeds against the
// common speed bit for bit, each evader's own speed in the flown trajectory, the value against
// trying every order, relabelling and rescaling the game, and the planner against the flown
// replay of its own JSON. The independent reference simulator's agreement on such plans is in
// src/simulation/continuous_time_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "failure_messages.hpp"
#include "planner/tree_planner_inspector.hpp"
#include "sentinel/error.hpp"
#include "sentinel/flight.hpp"
#include "sentinel/io.hpp"
#include "sentinel/planner.hpp"
#include "sentinel/scenario.hpp"
#include "sentinel/simulation.hpp"
#include "sentinel/value.hpp"
#include "simulation/simulation_test_support.hpp"

namespace sentinel {
// Named, not anonymous: unit tests are compiled in unity batches.
namespace evader_speeds_test {

using test_support::fmt;

std::string describe(const Scenario& sc) {
  std::string s = simulation_test::describe(sc) + ", speeds";
  for (const double v : sc.evaders.speeds) s += " " + fmt(v);
  return s;
}

/// A random game of the thesis arena with `n` evaders on the entry boundary, each of its own
/// speed: k_i = vP / vE_i ∈ [1, 3] (exactly 1 for one evader in five), r ∈ {0, 0.2}.
Scenario random_game(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double r = u(rng) < 0.5 ? 0.0 : 0.2;
  Scenario sc = simulation_test::thesis_scenario({2.5 + 2.5 * u(rng), 5.0 * u(rng)}, {}, 1.5, r);
  while (static_cast<int>(sc.evaders.positions.size()) < n) {
    const double s = 10.0 * u(rng);
    const Vec2 e = s < 5.0 ? Vec2(0.0, s) : s < 7.5 ? Vec2(s - 5.0, 5.0) : Vec2(s - 7.5, 0.0);
    if ((e - sc.pursuer.position).norm() <= r + 0.1) continue;
    sc.evaders.positions.push_back(e);
    const double k = u(rng) < 0.2 ? 1.0 : 1.0 + 2.0 * u(rng);
    sc.evaders.speeds.push_back(sc.pursuer.speed / k);
  }
  sc.evaders.speed = sc.evaders.max_speed();  // as the reader sets it
  validate(sc);
  return sc;
}

/// A plan's JSON without what two runs of one game may differ in: its scenario (a list of
/// equal speeds or one speed) and the wall-clock seconds.
nlohmann::json comparable(nlohmann::json doc) {
  doc.erase("scenario");
  doc["stats"].erase("seconds");
  for (nlohmann::json& p : doc["progress"]) p.erase("seconds");
  return doc;
}

// ----- Reading and writing ----------------------------------------------------------------

const char* const kThreeSpeeds = R"(
arena: {width: 5.0, height: 5.0}
safe_house: {center: [5.0, 2.5], radius: 1.25}
pursuer: {position: [3.5, 2.5], speed: 1.5}
evaders:
  speeds: [0.5, 0.75, 1.2]
  positions: [[0.0, 4.0], [0.0, 2.5], [0.0, 0.8]]
)";

TEST(EvaderSpeedsInput, ReadWrittenAndReadAgainUnchanged) {
  const Scenario sc = parse_scenario(kThreeSpeeds);
  EXPECT_EQ(sc.evaders.speeds, (std::vector<double>{0.5, 0.75, 1.2}));
  EXPECT_EQ(sc.evaders.speed_of(0), 0.5);
  EXPECT_EQ(sc.evaders.speed_of(2), 1.2);
  EXPECT_EQ(sc.evaders.max_speed(), 1.2);
  EXPECT_EQ(sc.speed_ratio(0), 3.0);
  EXPECT_EQ(sc.speed_ratio(), 1.5 / 1.2);  // the fastest evader's: the map's k
  const nlohmann::json written = scenario_to_json(sc);
  EXPECT_FALSE(written["evaders"].contains("speed")) << written;
  EXPECT_EQ(written["evaders"]["speeds"], nlohmann::json::parse("[0.5, 0.75, 1.2]"));
  const Scenario again = parse_scenario(written.dump());
  EXPECT_EQ(again.evaders.speeds, sc.evaders.speeds);
  EXPECT_EQ(scenario_to_json(again), written);
  // A common speed is written as one.
  const nlohmann::json common = scenario_to_json(default_scenario());
  EXPECT_FALSE(common["evaders"].contains("speeds")) << common;
  EXPECT_TRUE(parse_scenario(common.dump()).evaders.speeds.empty());
}

/// The InputError that parsing `yaml` raises (fails the test when there is none).
InputError parse_error(const std::string& yaml) {
  try {
    parse_scenario(yaml);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << yaml;
  return InputError("(none)", "", "");
}

std::string with_evaders(const std::string& evaders) {
  return "arena: {width: 5.0, height: 5.0}\n"
         "safe_house: {center: [5.0, 2.5], radius: 1.25}\n"
         "pursuer: {position: [3.5, 2.5], speed: 1.5}\n"
         "evaders: " +
         evaders + "\n";
}

TEST(EvaderSpeedsInput, ExactlyOneOfSpeedAndSpeeds) {
  const InputError both =
      parse_error(with_evaders("{speed: 1.0, speeds: [1.0], positions: [[0, 1]]}"));
  EXPECT_EQ(both.field(), "evaders.speed");
  EXPECT_NE(std::string(both.what()).find("not both"), std::string::npos) << both.what();
  const InputError neither = parse_error(with_evaders("{positions: [[0, 1]]}"));
  EXPECT_EQ(neither.field(), "evaders.speed");
  EXPECT_EQ(neither.value(), "missing");
}

TEST(EvaderSpeedsInput, BadSpeedsAreRefusedByName) {
  struct Case {
    std::string evaders, field, rule_part;
  };
  const std::vector<Case> cases = {
      {"{speeds: [], positions: [[0, 1]]}", "evaders.speeds", "one per evader"},
      {"{speeds: 1.0, positions: [[0, 1]]}", "evaders.speeds", "list of speeds"},
      {"{speeds: [1.0], positions: [[0, 1], [0, 2]]}", "evaders.speeds", "one speed per evader"},
      {"{speeds: [1.0, 1.0, 1.0], positions: [[0, 1], [0, 2]]}", "evaders.speeds",
       "one speed per evader"},
      {"{speeds: [1.0, -0.5], positions: [[0, 1], [0, 2]]}", "evaders.speeds[1]", ""},
      {"{speeds: [1.0, 0], positions: [[0, 1], [0, 2]]}", "evaders.speeds[1]", ""},
      {"{speeds: [1.0, fast], positions: [[0, 1], [0, 2]]}", "evaders.speeds[1]", ""},
      {"{speeds: [1.0, .nan], positions: [[0, 1], [0, 2]]}", "evaders.speeds[1]", ""},
      // k_i < 1 for the third evader only: the message names that evader's ratio.
      {"{speeds: [1.0, 1.5, 1.6], positions: [[0, 1], [0, 2], [0, 3]]}",
       "pursuer.speed / evaders.speeds[2]", "k must be >= 1"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.evaders);
    const InputError e = parse_error(with_evaders(c.evaders));
    EXPECT_EQ(e.field(), c.field) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.rule_part), std::string::npos) << e.what();
  }
}

// ----- Equal speeds are the common speed ------------------------------------------------

TEST(EvaderSpeeds, EqualSpeedsGiveTheCommonSpeedsResultsBitForBit) {
  std::mt19937_64 rng(0x5eed5ULL);
  for (int s = 0; s < 12; ++s) {
    Scenario each = random_game(rng, 2 + s % 3);
    const double v = each.evaders.speeds[0];
    std::fill(each.evaders.speeds.begin(), each.evaders.speeds.end(), v);
    each.evaders.speed = v;
    Scenario common = each;
    common.evaders.speeds.clear();
    SCOPED_TRACE(describe(each));
    const GameConstants game_each(each), game_common(common);
    const ValueResult v_each = state_value(game_each, GameState::initial(each, game_each));
    const ValueResult v_common = state_value(game_common, GameState::initial(common, game_common));
    EXPECT_EQ(v_each.outcome.escapes, v_common.outcome.escapes);
    EXPECT_EQ(v_each.outcome.distance, v_common.outcome.distance);
    EXPECT_EQ(v_each.order, v_common.order);
    PlannerSettings settings;
    settings.max_nodes = 60;
    settings.seed = static_cast<std::uint64_t>(s) + 1;
    const nlohmann::json a = comparable(plan_to_json(each, plan(each, settings)));
    const nlohmann::json b = comparable(plan_to_json(common, plan(common, settings)));
    EXPECT_TRUE(a == b) << "the plans differ: " << nlohmann::json::diff(a, b).dump();
  }
}

// ----- Each evader at its own speed -------------------------------------------------------

TEST(EvaderSpeeds, EachEvaderRunsAtItsOwnSpeedUntilItIsOut) {
  std::mt19937_64 rng(0x5eed6ULL);
  int distinct = 0;
  for (int s = 0; s < 10; ++s) {
    const Scenario sc = random_game(rng, 3);
    SCOPED_TRACE(describe(sc));
    std::vector<int> order(3);
    std::iota(order.begin(), order.end(), 0);
    const Flight flight = fly(sc, PursuerPath(std::vector<Vec2>{}, order));
    const Trajectory& tr = flight.trajectory;
    ASSERT_GE(tr.t.size(), 2u);
    for (std::size_t i = 0; i < 3; ++i) {
      const EvaderState& ev = flight.final_state.evaders[i];
      const double end = ev.status == EvaderStatus::free ? tr.t.back() : ev.event_time;
      const double v = sc.evaders.speeds[i];
      double length = 0.0;
      for (std::size_t j = 1; j < tr.t.size() && tr.t[j] <= end; ++j) {
        const double chord = (tr.evaders[i][j] - tr.evaders[i][j - 1]).norm();
        // Never faster than its own speed (a chord is at most the arc).
        ASSERT_LE(chord, v * (tr.t[j] - tr.t[j - 1]) * (1.0 + 1e-9) + 1e-12)
            << "evader " << i << " at t = " << fmt(tr.t[j]);
        length += chord;
      }
      // Isaacs' evader runs at full speed while it is in the game (docs/model.md §3); the
      // chords of its curved path fall short of the arc by far less than this.
      EXPECT_NEAR(length, v * end, 1e-3 * v * end + 1e-9) << "evader " << i;
    }
    distinct += sc.evaders.speeds[0] != sc.evaders.speeds[1];
  }
  EXPECT_GT(distinct, 5);
}

// ----- The value: every order tried; invariances ------------------------------------------

TEST(EvaderSpeeds, ValueEqualsTryingEveryOrder) {
  std::mt19937_64 rng(0x5eed7ULL);
  int escapes = 0;
  for (int s = 0; s < 40; ++s) {
    const Scenario sc = random_game(rng, 2 + s % 3);
    SCOPED_TRACE(describe(sc));
    const GameConstants game(sc);
    const GameState state = GameState::initial(sc, game);
    const ValueResult pruned = state_value(game, state);
    const ValueResult exhaustive = state_value_exhaustive(game, state);
    EXPECT_EQ(pruned.outcome.escapes, exhaustive.outcome.escapes);
    // The two fly orders in different pieces (chase by chase, or whole): their integration
    // steps differ, so distances agree to the integration's error (value_test.cpp).
    if (std::isfinite(exhaustive.outcome.distance)) {
      EXPECT_NEAR(pruned.outcome.distance, exhaustive.outcome.distance, 1e-6);
    } else {
      EXPECT_EQ(pruned.outcome.distance, exhaustive.outcome.distance);
    }
    escapes += exhaustive.outcome.escapes > 0;
  }
  EXPECT_GT(escapes, 3) << "no game where an evader can escape";
}

TEST(EvaderSpeeds, RelabellingEvadersWithTheirSpeedsRelabelsTheValue) {
  std::mt19937_64 rng(0x5eed8ULL);
  int other_games = 0;
  for (int s = 0; s < 20; ++s) {
    const Scenario sc = random_game(rng, 3);
    // Evader i of `turned` is evader perm[i] of `sc`, with its speed.
    const std::vector<int> perm = {2, 0, 1};
    Scenario turned = sc;
    for (std::size_t i = 0; i < 3; ++i) {
      turned.evaders.positions[i] = sc.evaders.positions[perm[i]];
      turned.evaders.speeds[i] = sc.evaders.speeds[perm[i]];
    }
    SCOPED_TRACE(describe(sc));
    const GameConstants game(sc), game_turned(turned);
    const ValueResult v = state_value_exhaustive(game, GameState::initial(sc, game));
    const ValueResult w =
        state_value_exhaustive(game_turned, GameState::initial(turned, game_turned));
    EXPECT_EQ(v.outcome.escapes, w.outcome.escapes);
    if (std::isfinite(v.outcome.distance)) {
      EXPECT_NEAR(v.outcome.distance, w.outcome.distance, 1e-9);
    }
    // Speeds that stay with their slots, not their evaders, make another game: so that this
    // test can tell a speed read by the wrong index, it must differ in most cases.
    Scenario mixed = turned;
    mixed.evaders.speeds = sc.evaders.speeds;
    const GameConstants game_mixed(mixed);
    const ValueResult m = state_value_exhaustive(game_mixed, GameState::initial(mixed, game_mixed));
    other_games += m.outcome.escapes != v.outcome.escapes ||
                   std::abs(m.outcome.distance - v.outcome.distance) > 1e-6;
  }
  EXPECT_GT(other_games, 10);
}

TEST(EvaderSpeeds, TheSameGameInOtherUnitsHasTheSameDistances) {
  std::mt19937_64 rng(0x5eed9ULL);
  for (int s = 0; s < 10; ++s) {
    const Scenario sc = random_game(rng, 3);
    // Lengths × 40, speeds × 0.25: times × 160 (docs/model.md §1 has no absolute scale).
    const Scenario big = simulation_test::in_other_units(sc, 40.0, 0.25);
    SCOPED_TRACE(describe(sc));
    for (std::size_t i = 0; i < 3; ++i)
      ASSERT_EQ(big.evaders.speeds[i], 0.25 * sc.evaders.speeds[i]);
    const GameConstants game(sc), game_big(big);
    const ValueResult v = state_value(game, GameState::initial(sc, game));
    const ValueResult w = state_value(game_big, GameState::initial(big, game_big));
    EXPECT_EQ(v.outcome.escapes, w.outcome.escapes);
    EXPECT_EQ(v.order, w.order);
    if (std::isfinite(v.outcome.distance)) {
      EXPECT_NEAR(40.0 * v.outcome.distance, w.outcome.distance, 40.0 * 1e-6);
    }
  }
}

// ----- The planner ------------------------------------------------------------------------

TEST(EvaderSpeeds, APlanReplaysFromItsJsonToItsValueAndIsNoWorseThanV) {
  std::mt19937_64 rng(0x5eedaULL);
  for (int s = 0; s < 8; ++s) {
    const Scenario sc = random_game(rng, 3 + s % 2);
    SCOPED_TRACE(describe(sc));
    PlannerSettings settings;
    settings.max_nodes = 80;
    settings.seed = static_cast<std::uint64_t>(s) + 7;
    const Plan p = plan(sc, settings);
    const nlohmann::json doc = plan_to_json(sc, p);
    // The JSON carries the speeds, and flying its waypoints in its own scenario gives its value.
    const Scenario read = parse_scenario(doc.at("scenario").dump(), "plan JSON");
    ASSERT_EQ(read.evaders.speeds, sc.evaders.speeds);
    std::vector<Vec2> waypoints;
    for (const auto& w : doc.at("waypoints")) waypoints.emplace_back(w.at(0), w.at(1));
    const Flight replay =
        fly(read, PursuerPath(waypoints, doc.at("order").get<std::vector<int>>()));
    EXPECT_EQ(replay.value.escapes, p.result.flight.value.escapes);
    EXPECT_EQ(replay.value.distance, p.result.flight.value.distance);
    // The root's V is a plan the tree holds (the policy from the start): never worse.
    const GameConstants game(sc);
    const ValueResult v = state_value(game, GameState::initial(sc, game));
    Outcome v_less = v.outcome;
    v_less.distance -= 1e-6;  // the integration's error between the two flights
    EXPECT_FALSE(v_less.better_than(p.result.flight.value))
        << "V " << v.outcome.escapes << " escapes, " << fmt(v.outcome.distance) << "; plan "
        << p.result.flight.value.escapes << ", " << fmt(p.result.flight.value.distance);
  }
}

// The planner skips V where a node's upper bound (each free evader's one-on-one value, with
// that evader's own k) cannot beat the best: a bound from another evader's speed would be too
// low for a slower evader and skip winners. Every node's bound must be at least the exact
// value of its state, found by trying every order.
TEST(EvaderSpeeds, EveryTreeNodesBoundIsAtLeastTheExactValueOfItsState) {
  std::mt19937_64 rng(0x5eedbULL);
  int nodes_checked = 0;
  for (int s = 0; s < 6; ++s) {
    const Scenario sc = random_game(rng, 3);
    SCOPED_TRACE(describe(sc));
    PlannerSettings settings;
    settings.max_nodes = 40;
    settings.seed = static_cast<std::uint64_t>(s) + 3;
    TreePlanner planner(sc, settings);
    planner.setup();
    planner.solve(settings.limits());
    TreePlannerInspector inspector(planner);
    inspector.refresh_all();
    const GameConstants& game = inspector.game();
    for (const TreePlannerInspector::Node& node : inspector.nodes()) {
      const ValueResult exact = state_value_exhaustive(game, node.state);
      ++nodes_checked;
      EXPECT_FALSE(exact.outcome.better_than(node.bound))
          << "V = " << exact.outcome.escapes << " escapes, " << fmt(exact.outcome.distance)
          << " above the bound " << node.bound.escapes << ", " << fmt(node.bound.distance);
    }
  }
  EXPECT_GT(nodes_checked, 150);
}

}  // namespace evader_speeds_test
}  // namespace sentinel
