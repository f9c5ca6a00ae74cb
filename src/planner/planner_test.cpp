// The tree planner against its invariants and against independent replays.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "sentinel/error.hpp"
#include "sentinel/evader_model.hpp"
#include "sentinel/io.hpp"
#include "sentinel/planner.hpp"

namespace sentinel {
namespace {

/// A random but fair scenario: evaders on the entry boundary, the pursuer in the right half.
Scenario random_scenario(std::mt19937_64& rng, int evaders, double capture_radius = 0.0) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Scenario sc = default_scenario();
  sc.pursuer.position = {2.5 + 2.0 * u(rng), 0.5 + 4.0 * u(rng)};
  sc.pursuer.speed = 1.3 + 0.7 * u(rng);
  sc.pursuer.capture_radius = capture_radius;
  sc.evaders.positions.clear();
  while (static_cast<int>(sc.evaders.positions.size()) < evaders) {
    const double s = u(rng) * 10.0;  // along left edge (0..5), then top/bottom left halves
    Vec2 e = s < 5.0 ? Vec2(0.0, s) : s < 7.5 ? Vec2(s - 5.0, 5.0) : Vec2(s - 7.5, 0.0);
    if ((e - sc.pursuer.position).norm() > capture_radius + 0.1) sc.evaders.positions.push_back(e);
  }
  return sc;
}

void expect_states_equal(const GameState& a, const GameState& b, double tolerance) {
  ASSERT_EQ(a.evaders.size(), b.evaders.size());
  EXPECT_NEAR(a.time, b.time, tolerance);
  EXPECT_NEAR((a.pursuer - b.pursuer).norm(), 0.0, tolerance);
  for (std::size_t i = 0; i < a.evaders.size(); ++i) {
    EXPECT_EQ(a.evaders[i].status, b.evaders[i].status) << "evader " << i;
    EXPECT_NEAR((a.evaders[i].position - b.evaders[i].position).norm(), 0.0, tolerance);
  }
}

struct TreeCase {
  int evaders;
  std::size_t nodes;
  RewireRule rule;
};

class TreeInvariants : public ::testing::TestWithParam<TreeCase> {};

TEST_P(TreeInvariants, HoldOnRandomScenarios) {
  const TreeCase c = GetParam();
  std::mt19937_64 rng(100 + c.evaders);
  for (int trial = 0; trial < 3; ++trial) {
    const Scenario sc = random_scenario(rng, c.evaders, trial == 2 ? 0.2 : 0.0);
    PlannerSettings settings;
    settings.max_nodes = c.nodes;
    settings.seed = 7 + trial;
    settings.rewire_rule = c.rule;
    TreePlanner planner(sc, settings);
    planner.setup();
    planner.solve(StopCondition::from(settings));
    planner.refresh_all();  // rewires leave subtrees stale until used
    const auto& nodes = planner.nodes();
    const Game& game = planner.game();
    ASSERT_GE(nodes.size(), c.nodes);

    // One root; every other node's parent exists, lists it as a child, and the parent chain
    // reaches the root without a cycle.
    int roots = 0;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (nodes[i].parent < 0) {
        ++roots;
        continue;
      }
      const auto& siblings = nodes[nodes[i].parent].children;
      EXPECT_EQ(std::count(siblings.begin(), siblings.end(), static_cast<int>(i)), 1);
      std::set<int> seen;
      int n = static_cast<int>(i);
      while (n >= 0) {
        ASSERT_TRUE(seen.insert(n).second) << "cycle through node " << i;
        n = nodes[n].parent;
      }
      EXPECT_TRUE(seen.count(0)) << "node " << i << " does not reach the root";
    }
    EXPECT_EQ(roots, 1);
    std::size_t child_links = 0;
    for (const auto& n : nodes) child_links += n.children.size();
    EXPECT_EQ(child_links, nodes.size() - 1);

    // Stored states are those obtained by re-steering from the root, stored values are V of
    // the stored state, stored capture sets are those of the state.
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const std::vector<int> path = planner.path_to(static_cast<int>(i));
      GameState state = nodes[0].state;
      for (std::size_t j = 1; j < path.size(); ++j) state = planner.steer(state, nodes[path[j]]);
      expect_states_equal(nodes[i].state, state, 1e-9);
      const ValueResult v = state_value(game, nodes[i].state);
      EXPECT_EQ(v.outcome, nodes[i].value.outcome) << "node " << i;
      EXPECT_EQ(v.order, nodes[i].value.order) << "node " << i;
      EXPECT_EQ(nodes[i].captured, nodes[i].state.captured_mask());
      EXPECT_EQ(nodes[i].escaped, nodes[i].state.escaped_mask());
    }
    // Only nodes of one capture set were rewired to each other.
    for (const auto& r : planner.rewires()) {
      EXPECT_EQ(r.node_captured, r.parent_captured);
      EXPECT_EQ(r.node_escaped, r.parent_escaped);
    }
    // The best node is the best of the tree.
    for (const auto& n : nodes)
      EXPECT_FALSE(n.value.outcome.better_than(nodes[planner.best_node()].value.outcome));
  }
}

