#include <cmath>
// Optimisation results as JSON (docs/json.md "optimization").
#include "sentinel/optimal_control.hpp"
#include "sentinel/result_json.hpp"

namespace sentinel {
nlohmann::json optimization_to_json(const Scenario& scenario, const OptimizeResult& result) {
  nlohmann::json j = result_to_json(scenario, result.result, "optimization");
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
                      {"waypoints", points_to_json(all_waypoints(c.legs))},
                      {"legs", legs_to_json(c.legs)}});
  nlohmann::json collocation = nullptr;
  if (!result.collocation.t.empty()) collocation = trajectory_to_json(result.collocation);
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
        {"time_budget", s.time_budget},
        {"planner_nodes", s.init == InitialGuess::plan ? nlohmann::json(s.planner.max_nodes)
                                                       : nlohmann::json(nullptr)},
        {"planner_seed",
         s.init == InitialGuess::plan ? nlohmann::json(s.planner.seed) : nlohmann::json(nullptr)}}},
      {"plan", result.plan_value
                   ? nlohmann::json{{"value", outcome_to_json(*result.plan_value)},
                                    {"seconds", result.plan_seconds},
                                    {"waypoints", points_to_json(result.plan_waypoints)}}
                   : nlohmann::json(nullptr)},
      {"kept_plan", result.kept_plan},
      {"best_solve", result.best_solve >= 0 ? nlohmann::json(result.best_solve) : nullptr},
      {"solves", solves},
      {"collocation", collocation},
      {"seconds", result.result.stats.seconds}};
  return j;
}

std::optional<double> capture_gap(const Outcome& a, const Outcome& b) {
  if (a.escapes != b.escapes || !std::isfinite(a.distance) || !std::isfinite(b.distance))
    return std::nullopt;
  return b.distance - a.distance;
}

nlohmann::json comparison_to_json(const std::vector<Comparison>& rows,
                                  const OptimizeSettings& settings) {
  const auto gap = [](const std::optional<double>& g) {
    return g ? nlohmann::json(*g) : nlohmann::json(nullptr);
  };
  nlohmann::json scenarios = nlohmann::json::array();
  for (const Comparison& c : rows) {
    const Outcome& plan_value = *c.from_plan.plan_value;
    scenarios.push_back(
        {{"scenario", c.scenario},
         {"plan", {{"value", outcome_to_json(plan_value)}, {"seconds", c.from_plan.plan_seconds}}},
         {"from_plan",
          {{"value", outcome_to_json(c.from_plan.result.value())},
           {"kept_plan", c.from_plan.kept_plan},
           {"seconds", c.from_plan.result.stats.seconds - c.from_plan.plan_seconds}}},
         {"from_straight",
          {{"value", outcome_to_json(c.from_straight.result.value())},
           {"seconds", c.from_straight.result.stats.seconds}}},
         {"polish_gain", gap(capture_gap(plan_value, c.from_plan.result.value()))},
         {"plan_minus_straight", gap(capture_gap(c.from_straight.result.value(), plan_value))}});
  }
  return {{"format", kJsonFormat},
          {"kind", "comparison"},
          {"planner_nodes", settings.planner.max_nodes},
          {"planner_seed", settings.planner.seed},
          {"max_iterations", settings.max_iterations},
          {"scenarios", scenarios}};
}

}  // namespace sentinel
