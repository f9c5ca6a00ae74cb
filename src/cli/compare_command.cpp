// `sentinel compare SCENARIO...`: per scenario, the tree planner against the collocation from
// the plan (polishing) and from the straight chase (the thesis' GPOPS check, chapter 5), every
// value re-simulated with the exact model (docs/optimal_control.md).
#include <cmath>
#include <iostream>
#include <limits>

#include "commands.hpp"
#include "flags.hpp"
#include "outputs.hpp"
#include "sentinel/error.hpp"
#include "sentinel/format.hpp"
#include "sentinel/io.hpp"
#include "sentinel/optimal_control.hpp"
#include "sentinel/result_json.hpp"
#include "table.hpp"

namespace sentinel::cli {
namespace {

struct CompareArguments {
  std::vector<std::string> scenarios;
  std::string nodes, seed, iterations, out;
  bool json = false;
};

std::string value_text(const Outcome& o) {
  if (o.escapes > 0) return std::to_string(o.escapes) + " esc";
  return std::isfinite(o.distance) ? fixed(o.distance, 5) : "-";
}

/// b − a in metres when both capture everyone, else "-".
nlohmann::json gap(const Outcome& a, const Outcome& b) {
  if (a.escapes != b.escapes || !std::isfinite(a.distance) || !std::isfinite(b.distance))
    return nullptr;
  return b.distance - a.distance;
}

std::string gap_text(const nlohmann::json& g) {
  return g.is_null() ? "-" : fixed(g.get<double>(), 5);
}

int run_compare(const CompareArguments& o) {
  OptimizeSettings settings;
  if (!o.nodes.empty()) settings.planner.max_nodes = parse_whole("--nodes", o.nodes, 1, 10'000'000);
  if (!o.seed.empty())
    settings.planner.seed =
        parse_whole("--seed", o.seed, 0, std::numeric_limits<std::uint64_t>::max());
  if (!o.iterations.empty())
    settings.max_iterations = parse_whole("--max-iterations", o.iterations, 1, 1'000'000);
  settings.validate();
  Outputs outputs;
  outputs.claim("--out", o.out);
  std::vector<Scenario> scenarios;
  for (const std::string& path : o.scenarios) scenarios.push_back(load_scenario(path));

  nlohmann::json rows = nlohmann::json::array();
  Table table({"scenario", "plan (m)", "plan s", "from plan (m)", "from straight (m)", "solver s",
               "polish gain (m)", "plan - straight (m)"});
  for (std::size_t k = 0; k < scenarios.size(); ++k) {
    OptimizeSettings polish = settings;
    polish.init = InitialGuess::plan;
    const OptimizeResult from_plan = optimize(scenarios[k], polish);
    OptimizeSettings naive = settings;
    naive.init = InitialGuess::straight;
    const OptimizeResult from_straight = optimize(scenarios[k], naive);
    const Outcome& plan_value = *from_plan.plan_value;
    const double solver_seconds = from_plan.result.stats.seconds - from_plan.plan_seconds +
                                  from_straight.result.stats.seconds;
    const nlohmann::json polish_gain = gap(plan_value, from_plan.result.value());
    const nlohmann::json versus_straight = gap(from_straight.result.value(), plan_value);
    rows.push_back(
        {{"scenario", o.scenarios[k]},
         {"plan", {{"value", outcome_to_json(plan_value)}, {"seconds", from_plan.plan_seconds}}},
         {"from_plan",
          {{"value", outcome_to_json(from_plan.result.value())},
           {"kept_plan", from_plan.kept_plan},
           {"seconds", from_plan.result.stats.seconds - from_plan.plan_seconds}}},
         {"from_straight",
          {{"value", outcome_to_json(from_straight.result.value())},
           {"seconds", from_straight.result.stats.seconds}}},
         {"polish_gain", polish_gain},
         {"plan_minus_straight", versus_straight}});
    table.add({o.scenarios[k], value_text(plan_value), fixed(from_plan.plan_seconds, 2),
               value_text(from_plan.result.value()) + (from_plan.kept_plan ? " (plan)" : ""),
               value_text(from_straight.result.value()), fixed(solver_seconds, 2),
               gap_text(polish_gain), gap_text(versus_straight)});
  }
  if (o.json) {
    outputs.set_text("--out", nlohmann::json{{"format", kJsonFormat},
                                             {"kind", "comparison"},
                                             {"planner_nodes", settings.planner.max_nodes},
                                             {"planner_seed", settings.planner.seed},
                                             {"max_iterations", settings.max_iterations},
                                             {"scenarios", rows}}
                                      .dump() +
                                  "\n");
  } else {
    std::ostringstream text;
    table.print(text);
    text << "\nvalues: closest capture distance, re-simulated with the exact model; "
            "\"(plan)\": no solution beat the plan\n";
    outputs.set_text("--out", text.str());
  }
  outputs.commit();
  return 0;
}

}  // namespace

void register_compare_command(CLI::App& app) {
  static CompareArguments o;
  auto* cmd = app.add_subcommand(
      "compare",
      "Per scenario: the tree planner against the collocation from the plan and from the "
      "straight chase (thesis chapter 5; docs/optimal_control.md)");
  cmd->add_option("scenarios", o.scenarios, "Scenario files")->required();
  cmd->add_option("--nodes", o.nodes, "The plans' nodes (default 1000)");
  cmd->add_option("--seed", o.seed, "The plans' seed (default 1)");
  cmd->add_option("--max-iterations", o.iterations, "Ipopt iterations per solve (default 3000)");
  cmd->add_flag("--json", o.json, "Print the table as JSON");
  cmd->add_option("--out", o.out, "Write to this file instead of stdout");
  add_command(cmd, [] { return run_compare(o); });
}

}  // namespace sentinel::cli
