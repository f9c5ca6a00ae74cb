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
    nlohmann::json node = {{"id", id},
                           {"position", point_to_json(n.position)},
                           {"parent", n.parent},
                           {"first_parent", n.first_parent},
                           {"added", n.added},
                           {"kind", edge_kind_name(n.kind)},
                           {"captured", n.captured.indices()},
                           {"escaped", n.escaped.indices()},
                           {"value", outcome_to_json(n.value)}};
    if (n.heading) node["heading"] = *n.heading;
    nodes.push_back(std::move(node));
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
  // Written only when off (a library caller's choice: the tool always prunes), so that every
  // plan written before the setting existed reads the same.
  if (!s.bound_pruning) j["settings"]["bound_pruning"] = false;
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
  // The count each snapshot was asked at: it may hold one node more, when the sample that
  // reached the count spawned a capture node (the pair is never split, docs/planner.md).
  for (std::size_t k = 0; k < plan.snapshots.size() && k < snapshot_nodes.size(); ++k)
    j["snapshots"][k]["stats"]["requested_nodes"] = snapshot_nodes[k];
  // A time budget may end the run before a requested snapshot: say so rather than drop it.
  for (std::size_t k = plan.snapshots.size(); k < snapshot_nodes.size(); ++k)
    j["warnings"].push_back("snapshot at " + std::to_string(snapshot_nodes[k]) +
                            " nodes: not taken, the run stopped at " +
                            std::to_string(plan.summary.nodes) + " nodes");
  return j;
}

namespace {

PlanTree read_tree(const JsonField& field, long long max_evader) {
  PlanTree tree;
  const JsonField nodes = field.at("nodes");
  if (nodes.size() == 0) nodes.fail("must hold at least the root");
  const long long count = static_cast<long long>(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const JsonField node = nodes.at(i);
    PlanTree::Node n;
    // A node's id is its index: the writer numbers them so, and parents name them by it.
    if (node.has("id") && node.at("id").integer(0, count - 1) != static_cast<long long>(i))
      node.at("id").fail("must be the node's index in the list (" + std::to_string(i) + ")");
    n.position = node.at("position").point();
    if (node.has("heading")) n.heading = node.at("heading").number();
    n.parent = static_cast<int>(node.at("parent").integer(-1, count - 1));
    // Older trees (and hand-made ones) may lack the insertion history; the current parent and
    // the list order stand in for it.
    n.first_parent = node.has("first_parent")
                         ? static_cast<int>(node.at("first_parent").integer(-1, count - 1))
                         : n.parent;
    n.added =
        node.has("added") ? static_cast<std::size_t>(node.at("added").integer(0, 1LL << 62)) : i;
    const std::string kind =
        node.has("kind") ? node.at("kind").string() : (n.parent < 0 ? "root" : "sample");
    if (kind == "root")
      n.kind = PlanTree::EdgeKind::root;
    else if (kind == "sample")
      n.kind = PlanTree::EdgeKind::sample;
    else if (kind == "spawn")
      n.kind = PlanTree::EdgeKind::spawn;
    else
      node.at("kind").fail("must be \"root\", \"sample\" or \"spawn\"");
    for (const char* key : {"captured", "escaped"})
      if (node.has(key)) {
        const JsonField set = node.at(key);
        EvaderSet& into = std::string(key) == "captured" ? n.captured : n.escaped;
        for (std::size_t c = 0; c < set.size(); ++c)
          into.insert(static_cast<std::size_t>(set.at(c).integer(0, max_evader)));
      }
    if (node.has("value"))
      n.value = node.at("value").outcome(static_cast<std::size_t>(max_evader) + 1);
    tree.nodes.push_back(std::move(n));
  }
  if (field.has("best")) tree.best = static_cast<int>(field.at("best").integer(-1, count - 1));
  return tree;
}

}  // namespace

PlanRecord read_plan_record(const JsonField& root, const PlanNeeds& needs) {
  PlanRecord plan;
  plan.document = read_result(root, needs.result);
  const long long max_evader =
      plan.document.scenario ? static_cast<long long>(plan.document.scenario->evader_count()) - 1
                             : 1'000'000;
  if (needs.progress || root.has("progress")) {
    const JsonField progress = root.at("progress");
    // plan_to_json writes a snapshot's "progress" empty (a snapshot records no run of its own):
    // only a reader that draws the improvements needs one.
    if (needs.progress && progress.size() == 0) progress.fail("must hold at least one point");
    for (std::size_t i = 0; i < progress.size(); ++i) {
      const JsonField entry = progress.at(i);
      PlannerProgress point;
      point.nodes = static_cast<std::size_t>(entry.at("nodes").integer(0, 1LL << 62));
      if (entry.has("seconds")) {
        point.seconds = entry.at("seconds").number();
        if (point.seconds < 0) entry.at("seconds").fail("must not be negative");
      }
      point.best = entry.outcome(static_cast<std::size_t>(max_evader) + 1);
      plan.progress.push_back(point);
    }
  }
  if (needs.tree || root.has("tree")) plan.tree = read_tree(root.at("tree"), max_evader);
  if (root.has("stats") && root.at("stats").has("nodes"))
    plan.nodes = static_cast<std::size_t>(root.at("stats").at("nodes").integer(0, 1LL << 62));
  if (root.has("stats") && root.at("stats").has("requested_nodes"))
    plan.requested_nodes =
        static_cast<std::size_t>(root.at("stats").at("requested_nodes").integer(1, 1LL << 62));
  if (needs.snapshots || root.has("snapshots")) {
    const JsonField snapshots = root.at("snapshots");
    if (snapshots.size() == 0) snapshots.fail("must hold at least one snapshot");
    PlanNeeds each;
    each.result.flight = true;
    each.tree = true;
    for (std::size_t i = 0; i < snapshots.size(); ++i) {
      plan.snapshots.push_back(read_plan_record(snapshots.at(i), each));
      if (!plan.snapshots.back().nodes) snapshots.at(i).at("stats").at("nodes");  // throws
    }
  }
  return plan;
}

}  // namespace sentinel
