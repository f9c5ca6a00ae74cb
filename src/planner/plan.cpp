// From the planner's best node to a replayable plan (docs/planner.md Result).
#include <algorithm>
#include <chrono>
#include <optional>

#include "sentinel/format.hpp"

#include "sentinel/planner.hpp"

namespace sentinel {

std::vector<int> root_policy_order(const TreePlanner& planner) {
  const TreePlanner::Node& root = planner.nodes().front();
  std::vector<int> order = evaders_out_of_game(root.state);
  order.insert(order.end(), root.value.order.begin(), root.value.order.end());
  return order;
}

Plan make_plan(const TreePlanner& planner, const Scenario& scenario,
               const GameReport* root_policy_replay) {
  Plan plan;
  plan.settings = planner.settings();
  const auto& nodes = planner.nodes();
  const std::vector<int> path = planner.path_to(planner.best_node());
  // The pursuer's path: the waypoint each edge after the root flew to, except repeats of the
  // previous one (an edge that ended where it began). The waypoint, not where the edge
  // ended: an edge cut short by the end of the game (its last evader caught on the way) ends
  // at the capture, and a replay flying only that far would graze r (a knife-edge) where
  // the tree's flight went robustly through.
  Vec2 previous = nodes[path.front()].state.pursuer;
  for (std::size_t j = 1; j < path.size(); ++j) {
    const Vec2& x = nodes[path[j]].target;
    if ((x - previous).norm() > planner.game().epsilon) plan.waypoints.push_back(x);
    previous = x;
  }
  // Evaders out of the game at the best node lead the order, by event time; then the order
  // of V at that node.
  const TreePlanner::Node& best = nodes[planner.best_node()];
  std::vector<int> order = evaders_out_of_game(best.state);
  order.insert(order.end(), best.value.order.begin(), best.value.order.end());
  plan.report = play(scenario, plan.waypoints, order);
  plan.report.exact = best.value.exact;
  // The tree ranks nodes at the planner's own integration tolerance; the replay above is at
  // the reporting one. Where the two disagree in the last digits, a plan that the tree found a
  // hair better than the one-by-one policy from the start could come out a hair worse: in such
  // a near tie the root policy is replayed too, and the better one reported.
  const TreePlanner::Node& root = nodes.front();
  const bool near_tie = best.value.outcome.escapes == root.value.outcome.escapes &&
                        best.value.outcome.distance - root.value.outcome.distance <
                            1e-4 * planner.game().arena.scale();
  if (!plan.waypoints.empty() && near_tie) {
    GameReport root_policy =
        root_policy_replay ? *root_policy_replay : play(scenario, {}, root_policy_order(planner));
    if (root_policy.value.better_than(plan.report.value)) {
      plan.report = std::move(root_policy);
      plan.report.exact = root.value.exact;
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
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  const auto wall = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  TreePlanner planner(scenario, settings);
  std::vector<PlannerProgress> history;
  const auto record = [&](const PlannerProgress& p) {
    if (p.improved && (history.empty() || p.best.better_than(history.back().best)))
      history.push_back(p);
    if (progress) progress(p);
  };
  // Under a time budget the replays must fit in it too (the budget is wall time for the whole
  // call): right after the setup, the root policy is replayed (what any plan's replay costs,
  // about), and that much is kept in reserve for the final replay.
  std::optional<GameReport> root_policy;
  double reserve = 0.0, planner_seconds = 0.0;
  const double budget = settings.time_budget;
  if (budget > 0.0) {
    // (The setup, which spawns a subtree per first capture, may take half of it at most.)
    planner_seconds =
        planner.solve(StopCondition::nodes(1) || StopCondition::seconds(0.5 * budget), record)
            .seconds;
    const double before = wall();
    root_policy = play(scenario, {}, root_policy_order(planner));
    reserve = 1.5 * (wall() - before) + 1e-3;
  }
  const auto limits = [&]() {
    StopCondition stop = StopCondition::nodes(settings.max_nodes);
    if (budget > 0.0)
      stop = stop ||
             StopCondition::seconds(std::max(planner_seconds + (budget - wall() - reserve), 1e-6));
    return stop;
  };
  std::vector<Plan> snapshots;
  for (const std::size_t count : snapshot_nodes) {
    const StopCondition stop = limits();
    const PlannerSummary partial = planner.solve(stop || StopCondition::nodes(count), record);
    planner_seconds = partial.seconds;
    if (partial.nodes < count) break;  // the budget (or the game) ended the run first
    snapshots.push_back(make_plan(planner, scenario, root_policy ? &*root_policy : nullptr));
    snapshots.back().summary = partial;
    snapshots.back().summary.best = snapshots.back().report.value;
  }
  PlannerSummary summary = planner.solve(limits(), record);
  Plan result = make_plan(planner, scenario, root_policy ? &*root_policy : nullptr);
  result.snapshots = std::move(snapshots);
  // What the plan achieves when replayed (the tree's own estimate differs in the last digits).
  summary.best = result.report.value;
  if (budget > 0.0 && (summary.termination == PlannerSummary::Termination::time_budget ||
                       wall() >= budget - reserve)) {
    summary.termination = PlannerSummary::Termination::time_budget;
    summary.message = "time budget spent (" + format_number(budget) + " s)";
  }
  result.summary = summary;
  history.push_back({summary.nodes, summary.seconds, summary.best});
  result.progress = std::move(history);
  return result;
}

Plan replan(const Scenario& scenario, const PlannerSettings& settings,
            const std::vector<Vec2>& previous, const std::atomic<bool>* cancel) {
  settings.validate();
  TreePlanner planner(scenario, settings);
  planner.warm_start(previous);
  StopCondition stop = StopCondition::from(settings);
  if (cancel) stop = stop || StopCondition::cancelled(*cancel);
  PlannerSummary summary = planner.solve(stop);
  Plan result = make_plan(planner, scenario);
  summary.best = result.report.value;
  result.summary = summary;
  result.progress = {{summary.nodes, summary.seconds, summary.best}};
  return result;
}

}  // namespace sentinel
