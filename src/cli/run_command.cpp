// `sentinel run`: a plan flown by simulated robots under noisy motion capture, open loop or
// replanning while the pursuer moves, once or as a Monte Carlo over noise seeds
// (docs/closed-loop.md).
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

#include "commands.hpp"
#include "flags.hpp"
#include "interrupt.hpp"
#include "outputs.hpp"
#include "progress.hpp"
#include "sentinel/closed_loop.hpp"
#include "sentinel/error.hpp"
#include "sentinel/format.hpp"
#include "sentinel/io.hpp"
#include "sentinel/planner.hpp"
#include "sentinel/plot.hpp"
#include "table.hpp"

namespace sentinel::cli {
namespace {

/// The flags as typed (empty: not given; the scenario file's closed_loop section, else the
/// library's default, applies).
struct RunArguments {
  std::string scenario, plan, out, figure, kind, html;
  std::string nodes, seed, replan_hz, replan_budget, replan_nodes, noise, heading_noise, latency,
      dropout, control_rate, trials, threads;
  std::vector<std::string> evader_policies;
  bool json = false, replan_background = false;
};

/// The library's field names and the flags that set them, for errors about a flag's value.
constexpr std::pair<const char*, const char*> kFlags[] = {
    {"closed_loop.replan.rate", "--replan-hz"},
    {"closed_loop.replan.budget", "--replan-budget"},
    {"closed_loop.replan.nodes", "--replan-nodes"},
    {"closed_loop.motion_capture.position_noise", "--noise"},
    {"closed_loop.motion_capture.heading_noise", "--heading-noise"},
    {"closed_loop.motion_capture.latency", "--latency"},
    {"closed_loop.motion_capture.dropout", "--dropout"},
    {"closed_loop.control_rate", "--control-rate"},
};

/// The loop's settings: the scenario file's section, then the flags over it. Numbers are read
/// unchecked here (any finite number, or as the flag's type allows) so that the one validator
/// states every rule; an error about a value a flag set names the flag.
ClosedLoopSettings loop_settings(const RunArguments& o, const std::string& scenario_text,
                                 std::vector<std::string>& flags_given) {
  ClosedLoopSettings s = scenario_text.empty()
                             ? ClosedLoopSettings{}
                             : read_closed_loop_settings(scenario_text, "scenario " + o.scenario);
  const RealRule any{0.0, true, false, true};
  const auto real = [&](const std::string& text, const char* flag, double& field) {
    if (text.empty()) return;
    field = parse_real(flag, text, any);
    flags_given.emplace_back(flag);
  };
  real(o.replan_hz, "--replan-hz", s.replan.rate);
  real(o.replan_budget, "--replan-budget", s.replan.budget);
  real(o.noise, "--noise", s.motion_capture.position_noise);
  real(o.heading_noise, "--heading-noise", s.motion_capture.heading_noise);
  real(o.latency, "--latency", s.motion_capture.latency);
  real(o.dropout, "--dropout", s.motion_capture.dropout);
  real(o.control_rate, "--control-rate", s.control_rate);
  if (!o.replan_nodes.empty()) {
    s.replan.nodes = parse_whole("--replan-nodes", o.replan_nodes, 2, 10'000'000);
    flags_given.emplace_back("--replan-nodes");
  }
  if (o.replan_background) {
    // As on a vehicle: the loop paced to the wall clock, the replans racing it.
    s.replan.background = true;
    s.real_time = true;
    flags_given.emplace_back("--replan-background");
  }
  if (!o.seed.empty())
    s.seed = parse_whole("--seed", o.seed, 0, std::numeric_limits<std::uint64_t>::max());
  if (!o.evader_policies.empty()) {
    // The flags replace the file's list: a run's policies are read in one place.
    s.evader_policies.clear();
    for (const std::string& text : o.evader_policies) {
      const auto [evader, policy] = parse_evader_policy(text, "--evader-policy");
      s.evader_policies.push_back({evader, policy, "--evader-policy"});
    }
  }
  return s;
}

InputError in_flag_terms(const InputError& e, const std::vector<std::string>& given) {
  for (const auto& [name, flag] : kFlags)
    if (e.field() == name && std::find(given.begin(), given.end(), flag) != given.end())
      return InputError(flag, e.value(), e.rule());
  return e;
}

std::string capture_cell(const std::vector<CaptureEvent>& events, int evader, bool time) {
  for (const CaptureEvent& c : events)
    if (c.evader == evader) return time ? fixed(c.time, 2) : fixed(c.distance, 5);
  return "escaped";
}

std::string policy_name(const ClosedLoopSettings& s, int evader) {
  for (const EvaderPolicyAssignment& a : s.evader_policies)
    if (a.evader == evader) return a.policy.text();
  return "isaacs";
}

void print_text(std::ostream& out, const std::string& scenario_name, const Scenario& sc,
                const std::string& plan_line, const ClosedLoopSettings& s,
                const ClosedLoopResult& r, const TrialsSummary* trials) {
  out << "scenario: " << scenario_name << "\n";
  out << "plan: " << plan_line << "\n";
  out << "loop: control " << format_number(s.control_rate) << " Hz, motion capture "
      << format_number(s.motion_capture.rate) << " Hz (sigma "
      << format_number(s.motion_capture.position_noise) << " m, "
      << format_number(s.motion_capture.heading_noise) << " rad, latency "
      << format_number(s.motion_capture.latency) << " s, dropout "
      << format_number(s.motion_capture.dropout) << "), seed " << s.seed << "\n";
  if (s.replan.rate > 0.0)
    out << "replanning: " << format_number(s.replan.rate) << " Hz, budget "
        << format_number(s.replan.budget) << " s, " << s.replan.nodes << " nodes; "
        << r.replans.size() << " replans\n";
  else
    out << "replanning: off (the plan is flown open loop)\n";
  out << "\n";
  Table table({"evader", "policy", "planned (m)", "at (s)", "achieved (m)", "at (s)"});
  for (std::size_t i = 0; i < sc.evader_count(); ++i) {
    const int e = static_cast<int>(i);
    table.add({std::to_string(i), policy_name(s, e), capture_cell(r.planned.captures, e, false),
               capture_cell(r.planned.captures, e, true),
               capture_cell(r.result.flight.captures, e, false),
               capture_cell(r.result.flight.captures, e, true)});
  }
  table.print(out);
  out << "\nplanned:  " << outcome_text(r.planned.value) << "\n";
  out << "achieved: " << outcome_text(r.result.flight.value) << "\n";
  out << "stationary turns: " << r.stationary_turns << ", game time flown " << fixed(r.seconds, 2)
      << " s\n";
  if (trials) {
    const auto text = [](const Outcome& o) {
      return o.escapes > 0 ? std::to_string(o.escapes) + (o.escapes == 1 ? " escape" : " escapes")
                           : fixed(o.distance, 5) + " m";
    };
    out << "\ntrials: " << trials->outcomes.size() << " (seeds " << s.seed << " to "
        << s.seed + trials->outcomes.size() - 1 << ")\n";
    out << "  median " << text(trials->median) << ", 5th percentile " << text(trials->p5)
        << ", 95th percentile " << text(trials->p95) << "\n";
    out << "  escape rate " << fixed(trials->escape_rate, 3);
    if (s.replan.rate > 0.0)
      out << ", " << fixed(trials->mean_replans, 1) << " replans per trial, "
          << trials->replans_cut_short << " cut short by the budget";
    out << "\n";
  }
}

int run_run(const RunArguments& o) {
  refuse_outputs_over_inputs({{"--out", o.out}, {"--figure", o.figure}, {"--html", o.html}},
                             {{"scenario", o.scenario}, {"--plan", o.plan}});
  if (!o.plan.empty() && !o.nodes.empty())
    throw InputError("--nodes", o.nodes,
                     "plans the run; with --plan FILE the plan is read instead: give one");
  std::vector<std::string> given;
  const std::string scenario_text =
      o.scenario.empty() ? "" : read_file_text(o.scenario, "scenario");
  ClosedLoopSettings settings = loop_settings(o, scenario_text, given);
  if (o.replan_background && settings.replan.rate == 0.0)
    throw InputError("--replan-background", "given",
                     "applies to replanning only: give --replan-hz (or closed_loop.replan.rate)");
  // The other replanning flags would do nothing without replanning either.
  if (settings.replan.rate == 0.0)
    for (const auto& [flag, text] : {std::pair{"--replan-budget", &o.replan_budget},
                                     std::pair{"--replan-nodes", &o.replan_nodes}})
      if (!text->empty())
        throw InputError(flag, *text,
                         "applies to replanning only: give --replan-hz (or "
                         "closed_loop.replan.rate)");
  std::size_t trials = 0;
  if (!o.trials.empty()) trials = parse_whole("--trials", o.trials, 1, 1'000'000);
  std::size_t threads = 0;
  if (!o.threads.empty()) threads = parse_threads(o.threads);
  FigureOptions figure;
  figure.output_field = "--figure";
  if (!o.kind.empty()) {
    if (o.figure.empty())
      throw InputError("--kind", o.kind, "only chooses the kind of --figure; give --figure FILE");
    figure.kind = parse_figure_kind(o.kind, "--kind");
    if (figure.kind != FigureKind::timeseries && figure.kind != FigureKind::plan)
      throw InputError("--kind", o.kind, "must be timeseries or plan for a run");
  }
  if (!o.threads.empty() && o.trials.empty())
    throw InputError("--threads", o.threads, "only applies to --trials N; give --trials");
  if (!o.figure.empty()) check_figure_path("--figure", o.figure);
  check_report_path("--out", o.out, o.json);
  Outputs outputs;
  outputs.claim("--out", o.out);
  if (!o.figure.empty()) outputs.claim("--figure", o.figure);
  if (!o.html.empty()) outputs.claim("--html", o.html);

  // The plan file (when given) is read first: a result carries its own scenario, flown when
  // no SCENARIO is given.
  std::optional<ResultDocument> file;
  if (!o.plan.empty()) file = read_path_file(o.plan, "--plan");
  Scenario sc;
  std::string name;
  if (!o.scenario.empty()) {
    sc = read_scenario_text(scenario_text, o.scenario);
    name = o.scenario;
  } else if (file && file->scenario) {
    sc = *file->scenario;
    name = "the one in " + o.plan;
  } else {
    sc = default_robot_scenario();
    name = "built-in robot case (thesis §6.3, Fig. 6.4)";
  }
  try {
    settings.validate(sc);
  } catch (const InputError& e) {
    throw in_flag_terms(e, given);
  }

  // The plan: read (as `simulate --waypoints` reads one), or grown here.
  Result plan;
  std::string plan_line;
  if (file) {
    if (file->scenario && scenario_to_json(*file->scenario) != scenario_to_json(sc))
      throw InputError(
          "--plan", o.plan,
          "was made for another scenario than " + name + " (give the scenario it was made for)");
    plan = path_result(sc, *file, "--plan ");
    plan_line = o.plan + ": " + outcome_text(plan.value());
  } else {
    PlannerSettings planner;
    planner.max_nodes =
        o.nodes.empty() ? kRunPlanNodes : parse_whole("--nodes", o.nodes, 1, 10'000'000);
    planner.seed = settings.seed;
    const Plan grown = sentinel::plan(sc, planner);
    plan = grown.result;
    plan_line = "tree, " + std::to_string(planner.max_nodes) + " nodes (seed " +
                std::to_string(planner.seed) + "): " + outcome_text(plan.value());
  }

  // Ctrl-C: a run cut short is no game to report, and nothing is written.
  const ClosedLoopResult result = run_closed_loop(sc, plan, settings, interrupted());
  std::optional<TrialsSummary> summary;
  if (trials > 0 && !was_interrupted()) {
    ProgressLine progress(trials, "trials");
    summary = run_trials(sc, plan, settings, trials, threads, interrupted(),
                         [&](std::size_t done) { progress.update(done); });
  }
  if (was_interrupted()) return interrupted_status();
  const nlohmann::json j = run_to_json(sc, settings, result, summary ? &*summary : nullptr);
  if (o.json) {
    outputs.set_text("--out", j.dump() + "\n");
  } else {
    std::ostringstream text;
    print_text(text, name, sc, plan_line, settings, result, summary ? &*summary : nullptr);
    outputs.set_text("--out", text.str());
  }
  // Without --kind, the kind `sentinel plot` draws of the saved run: the same figure either way.
  if (o.kind.empty()) figure.kind = default_figure_kind(j);
  if (!o.figure.empty())
    outputs.write_file("--figure",
                       [&](const std::string& temporary) { render_figure(j, temporary, figure); });
  if (!o.html.empty()) outputs.set_text("--html", viewer_html(j));
  outputs.commit();
  print_warnings(j["warnings"].get<std::vector<std::string>>());
  return 0;
}

}  // namespace

void register_run_command(CLI::App& app) {
  static RunArguments o;
  auto* cmd = app.add_subcommand(
      "run",
      "Fly a plan with simulated robots under noisy motion capture, open loop or replanning, "
      "and report the planned and achieved outcome (docs/closed-loop.md)");
  cmd->add_option("scenario", o.scenario,
                  "Scenario file, maybe with a closed_loop section (default: the --plan file's "
                  "own scenario, else the built-in robot case, thesis §6.3)");
  cmd->add_option("--plan", o.plan,
                  "Fly this result (sentinel plan|optimize --json) instead of planning here");
  cmd->add_option("--nodes", o.nodes, "Plan with this many nodes (default 200, as the thesis)");
  cmd->add_option("--seed", o.seed,
                  "Seed of every random choice: the plan, the noise, noisy evaders (default 1)");
  cmd->add_option("--replan-hz", o.replan_hz, "Replan this many times per second (default 0: off)");
  cmd->add_option("--replan-budget", o.replan_budget,
                  "Seconds each replan may take; its plan takes over that much later (default "
                  "0.5, at most the replan period)");
  cmd->add_option("--replan-nodes", o.replan_nodes, "Node limit of each replan (default 150)");
  cmd->add_flag("--replan-background", o.replan_background,
                "Replan on a thread of its own, as a vehicle does, the loop paced to the wall "
                "clock: a plan takes over once it is ready, a newer replan cancels one still "
                "running (the run then depends on the machine)");
  cmd->add_option("--noise", o.noise, "Motion capture position noise sigma, m (default 0.0005)");
  cmd->add_option("--heading-noise", o.heading_noise,
                  "Motion capture heading noise sigma, rad (default 0.002)");
  cmd->add_option("--latency", o.latency, "Motion capture latency, s (default 0)");
  cmd->add_option("--dropout", o.dropout,
                  "Probability that a robot is missing from a frame (default 0)");
  cmd->add_option("--control-rate", o.control_rate, "Control periods per second (default 50)");
  cmd->add_option("--evader-policy", o.evader_policies,
                  "I=KIND: evader I is isaacs (default), straight, noisy[:SIGMA[:HOLD]] or "
                  "scripted:X,Y;X,Y;... (repeatable)");
  cmd->add_option("--trials", o.trials,
                  "Also fly N noise seeds (seed, seed+1, ...) and report the distribution");
  cmd->add_option("--threads", o.threads, "Threads for --trials (default 0: every core)");
  cmd->add_flag("--json", o.json, "Print the run as JSON (kind run, docs/json.md)");
  cmd->add_option("--out", o.out, "Write to this file instead of stdout");
  cmd->add_option("--figure", o.figure,
                  "Draw the run to this file (.svg, .png, .pdf; --kind, default plan)");
  cmd->add_option(
      "--kind", o.kind,
      "Figure kind for --figure: plan (default: flown over planned paths) or timeseries");
  cmd->add_option("--html", o.html, "Write the animated viewer to this HTML file");
  add_command(cmd, [] { return run_run(o); });
}

}  // namespace sentinel::cli
