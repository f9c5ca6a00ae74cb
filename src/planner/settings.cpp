// Planner settings, stop conditions and summaries.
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

StopCondition StopCondition::nodes(std::size_t count) {
  StopCondition c;
  c.max_nodes_ = count;
  return c;
}

StopCondition StopCondition::seconds(double budget) {
  StopCondition c;
  c.max_seconds_ = budget;
  return c;
}

StopCondition StopCondition::cancelled(const std::atomic<bool>& flag) {
  StopCondition c;
  c.cancel_ = &flag;
  return c;
}

StopCondition operator||(const StopCondition& a, const StopCondition& b) {
  StopCondition c;
  // (Two different flags cannot be composed: one condition watches one flag.)
  assert(!(a.cancel_ && b.cancel_ && a.cancel_ != b.cancel_));
  c.cancel_ = a.cancel_ ? a.cancel_ : b.cancel_;
  c.max_nodes_ = a.max_nodes_ == 0   ? b.max_nodes_
                 : b.max_nodes_ == 0 ? a.max_nodes_
                                     : std::min(a.max_nodes_, b.max_nodes_);
  c.max_seconds_ = a.max_seconds_ == 0.0   ? b.max_seconds_
                   : b.max_seconds_ == 0.0 ? a.max_seconds_
                                           : std::min(a.max_seconds_, b.max_seconds_);
  return c;
}

StopCondition StopCondition::from(const PlannerSettings& settings) {
  return StopCondition::nodes(settings.max_nodes) || StopCondition::seconds(settings.time_budget);
}

bool StopCondition::reached(std::size_t nodes, double seconds) const {
  return (max_nodes_ > 0 && nodes >= max_nodes_) ||
         (max_seconds_ > 0.0 && seconds >= max_seconds_) || is_cancelled();
}

std::string StopCondition::describe(std::size_t nodes, double seconds) const {
  if (max_nodes_ > 0 && nodes >= max_nodes_)
    return "node limit reached (" + std::to_string(nodes) + " >= " + std::to_string(max_nodes_) +
           ")";
  if (max_seconds_ > 0.0 && seconds >= max_seconds_)
    return "time budget spent (" + format_number(max_seconds_) + " s)";
  if (is_cancelled()) return "cancelled";
  return "running";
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
