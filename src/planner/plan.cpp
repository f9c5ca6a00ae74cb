// From the planner's best node to a replayable plan (docs/planner.md Result).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "sentinel/finite.hpp"
#include "sentinel/format.hpp"

#include "sentinel/planner.hpp"

namespace sentinel {

std::vector<int> root_policy_order(const TreePlanner& planner) {
  const TreePlanner::Node& root = planner.nodes().front();
  // Why: a root the tree cannot rank (a free evader within the knife-edge tie of the pursuer at
  // the start) has no order of V; the evaders out of the game alone are no permutation, and
  // play() refused them (edge_cases_test, PlannerWithThePursuerWithinTheKnifeEdgeTie). The empty
  // order lets play() take V's.
  if (root.value.order.size() != root.state.free_count()) return {};
  std::vector<int> order = evaders_out_of_game(root.state);
  order.insert(order.end(), root.value.order.begin(), root.value.order.end());
  return order;
}

void check_finite(const FiniteCheck& check, const Plan& plan) {
  check_finite(check.member("report"), plan.report);
  for (std::size_t j = 0; j < plan.waypoints.size(); ++j)
    check.point("waypoints", j, plan.waypoints[j]);
  check.number("summary.seconds", plan.summary.seconds);
  check.outcome("summary.best", plan.summary.best);
  for (std::size_t j = 0; j < plan.progress.size(); ++j) {
    const FiniteCheck progress = check.member("progress", j);
    progress.number("seconds", plan.progress[j].seconds);
    progress.outcome("best", plan.progress[j].best);
  }
  for (std::size_t j = 0; j < plan.tree.size(); ++j) {
    const TreePlanner::Node& node = plan.tree[j];
    // The node's strings are built only for a node that fails (one comparison per number).
    const auto bad = [](double v) { return !std::isfinite(v); };
    if (bad(node.target.x()) || bad(node.target.y()) || bad(node.state.time) ||
        bad(node.state.pursuer.x()) || bad(node.state.pursuer.y()) ||
        std::isnan(node.value.outcome.distance) || std::isnan(node.bound.distance) ||
        std::any_of(node.state.evaders.begin(), node.state.evaders.end(),
                    [&](const EvaderState& e) {
                      return bad(e.position.x()) || bad(e.position.y()) || bad(e.event_time);
                    })) {
      const FiniteCheck tree = check.member("tree", j);
      tree.point("target", node.target);
      check_finite(tree.member("state"), node.state);
      tree.outcome("value", node.value.outcome);
      tree.outcome("bound", node.bound);
    }
  }
  for (std::size_t j = 0; j < plan.snapshots.size(); ++j)
    check_finite(check.member("snapshots", j), plan.snapshots[j]);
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
  // Why: a best node the tree could not rank (only the root, a knife-edge at the start) has no
  // order of V: the empty order lets play() take V's (a partial one it refuses).
  const bool ranked = best.value.order.size() == best.state.free_count();
  if (!ranked) order.clear();
  plan.report = play(scenario, plan.waypoints, order);
  if (ranked) plan.report.exact = best.value.exact;
  // The tree ranks nodes at the planner's own integration tolerance; the replay above is at
  // the reporting one. Where the two disagree in the last digits, a plan that the tree found a
  // hair better than the one-by-one policy from the start could come out a hair worse: in such
  // a near tie the root policy is replayed too, and the better one reported.
  const TreePlanner::Node& root = nodes.front();
  const bool near_tie = best.value.outcome.escapes == root.value.outcome.escapes &&
                        best.value.outcome.distance - root.value.outcome.distance <
                            1e-4 * planner.game().arena.scale();
  // Why: a root the tree cannot rank (its value the placeholder of more escapes than evaders: a
  // free evader within the knife-edge tie at the start) says nothing of the policy from it,
  // which catches that evader by feedback; without this a plan could be worse than no
  // planning (edge_cases_test, PlannerWithThePursuerWithinTheKnifeEdgeTie).
  const bool root_unranked =
      root.value.outcome.escapes > static_cast<int>(root.state.evaders.size());
  if (!plan.waypoints.empty() && (near_tie || root_unranked)) {
    GameReport root_policy =
        root_policy_replay ? *root_policy_replay : play(scenario, {}, root_policy_order(planner));
    if (root_policy.value.better_than(plan.report.value)) {
      plan.report = std::move(root_policy);
      if (!root_unranked) plan.report.exact = root.value.exact;
      plan.waypoints.clear();
    }
  }
  plan.tree = nodes;
  plan.best_node = planner.best_node();
  check_finite(FiniteCheck("make_plan()", "plan."), plan);  // docs/numerics.md
  return plan;
}

Plan plan(const Scenario& scenario, const PlannerSettings& settings,
          const ProgressCallback& progress, const std::vector<std::size_t>& snapshot_nodes,
          const std::atomic<bool>* cancel) {
  settings.validate();
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  const auto wall = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  TreePlanner planner(scenario, settings);
  std::vector<PlannerProgress> history;
  const auto record = [&](const PlannerProgress& p) {
    const bool better = history.empty() || p.best.better_than(history.back().best);
    if (p.improved && better) history.push_back(p);
    if (!progress) return;
    // Each solve() reports its start as an improvement; under a time budget the setup's solve
    // and the main one both do, with the same value. The caller hears of an improvement once.
    PlannerProgress report = p;
    report.improved = p.improved && better;
    progress(report);
  };
  // Under a time budget the replays must fit in it too (the budget is wall time for the whole
  // call): right after the setup, the root policy is replayed (what any plan's replay costs,
  // about), and that much is kept in reserve for the final replay.
  std::optional<GameReport> root_policy;
  double reserve = 0.0, planner_seconds = 0.0;
  const double budget = settings.time_budget;
  if (budget > 0.0) {
    // (The setup, which spawns a subtree per first capture, may take half of it at most.)
    StopCondition setup_stop = StopCondition::nodes(1) || StopCondition::seconds(0.5 * budget);
    if (cancel) setup_stop = setup_stop || StopCondition::cancelled(*cancel);
    planner_seconds = planner.solve(setup_stop, record).seconds;
    const double before = wall();
    root_policy = play(scenario, {}, root_policy_order(planner));
    reserve = 1.5 * (wall() - before) + 1e-3;
  }
  const auto limits = [&]() {
    StopCondition stop = StopCondition::nodes(settings.max_nodes);
    if (budget > 0.0)
      stop = stop ||
             StopCondition::seconds(std::max(planner_seconds + (budget - wall() - reserve), 1e-6));
    if (cancel) stop = stop || StopCondition::cancelled(*cancel);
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
  if (budget > 0.0 && summary.termination != PlannerSummary::Termination::cancelled &&
      (summary.termination == PlannerSummary::Termination::time_budget ||
       wall() >= budget - reserve)) {
    summary.termination = PlannerSummary::Termination::time_budget;
    summary.message = "time budget spent (" + format_number(budget) + " s)";
  }
  result.summary = summary;
  history.push_back({summary.nodes, summary.seconds, summary.best});
  result.progress = std::move(history);
  check_finite(FiniteCheck("plan()", "plan."), result);  // docs/numerics.md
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
  check_finite(FiniteCheck("replan()", "plan."), result);  // docs/numerics.md
  return result;
}

}  // namespace sentinel
