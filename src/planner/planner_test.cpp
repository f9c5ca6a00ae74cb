// The tree planner against its invariants, against independent replays, and against brute
// force for what each step of the algorithm optimises.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <unordered_map>

#include "sentinel/error.hpp"
#include "sentinel/flight.hpp"
#include "sentinel/io.hpp"
#include "sentinel/planner.hpp"
#include "sentinel/result_json.hpp"
#include "sentinel/simulation.hpp"
#include "tree_planner_inspector.hpp"

namespace sentinel {
namespace {

Effort effort(std::size_t nodes, double seconds) {
  Effort e;
  e.iterations = nodes;
  e.seconds = seconds;
  return e;
}
PlanOptions with_tree() {
  PlanOptions options;
  options.keep_tree = true;
  return options;
}
PlanOptions with_progress(ProgressCallback progress) {
  PlanOptions options;
  options.progress = std::move(progress);
  return options;
}
PlanOptions snapshots_at(std::vector<std::size_t> nodes) {
  PlanOptions options;
  options.snapshot_nodes = std::move(nodes);
  return options;
}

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

/// A state reached through a knife-edge capture: the continuous game may not have that
/// capture, so the planner ranks it below any game (docs/planner.md).
bool has_knife_edge(const GameConstants& game, const GameState& state) {
  const double tie = game.capture_radius + 2.0 * robust_capture_depth(game);
  for (const EvaderState& e : state.evaders) {
    if (e.status == EvaderStatus::captured && e.knife_edge) return true;
    if (e.status == EvaderStatus::free && (e.position - state.pursuer).norm() <= tie) return true;
  }
  return false;
}

/// V as the planner computes it: orders that rest on a knife-edge capture in the policy rank
/// below any game (ValueOptions::robust_only).
ValueResult planner_value(const GameConstants& game, const GameState& state) {
  ValueOptions options;
  options.robust_only = true;
  return state_value(game, state, options);
}

/// What the planner ranks a state by: V at the planner's own integration tolerance (pass
/// `TreePlannerInspector(planner).game()`), and worse than any game for a knife-edge state.
Outcome worth(const GameConstants& game, const GameState& state) {
  if (has_knife_edge(game, state))
    return {static_cast<int>(state.evaders.size()) + 1, -std::numeric_limits<double>::infinity()};
  return planner_value(game, state).outcome;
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
    planner.solve(settings.limits());
    TreePlannerInspector(planner).refresh_all();  // rewires leave subtrees stale until used
    const auto& nodes = TreePlannerInspector(planner).nodes();
    const GameConstants& game = TreePlannerInspector(planner).game();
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
    // the stored state (at the planner's tolerance), stored capture sets are those of the state.
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const std::vector<int> path = TreePlannerInspector(planner).path_to(static_cast<int>(i));
      GameState state = nodes[0].state;
      for (std::size_t j = 1; j < path.size(); ++j)
        state = TreePlannerInspector(planner).steer(state, nodes[path[j]]);
      expect_states_equal(nodes[i].state, state, 1e-9);
      if (has_knife_edge(game, nodes[i].state)) {  // (worse than any game instead, and no order)
        EXPECT_EQ(worth(game, nodes[i].state), nodes[i].value.outcome) << "node " << i;
      } else {
        const ValueResult v = planner_value(game, nodes[i].state);
        EXPECT_EQ(v.outcome, nodes[i].value.outcome) << "node " << i;
        EXPECT_EQ(v.order, nodes[i].value.order) << "node " << i;
      }
      EXPECT_EQ(nodes[i].captured, nodes[i].state.captured_set());
      EXPECT_EQ(nodes[i].escaped, nodes[i].state.escaped_set());
    }
    // Only nodes of one capture set were rewired to each other (and some were: a loop over no
    // rewires would pass whatever the planner did).
    EXPECT_GE(TreePlannerInspector(planner).rewires().size(), 1u) << "trial " << trial;
    for (const auto& r : TreePlannerInspector(planner).rewires()) {
      EXPECT_EQ(r.node_captured, r.parent_captured);
      EXPECT_EQ(r.node_escaped, r.parent_escaped);
    }
    // The best node is the best of the tree.
    for (const auto& n : nodes)
      EXPECT_FALSE(n.value.outcome.better_than(
          nodes[TreePlannerInspector(planner).best_node()].value.outcome));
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
    const Plan p = plan(sc, settings, with_tree());
    // Replay the JSON as an outsider would: its scenario, waypoints and order only.
    const nlohmann::json j = plan_to_json(sc, p);
    const Scenario replay_scenario = parse_scenario(j["scenario"].dump());
    std::vector<Vec2> waypoints;
    for (const auto& w : j["waypoints"])
      waypoints.push_back({w[0].get<double>(), w[1].get<double>()});
    const Flight replay =
        fly(replay_scenario, PursuerPath(waypoints, j["order"].get<std::vector<int>>()));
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
    std::vector<int> escaped;
    for (const auto& e : j["escape_events"]) escaped.push_back(e["evader"].get<int>());
    EXPECT_EQ(replay.escaped(), escaped);
    // And the reported value is the best node's V, up to the planner's integration tolerance
    // (1e-7 of the arena per step, against 1e-9 for the replay).
    EXPECT_EQ(p.result.flight.value.escapes, p.tree->nodes[p.tree->best].value.escapes);
    if (std::isfinite(p.result.flight.value.distance)) {
      EXPECT_NEAR(p.result.flight.value.distance, p.tree->nodes[p.tree->best].value.distance, 2e-5);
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
    const Plan p =
        plan(sc, settings, with_progress([&](const PlannerProgress& pr) { seen.push_back(pr); }));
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
  const auto a = without_timing(plan_to_json(sc, plan(sc, settings, with_tree())));
  const auto b = without_timing(plan_to_json(sc, plan(sc, settings, with_tree())));
  EXPECT_EQ(a.dump(), b.dump());
  settings.seed = 2;
  const auto c = without_timing(plan_to_json(sc, plan(sc, settings, with_tree())));
  EXPECT_NE(a["tree"].dump(), c["tree"].dump());
}

// Connect steers its candidates in fixed batches on the worker threads (docs/planner.md):
// the plan, the tree and the work counted must be the same bit for bit for any thread
// count, with and without capture subtrees.
TEST(Planner, ThreadCountChangesNothing) {
  // Heavy and numerical: the Release pass checks it; the sanitizer pass (looking for memory
  // errors, which the lighter tests of the same code find as well) leaves it out.
  if (SENTINEL_TEST_SCALE > 1) GTEST_SKIP() << "run by the Release pass";

  struct Case {
    int evaders;
    double capture_radius;
    std::uint64_t seed;
  };
  int checked = 0;
  for (const Case& c : {Case{2, 0.0, 5}, Case{3, 0.3, 6}, Case{4, 0.2, 7}, Case{3, 0.0, 8}}) {
    std::mt19937_64 rng(c.seed);
    const Scenario sc = random_scenario(rng, c.evaders, c.capture_radius);
    PlannerSettings settings;
    settings.max_nodes = 300;
    settings.threads = 1;
    const Plan one = plan(sc, settings, with_tree());
    const auto reference = without_timing(plan_to_json(sc, one));
    for (const std::size_t threads : {2, 4}) {
      settings.threads = threads;
      auto other = without_timing(plan_to_json(sc, plan(sc, settings, with_tree())));
      other["settings"]["threads"] = 1;  // the one field that may differ
      EXPECT_EQ(reference.dump(), other.dump())
          << c.evaders << " evaders, r = " << c.capture_radius << ", seed " << c.seed << ": "
          << threads << " threads differ from one";
      ++checked;
    }
    // The comparison covers the parallel path only if Connect had batches to split.
    EXPECT_GT(one.summary.value_evaluations, one.summary.nodes);
  }
  EXPECT_EQ(checked, 8);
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
    p->solve(settings.limits());
  }
  ASSERT_GE(TreePlannerInspector(fast).nodes().size(), 200u);
  ASSERT_EQ(TreePlannerInspector(fast).nodes().size(), TreePlannerInspector(slow).nodes().size());
  for (std::size_t i = 0; i < TreePlannerInspector(fast).nodes().size(); ++i) {
    EXPECT_EQ(TreePlannerInspector(fast).nodes()[i].parent,
              TreePlannerInspector(slow).nodes()[i].parent)
        << "node " << i;
    EXPECT_EQ(TreePlannerInspector(fast).nodes()[i].state.pursuer,
              TreePlannerInspector(slow).nodes()[i].state.pursuer)
        << "node " << i;
  }
  EXPECT_EQ(TreePlannerInspector(fast).best_node(), TreePlannerInspector(slow).best_node());
}

TEST(Planner, ThreeEvadersGrowOneSubtreePerFirstCapture) {
  std::mt19937_64 rng(9);
  const Scenario sc = random_scenario(rng, 3, 0.3);
  PlannerSettings settings;
  settings.max_nodes = 200;
  TreePlanner planner(sc, settings);
  planner.setup();
  // Thesis algorithm 6: the setup spawns one chase child of the root for each evader that a
  // chase edge can capture robustly from the start, each opening its own first-capture set.
  const GameState start = TreePlannerInspector(planner).nodes()[0].state;
  std::set<int> chaseable;
  for (int i = 0; i < static_cast<int>(start.evaders.size()); ++i)
    if (chase_waypoint(TreePlannerInspector(planner).game(), start, i)) chaseable.insert(i);
  ASSERT_GE(chaseable.size(), 2u);  // (else the scenario tests little)
  ASSERT_EQ(TreePlannerInspector(planner).nodes().size(), 1 + chaseable.size());
  std::set<int> spawned;
  for (std::size_t k = 1; k < TreePlannerInspector(planner).nodes().size(); ++k) {
    const TreePlannerInspector::Node& n = TreePlannerInspector(planner).nodes()[k];
    EXPECT_EQ(n.kind, PlanTree::EdgeKind::spawn);
    EXPECT_EQ(n.parent, 0);
    spawned.insert(n.chase_evader);
  }
  EXPECT_EQ(spawned, chaseable);
  const std::size_t setup_size = TreePlannerInspector(planner).nodes().size();

  planner.solve(settings.limits());
  std::set<std::vector<int>> sets;
  std::size_t later_spawns = 0;
  for (const auto& n : TreePlannerInspector(planner).nodes()) {
    sets.insert(n.captured.indices());
    if (n.kind == PlanTree::EdgeKind::spawn) {
      later_spawns += n.added >= setup_size;
      // The chased evader is captured (the open-loop flight may catch another on the way).
      EXPECT_TRUE(n.captured.contains(static_cast<std::size_t>(n.chase_evader)));
      EXPECT_GT(n.captured.size(), TreePlannerInspector(planner).nodes()[n.parent].captured.size());
    }
  }
  EXPECT_GE(sets.size(), 1 + chaseable.size());  // none captured, and each first capture
  // SpawnNode follows every Connect of a node with three free evaders, not only the setup. The
  // count is a floor: a rewired chase node becomes a move (measured: 20 of the 81 spawns of
  // this run are still chase edges at the end).
  EXPECT_GE(later_spawns, 10u);
}

TEST(Planner, StopsAtNodeCountOrTimeWhicheverFirst) {
  const Scenario sc = default_scenario();
  PlannerSettings settings;
  settings.max_nodes = 50;
  EXPECT_EQ(plan(sc, settings).summary.nodes, 50u);
  EXPECT_EQ(plan(sc, settings).summary.termination, Termination::node_limit);
  settings.max_nodes = 0;
  settings.time_budget = 0.05;
  const Plan timed = plan(sc, settings);
  // The budget covers the whole call: the tree stops early enough for the final replay.
  EXPECT_EQ(timed.summary.termination, Termination::time_budget);
  EXPECT_GT(timed.summary.nodes, 1u);
  // Each report marked improved is one (under a budget the setup and the main run both
  // report their start: the second, a repeat, was reported as an improvement too).
  std::vector<PlannerProgress> improvements;
  (void)plan(sc, settings, with_progress([&](const PlannerProgress& p) {
               if (p.improved) improvements.push_back(p);
             }));
  ASSERT_FALSE(improvements.empty());
  for (std::size_t k = 1; k < improvements.size(); ++k)
    EXPECT_TRUE(improvements[k].best.better_than(improvements[k - 1].best)) << k;
  const StopCondition either = StopCondition::nodes(10) || StopCondition::seconds(100.0);
  EXPECT_TRUE(either.reached(effort(10, 0.0)));
  EXPECT_TRUE(either.reached(effort(3, 100.0)));
  EXPECT_FALSE(either.reached(effort(9, 99.0)));
}

TEST(Planner, SpawnedNodesCountTowardTheNodeLimit) {
  // With three or more free evaders a sample may bring a spawned (capture) node along; the
  // limit is the tree's size all the same, whatever the count and however the tree grows.
  std::mt19937_64 rng(29);
  for (int evaders : {3, 4, 5}) {
    const Scenario sc = random_scenario(rng, evaders, 0.2);  // r > 0: spawning is on
    for (std::size_t limit : {2u, 3u, 5u, 37u, 200u, 201u}) {
      PlannerSettings settings;
      settings.max_nodes = limit;
      const Plan p = plan(sc, settings, with_tree());
      EXPECT_EQ(p.summary.nodes, limit) << evaders << " evaders, limit " << limit;
      EXPECT_EQ(p.tree->nodes.size(), limit) << evaders << " evaders, limit " << limit;
    }
  }
}

TEST(Planner, SnapshotsAreThePlanAtEachCount) {
  const Scenario sc = default_scenario();
  PlannerSettings settings;
  settings.max_nodes = 120;
  const Plan full = plan(sc, settings, snapshots_at({40, 80}));
  ASSERT_EQ(full.snapshots.size(), 2u);
  settings.max_nodes = 40;
  const Plan at40 = plan(sc, settings, with_tree());
  EXPECT_EQ(full.snapshots[0].tree->nodes.size(), at40.tree->nodes.size());
  EXPECT_EQ(full.snapshots[0].result.flight.value, at40.result.flight.value);
}

TEST(Planner, SnapshotsReadBackAreNamedByTheirPath) {
  const Scenario sc = default_scenario();
  PlannerSettings settings;
  settings.max_nodes = 60;
  nlohmann::json j = plan_to_json(sc, plan(sc, settings, snapshots_at({20, 40})));
  const PlanRecord read = read_plan_record(JsonField::root(j, "", "the test"), {});
  ASSERT_EQ(read.snapshots.size(), 2u);
  EXPECT_EQ(read.snapshots[1].nodes, std::optional<std::size_t>(40));
  ASSERT_TRUE(read.snapshots[1].tree);
  EXPECT_EQ(read.snapshots[1].tree->nodes.size(), 40u);
  // Each snapshot is a plan of its own format (docs/json.md); one without it is named whole.
  j["snapshots"][1].erase("format");
  try {
    read_plan_record(JsonField::root(j, "", "the test"), {});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "snapshots[1]") << e.what();
  }
}

