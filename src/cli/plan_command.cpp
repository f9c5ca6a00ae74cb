// `sentinel plan`: the main job — plan the pursuer's trajectory with the tree planner.
#include <unistd.h>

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
#include "sentinel/planner.hpp"
#include "sentinel/plot.hpp"
#include "table.hpp"

namespace sentinel::cli {
namespace {

/// The flags as typed: numbers are converted (and refused) by the tool, not by CLI11, so that
/// an error names the flag, its value and the rule. Empty: not given, the default applies.
struct PlanArguments {
  std::string scenario, out, rewire, snapshots, figure, kind, html;
  std::string nodes, time_budget, seed, min_spacing, gamma, epsilon, connect_candidates,
      rewire_lateness, threads;
  bool json = false, tree = false, progress = false;
};

std::vector<std::size_t> parse_counts(const std::string& text) {
  const std::string rule = "must be increasing positive node counts, e.g. 80,200,280,400";
  const std::vector<std::size_t> counts = parse_index_list(text, "--snapshots", rule);
  for (std::size_t j = 0; j < counts.size(); ++j)
    if (counts[j] == 0 || (j > 0 && counts[j] <= counts[j - 1]))
      throw InputError("--snapshots", text, rule);
  return counts;
}

/// The planner's own field names (PlannerSettings::validate) and the flags that set them.
constexpr std::pair<const char*, const char*> kSettingFlags[] = {
    {"planner.max_nodes", "--nodes"},
    {"planner.time_budget", "--time-budget"},
    {"planner.seed", "--seed"},
    {"planner.min_spacing", "--min-spacing"},
    {"planner.gamma", "--gamma"},
    {"planner.choose_type_epsilon", "--epsilon"},
    {"planner.connect_candidates", "--connect-candidates"},
    {"planner.rewire_lateness", "--rewire-lateness"},
    {"planner.threads", "--threads"},
};

/// The library names its own fields; on the command line the user typed flags.
InputError in_flag_terms(const InputError& e) {
  std::string field = e.field(), rule = e.rule();
  for (const auto& [name, flag] : kSettingFlags) {
    if (field == name) field = flag;
    for (std::size_t at; (at = rule.find(name)) != std::string::npos;)
      rule.replace(at, std::string(name).size(), flag);
  }
  return InputError(field, e.value(), rule);
}

PlannerSettings settings_from(const PlanArguments& o) {
  PlannerSettings s;  // every default is the library's own
  s.set_limits(o.nodes.empty()
                   ? std::nullopt
                   : std::optional<std::size_t>(parse_whole("--nodes", o.nodes, 0, 10'000'000)),
               o.time_budget.empty()
                   ? std::nullopt
                   : std::optional<double>(parse_real("--time-budget", o.time_budget, {})));
  if (s.max_nodes == 0 && s.time_budget == 0.0)
    throw InputError(o.nodes.empty() ? "--time-budget" : "--nodes",
                     o.nodes.empty() ? o.time_budget : o.nodes,
                     "a run needs a node limit (--nodes N), a time budget (--time-budget S), or "
                     "both");
  if (!o.seed.empty())
    s.seed = parse_whole("--seed", o.seed, 0, std::numeric_limits<std::uint64_t>::max());
  if (!o.min_spacing.empty()) s.min_spacing = parse_real("--min-spacing", o.min_spacing, {});
  if (!o.gamma.empty()) s.gamma = parse_real("--gamma", o.gamma, {});
  if (!o.epsilon.empty()) s.choose_type_epsilon = parse_real("--epsilon", o.epsilon, {0.0, false});
  if (!o.rewire.empty()) {
    if (o.rewire != "subtree" && o.rewire != "node")
      throw InputError("--rewire", o.rewire, "must be subtree or node");
    s.rewire_rule = o.rewire == "node" ? RewireRule::node : RewireRule::subtree;
  }
  if (!o.connect_candidates.empty())
    s.connect_candidates = parse_whole("--connect-candidates", o.connect_candidates, 0, 1'000'000);
  if (!o.rewire_lateness.empty())
    s.rewire_lateness = parse_real("--rewire-lateness", o.rewire_lateness, {0.0, true, true});
  if (!o.threads.empty()) s.threads = parse_threads(o.threads);
  try {
    s.validate();
  } catch (const InputError& e) {
    throw in_flag_terms(e);
  }
  return s;
}

/// What `plan` will draw, checked against the other flags before any work.
FigureKind figure_kind_of(const PlanArguments& o) {
  if (o.kind.empty()) return o.tree ? FigureKind::tree : FigureKind::plan;
  const FigureKind kind = parse_figure_kind(o.kind, "--kind");
  switch (kind) {
    case FigureKind::tree:
      if (!o.tree) throw InputError("--kind", o.kind, "draws the tree: add --tree");
      break;
    case FigureKind::progression:
      if (o.snapshots.empty())
        throw InputError("--kind", o.kind,
                         "draws the plan at several node counts: add --snapshots, e.g. "
                         "--snapshots 80,200,400");
      break;
    case FigureKind::comparison:
      throw InputError("--kind", o.kind,
                       "compares two results; plan draws its own only. Save both with --json "
                       "--out, then: sentinel plot A.json --compare B.json --out FIG");
    case FigureKind::feasibility:
      throw InputError("--kind", o.kind, "draws a map of many games: use sentinel map");
    default:
      break;
  }
  return kind;
}

/// Refuses flags that would otherwise do nothing, with what to do instead.
void check_flag_uses(const PlanArguments& o, const std::vector<std::size_t>& snapshots,
                     const PlannerSettings& settings) {
  const bool has_result_output = o.json || !o.figure.empty() || !o.html.empty();
  if (o.tree && !has_result_output)
    throw InputError("--tree", "given",
                     "only adds the tree to --json, --figure or --html; give one of them");
  if (!o.snapshots.empty() && !has_result_output)
    throw InputError("--snapshots", o.snapshots,
                     "only adds snapshots to --json, --figure (--kind progression) or --html; "
                     "give one of them");
  if (!o.kind.empty() && o.figure.empty())
    throw InputError("--kind", o.kind, "only applies to --figure FILE; give one");
  if (settings.max_nodes > 0 && !snapshots.empty() && snapshots.back() > settings.max_nodes)
    throw InputError("--snapshots", o.snapshots,
                     "asks for " + std::to_string(snapshots.back()) + " nodes, more than the " +
                         std::to_string(settings.max_nodes) +
                         " the run will grow (--nodes); every count must be at most that");
}

/// A one-line bar on a terminal's stderr, shown once the run has lasted a second.
class ProgressBar {
 public:
  ProgressBar(std::size_t nodes, double budget)
      : nodes_(nodes), budget_(budget), enabled_(progress_wanted()) {}
  ~ProgressBar() { clear(); }
  /// Erases the bar, so that what follows starts on a clean line.
  void clear() {
    if (shown_) std::cerr << "\r\033[K" << std::flush;
    shown_ = false;
  }
  void update(const PlannerProgress& p) {
    if (!enabled_ || p.seconds < 1.0) return;
    shown_ = true;
    double fraction = 0.0;
    if (nodes_ > 0) fraction = std::max(fraction, static_cast<double>(p.nodes) / nodes_);
    if (budget_ > 0.0) fraction = std::max(fraction, p.seconds / budget_);
    fraction = std::min(fraction, 1.0);
    const int width = 30, filled = static_cast<int>(fraction * width);
    std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] "
              << p.nodes << " nodes, " << fixed(p.seconds, 1) << " s, best " << outcome_text(p.best)
              << "\033[K" << std::flush;
  }

