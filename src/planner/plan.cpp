// From the planner's best node to a replayable plan (SPEC §5 Result).
#include <algorithm>

#include "sentinel/planner.hpp"

namespace sentinel {

Plan make_plan(const TreePlanner& planner, const Scenario& scenario) {
  Plan plan;
  const auto& nodes = planner.nodes();
  const std::vector<int> path = planner.path_to(planner.best_node());
  // The pursuer's path: every node after the root, except repeats of the previous position
  // (an edge that ended where it began).
  Vec2 previous = nodes[path.front()].state.pursuer;
  for (std::size_t j = 1; j < path.size(); ++j) {
    const Vec2& x = nodes[path[j]].state.pursuer;
    if ((x - previous).norm() > planner.game().epsilon) plan.waypoints.push_back(x);
    previous = x;
  }
  // Evaders out of the game at the best node lead the order, by event time; then the order
  // of V at that node.
  const TreePlanner::Node& best = nodes[planner.best_node()];
  std::vector<int> order = evaders_out_of_game(best.state);
  order.insert(order.end(), best.value.order.begin(), best.value.order.end());
  plan.report = play(scenario, plan.waypoints, order);
  // The tree ranks nodes at the planner's own integration tolerance; the replay above is at
  // the reporting one. Where the two disagree in the last digits, a plan could come out a
  // hair worse than doing nothing but the one-by-one policy from the start: never report that.
  if (!plan.waypoints.empty()) {
    GameReport root_policy = play(scenario, {}, {});
    if (root_policy.value.better_than(plan.report.value)) {
      plan.report = std::move(root_policy);
      plan.waypoints.clear();
    }
  }
  plan.tree = nodes;
  plan.best_node = planner.best_node();
  return plan;
}

Plan plan(const Scenario& scenario, const PlannerSettings& settings,
          const ProgressCallback& progress, const std::vector<std::size_t>& snapshot_nodes) {
  settings.validate();
  TreePlanner planner(scenario, settings);
  planner.setup();
  std::vector<PlannerProgress> history;
  const auto record = [&](const PlannerProgress& p) {
    if (p.improved && (history.empty() || p.best.better_than(history.back().best)))
      history.push_back(p);
    if (progress) progress(p);
  };
  const StopCondition limits = StopCondition::from(settings);
  std::vector<Plan> snapshots;
  for (const std::size_t count : snapshot_nodes) {
    const PlannerSummary partial = planner.solve(limits || StopCondition::nodes(count), record);
    if (partial.nodes < count && limits.reached(partial.nodes, partial.seconds)) break;
    snapshots.push_back(make_plan(planner, scenario));
    snapshots.back().summary = partial;
    snapshots.back().summary.best = snapshots.back().report.value;
  }
  PlannerSummary summary = planner.solve(limits, record);
  Plan result = make_plan(planner, scenario);
  result.snapshots = std::move(snapshots);
  // What the plan achieves when replayed (the tree's own estimate differs in the last digits).
  summary.best = result.report.value;
  result.summary = summary;
  history.push_back({summary.nodes, summary.seconds, summary.best});
  result.progress = std::move(history);
  return result;
}

}  // namespace sentinel