// What each step of the algorithm optimises, checked against brute force: the tree is grown
// one iteration at a time and every decision compared with what a snapshot taken just before
// it says the decision should have been.

/// The worth of `node` recomputed from the root: its path re-steered edge by edge, without the
/// tree's stored states or values.
Outcome worth_by_replay(const TreePlanner& planner, int node) {
  const std::vector<int> path = TreePlannerInspector(planner).path_to(node);
  GameState state = TreePlannerInspector(planner).nodes()[0].state;
  for (std::size_t j = 1; j < path.size(); ++j)
    state =
        TreePlannerInspector(planner).steer(state, TreePlannerInspector(planner).nodes()[path[j]]);
  return worth(TreePlannerInspector(planner).game(), state);
}

std::string text(const Outcome& o) {
  std::ostringstream s;
  s.precision(17);
  s << "{escapes " << o.escapes << ", distance " << o.distance << "}";
  return s.str();
}

/// `a` is at least as good as `b`, allowing `tolerance` metres of capture distance.
bool at_least(const Outcome& a, const Outcome& b, double tolerance) {
  if (a.escapes != b.escapes) return a.escapes < b.escapes;
  return a.distance >= b.distance - tolerance;
}

bool near(const Outcome& a, const Outcome& b, double tolerance) {
  return a.escapes == b.escapes &&
         (a.distance == b.distance || std::abs(a.distance - b.distance) <= tolerance);
}