INSTANTIATE_TEST_SUITE_P(Planner, TreeInvariants,
                         ::testing::Values(TreeCase{2, 150, RewireRule::subtree},
                                           TreeCase{3, 150, RewireRule::subtree},
                                           TreeCase{5, 80, RewireRule::subtree},
                                           TreeCase{2, 150, RewireRule::node},
                                           TreeCase{3, 100, RewireRule::node}),
                         [](const auto& info) {
                           return std::to_string(info.param.evaders) + "evaders_" +
                                  (info.param.rule == RewireRule::node ? "node" : "subtree") +
                                  "_rule";
                         });

TEST(Planner, PlanReplaysToTheSameOutcome) {
  std::mt19937_64 rng(5);
  for (int evaders : {1, 2, 3, 4}) {
    const Scenario sc = random_scenario(rng, evaders, evaders == 3 ? 0.3 : 0.0);
    PlannerSettings settings;
    settings.max_nodes = 120;
    const Plan p = plan(sc, settings);
    // Replay the JSON as an outsider would: its scenario, waypoints and order only.
    const nlohmann::json j = plan_to_json(sc, p, false);
    const Scenario replay_scenario = parse_scenario(j["scenario"].dump());
    std::vector<Vec2> waypoints;
    for (const auto& w : j["waypoints"])
      waypoints.push_back({w[0].get<double>(), w[1].get<double>()});
    const GameReport replay = play(replay_scenario, waypoints, j["order"].get<std::vector<int>>());
    EXPECT_EQ(replay.value.escapes, j["value"]["escapes"].get<int>());
    if (j["value"]["distance"].is_number()) {
      EXPECT_NEAR(replay.value.distance, j["value"]["distance"].get<double>(), 1e-6);
    }
    ASSERT_EQ(replay.captures.size(), j["captures"].size());
    for (std::size_t k = 0; k < replay.captures.size(); ++k) {
      EXPECT_EQ(replay.captures[k].evader, j["captures"][k]["evader"].get<int>());
      EXPECT_NEAR(replay.captures[k].time, j["captures"][k]["time"].get<double>(), 1e-6);
      EXPECT_NEAR(replay.captures[k].distance, j["captures"][k]["distance"].get<double>(), 1e-6);
    }
    EXPECT_EQ(replay.escapes, j["escapes"].get<std::vector<int>>());
    // And the reported value is the best node's V, up to the planner's integration tolerance
    // (1e-7 of the arena per step, against 1e-9 for the replay).
    EXPECT_EQ(p.report.value.escapes, p.tree[p.best_node].value.outcome.escapes);
    if (std::isfinite(p.report.value.distance)) {
      EXPECT_NEAR(p.report.value.distance, p.tree[p.best_node].value.outcome.distance, 2e-5);
    }
  }
}

