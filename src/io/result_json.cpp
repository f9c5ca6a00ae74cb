// Results as JSON: everything needed to replay a game with another simulator.
#include <cmath>

#include "sentinel/error.hpp"
#include "sentinel/io.hpp"
#include "sentinel/report.hpp"

namespace sentinel {
namespace {
nlohmann::json point(const Vec2& x) {
  return nlohmann::json::array({x.x(), x.y()});
}
}  // namespace

std::vector<std::string> report_warnings(const Scenario& scenario, const GameReport& report) {
  std::vector<std::string> warnings = validate(scenario);
  for (const CaptureEvent& c : report.captures)
    if (c.knife_edge)
      warnings.push_back("evader " + std::to_string(c.evader) +
                         " is caught on an open-loop leg that comes no closer than the capture "
                         "radius allows by a hair (a knife-edge): the continuous game may not "
                         "have this capture (docs/model.md, \"Knife-edge captures\")");
  return warnings;
}

void check_json_format(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object() || !j.contains("format"))
    throw InputError::plain(
        source, std::string("is not a Sentinel JSON: it has no \"format\": \"") + kJsonFormat +
                    "\" member (docs/json.md)");
  if (j["format"] != kJsonFormat)
    throw InputError(source + ": format", j["format"].dump(),
                     std::string("this build reads \"") + kJsonFormat + "\" only");
}

nlohmann::json outcome_to_json(const Outcome& outcome) {
  nlohmann::json j = {{"escapes", outcome.escapes}};
  j["distance"] = std::isfinite(outcome.distance) ? nlohmann::json(outcome.distance) : nullptr;
  return j;
}

nlohmann::json report_to_json(const Scenario& scenario, const GameReport& report,
                              const std::string& kind) {
  nlohmann::json captures = nlohmann::json::array();
  for (const CaptureEvent& c : report.captures)
    captures.push_back({{"evader", c.evader},
                        {"time", c.time},
                        {"point", point(c.point)},
                        {"distance", c.distance},
                        {"knife_edge", c.knife_edge}});
  nlohmann::json escapes = nlohmann::json::array();
  for (int i : report.escapes) {
    const EvaderState& ev = report.final_state.evaders[i];
    escapes.push_back(
        {{"evader", i},
         {"time", ev.event_time},
         {"point", point(ev.position)},
         {"reason",
          escape_reason(scenario, ev) == EscapeReason::safe_house ? "safe_house" : "time_limit"}});
  }
  nlohmann::json pursuer = nlohmann::json::array();
  for (const Vec2& x : report.trajectory.pursuer) pursuer.push_back(point(x));
  nlohmann::json evaders = nlohmann::json::array();
  for (const auto& path : report.trajectory.evaders) {
    nlohmann::json samples = nlohmann::json::array();
    for (const Vec2& x : path) samples.push_back(point(x));
    evaders.push_back(std::move(samples));
  }
  return {
      {"format", kJsonFormat},
      {"kind", kind},
      {"scenario", scenario_to_json(scenario)},
      {"warnings", report_warnings(scenario, report)},
      {"value", outcome_to_json(report.value)},
      {"exact", report.exact ? nlohmann::json(*report.exact) : nlohmann::json(nullptr)},
      {"order", report.order},
      {"captures", captures},
      {"escape_events", escapes},
      {"trajectory", {{"t", report.trajectory.t}, {"pursuer", pursuer}, {"evaders", evaders}}},
  };
}

}  // namespace sentinel

#include "sentinel/optimal_control.hpp"
#include "sentinel/planner.hpp"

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

namespace {
nlohmann::json points_json(const std::vector<Vec2>& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const Vec2& w : points) out.push_back(point(w));
  return out;
}
}  // namespace

