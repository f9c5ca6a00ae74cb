// `sentinel optimize`: the game as a multi-phase optimal-control problem, solved by
// collocation with Ipopt from a plan or a naive guess, every solution re-simulated with the
// exact model (docs/optimal_control.md).
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

#include "commands.hpp"
#include "flags.hpp"
#include "interrupt.hpp"
#include "outputs.hpp"
#include "progress.hpp"
#include "sentinel/error.hpp"
#include "sentinel/format.hpp"
#include "sentinel/io.hpp"
#include "sentinel/optimal_control.hpp"
#include "sentinel/plot.hpp"
#include "table.hpp"

namespace sentinel::cli {
namespace {

struct OptimizeArguments {
  std::string scenario, init = "plan", out, figure;
  std::string nodes, seed, sharpness, intervals, mesh_tolerance, refinements, iterations,
      time_budget;
  bool json = false;
};

OptimizeSettings settings_from(const OptimizeArguments& o) {
  OptimizeSettings s;
  if (o.init != "plan" && o.init != "straight")
    throw InputError("--init", o.init,
                     "must be plan (start from a tree plan) or straight (the one-by-one chase)");
  s.init = o.init == "plan" ? InitialGuess::plan : InitialGuess::straight;
  if (s.init == InitialGuess::straight)
    for (const auto& [flag, value] :
         {std::pair<const char*, const std::string&>{"--nodes", o.nodes}, {"--seed", o.seed}})
      if (!value.empty()) throw InputError(flag, value, "only applies to --init plan");
  if (!o.nodes.empty()) s.planner.max_nodes = parse_whole("--nodes", o.nodes, 1, 10'000'000);
  if (!o.seed.empty())
    s.planner.seed = parse_whole("--seed", o.seed, 0, std::numeric_limits<std::uint64_t>::max());
  if (!o.sharpness.empty()) s.sharpness = parse_real("--sharpness", o.sharpness, {0.0, false});
  if (!o.intervals.empty()) s.intervals = parse_whole("--intervals", o.intervals, 2, 1000);
  if (!o.mesh_tolerance.empty())
    s.mesh_tolerance = parse_real("--mesh-tolerance", o.mesh_tolerance, {0.0, false});
  if (!o.refinements.empty())
    s.max_refinements = parse_whole("--max-refinements", o.refinements, 0, 20);
  if (!o.iterations.empty())
    s.max_iterations = parse_whole("--max-iterations", o.iterations, 1, 1'000'000);
  if (!o.time_budget.empty())
    s.time_budget = parse_real("--time-budget", o.time_budget, {0.0, true});
  s.validate();
  return s;
}

std::string order_text(const std::vector<int>& order) {
  std::string text;
  for (int i : order) {
    if (!text.empty()) text += ',';
    text += std::to_string(i);
  }
  return text;
}

void print_text(std::ostream& out, const std::string& scenario_name, const Scenario& sc,
                const OptimizeResult& r) {
  out << "scenario: " << scenario_name << "\n";
  if (r.plan_value)
    out << "plan (" << r.settings.planner.max_nodes << " nodes, seed " << r.settings.planner.seed
        << "): " << outcome_text(*r.plan_value) << " in " << fixed(r.plan_seconds, 2) << " s\n";
  out << "\n";
  Table table({"order", "guess", "Ipopt", "iterations", "NLP value (m)", "replayed", "mesh",
               "error (m)", "seconds"});
  for (const CollocationSolve& c : r.solves) {
    std::string mesh;
    for (std::size_t m : c.mesh) {
      if (!mesh.empty()) mesh += '+';  // piece by piece: GCC 12 warns falsely on "" + string
      mesh += std::to_string(m);
    }
    table.add({order_text(c.order), initial_guess_name(c.guess), c.status,
               std::to_string(c.iterations), fixed(c.objective, 5),
               c.replayed ? outcome_text(*c.replayed) : "-", mesh, scientific(c.collocation_error),
               fixed(c.seconds, 2)});
  }
  table.print(out);
  out << "\n";
  if (r.kept_plan)
    out << "no solution beat the plan: the plan's own path is reported\n";
  else if (r.best_solve >= 0)
    out << "best: order " << order_text(r.solves[static_cast<std::size_t>(r.best_solve)].order)
        << " from the "
        << initial_guess_name(r.solves[static_cast<std::size_t>(r.best_solve)].guess) << " guess\n";
  out << "value (exact model, re-simulated): " << outcome_text(r.result.value()) << "\n";
  if (r.plan_value && !r.kept_plan && std::isfinite(r.plan_value->distance) &&
      r.result.value().escapes == r.plan_value->escapes)
    out << "gain over the plan: " << fixed(r.result.value().distance - r.plan_value->distance, 5)
        << " m\n";
  out << "\n";
  print_events(out, sc, r.result.flight);
  out << "\ntime: " << fixed(r.result.stats.seconds, 2) << " s\n";
}

int run_optimize(const OptimizeArguments& o) {
  refuse_outputs_over_inputs({{"--out", o.out}, {"--figure", o.figure}},
                             {{"scenario", o.scenario}});
  const OptimizeSettings settings = [&] {
    try {
      return settings_from(o);
    } catch (const InputError& e) {
      // The library names its own fields; on the command line they are flags.
      std::string field = e.field();
      const std::pair<const char*, const char*> names[] = {
          {"optimize.sharpness", "--sharpness"},
          {"optimize.intervals", "--intervals"},
          {"optimize.mesh_tolerance", "--mesh-tolerance"},
          {"optimize.max_refinements", "--max-refinements"},
          {"optimize.max_iterations", "--max-iterations"},
          {"optimize.time_budget", "--time-budget"},
          {"planner.max_nodes", "--nodes"},
          {"planner.seed", "--seed"}};
      for (const auto& [name, flag] : names)
        if (field == name) field = flag;
      throw InputError(field, e.value(), e.rule());
    }
  }();
  if (!o.figure.empty()) check_figure_path("--figure", o.figure);
  check_report_path("--out", o.out, o.json);
  Outputs outputs;
  outputs.claim("--out", o.out);
  if (!o.figure.empty()) outputs.claim("--figure", o.figure);
  const Scenario sc = read_scenario(o.scenario);

  // Ctrl-C stops it with the best result so far, which is written (termination cancelled).
  ProgressLine progress(settings.planner.max_nodes, "plan nodes");
  const OptimizeResult result =
      optimize(sc, settings, interrupted(), [&](const OptimizeProgress& p) {
        if (p.phase == OptimizeProgress::Phase::orders && p.done == 1)
          progress.set_total(p.total, "capture orders solved");
        progress.update(p.done, p.best ? "best " + outcome_text(*p.best) : "");
      });
  progress.clear();
  const nlohmann::json j = optimization_to_json(sc, result);
  if (o.json) {
    outputs.set_text("--out", j.dump() + "\n");
  } else {
    std::ostringstream text;
    print_text(text, o.scenario.empty() ? "built-in" : o.scenario, sc, result);
    outputs.set_text("--out", text.str());
  }
  if (!o.figure.empty()) {
    FigureOptions figure;
    figure.kind = FigureKind::plan;
    figure.output_field = "--figure";
    outputs.write_file("--figure",
                       [&](const std::string& temporary) { render_figure(j, temporary, figure); });
  }
  outputs.commit();
  print_warnings(j["warnings"].get<std::vector<std::string>>());
  return 0;
}

}  // namespace

void register_optimize_command(CLI::App& app) {
  static OptimizeArguments o;
  auto* cmd = app.add_subcommand(
      "optimize",
      "Solve the game by collocation with Ipopt from a plan or a naive guess; every solution "
      "re-simulated with the exact model (docs/optimal_control.md)");
  cmd->add_option("scenario", o.scenario, "Scenario file (the built-in one when left out)");
  cmd->add_option("--init", o.init,
                  "plan: polish a tree plan (default; never reports less than the plan); "
                  "straight: start from the one-by-one chase in every order");
  cmd->add_option("--nodes", o.nodes, "With --init plan: the plan's nodes (default 1000)");
  cmd->add_option("--seed", o.seed, "With --init plan: the plan's seed (default 1)");
  cmd->add_option("--sharpness", o.sharpness,
                  "zeta, per arena scale: sharpness of the evader's smoothed switch (default 500)");
  cmd->add_option("--intervals", o.intervals,
                  "Collocation intervals per phase on the first mesh (default 10)");
  cmd->add_option("--mesh-tolerance", o.mesh_tolerance,
                  "Largest interval error, in arena scales, before refining (default 2e-7)");
  cmd->add_option("--max-refinements", o.refinements, "Mesh refinement passes (default 4)");
  cmd->add_option("--max-iterations", o.iterations, "Ipopt iterations per solve (default 3000)");
  cmd->add_option("--time-budget", o.time_budget,
                  "Seconds the whole optimisation may take, plan and solves included (default 0: "
                  "none); then the best result so far is reported");
  cmd->add_flag("--json", o.json, "Print the result as JSON (kind optimization, docs/json.md)");
  cmd->add_option("--out", o.out, "Write to this file instead of stdout");
  cmd->add_option("--figure", o.figure, "Draw the replayed game to this file (.svg, .png, .pdf)");
  add_command(cmd, [] { return run_optimize(o); });
}

}  // namespace sentinel::cli
