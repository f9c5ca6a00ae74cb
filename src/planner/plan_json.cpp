// Plans as JSON (docs/json.md "plan").
#include <cmath>

#include "sentinel/planner.hpp"
#include "sentinel/result_json.hpp"

namespace sentinel {
namespace {

nlohmann::json tree_to_json(const PlanTree& tree) {
  nlohmann::json nodes = nlohmann::json::array();
  for (std::size_t id = 0; id < tree.nodes.size(); ++id) {
    const PlanTree::Node& n = tree.nodes[id];
    nodes.push_back({{"id", id},
                     {"position", point_to_json(n.position)},
                     {"parent", n.parent},
                     {"first_parent", n.first_parent},
                     {"added", n.added},
                     {"kind", edge_kind_name(n.kind)},
                     {"captured", n.captured.indices()},
                     {"escaped", n.escaped.indices()},
                     {"value", outcome_to_json(n.value)}});
  }
  return {{"best", tree.best}, {"nodes", nodes}};
}

nlohmann::json plan_json(const Scenario& scenario, const Plan& plan) {
  nlohmann::json j = result_to_json(scenario, plan.result, "plan");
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
  nlohmann::json& stats = j["stats"];
  stats["nodes"] = plan.summary.nodes;
  stats["value_evaluations"] = plan.summary.value_evaluations;
  stats["bound_skips"] = plan.summary.bound_skips;
  stats["rewires"] = plan.summary.rewires;
  stats["cut_short"] = plan.summary.cut_short;
  nlohmann::json progress = nlohmann::json::array();
  for (const PlannerProgress& p : plan.progress) {
    nlohmann::json entry = outcome_to_json(p.best);
    entry["nodes"] = p.nodes;
    entry["seconds"] = p.seconds;
    progress.push_back(entry);
  }
  j["progress"] = progress;
  if (plan.tree) {
    j["tree"] = tree_to_json(*plan.tree);
    if (!plan.snapshots.empty()) {
      j["snapshots"] = nlohmann::json::array();
      for (const Plan& snapshot : plan.snapshots)
        j["snapshots"].push_back(plan_json(scenario, snapshot));
    }
  }
  return j;
}

}  // namespace

nlohmann::json plan_to_json(const Scenario& scenario, const Plan& plan,
                            const std::vector<std::size_t>& snapshot_nodes) {
  nlohmann::json j = plan_json(scenario, plan);
  // A time budget may end the run before a requested snapshot: say so rather than drop it.
  for (std::size_t k = plan.snapshots.size(); k < snapshot_nodes.size(); ++k)
    j["warnings"].push_back("snapshot at " + std::to_string(snapshot_nodes[k]) +
                            " nodes: not taken, the run stopped at " +
                            std::to_string(plan.summary.nodes) + " nodes");
  return j;
}

}  // namespace sentinel