 private:
  std::size_t nodes_;
  double budget_;
  bool enabled_, shown_ = false;
};

int run_plan(const PlanArguments& o) {
  refuse_outputs_over_inputs({{"--out", o.out}, {"--figure", o.figure}, {"--html", o.html}},
                             {{"scenario", o.scenario}});
  // Every flag and every output path is checked before the run, which may take long.
  PlannerSettings settings = settings_from(o);
  const std::vector<std::size_t> snapshots =
      o.snapshots.empty() ? std::vector<std::size_t>{} : parse_counts(o.snapshots);
  // Neither limit given: the library's defaults for this game's size (many evaders: fewer
  // nodes and a time budget), known once the scenario is read.
  const Scenario sc = read_scenario(o.scenario);
  if (o.nodes.empty() && o.time_budget.empty()) settings.set_default_limits(sc);
  check_flag_uses(o, snapshots, settings);
  FigureOptions figure_options;
  if (!o.figure.empty()) {
    check_figure_path("--figure", o.figure);
    figure_options.kind = figure_kind_of(o);
    figure_options.output_field = "--figure";
  }
  check_report_path("--out", o.out, o.json);
  Outputs outputs;
  outputs.claim("--out", o.out);
  if (!o.figure.empty()) outputs.claim("--figure", o.figure);
  if (!o.html.empty()) outputs.claim("--html", o.html);

  Table progress_table({"nodes", "seconds", "escapes", "distance (m)"});
  ProgressBar bar(settings.max_nodes, settings.time_budget);
  sentinel::PlanOptions options;
  options.progress = [&](const PlannerProgress& p) {
    bar.update(p);
    if (o.progress && p.improved)
      progress_table.add({std::to_string(p.nodes), fixed(p.seconds, 4),
                          std::to_string(p.best.escapes),
                          std::isfinite(p.best.distance) ? fixed(p.best.distance, 6) : "-"});
  };
  options.snapshot_nodes = snapshots;
  options.keep_tree = o.tree;
  options.stop = interrupted();  // Ctrl-C: the plan of the tree grown so far is written
  const Plan result = plan(sc, settings, options);
  bar.clear();  // before anything else is printed

  const nlohmann::json j = plan_to_json(sc, result, snapshots);
  std::ostringstream progress_text;
  if (o.progress) {
    progress_text << "progress (best value as the tree grows)\n";
    progress_table.print(progress_text);
  }
  std::ostringstream out;
  if (o.json) {
    out << j.dump() << "\n";
  } else {
    if (o.progress) out << progress_text.str() << "\n";
    const Flight& r = result.result.flight;
    out << "plan: " << outcome_text(r.value) << "\n";
    out << order_lines(r) << "waypoints: " << result.waypoints().size() << "\n\n";
    print_events(out, sc, r);
    out << "\n" << result.summary.brief_report() << "\n";
  }
  outputs.set_text("--out", out.str());
  if (!o.figure.empty())
    outputs.write_file("--figure", [&](const std::string& temporary) {
      render_figure(j, temporary, figure_options);
    });
  if (!o.html.empty()) outputs.set_text("--html", viewer_html(j));
  outputs.commit();
  // With --json the standard output is the JSON; the progress table goes to stderr.
  if (o.progress && o.json) std::cerr << progress_text.str();
  print_warnings(j["warnings"].get<std::vector<std::string>>());
  return 0;
}

}  // namespace