using Nodes = std::vector<TreePlannerInspector::Node>;

/// `node` and every node below it.
std::vector<int> subtree_of(const Nodes& nodes, int node) {
  std::vector<int> out, stack{node};
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    out.push_back(n);
    stack.insert(stack.end(), nodes[n].children.begin(), nodes[n].children.end());
  }
  return out;
}

/// `node` is `top` or below it.
bool in_subtree(const Nodes& nodes, int top, int node) {
  for (int n = node; n >= 0; n = nodes[n].parent)
    if (n == top) return true;
  return false;
}

/// One iteration of the planner seen from outside: the tree just before it, and where its
/// records start.
struct Step {
  Nodes before;                  ///< refreshed: every state re-steered, every value known
  double near_radius = 0.0;      ///< the Connect and Rewire radius at the size of `before`
  std::size_t first_rewire = 0;  ///< the iteration's first record in rewires()
  int added() const { return static_cast<int>(before.size()); }  ///< the Connect node
};

/// Grows `planner` from its setup to `nodes` nodes one iteration at a time (a solve to one node
/// more runs exactly one: a sample, its spawn if any, and their rewires) and calls `check`
/// after each, until it returns false. refresh_all() before each iteration re-steers the nodes
/// that rewires left stale, as the planner would when it next used them, so that the snapshot
/// is the tree exactly.
template <class Check>
void step_by_step(TreePlanner& planner, std::size_t nodes, Check&& check) {
  planner.setup();
  Step step;
  while (TreePlannerInspector(planner).nodes().size() < nodes) {
    TreePlannerInspector(planner).refresh_all();
    step.before = TreePlannerInspector(planner).nodes();
    step.near_radius = TreePlannerInspector(planner).near_radius();
    step.first_rewire = TreePlannerInspector(planner).rewires().size();
    planner.solve(StopCondition::nodes(step.before.size() + 1));
    if (!check(step)) return;
  }
}

