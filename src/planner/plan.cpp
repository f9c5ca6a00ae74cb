// From the planner's best node to a replayable plan (docs/planner.md Result).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "sentinel/finite.hpp"
#include "sentinel/format.hpp"
#include "sentinel/planner.hpp"

namespace sentinel {

std::vector<int> TreePlanner::root_policy_order() const {
  const Node& root = nodes_.front();
  // Why: a root the tree cannot rank (a free evader within the knife-edge tie of the pursuer at
  // the start) has no order of V; the evaders out of the game alone are no permutation, and
  // fly() refused them (edge_cases_test, PlannerWithThePursuerWithinTheKnifeEdgeTie). The empty
  // order lets fly() take V's.
  if (root.value.order.size() != root.state.free_count()) return {};
  std::vector<int> order = evaders_out_of_game(root.state);
  order.insert(order.end(), root.value.order.begin(), root.value.order.end());
  return order;
}

const Flight& TreePlanner::root_policy_flight() const {
  if (!root_policy_)
    root_policy_ = fly(scenario_, PursuerPath(std::vector<Vec2>{}, root_policy_order()));
  return *root_policy_;
}

void check_finite(const FiniteCheck& check, const Plan& plan) {
  check_finite(check.member("result.flight"), plan.result.flight);
  check_finite(check.member("result"), plan.result.legs);
  check.number("summary.seconds", plan.summary.seconds);
  check.outcome("summary.best", plan.summary.best);
  for (std::size_t j = 0; j < plan.progress.size(); ++j) {
    const FiniteCheck progress = check.member("progress", j);
    progress.number("seconds", plan.progress[j].seconds);
    progress.outcome("best", plan.progress[j].best);
  }
  if (plan.tree)
    for (std::size_t j = 0; j < plan.tree->nodes.size(); ++j) {
      const PlanTree::Node& node = plan.tree->nodes[j];
      // The node's strings are built only for a node that fails (one comparison per number).
      if (!node.position.allFinite() || std::isnan(node.value.distance)) {
        const FiniteCheck tree = check.member("tree.nodes", j);
        tree.point("position", node.position);
        tree.outcome("value", node.value);
      }
    }
  for (std::size_t j = 0; j < plan.snapshots.size(); ++j)
    check_finite(check.member("snapshots", j), plan.snapshots[j]);
}

Result TreePlanner::result() const {
  Result result;
  result.method = method();
  result.stats = stats_.stats();
  const std::vector<int> path = path_to(best_);
  // The pursuer's path: the waypoint each edge after the root flew to, except repeats of the
  // previous one (an edge that ended where it began). The waypoint, not where the edge
  // ended: an edge cut short by the end of the game (its last evader caught on the way) ends
  // at the capture, and a replay flying only that far would graze r (a knife-edge) where
  // the tree's flight went robustly through.
  std::vector<Vec2> waypoints;
  // A vehicle's path (docs/planner.md "A vehicle"): its sampled poses, and each spawn a chase
  // that ends a leg.
  std::vector<PursuerLeg> vehicle_legs(1);
  Vec2 previous = nodes_[path.front()].state.pursuer;
  for (std::size_t j = 1; j < path.size(); ++j) {
    const Node& n = nodes_[path[j]];
    if (vehicle()) {
      if (n.kind == PlanTree::EdgeKind::spawn) {
        vehicle_legs.back().chase = n.chase_evader;
        vehicle_legs.emplace_back();
      } else {
        vehicle_legs.back().waypoints.push_back(n.target);
        vehicle_legs.back().headings.push_back(n.target_heading);
      }
      continue;
    }
    const Vec2& x = n.target;
    if ((x - previous).norm() > game_.epsilon) waypoints.push_back(x);
    previous = x;
  }
  if (vehicle_legs.size() > 1 && vehicle_legs.back().waypoints.empty()) vehicle_legs.pop_back();
  // Evaders out of the game at the best node lead the order, by event time; then the order
  // of V at that node.
  const Node& best = nodes_[best_];
  std::vector<int> order = evaders_out_of_game(best.state);
  order.insert(order.end(), best.value.order.begin(), best.value.order.end());
  // Why: a best node the tree could not rank (only the root, a knife-edge at the start) has no
  // order of V: the empty order lets fly() take V's (a partial one it refuses).
  const bool ranked = best.value.order.size() == best.state.free_count();
  if (!ranked) order.clear();
  const PursuerPath flown =
      vehicle() ? PursuerPath(vehicle_legs, order) : PursuerPath(waypoints, order);
  result.flight = fly(scenario_, flown);
  if (ranked) result.flight.exact = best.value.exact;
  // The tree ranks nodes at the planner's own integration tolerance; the replay above is at
  // the reporting one. Where the two disagree in the last digits, a plan that the tree found a
  // hair better than the one-by-one policy from the start could come out a hair worse: in such
  // a near tie the root policy is flown too, and the better one reported.
  const Node& root = nodes_.front();
  const bool near_tie =
      best.value.outcome.escapes == root.value.outcome.escapes &&
      best.value.outcome.distance - root.value.outcome.distance < 1e-4 * game_.arena.scale();
  // Why: a root the tree cannot rank (its value the placeholder of more escapes than evaders: a
  // free evader within the knife-edge tie at the start) says nothing of the policy from it,
  // which catches that evader by feedback; without this a plan could be worse than no
  // planning (edge_cases_test, PlannerWithThePursuerWithinTheKnifeEdgeTie).
  const bool root_unranked =
      root.value.outcome.escapes > static_cast<int>(root.state.evaders.size());
  bool root_policy_kept = false;
  if (!flown.legs.front().waypoints.empty() || flown.legs.front().chase >= 0)
    if (near_tie || root_unranked) {
      const Flight& root_policy = root_policy_flight();
      if (root_policy.value.better_than(result.flight.value)) {
        result.flight = root_policy;
        if (!root_unranked) result.flight.exact = root.value.exact;
        root_policy_kept = true;
      }
    }
  if (root_policy_kept)
    result.legs = {PursuerLeg()};
  else
    result.legs =
        vehicle() ? vehicle_legs : std::vector<PursuerLeg>{PursuerLeg(std::move(waypoints))};
  check_finite(FiniteCheck("TreePlanner::result()", "result."), result.legs);  // docs/numerics.md
  return result;
}

namespace {

/// The plan of the planner as it stands, its summary `summary` (its best: the flight's value).
Plan plan_of(const TreePlanner& planner, const PlannerSummary& summary, bool keep_tree) {
  Plan plan;
  plan.settings = planner.settings();
  plan.result = planner.result();
  plan.summary = summary;
  // What the plan achieves when flown (the tree's own estimate differs in the last digits).
  plan.summary.best = plan.result.flight.value;
  plan.result.stats = plan.summary.stats();
  if (keep_tree) plan.tree = std::make_shared<const PlanTree>(planner.tree());
  return plan;
}

}  // namespace

Plan plan(const Scenario& scenario, const PlannerSettings& settings, const PlanOptions& options) {
  settings.validate();
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  const auto wall = [&] { return seconds_since(start); };
  TreePlanner planner(scenario, settings);
  std::vector<PlannerProgress> history;
  const auto record = [&](const PlannerProgress& p) {
    const bool better = history.empty() || p.best.better_than(history.back().best);
    if (p.improved && better) history.push_back(p);
    if (!options.progress) return;
    // Each solve() reports its start as an improvement; under a time budget the setup's solve
    // and the main one both do, with the same value. The caller hears of an improvement once.
    PlannerProgress report = p;
    report.improved = p.improved && better;
    options.progress(report);
  };
  // Under a time budget the replays must fit in it too (the budget is wall time for the whole
  // call): right after the setup, the root policy is flown (what any plan's replay costs,
  // about), and that much is kept in reserve for the final replay.
  double reserve = 0.0, planner_seconds = 0.0;
  const double budget = settings.time_budget;
  if (budget > 0.0) {
    // (The setup, which spawns a subtree per first capture, may take half of it at most.)
    const StopCondition setup_stop =
        StopCondition::nodes(1) || StopCondition::seconds(0.5 * budget) || options.stop;
    planner_seconds = planner.solve(setup_stop, record).seconds;
    const double before = wall();
    (void)planner.root_policy_flight();
    reserve = 1.5 * (wall() - before) + 1e-3;
  }
  const auto limits = [&]() {
    StopCondition stop = StopCondition::nodes(settings.max_nodes);
    if (budget > 0.0)
      stop = stop ||
             StopCondition::seconds(std::max(planner_seconds + (budget - wall() - reserve), 1e-6));
    return stop || options.stop;
  };
  const bool keep_tree = options.keep_tree || !options.snapshot_nodes.empty();
  std::vector<Plan> snapshots;
  for (const std::size_t count : options.snapshot_nodes) {
    const StopCondition stop = limits();
    const PlannerSummary partial = planner.solve(stop || StopCondition::nodes(count), record);
    planner_seconds = partial.seconds;
    if (partial.nodes < count) break;  // the budget (or the game) ended the run first
    snapshots.push_back(plan_of(planner, partial, true));
  }
  PlannerSummary summary = planner.solve(limits(), record);
  if (budget > 0.0 && summary.termination != Termination::cancelled &&
      (summary.termination == Termination::time_budget || wall() >= budget - reserve)) {
    summary.termination = Termination::time_budget;
    summary.message = "time budget spent (" + format_number(budget) + " s)";
  }
  Plan result = plan_of(planner, summary, keep_tree);
  result.snapshots = std::move(snapshots);
  history.push_back({result.summary.nodes, result.summary.seconds, result.summary.best});
  result.progress = std::move(history);
  check_finite(FiniteCheck("plan()", "plan."), result);  // docs/numerics.md
  return result;
}

Plan replan(const Scenario& scenario, const PlannerSettings& settings,
            const std::vector<Vec2>& previous, const StopCondition& stop) {
  settings.validate();
  TreePlanner planner(scenario, settings);
  planner.warm_start(previous);
  const PlannerSummary summary = planner.solve(settings.limits() || stop, {});
  Plan result = plan_of(planner, summary, false);
  result.progress = {{result.summary.nodes, result.summary.seconds, result.summary.best}};
  check_finite(FiniteCheck("replan()", "plan."), result);  // docs/numerics.md
  return result;
}

}  // namespace sentinel
