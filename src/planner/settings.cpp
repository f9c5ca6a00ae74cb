// Planner settings and summaries.
#include <cassert>
#include <cmath>
#include <string>

#include "sentinel/error.hpp"
#include "sentinel/format.hpp"
#include "sentinel/planner.hpp"

namespace sentinel {
namespace {

void require_non_negative(const std::string& field, double value) {
  if (!std::isfinite(value) || value < 0.0)
    throw InputError(field, format_number(value), "must be a finite number >= 0");
}

}  // namespace

void PlannerSettings::set_limits(std::optional<std::size_t> nodes, std::optional<double> budget) {
  if (nodes)
    max_nodes = *nodes;
  else if (budget)
    max_nodes = 0;
  if (budget) time_budget = *budget;
}

void PlannerSettings::set_default_limits(const Scenario& scenario) {
  const PlannerSettings defaults;
  max_nodes = defaults.max_nodes;
  time_budget = defaults.time_budget;
  if (scenario.evader_count() > kExactOrderEvaders) {
    max_nodes = kManyEvadersNodes;
    time_budget = kManyEvadersSeconds;
  }
}

void PlannerSettings::validate() const {
  constexpr std::size_t kMaxNodes = 10'000'000;
  if (max_nodes > kMaxNodes)
    throw InputError("planner.max_nodes", std::to_string(max_nodes),
                     "must be at most " + std::to_string(kMaxNodes));
  require_non_negative("planner.time_budget", time_budget);
  if (max_nodes == 0 && time_budget == 0.0)
    throw InputError("planner.max_nodes", "0",
                     "set a node limit, a time budget (planner.time_budget), or both");
  require_non_negative("planner.min_spacing", min_spacing);
  require_non_negative("planner.gamma", gamma);
  if (!std::isfinite(choose_type_epsilon) || choose_type_epsilon <= 0.0)
    throw InputError("planner.choose_type_epsilon", format_number(choose_type_epsilon),
                     "must be a finite number > 0");
  require_non_negative("planner.bound_slack", bound_slack);
  if (std::isnan(rewire_lateness) || rewire_lateness < 0.0)
    throw InputError("planner.rewire_lateness", format_number(rewire_lateness),
                     "must be >= 0 seconds (inf: no limit)");
  if (threads > 1024)
    throw InputError("planner.threads", std::to_string(threads), "must be at most 1024 (0: all)");
  if (!std::isfinite(integration_tolerance) || integration_tolerance <= 0.0 ||
      integration_tolerance > 1e-5)
    throw InputError("planner.integration_tolerance", format_number(integration_tolerance),
                     "must be > 0 and at most 1e-5 (a fraction of the arena's larger side)");
}

StopCondition PlannerSettings::limits() const {
  return StopCondition::nodes(max_nodes) || StopCondition::seconds(time_budget);
}

std::string PlannerSummary::brief_report() const {
  std::string text = message + ": " + std::to_string(nodes) + " nodes in " +
                     format_number(std::round(seconds * 1e4) / 1e4) + " s, best " +
                     std::to_string(best.escapes) + (best.escapes == 1 ? " escape" : " escapes");
  if (std::isfinite(best.distance))
    text += ", distance " + format_number(std::round(best.distance * 1e6) / 1e6) + " m";
  return text;
}

}  // namespace sentinel