/// A scenario and how to rebuild it, for failure messages.
struct NamedScenario {
  std::string name;
  Scenario scenario;
};

NamedScenario builtin_case() {
  return {"default_scenario()", default_scenario()};
}

NamedScenario random_case(std::uint64_t seed, int evaders, double capture_radius) {
  std::mt19937_64 rng(seed);
  std::ostringstream name;
  name << "random_scenario(mt19937_64(" << seed << "), " << evaders << ", " << capture_radius
       << ")";
  return {name.str(), random_scenario(rng, evaders, capture_radius)};
}

TEST(Planner, EveryRewireImprovesWhatItsRuleCompares) {
  // Subtree rule (thesis §4.4.2, algorithm 8): a rewire is accepted when the best V in the
  // node's subtree improves, and its record's `before` is that subtree best as the iteration
  // found it. Node rule (§4.3.4): when the node's own V improves. Both checked against the
  // snapshot before each iteration, and `after` against the improved node's path re-steered
  // from the root after it.
  struct RewireCase {
    NamedScenario c;
    RewireRule rule;
    std::size_t nodes;
    std::size_t min_rewires;  ///< about half the number measured with these seeds
  };
  const std::vector<RewireCase> cases = {
      {builtin_case(), RewireRule::subtree, 250, 20},
      {random_case(41, 3, 0.2), RewireRule::subtree, 200, 40},
      {random_case(43, 2, 0.0), RewireRule::node, 200, 15},
  };
  for (const RewireCase& rc : cases) {
    PlannerSettings settings;
    settings.seed = 5;
    settings.rewire_rule = rc.rule;
    TreePlanner planner(rc.c.scenario, settings);
    std::size_t accepted = 0, references_checked = 0, results_checked = 0;
    step_by_step(planner, rc.nodes, [&](const Step& step) {
      TreePlannerInspector(planner).refresh_all();
      const Nodes& after = TreePlannerInspector(planner).nodes();
      const auto& records = TreePlannerInspector(planner).rewires();
      for (std::size_t k = step.first_rewire; k < records.size(); ++k) {
        const TreePlannerInspector::Rewire& r = records[k];
        ++accepted;
        std::ostringstream where;
        where << rc.c.name << ", seed " << settings.seed << ", "
              << (rc.rule == RewireRule::node ? "node" : "subtree") << " rule: iteration from "
              << step.before.size() << " nodes, rewire of node " << r.node << " from "
              << r.old_parent << " to " << r.new_parent << " (improved node " << r.improved_node
              << ")";
        SCOPED_TRACE(where.str());
        EXPECT_TRUE(r.after.better_than(r.before))
            << "after " << text(r.after) << ", before " << text(r.before);
        if (rc.rule == RewireRule::node) {
          EXPECT_EQ(r.improved_node, r.node);
        }

        // The reference, from the snapshot: it holds unless an earlier rewire of the same
        // iteration moved a node above or below this one.
        bool snapshot_current = true;
        for (std::size_t e = step.first_rewire; e < k; ++e)
          if (in_subtree(step.before, r.node, records[e].node) ||
              in_subtree(step.before, records[e].node, r.node))
            snapshot_current = false;
        Outcome reference;
        if (snapshot_current) {
          ++references_checked;
          EXPECT_EQ(r.old_parent, step.before[r.node].parent);
          const std::vector<int> below = subtree_of(step.before, r.node);
          reference = step.before[r.node].value.outcome;
          if (rc.rule == RewireRule::subtree)
            for (int n : below)
              if (step.before[n].value.outcome.better_than(reference))
                reference = step.before[n].value.outcome;
          EXPECT_EQ(r.before, reference)
              << "recorded " << text(r.before) << ", snapshot's " << text(reference);
          EXPECT_TRUE(std::find(below.begin(), below.end(), r.improved_node) != below.end());
        }
        // The improved value, in the tree after the iteration and by a replay of the path:
        // they hold unless a later rewire of the same iteration moved a node on that path.
        const std::vector<int> path = TreePlannerInspector(planner).path_to(r.improved_node);
        bool path_kept = true;
        for (std::size_t l = k + 1; l < records.size(); ++l)
          if (std::find(path.begin(), path.end(), records[l].node) != path.end()) path_kept = false;
        if (!path_kept) continue;
        ++results_checked;
        EXPECT_EQ(after[r.node].parent, r.new_parent);
        EXPECT_TRUE(near(after[r.improved_node].value.outcome, r.after, 1e-6))
            << "tree " << text(after[r.improved_node].value.outcome) << ", recorded "
            << text(r.after);
        const Outcome replayed = worth_by_replay(planner, r.improved_node);
        EXPECT_TRUE(near(replayed, r.after, 1e-6))
            << "replayed " << text(replayed) << ", recorded " << text(r.after);
        if (snapshot_current) {
          EXPECT_TRUE(replayed.better_than(reference))
              << "replayed " << text(replayed) << ", reference " << text(reference);
        }
      }
      return true;
    });
    // Rewires that never happen would pass every check above: they must be there.
    EXPECT_GE(accepted, rc.min_rewires) << rc.c.name;
    EXPECT_GE(references_checked, rc.min_rewires / 2) << rc.c.name;
    EXPECT_GE(results_checked, rc.min_rewires / 2) << rc.c.name;
  }
}

