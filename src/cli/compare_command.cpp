// `sentinel compare SCENARIO...`: per scenario, the tree planner against the collocation from
// the plan (polishing) and from the straight chase (the thesis' GPOPS check, chapter 5), every
// value re-simulated with the exact model (docs/optimal_control.md).
#include <cmath>
#include <iostream>
#include <limits>

#include "commands.hpp"
#include "flags.hpp"
#include "interrupt.hpp"
#include "outputs.hpp"
#include "progress.hpp"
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

std::string gap_text(const std::optional<double>& g) {
  return g ? fixed(*g, 5) : "-";
}

int run_compare(const CompareArguments& o) {
  std::vector<NamedPath> inputs;
  for (const std::string& path : o.scenarios) inputs.push_back({"scenario", path});
  refuse_outputs_over_inputs({{"--out", o.out}}, inputs);
  OptimizeSettings settings;
  if (!o.nodes.empty()) settings.planner.max_nodes = parse_whole("--nodes", o.nodes, 1, 10'000'000);
  if (!o.seed.empty())
    settings.planner.seed =
        parse_whole("--seed", o.seed, 0, std::numeric_limits<std::uint64_t>::max());
  if (!o.iterations.empty())
    settings.max_iterations = parse_whole("--max-iterations", o.iterations, 1, 1'000'000);
  settings.validate();
  check_report_path("--out", o.out, o.json);
  Outputs outputs;
  outputs.claim("--out", o.out);
  std::vector<Scenario> scenarios;
  for (const std::string& path : o.scenarios) scenarios.push_back(read_scenario(path));

  std::vector<Comparison> rows;
  std::vector<std::string> warnings;
  Table table({"scenario", "plan (m)", "plan s", "from plan (m)", "from straight (m)", "solver s",
               "polish gain (m)", "plan - straight (m)"});
  // Two optimisations per scenario (from the plan, from the straight chase).
  ProgressLine progress(2 * scenarios.size(), "optimisations");
  std::size_t optimised = 0;
  const auto tell = [&](const OptimizeProgress& p) {
    progress.update(
        optimised,
        std::string(p.phase == OptimizeProgress::Phase::plan ? "planning " : "solving orders of ") +
            o.scenarios[optimised / 2]);
  };
  for (std::size_t k = 0; k < scenarios.size(); ++k) {
    OptimizeSettings polish = settings;
    polish.init = InitialGuess::plan;
    OptimizeSettings naive = settings;
    naive.init = InitialGuess::straight;
    OptimizeResult from_plan = optimize(scenarios[k], polish, interrupted(), tell);
    ++optimised;
    OptimizeResult from_straight = optimize(scenarios[k], naive, interrupted(), tell);
    ++optimised;
    progress.update(optimised);
    Comparison c{o.scenarios[k], std::move(from_plan), std::move(from_straight)};
    if (was_interrupted()) return interrupted_status();  // (a part of a table: nothing written)
    const Outcome& plan_value = *c.from_plan.plan_value;
    const double solver_seconds = c.from_plan.result.stats.seconds - c.from_plan.plan_seconds +
                                  c.from_straight.result.stats.seconds;
    table.add({o.scenarios[k], value_text(plan_value), fixed(c.from_plan.plan_seconds, 2),
               value_text(c.from_plan.result.value()) + (c.from_plan.kept_plan ? " (plan)" : ""),
               value_text(c.from_straight.result.value()), fixed(solver_seconds, 2),
               gap_text(capture_gap(plan_value, c.from_plan.result.value())),
               gap_text(capture_gap(c.from_straight.result.value(), plan_value))});
    // An evader the clock stopped, in either solution: said, per scenario.
    for (const OptimizeResult* r : {&c.from_plan, &c.from_straight})
      for (const std::string& w : time_limit_warnings(scenarios[k], r->result.flight))
        warnings.push_back(o.scenarios[k] + ": " + w);
    rows.push_back(std::move(c));
  }
  progress.clear();
  if (o.json) {
    nlohmann::json j = comparison_to_json(rows, settings);
    j["warnings"] = warnings;
    outputs.set_text("--out", j.dump() + "\n");
  } else {
    std::ostringstream text;
    table.print(text);
    text << "\nvalues: closest capture distance, re-simulated with the exact model; "
            "\"(plan)\": no solution beat the plan\n";
    outputs.set_text("--out", text.str());
  }
  outputs.commit();
  print_warnings(warnings);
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
