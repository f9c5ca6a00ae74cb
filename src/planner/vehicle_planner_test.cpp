// The tree planner for a Dubins vehicle (docs/planner.md "A vehicle", docs/model.md §7):
// samples carry a heading and edges are shortest Dubins paths, spawns the vehicle's own chase.
// Its plans replay to the value they report, from their JSON too; the flown path reaches every
// planned pose (position and heading, against OMPL-checked closed forms of the vehicle module)
// and is flyable; no plan is worse than the one-by-one policy from the start (the tree's root);
// and the tree is the same for any number of threads.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "sentinel/flight.hpp"
#include "sentinel/io.hpp"
#include "sentinel/planner.hpp"
#include "sentinel/result_json.hpp"
#include "sentinel/result_reader.hpp"
#include "sentinel/value.hpp"

namespace sentinel {
// Named, not anonymous: unit tests are compiled in unity batches.
namespace vehicle_planner_test {

/// A vehicle in the thesis arena: two or three evaders on the entry edge, r > 0 (spawns) or 0.
Scenario random_vehicle(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Scenario sc = default_scenario();
  sc.pursuer.position = {2.5 + 2.0 * u(rng), 0.5 + 4.0 * u(rng)};
  sc.pursuer.speed = 1.2 + 0.8 * u(rng);
  sc.pursuer.capture_radius = u(rng) < 0.75 ? 0.1 + 0.2 * u(rng) : 0.0;
  sc.pursuer.heading = (2.0 * u(rng) - 1.0) * std::numbers::pi;
  sc.pursuer.turn_radius = 0.1 + 0.5 * u(rng);
  sc.evaders.positions.clear();
  for (int i = 0; i < n; ++i) sc.evaders.positions.push_back({0.0, 5.0 * u(rng)});
  return sc;
}

PlannerSettings settings(std::size_t nodes, std::uint64_t seed, std::size_t threads = 0) {
  PlannerSettings s;
  s.max_nodes = nodes;
  s.seed = seed;
  s.threads = threads;
  return s;
}

/// The trajectory sample nearest to `pose`'s position, and how far it is in position and heading.
std::pair<double, double> nearest_sample(const Trajectory& tr, const Pose& pose) {
  double best = INFINITY, heading_off = INFINITY;
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    const double d = (tr.pursuer[k] - pose.position).norm();
    if (d < best) {
      best = d;
      heading_off = std::abs(std::remainder(tr.heading[k] - pose.heading, 2.0 * std::numbers::pi));
    }
  }
  return {best, heading_off};
}

TEST(VehiclePlanner, PlansReplayReachTheirPosesAreFlyableAndBeatThePolicy) {
  std::mt19937_64 rng(0x7e41);
  int with_poses = 0, reached = 0, with_chases = 0, better_than_policy = 0;
  // (A quarter in the sanitizer pass: SENTINEL_TEST_SCALE, tests/CMakeLists.txt.)
  const int cases = 24 / SENTINEL_TEST_SCALE;
  for (int s = 0; s < cases; ++s) {
    const Scenario sc = random_vehicle(rng, 2 + s % 2);
    SCOPED_TRACE("scenario " + std::to_string(s) + ": " + scenario_to_json(sc).dump());
    const Plan p = plan(sc, settings(150, 7 + s));
    const Result& r = p.result;
    // The one-by-one policy from the start is the root of the tree: never worse than it.
    const GameConstants game(sc);
    const ValueResult root = state_value(game, GameState::initial(sc, game));
    ASSERT_FALSE(root.outcome.better_than(r.flight.value)) << "worse than the policy";
    better_than_policy += r.flight.value.better_than(root.outcome);
    // Its legs, flown afresh and through their JSON, give its value and trajectory.
    const Flight again = fly(sc, PursuerPath(r.legs, r.flight.order));
    EXPECT_EQ(again.value, r.flight.value);
    const nlohmann::json doc = result_to_json(sc, r, "plan");
    const ResultDocument read = read_result(JsonField::root(doc, "", "plan"), {});
    const Flight from_json =
        fly(*read.scenario, PursuerPath(read.result.legs, read.result.flight.order));
    EXPECT_EQ(from_json.value, r.flight.value);
    EXPECT_EQ(from_json.trajectory.heading, r.flight.trajectory.heading);
    // Every planned pose is reached (unless the game ended on the way), and the path is
    // flyable: speed vP, no more turn between samples than vP·dt/ρ (+ the chase's facing snap).
    const Trajectory& tr = r.flight.trajectory;
    ASSERT_EQ(tr.heading.size(), tr.t.size());
    for (const PursuerLeg& leg : r.legs) {
      with_chases += leg.chase >= 0;
      ASSERT_EQ(leg.headings.size(), leg.waypoints.size());
      for (std::size_t k = 0; k < leg.waypoints.size(); ++k) {
        ++with_poses;
        const auto [d, off] = nearest_sample(tr, {leg.waypoints[k], leg.headings[k]});
        if (d > 1e-9) {
          // only where the game was over before the pose: no evader free after that sample
          EXPECT_TRUE(r.flight.final_state.over()) << "pose " << k << " missed by " << d;
          continue;
        }
        EXPECT_LT(off, 1e-9) << "pose " << k << " reached with the wrong heading";
        ++reached;
      }
    }
    const double rho = *sc.pursuer.turn_radius;
    for (std::size_t k = 1; k < tr.t.size(); ++k) {
      const double dt = tr.t[k] - tr.t[k - 1];
      ASSERT_LE((tr.pursuer[k] - tr.pursuer[k - 1]).norm(),
                sc.pursuer.speed * dt * (1 + 1e-9) + 1e-12);
      const double turn =
          std::abs(std::remainder(tr.heading[k] - tr.heading[k - 1], 2 * std::numbers::pi));
      ASSERT_LE(turn, sc.pursuer.speed * dt / rho * (1 + 1e-9) + 2.0 * OneOnOneChase::kFacing)
          << "sample " << k;
    }
  }
  // (The guards scale with the cases: more than 10 and 3 of the 24.)
  EXPECT_GT(with_poses, 10 * cases / 24);
  EXPECT_GT(reached, with_poses / 2);
  EXPECT_GT(better_than_policy, 3 * cases / 24);
  RecordProperty("plans with a chase leg", with_chases);
}

TEST(VehiclePlanner, TheTreeIsTheSameForAnyNumberOfThreads) {
  std::mt19937_64 rng(0x7e42);
  for (int s = 0; s < 4 / std::min(SENTINEL_TEST_SCALE, 2); ++s) {
    const Scenario sc = random_vehicle(rng, 3);
    const Plan one = plan(sc, settings(120, 3, 1));
    const Plan two = plan(sc, settings(120, 3, 2));
    EXPECT_EQ(result_to_json(sc, one.result, "plan")["legs"],
              result_to_json(sc, two.result, "plan")["legs"]);
    EXPECT_EQ(one.result.flight.value, two.result.flight.value);
    EXPECT_EQ(one.result.flight.trajectory.pursuer, two.result.flight.trajectory.pursuer);
  }
}

TEST(VehiclePlanner, SpawnsChaseAndTheirLegsReplay) {
  // Three evaders and r > 0: the tree grows capture subtrees by the vehicle's chase.
  Scenario sc = default_scenario();
  sc.pursuer = {{4.0, 2.5}, 1.7, 0.2, 3.0, 0.25};
  sc.evaders.positions = {{0.0, 4.5}, {0.0, 2.5}, {0.0, 0.5}};
  const Plan p = plan(sc, settings(300, 5));
  TreePlanner planner(sc, settings(300, 5));
  planner.setup();
  (void)planner.solve(settings(300, 5).limits());
  int spawns = 0;
  for (const PlanTree::Node& n : planner.tree().nodes)
    spawns += n.kind == PlanTree::EdgeKind::spawn;
  EXPECT_GT(spawns, 3) << "no capture subtrees grown";
  const Flight again = fly(sc, PursuerPath(p.result.legs, p.result.flight.order));
  EXPECT_EQ(again.value, p.result.flight.value);
}

}  // namespace vehicle_planner_test
}  // namespace sentinel