TEST(Planner, ConnectChoosesTheCandidateParentWithTheBestValue) {
  // Connect (docs/planner.md, step 2) against brute force: every candidate parent steered to
  // the sample and valued. With connect_candidates = 0 (the thesis) the chosen parent must be
  // the best of all candidates by V; with 8, at least as good as the best of the 8 that arrive
  // first (the planner steers later ones too when its bound lets it skip some).
  const std::vector<NamedScenario> cases = {
      builtin_case(),
      random_case(51, 3, 0.2),
      random_case(53, 2, 0.3),
  };
  for (const NamedScenario& c : cases) {
    for (const std::size_t limit : {std::size_t{0}, std::size_t{8}}) {
      PlannerSettings settings;
      settings.seed = 9;
      settings.connect_candidates = limit;
      TreePlanner planner(c.scenario, settings);
      std::size_t insertions = 0, not_nearest = 0;
      step_by_step(planner, 160, [&](const Step& step) {
        const Nodes& before = step.before;
        const TreePlannerInspector::Node& added =
            TreePlannerInspector(planner).nodes()[step.added()];
        const Vec2 q = added.target;
        std::ostringstream where;
        where << c.name << ", seed " << settings.seed << ", connect_candidates " << limit
              << ": node " << step.added() << " at [" << q.x() << ", " << q.y() << "]";
        SCOPED_TRACE(where.str());
        if (added.kind != PlanTree::EdgeKind::sample) {
          ADD_FAILURE() << "the iteration's first node is no move";
          return false;
        }
        // The candidates: every node within the near radius and the nearest node, except
        // those whose game is over (the root when none is left).
        std::vector<int> candidates;
        int nearest = 0;
        for (std::size_t i = 0; i < before.size(); ++i) {
          const double d2 = (before[i].state.pursuer - q).squaredNorm();
          if (d2 < (before[nearest].state.pursuer - q).squaredNorm()) nearest = static_cast<int>(i);
          if (d2 < step.near_radius * step.near_radius) candidates.push_back(static_cast<int>(i));
        }
        if (std::find(candidates.begin(), candidates.end(), nearest) == candidates.end())
          candidates.insert(std::lower_bound(candidates.begin(), candidates.end(), nearest),
                            nearest);
        std::erase_if(candidates, [&](int i) { return before[i].state.over(); });
        if (candidates.empty()) candidates.push_back(0);
        const int chosen = added.first_parent;
        if (std::find(candidates.begin(), candidates.end(), chosen) == candidates.end()) {
          ADD_FAILURE() << "parent " << chosen << " is no candidate";
          return false;
        }
        const auto arrival = [&](int i) {
          return before[i].state.time + (before[i].state.pursuer - q).norm() /
                                            TreePlannerInspector(planner).game().pursuer_speed;
        };
        std::stable_sort(candidates.begin(), candidates.end(),
                         [&](int a, int b) { return arrival(a) < arrival(b); });
        if (limit > 0 && candidates.size() > limit) candidates.resize(limit);

        TreePlannerInspector::Node edge;
        edge.kind = PlanTree::EdgeKind::sample;
        edge.target = q;
        const auto value_from = [&](int parent) {
          return worth(TreePlannerInspector(planner).game(),
                       TreePlannerInspector(planner).steer(before[parent].state, edge));
        };
        const Outcome chosen_value = value_from(chosen);
        EXPECT_TRUE(near(added.value.outcome, chosen_value, 1e-6))
            << "stored " << text(added.value.outcome) << ", recomputed " << text(chosen_value);
        int best = chosen;
        Outcome best_value = chosen_value;
        for (int i : candidates) {
          const Outcome v = value_from(i);
          if (v.better_than(best_value)) {
            best = i;
            best_value = v;
          }
        }
        EXPECT_TRUE(at_least(chosen_value, best_value, 1e-6))
            << "parent " << chosen << " gives " << text(chosen_value) << ", candidate " << best
            << " of " << candidates.size() << " gives " << text(best_value);
        ++insertions;
        not_nearest += chosen != nearest;
        return true;
      });
      // The check means something only if Connect had choices to make: most parents
      // (measured: 9 in 10) are not the nearest node.
      EXPECT_GE(insertions, 100u) << c.name << ", connect_candidates " << limit;
      EXPECT_GE(not_nearest, insertions / 2) << c.name << ", connect_candidates " << limit;
    }
  }
}