nlohmann::json legs_to_json(const std::vector<PursuerLeg>& legs) {
  nlohmann::json out = nlohmann::json::array();
  for (const PursuerLeg& leg : legs) {
    nlohmann::json j = {{"waypoints", points_json(leg.waypoints)},
                        {"chase", leg.chase >= 0 ? nlohmann::json(leg.chase) : nullptr}};
    if (!leg.times.empty()) j["t"] = leg.times;
    out.push_back(std::move(j));
  }
  return out;
}

nlohmann::json simulation_to_json(const Scenario& scenario, const GameReport& report,
                                  const std::vector<PursuerLeg>& legs, bool write_legs,
                                  const std::vector<EvaderPolicyAssignment>& assignments) {
  nlohmann::json j = report_to_json(scenario, report, "simulation");
  j["waypoints"] = points_json(all_waypoints(legs));
  if (write_legs) j["legs"] = legs_to_json(legs);
  if (!assignments.empty()) {
    nlohmann::json names = nlohmann::json::array();
    for (const EvaderPolicyAssignment& a : assignments)
      names.push_back(std::to_string(a.evader) + "=" + a.policy.text());
    j["evader_policies"] = names;
  }
  return j;
}

nlohmann::json solution_to_json(const Scenario& scenario, const Solution& solution,
                                const std::string& kind) {
  nlohmann::json j = report_to_json(scenario, solution.report, kind);
  j["method"] = solution.method;
  j["waypoints"] = points_json(all_waypoints(solution.legs));
  j["legs"] = legs_to_json(solution.legs);
  return j;
}

nlohmann::json optimization_to_json(const Scenario& scenario, const OptimizeResult& result) {
  nlohmann::json j = solution_to_json(scenario, result.solution(), "optimization");
  const OptimizeSettings& s = result.settings;
  nlohmann::json solves = nlohmann::json::array();
  for (const CollocationSolve& c : result.solves)
    solves.push_back({{"order", c.order},
                      {"guess", initial_guess_name(c.guess)},
                      {"status", c.status},
                      {"iterations", c.iterations},
                      {"seconds", c.seconds},
                      {"objective", c.objective},
                      {"collocation_error", c.collocation_error},
                      {"mesh", c.mesh},
                      {"replayed", c.replayed ? outcome_to_json(*c.replayed) : nullptr},
                      {"waypoints", points_json(all_waypoints(c.legs))},
                      {"legs", legs_to_json(c.legs)}});
  nlohmann::json collocation = nullptr;
  if (!result.collocation.t.empty()) {
    nlohmann::json evaders = nlohmann::json::array();
    for (const auto& path : result.collocation.evaders) evaders.push_back(points_json(path));
    collocation = {{"t", result.collocation.t},
                   {"pursuer", points_json(result.collocation.pursuer)},
                   {"evaders", evaders}};
  }
  j["optimization"] = {
      {"settings",
       {{"init", initial_guess_name(s.init)},
        {"sharpness", s.sharpness},
        {"intervals", s.intervals},
        {"mesh_tolerance", s.mesh_tolerance},
        {"max_refinements", s.max_refinements},
        {"max_iterations", s.max_iterations},
        {"tolerance", s.tolerance},
        {"all_orders_up_to", s.all_orders_up_to},
        {"regularization", s.regularization},
        {"planner_nodes", s.init == InitialGuess::plan ? nlohmann::json(s.planner.max_nodes)
                                                       : nlohmann::json(nullptr)},
        {"planner_seed",
         s.init == InitialGuess::plan ? nlohmann::json(s.planner.seed) : nlohmann::json(nullptr)}}},
      {"plan", result.plan_value ? nlohmann::json{{"value", outcome_to_json(*result.plan_value)},
                                                  {"seconds", result.plan_seconds},
                                                  {"waypoints", points_json(result.plan_waypoints)}}
                                 : nlohmann::json(nullptr)},
      {"kept_plan", result.kept_plan},
      {"best_solve", result.best_solve >= 0 ? nlohmann::json(result.best_solve) : nullptr},
      {"solves", solves},
      {"collocation", collocation},
      {"seconds", result.seconds}};
  return j;
}

}  // namespace sentinel