TEST(Planner, BestValueNeverDecreases) {
  std::mt19937_64 rng(11);
  for (int evaders : {2, 3}) {
    const Scenario sc = random_scenario(rng, evaders);
    PlannerSettings settings;
    settings.max_nodes = 300;
    std::vector<PlannerProgress> seen;
    const Plan p = plan(sc, settings, [&](const PlannerProgress& pr) { seen.push_back(pr); });
    ASSERT_GE(seen.size(), 1u);
    for (std::size_t k = 1; k < seen.size(); ++k) {
      EXPECT_FALSE(seen[k - 1].best.better_than(seen[k].best))
          << "at " << seen[k].nodes << " nodes";
      EXPECT_GE(seen[k].nodes, seen[k - 1].nodes);
    }
    // The summary holds the replayed value; the tree's estimate agrees to its tolerance.
    EXPECT_EQ(seen.back().best.escapes, p.summary.best.escapes);
    if (std::isfinite(p.summary.best.distance)) {
      EXPECT_NEAR(seen.back().best.distance, p.summary.best.distance, 2e-5);
    }
  }
}

TEST(Planner, NeverWorseThanTheRootPolicy) {
  std::mt19937_64 rng(21);
  for (int trial = 0; trial < 6; ++trial) {
    const Scenario sc = random_scenario(rng, 2 + trial % 3, trial % 2 ? 0.25 : 0.0);
    const Game game(sc);
    const ValueResult root = state_value(game, GameState::initial(sc, game));
    PlannerSettings settings;
    settings.max_nodes = 100;
    const Plan p = plan(sc, settings);
    // (V and the replay integrate the same game with different steps: 1e-6 m of slack.)
    EXPECT_LE(p.report.value.escapes, root.outcome.escapes);
    if (p.report.value.escapes == root.outcome.escapes) {
      EXPECT_GE(p.report.value.distance, root.outcome.distance - 1e-6);
    }
  }
}

nlohmann::json without_timing(nlohmann::json j) {
  j["stats"].erase("seconds");
  for (auto& p : j["progress"]) p.erase("seconds");
  return j;
}

TEST(Planner, SameSeedSameJsonOtherSeedOtherTree) {
  std::mt19937_64 rng(3);
  const Scenario sc = random_scenario(rng, 3);
  PlannerSettings settings;
  settings.max_nodes = 150;
  const auto a = without_timing(plan_to_json(sc, plan(sc, settings), true));
  const auto b = without_timing(plan_to_json(sc, plan(sc, settings), true));
  EXPECT_EQ(a.dump(), b.dump());
  settings.seed = 2;
  const auto c = without_timing(plan_to_json(sc, plan(sc, settings), true));
  EXPECT_NE(a["tree"].dump(), c["tree"].dump());
}

TEST(Planner, KdTreeAndLinearScanGrowTheSameTree) {
  // The planner's neighbour search injected both ways: the k-d tree must change nothing.
  std::mt19937_64 rng(17);
  const Scenario sc = random_scenario(rng, 3);
  PlannerSettings settings;
  settings.max_nodes = 200;
  TreePlanner fast(sc, settings, make_kd_tree_neighbors());
  TreePlanner slow(sc, settings, make_linear_neighbors());
  for (TreePlanner* p : {&fast, &slow}) {
    p->setup();
    p->solve(StopCondition::from(settings));
  }
  ASSERT_GE(fast.nodes().size(), 200u);
  ASSERT_EQ(fast.nodes().size(), slow.nodes().size());
  for (std::size_t i = 0; i < fast.nodes().size(); ++i) {
    EXPECT_EQ(fast.nodes()[i].parent, slow.nodes()[i].parent) << "node " << i;
    EXPECT_EQ(fast.nodes()[i].state.pursuer, slow.nodes()[i].state.pursuer) << "node " << i;
  }
  EXPECT_EQ(fast.best_node(), slow.best_node());
}