TEST(Planner, BoundPruningChangesNoTree) {
  // docs/planner.md "Bounded work per node": a candidate parent or a rewire is skipped
  // unsteered only when its admissible bound cannot beat what it must, so with every
  // candidate steered (connect_candidates = 0) the tree with the pruning is the tree without
  // it, node by node. large-radius.yaml is where skipping by a candidate's value instead
  // lost 2-6 % (issue 26).
  std::vector<NamedScenario> cases = {
      {"docs/scenarios/large-radius.yaml",
       load_scenario(std::string(SENTINEL_SOURCE_DIR) + "/docs/scenarios/large-radius.yaml")},
      random_case(61, 3, 0.3),
      random_case(62, 2, 0.4),
  };
  for (const NamedScenario& c : cases) {
    SCOPED_TRACE(c.name);
    PlannerSettings settings;
    settings.max_nodes = 250 / SENTINEL_TEST_SCALE;
    settings.connect_candidates = 0;
    settings.seed = 4;
    PlannerSettings everything = settings;
    everything.bound_pruning = false;
    TreePlanner pruned(c.scenario, settings), full(c.scenario, everything);
    for (TreePlanner* p : {&pruned, &full}) {
      p->setup();
      (void)p->solve(settings.limits());
    }
    const auto& a = TreePlannerInspector(pruned).nodes();
    const auto& b = TreePlannerInspector(full).nodes();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a[i].first_parent, b[i].first_parent) << "node " << i;
      EXPECT_EQ(a[i].parent, b[i].parent) << "node " << i;
    }
    EXPECT_EQ(pruned.result().flight.value, full.result().flight.value);
    EXPECT_GT(pruned.summary().bound_skips, 0u) << "nothing was pruned: the check is empty";
  }
}

TEST(Planner, ChooseTypeSpawnsInProportionToSubtreeSize) {
  // ChooseType (thesis eq. 4.4): each spawn captures evader i with probability proportional
  // to (nodes already in the capture set it would open or join + ε), among the evaders a chase
  // edge can capture robustly. The weights are rebuilt from the snapshot before each
  // iteration; the statistic is the sum over spawns of the probability the model gave the
  // evader actually chosen. Each term minus its conditional mean (Σ p²) is a martingale
  // increment, so under the model the sum stays within a few standard deviations of its
  // expectation whatever the history did to the weights. A small ε makes the model favour the
  // big capture sets strongly, and a uniform choice scores far below it.
  const std::vector<NamedScenario> cases = {
      random_case(70, 3, 0.25),
      random_case(63, 4, 0.25),
  };
  for (const NamedScenario& c : cases) {
    PlannerSettings settings;
    settings.seed = 11;
    settings.choose_type_epsilon = 0.05;
    TreePlanner planner(c.scenario, settings);
    std::size_t spawns = 0;
    double chosen = 0.0, expected = 0.0, variance = 0.0, uniform = 0.0;
    step_by_step(planner, 300, [&](const Step& step) {
      const Nodes& after = TreePlannerInspector(planner).nodes();
      const TreePlannerInspector::Node& added = after[step.added()];
      if (added.state.free_count() < 3) return true;
      std::ostringstream where;
      where << c.name << ", seed " << settings.seed << ", epsilon " << settings.choose_type_epsilon
            << ": spawn from node " << step.added();
      SCOPED_TRACE(where.str());
      // Nodes per capture set when the spawn is chosen: the snapshot and the Connect node.
      std::map<std::vector<int>, double> count;
      for (const auto& n : step.before) ++count[n.captured.indices()];
      ++count[added.captured.indices()];
      std::vector<int> choices;
      std::vector<double> p;
      double total = 0.0;
      for (std::size_t i = 0; i < added.state.evaders.size(); ++i) {
        if (!chase_waypoint(TreePlannerInspector(planner).game(), added.state, static_cast<int>(i)))
          continue;
        choices.push_back(static_cast<int>(i));
        p.push_back(count[added.captured.with(i).indices()] + settings.choose_type_epsilon);
        total += p.back();
      }
      const std::size_t spawned = after.size() - step.before.size() - 1;
      if (choices.empty()) {
        EXPECT_EQ(spawned, 0u) << "a spawn with nothing to chase";
        return true;
      }
      if (spawned != 1 || after[step.added() + 1].kind != PlanTree::EdgeKind::spawn ||
          after[step.added() + 1].first_parent != step.added()) {
        ADD_FAILURE() << "no spawn from a node with " << choices.size() << " evaders to chase";
        return false;
      }
      const int evader = after[step.added() + 1].chase_evader;
      const auto it = std::find(choices.begin(), choices.end(), evader);
      if (it == choices.end()) {
        ADD_FAILURE() << "evader " << evader << " chased, which no chase edge captures";
        return false;
      }
      double sum_p2 = 0.0, sum_p3 = 0.0;
      for (double& w : p) {
        w /= total;
        sum_p2 += w * w;
        sum_p3 += w * w * w;
      }
      ++spawns;
      chosen += p[it - choices.begin()];
      expected += sum_p2;
      variance += sum_p3 - sum_p2 * sum_p2;
      uniform += 1.0 / static_cast<double>(p.size());
      return true;
    });
    const double sd = std::sqrt(variance);
    std::ostringstream summary;
    summary << c.name << ", seed " << settings.seed << ", epsilon " << settings.choose_type_epsilon
            << ": " << spawns << " spawns, the chosen evaders' probabilities sum to " << chosen
            << ", the model expects " << expected << " ± " << sd << ", a uniform choice "
            << uniform;
    EXPECT_GE(spawns, 80u) << summary.str();
    EXPECT_LE(std::abs(chosen - expected), 4.0 * sd) << summary.str();
    // The test can tell the two apart (measured: 14-16 sd with these seeds).
    EXPECT_GE(expected - uniform, 8.0 * sd) << summary.str();
  }
}

