// Plans as JSON (docs/json.md "plan").
#include <cmath>

#include "sentinel/planner.hpp"
#include "sentinel/result_json.hpp"

namespace sentinel {
namespace {
nlohmann::json point(const Vec2& x) {
  return nlohmann::json::array({x.x(), x.y()});
}
}  // namespace
}  // namespace sentinel


namespace sentinel {
namespace {

nlohmann::json indices_of(std::uint64_t mask) {
  nlohmann::json out = nlohmann::json::array();
  for (int i = 0; i < 64; ++i)
    if (mask >> i & 1) out.push_back(i);
  return out;
}

nlohmann::json tree_to_json(const Plan& plan) {
  nlohmann::json nodes = nlohmann::json::array();
  for (std::size_t id = 0; id < plan.tree.size(); ++id) {
    const TreePlanner::Node& n = plan.tree[id];
    const char* kind = n.kind == TreePlanner::EdgeKind::root   ? "root"
                       : n.kind == TreePlanner::EdgeKind::move ? "sample"
                                                               : "spawn";
    nodes.push_back({{"id", id},
                     {"position", point(n.state.pursuer)},
                     {"parent", n.parent},
                     {"first_parent", n.first_parent},
                     {"added", n.added},
                     {"kind", kind},
                     {"captured", indices_of(n.captured)},
                     {"escaped", indices_of(n.escaped)},
                     {"value", outcome_to_json(n.value.outcome)}});
  }
  return {{"best", plan.best_node}, {"nodes", nodes}};
}

}  // namespace

nlohmann::json plan_to_json(const Scenario& scenario, const Plan& plan, bool include_tree) {
  nlohmann::json j = solution_to_json(scenario, plan.solution(), "plan");
  const PlannerSettings& s = plan.settings;
  // Everything a user needs to reproduce the plan: with "max_nodes" set to stats.nodes, a
  // time-budget run is reproduced exactly (docs/json.md).
  j["settings"] = {
      {"max_nodes", s.max_nodes},
      {"time_budget", s.time_budget},
      {"seed", s.seed},
      {"min_spacing", s.min_spacing},
      {"gamma", s.gamma},
      {"choose_type_epsilon", s.choose_type_epsilon},
      {"rewire_rule", s.rewire_rule == RewireRule::node ? "node" : "subtree"},
      {"connect_candidates", s.connect_candidates},
      {"rewire_lateness",
       std::isfinite(s.rewire_lateness) ? nlohmann::json(s.rewire_lateness) : nullptr},
      {"bound_slack", s.bound_slack},
      {"integration_tolerance", s.integration_tolerance},
      {"threads", s.threads},
  };
  j["stats"] = {{"nodes", plan.summary.nodes},
                {"seconds", plan.summary.seconds},
                {"value_evaluations", plan.summary.value_evaluations},
                {"bound_skips", plan.summary.bound_skips},
                {"rewires", plan.summary.rewires},
                {"cut_short", plan.summary.cut_short},
                {"termination", plan.summary.message}};
  nlohmann::json progress = nlohmann::json::array();
  for (const PlannerProgress& p : plan.progress) {
    nlohmann::json entry = outcome_to_json(p.best);
    entry["nodes"] = p.nodes;
    entry["seconds"] = p.seconds;
    progress.push_back(entry);
  }
  j["progress"] = progress;
  if (include_tree) {
    j["tree"] = tree_to_json(plan);
    if (!plan.snapshots.empty()) {
      j["snapshots"] = nlohmann::json::array();
      for (const Plan& snapshot : plan.snapshots)
        j["snapshots"].push_back(plan_to_json(scenario, snapshot, true));
    }
  }
  return j;
}

nlohmann::json plan_to_json(const Scenario& scenario, const Plan& plan, bool include_tree,
                            const std::vector<std::size_t>& snapshot_nodes) {
  nlohmann::json j = plan_to_json(scenario, plan, include_tree || !snapshot_nodes.empty());
  // A time budget may end the run before a requested snapshot: say so rather than drop it.
  for (std::size_t k = plan.snapshots.size(); k < snapshot_nodes.size(); ++k)
    j["warnings"].push_back("snapshot at " + std::to_string(snapshot_nodes[k]) +
                            " nodes: not taken, the run stopped at " +
                            std::to_string(plan.summary.nodes) + " nodes");
  return j;
}

}  // namespace sentinel