void register_plan_command(CLI::App& app) {
  static PlanArguments o;
  const PlannerSettings d;  // the help states the library's own defaults
  const auto fallback = [](const std::string& text) { return " (default: " + text + ")"; };
  auto* cmd = app.add_subcommand(
      "plan", "Plan the pursuer's trajectory with the anytime tree planner (docs/planner.md)");
  cmd->add_option("scenario", o.scenario, "Scenario file (the built-in one when left out)");
  cmd->add_option("--nodes", o.nodes,
                  "Stop at this many tree nodes (0: no node limit)" +
                      fallback(std::to_string(d.max_nodes) + "; beyond " +
                               std::to_string(PlannerSettings::kExactOrderEvaders) + " evaders " +
                               std::to_string(PlannerSettings::kManyEvadersNodes) + " or " +
                               format_number(PlannerSettings::kManyEvadersSeconds) +
                               " s, whichever first; none with --time-budget alone"))
      ->type_name("N");
  cmd->add_option("--time-budget", o.time_budget,
                  "Stop after this many seconds (0: none). Alone, the run takes that long; a "
                  "timed run is not reproducible, but --nodes (its JSON stats.nodes) --seed is")
      ->type_name("S");
  cmd->add_option("--seed", o.seed,
                  "Seed of every random choice" + fallback(std::to_string(d.seed)))
      ->type_name("N");
  cmd->add_option("--min-spacing", o.min_spacing,
                  "Minimum sample spacing, m (0: automatic, shrinking as the tree grows)" +
                      fallback(format_number(d.min_spacing)))
      ->type_name("M");
  cmd->add_option("--gamma", o.gamma,
                  "Near radius factor γ of γ·sqrt(log n / n), m (0: automatic)" +
                      fallback(format_number(d.gamma)))
      ->type_name("M");
  cmd->add_option(
         "--epsilon", o.epsilon,
         "ε of ChooseType (thesis eq. 4.4), > 0" + fallback(format_number(d.choose_type_epsilon)))
      ->type_name("X");
  cmd->add_option("--rewire", o.rewire,
                  "Rewire rule: subtree (thesis §4.4.2) or node (§4.3.4)" +
                      fallback(d.rewire_rule == RewireRule::node ? "node" : "subtree"))
      ->type_name("RULE");
  cmd->add_option("--connect-candidates", o.connect_candidates,
                  "Candidate parents steered per sample, earliest arrival first (0: all, as the "
                  "thesis)" +
                      fallback(std::to_string(d.connect_candidates)))
      ->type_name("N");
  cmd->add_option("--rewire-lateness", o.rewire_lateness,
                  "Rewire only where the new parent arrives at most this many seconds later "
                  "(inf: always, as the thesis)" +
                      fallback(format_number(d.rewire_lateness)))
      ->type_name("S");
  cmd->add_option("--threads", o.threads,
                  "Threads to use (0: every core; the plan is the same)" +
                      fallback(std::to_string(d.threads)))
      ->type_name("N");
  cmd->add_flag("--json", o.json, "Print the plan as JSON (docs/json.md)");
  cmd->add_flag("--tree", o.tree,
                "Include every tree node in the JSON and the viewer (and draw it in --figure)");
  cmd->add_option("--snapshots", o.snapshots,
                  "Also record the plan at these node counts, e.g. 80,200,280,400 (for --json, "
                  "--figure --kind progression, --html)");
  cmd->add_flag("--progress", o.progress,
                "Print the best value against nodes and time (on stderr with --json)");
  cmd->add_option("--out", o.out, "Write to this file instead of standard output");
  cmd->add_option("--figure", o.figure, "Draw the plan to this file (.svg, .png or .pdf)");
  cmd->add_option("--kind", o.kind,
                  "Figure kind: plan, tree, progression, convergence, timeseries (default: tree "
                  "with --tree, else plan)");
  cmd->add_option("--html", o.html, "Write the animated viewer to this HTML file");
  add_command(cmd, [] { return run_plan(o); });
}

}  // namespace sentinel::cli