TEST(Planner, MoreNodesNeverGiveAWorsePlan) {
  // Heavy and numerical: the Release pass checks it; the sanitizer pass (looking for memory
  // errors, which the lighter tests of the same code find as well) leaves it out.
  if (SENTINEL_TEST_SCALE > 1) GTEST_SKIP() << "run by the Release pass";

  // Anytime: with a fixed seed the 300-node tree is the 100-node tree grown further, and the
  // subtree rule never lets the best node get worse, so neither may the replayed plan (up to
  // the 1e-6 m by which the tree's tolerance and the replay's differ). The chain starts at the
  // one-by-one policy from the start: a plan is never worse than no planning at all.
  const std::vector<NamedScenario> cases = {
      builtin_case(),
      random_case(71, 2, 0.3),
      random_case(73, 3, 0.2),
      random_case(75, 4, 0.0),
  };
  for (const NamedScenario& c : cases) {
    PlannerSettings settings;
    settings.seed = 13;
    settings.max_nodes = 1000;
    const Plan p = plan(c.scenario, settings, snapshots_at({100, 300}));
    ASSERT_EQ(p.snapshots.size(), 2u) << c.name;
    const std::vector<std::pair<std::string, Outcome>> chain = {
        {"the root policy", fly(c.scenario, PursuerPath(std::vector<Vec2>{}, {})).value},
        {"100 nodes", p.snapshots[0].result.flight.value},
        {"300 nodes", p.snapshots[1].result.flight.value},
        {"1000 nodes", p.result.flight.value},
    };
    for (std::size_t k = 1; k < chain.size(); ++k)
      EXPECT_TRUE(at_least(chain[k].second, chain[k - 1].second, 1e-6))
          << c.name << ", seed " << settings.seed << ": " << chain[k].first << " "
          << text(chain[k].second) << " is worse than " << chain[k - 1].first << " "
          << text(chain[k - 1].second);
  }
}

/// The best plan "fly to w1, then to w2, then the one-by-one policy in its best order" (play),
/// found with no part of the planner: every (w1, w2) of a 6×6 grid of cell centres, then
/// Nelder–Mead over the four coordinates from the 8 best grid points until the simplex is
/// 1e-5 m wide. A plan that rests on a knife-edge capture counts as worse than any.
struct TwoWaypointOptimum {
  Outcome value;
  Vec2 w1, w2;
};