namespace sentinel {
namespace vehicle_planner_test {

TEST(VehiclePlanner, TreeNodesArePosesTheFlightPassesThrough) {
  // The tree a user sees (and the viewer draws) holds a vehicle's heading at every node: at the
  // sample nodes on the best path it is the heading the replayed flight has there. A point
  // pursuer's tree holds none, in its JSON too.
  std::mt19937_64 rng(41);
  PlanOptions keep;
  keep.keep_tree = true;
  int checked = 0;
  for (int game = 0; game < 6; ++game) {
    const Scenario sc = random_vehicle(rng, 2 + game % 2);
    const Plan p = plan(sc, settings(150, 9), keep);
    ASSERT_TRUE(p.tree);
    const PlanTree& tree = *p.tree;
    const Flight flown = fly(sc, PursuerPath(p.result.legs, p.result.flight.order));
    ASSERT_FALSE(flown.trajectory.heading.empty());
    for (const PlanTree::Node& n : tree.nodes) {
      ASSERT_TRUE(n.heading.has_value());
      EXPECT_GT(*n.heading, -std::numbers::pi - 1e-12);
      EXPECT_LE(*n.heading, std::numbers::pi + 1e-12);
    }
    for (int id = tree.best; id > 0; id = tree.nodes[id].parent) {
      const PlanTree::Node& n = tree.nodes[id];
      if (n.kind != PlanTree::EdgeKind::sample) continue;
      const auto [distance, heading_off] =
          nearest_sample(flown.trajectory, {n.position, *n.heading});
      EXPECT_LT(distance, 1e-6) << "game " << game << ", node " << id;
      EXPECT_LT(heading_off, 1e-6) << "game " << game << ", node " << id;
      ++checked;
    }
    const nlohmann::json written = plan_to_json(sc, p);
    for (const nlohmann::json& node : written["tree"]["nodes"])
      ASSERT_TRUE(node.contains("heading"));
    const PlanRecord read =
        read_plan_record(JsonField::root(written, "", "the plan"), {.result = {}, .tree = true});
    ASSERT_TRUE(read.tree);
    for (std::size_t k = 0; k < read.tree->nodes.size(); ++k)
      EXPECT_EQ(read.tree->nodes[k].heading, tree.nodes[k].heading);
    if (game == 0) {
      Scenario point = sc;
      point.pursuer.turn_radius.reset();
      const nlohmann::json point_plan = plan_to_json(point, plan(point, settings(60, 9), keep));
      for (const nlohmann::json& node : point_plan["tree"]["nodes"])
        EXPECT_FALSE(node.contains("heading"));
    }
  }
  EXPECT_GE(checked, 3) << "too few best paths through sample nodes";
}

}  // namespace vehicle_planner_test
}  // namespace sentinel