TEST(Planner, SingleEvaderPlanHasTheSpseValue) {
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 5; ++trial) {
    const Scenario sc = random_scenario(rng, 1, trial % 2 ? 0.3 : 0.0);
    const Game game(sc);
    const auto spse = spse_value(game, sc.pursuer.position, sc.evaders.positions[0]);
    ASSERT_TRUE(spse.has_value());
    PlannerSettings settings;
    settings.max_nodes = 60;
    const Plan p = plan(sc, settings);
    EXPECT_EQ(p.report.value.escapes, 0);
    EXPECT_NEAR(p.report.value.distance, *spse, 1e-6);
  }
}

TEST(Planner, ThreeEvadersGrowOneSubtreePerFirstCapture) {
  std::mt19937_64 rng(9);
  const Scenario sc = random_scenario(rng, 3, 0.3);
  PlannerSettings settings;
  settings.max_nodes = 200;
  TreePlanner planner(sc, settings);
  planner.setup();
  planner.solve(StopCondition::from(settings));
  std::set<std::uint64_t> sets;
  std::size_t spawns = 0;
  for (const auto& n : planner.nodes()) {
    sets.insert(n.captured);
    if (n.kind == TreePlanner::EdgeKind::chase) {
      ++spawns;
      // The chased evader is captured (the open-loop flight may catch another on the way).
      EXPECT_TRUE(n.captured >> n.chase_evader & 1);
      EXPECT_GT(std::popcount(n.captured), std::popcount(planner.nodes()[n.parent].captured));
    }
  }
  EXPECT_GE(sets.size(), 4u);  // none captured, and each of the three first captures
  EXPECT_GE(spawns, 3u);
}

TEST(Planner, StopsAtNodeCountOrTimeWhicheverFirst) {
  const Scenario sc = default_scenario();
  PlannerSettings settings;
  settings.max_nodes = 50;
  EXPECT_GE(plan(sc, settings).summary.nodes, 50u);
  EXPECT_EQ(plan(sc, settings).summary.termination, PlannerSummary::Termination::node_limit);
  settings.max_nodes = 0;
  settings.time_budget = 0.05;
  const Plan timed = plan(sc, settings);
  // The budget covers the whole call: the tree stops early enough for the final replay.
  EXPECT_EQ(timed.summary.termination, PlannerSummary::Termination::time_budget);
  EXPECT_GT(timed.summary.nodes, 1u);
  const StopCondition either = StopCondition::nodes(10) || StopCondition::seconds(100.0);
  EXPECT_TRUE(either.reached(10, 0.0));
  EXPECT_TRUE(either.reached(3, 100.0));
  EXPECT_FALSE(either.reached(9, 99.0));
}

TEST(Planner, SnapshotsAreThePlanAtEachCount) {
  const Scenario sc = default_scenario();
  PlannerSettings settings;
  settings.max_nodes = 120;
  const Plan full = plan(sc, settings, {}, {40, 80});
  ASSERT_EQ(full.snapshots.size(), 2u);
  settings.max_nodes = 40;
  const Plan at40 = plan(sc, settings);
  EXPECT_EQ(full.snapshots[0].tree.size(), at40.tree.size());
  EXPECT_EQ(full.snapshots[0].report.value, at40.report.value);
}

TEST(PlannerSettings, BadSettingsNameTheField) {
  auto message_of = [](PlannerSettings s) {
    try {
      s.validate();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  PlannerSettings s;
  s.max_nodes = 0;
  EXPECT_NE(message_of(s).find("max_nodes"), std::string::npos);
  s = {};
  s.time_budget = -1.0;
  EXPECT_NE(message_of(s).find("time_budget"), std::string::npos);
  s = {};
  s.gamma = std::nan("");
  EXPECT_NE(message_of(s).find("gamma"), std::string::npos);
  s = {};
  s.choose_type_epsilon = 0.0;
  EXPECT_NE(message_of(s).find("epsilon"), std::string::npos);
  s = {};
  s.min_spacing = -0.1;
  EXPECT_NE(message_of(s).find("min_spacing"), std::string::npos);
  EXPECT_EQ(message_of(PlannerSettings{}), "accepted");
}

}  // namespace
}  // namespace sentinel