TwoWaypointOptimum two_waypoint_optimum(const Scenario& sc) {
  using X = std::array<double, 4>;
  const double width = sc.arena.width, height = sc.arena.height;
  const auto waypoints = [&](const X& x) {
    return std::vector<Vec2>{{std::clamp(x[0], 0.0, width), std::clamp(x[1], 0.0, height)},
                             {std::clamp(x[2], 0.0, width), std::clamp(x[3], 0.0, height)}};
  };
  const auto outcome = [&](const X& x) {
    const Flight report = fly(sc, PursuerPath(waypoints(x), {}));
    for (const CaptureEvent& c : report.captures)
      if (c.knife_edge) return Outcome{static_cast<int>(sc.evader_count()) + 1, 0.0};
    return report.value;
  };
  // Fewer escapes first, then the distance, as one number for the simplex.
  const auto score = [&](const X& x) {
    const Outcome o = outcome(x);
    return (std::isfinite(o.distance) ? o.distance : 0.0) - 1e3 * sc.arena.scale() * o.escapes;
  };
  constexpr int kGrid = 6, kStarts = 8;
  std::vector<std::pair<double, X>> grid;
  for (int i = 0; i < kGrid * kGrid * kGrid * kGrid; ++i) {
    const int a = i % kGrid, b = i / kGrid % kGrid, c = i / (kGrid * kGrid) % kGrid,
              d = i / (kGrid * kGrid * kGrid);
    const X x{(a + 0.5) * width / kGrid, (b + 0.5) * height / kGrid, (c + 0.5) * width / kGrid,
              (d + 0.5) * height / kGrid};
    grid.push_back({score(x), x});
  }
  std::stable_sort(grid.begin(), grid.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  double best_score = -std::numeric_limits<double>::infinity();
  X best{};
  for (int s = 0; s < kStarts; ++s) {
    // Nelder–Mead, maximising, from a simplex of half a grid cell.
    std::array<X, 5> simplex;
    std::array<double, 5> f;
    simplex.fill(grid[s].second);
    for (int d = 0; d < 4; ++d) simplex[d + 1][d] += 0.5 * (d % 2 ? height : width) / kGrid;
    for (int v = 0; v < 5; ++v) f[v] = score(simplex[v]);
    for (int iteration = 0; iteration < 500; ++iteration) {
      std::array<int, 5> order{0, 1, 2, 3, 4};
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return f[a] > f[b]; });
      const auto unsorted_simplex = simplex;
      const auto unsorted_f = f;
      for (int v = 0; v < 5; ++v) {
        simplex[v] = unsorted_simplex[order[v]];
        f[v] = unsorted_f[order[v]];
      }
      double size = 0.0;
      for (int v = 1; v < 5; ++v)
        for (int d = 0; d < 4; ++d) size = std::max(size, std::abs(simplex[v][d] - simplex[0][d]));
      if (size < 1e-5) break;
      X centroid{};
      for (int v = 0; v < 4; ++v)
        for (int d = 0; d < 4; ++d) centroid[d] += simplex[v][d] / 4.0;
      const auto along = [&](double t) {  // t = -1: the worst vertex reflected
        X y;
        for (int d = 0; d < 4; ++d) y[d] = centroid[d] + t * (simplex[4][d] - centroid[d]);
        return y;
      };
      const X reflected = along(-1.0);
      const double fr = score(reflected);
      if (fr > f[0]) {
        const X expanded = along(-2.0);
        const double fe = score(expanded);
        simplex[4] = fe > fr ? expanded : reflected;
        f[4] = std::max(fe, fr);
      } else if (fr > f[3]) {
        simplex[4] = reflected;
        f[4] = fr;
      } else {
        const X contracted = along(fr > f[4] ? -0.5 : 0.5);
        const double fc = score(contracted);
        if (fc > std::max(fr, f[4])) {
          simplex[4] = contracted;
          f[4] = fc;
        } else {
          for (int v = 1; v < 5; ++v) {
            for (int d = 0; d < 4; ++d) simplex[v][d] = 0.5 * (simplex[0][d] + simplex[v][d]);
            f[v] = score(simplex[v]);
          }
        }
      }
    }
    for (int v = 0; v < 5; ++v)
      if (f[v] > best_score) {
        best_score = f[v];
        best = simplex[v];
      }
  }
  const std::vector<Vec2> w = waypoints(best);
  return {outcome(best), w[0], w[1]};
}

TEST(Planner, TwoEvaderPlansComeNearAnIndependentOptimum) {
  // Heavy and numerical: the Release pass checks it; the sanitizer pass (looking for memory
  // errors, which the lighter tests of the same code find as well) leaves it out.
  if (SENTINEL_TEST_SCALE > 1) GTEST_SKIP() << "run by the Release pass";

  // The plan at 3000 nodes against the best two-waypoint plan (two_waypoint_optimum; a finer
  // grid or more starts change it by < 2e-5 m), on the built-in scenario and on the hardest of
  // six random two-evader scenarios tried. The tree's paths have any number of waypoints, so
  // it may beat the reference: at 10,000 nodes (seed 1) it does on both, by 0.0028 m and
  // 0.0006 m. At 3000 nodes, over seeds 1-12, it fell short by at most 0.0043 m (the built-in
  // scenario: never short), hence a margin of 0.005 m, 0.1% of the arena's side.
  constexpr double kMargin = 0.005;
  const std::vector<NamedScenario> cases = {
      builtin_case(),
      random_case(31, 2, 0.0),
  };
  for (const NamedScenario& c : cases) {
    const TwoWaypointOptimum reference = two_waypoint_optimum(c.scenario);
    PlannerSettings settings;
    settings.seed = 1;
    settings.max_nodes = 3000;
    const Plan p = plan(c.scenario, settings, snapshots_at({1000}));
    ASSERT_EQ(p.snapshots.size(), 1u) << c.name;
    EXPECT_TRUE(at_least(p.result.flight.value, reference.value, kMargin))
        << c.name << ", seed " << settings.seed << ", " << settings.max_nodes << " nodes: plan "
        << text(p.result.flight.value) << ", reference " << text(reference.value) << " via ["
        << reference.w1.x() << ", " << reference.w1.y() << "], [" << reference.w2.x() << ", "
        << reference.w2.y() << "]";
    EXPECT_TRUE(at_least(p.result.flight.value, p.snapshots[0].result.flight.value, 1e-6))
        << c.name << ": 3000 nodes " << text(p.result.flight.value) << ", 1000 nodes "
        << text(p.snapshots[0].result.flight.value);
  }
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
  // The library names its own fields; mapping them to command-line flags is the CLI's job.
  s = {};
  s.max_nodes = 0;
  EXPECT_EQ(message_of(s).find("--"), std::string::npos) << message_of(s);
}

}  // namespace
}  // namespace sentinel
