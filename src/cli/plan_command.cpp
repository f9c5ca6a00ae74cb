// `sentinel plan`: the main job — plan the pursuer's trajectory with the tree planner.
#include <unistd.h>

#include <cmath>
#include <iostream>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/table.hpp"
#include "sentinel/error.hpp"
#include "sentinel/io.hpp"
#include "sentinel/planner.hpp"

namespace sentinel::cli {
namespace {

struct PlanOptions {
  std::string scenario, out, rewire = "subtree", snapshots, figure, kind, html;
  std::size_t nodes = 1000;
  double time_budget = 0.0, min_spacing = 0.0, gamma = 0.0, epsilon = 1.0;
  std::uint64_t seed = 1;
  bool json = false, tree = false, progress = false;
  std::size_t connect_candidates = PlannerSettings{}.connect_candidates;
  double rewire_lateness = PlannerSettings{}.rewire_lateness;
  std::size_t threads = PlannerSettings{}.threads;
};

std::vector<std::size_t> parse_counts(const std::string& text) {
  const std::string rule = "must be increasing positive node counts, e.g. 80,200,280,400";
  const std::vector<std::size_t> counts = parse_index_list(text, "--snapshots", rule);
  for (std::size_t j = 0; j < counts.size(); ++j)
    if (counts[j] == 0 || (j > 0 && counts[j] <= counts[j - 1]))
      throw InputError("--snapshots", text, rule);
  return counts;
}

std::string outcome_text(const Outcome& o) {
  std::string text = std::to_string(o.escapes) + " escape" + (o.escapes == 1 ? "" : "s");
  if (std::isfinite(o.distance)) text += ", closest capture " + fixed(o.distance, 5) + " m";
  return text;
}

/// A one-line bar on a terminal's stderr, shown once the run has lasted a second.
class ProgressBar {
 public:
  ProgressBar(std::size_t nodes, double budget)
      : nodes_(nodes), budget_(budget), enabled_(isatty(STDERR_FILENO)) {}
  ~ProgressBar() {
    if (shown_) std::cerr << "\r\033[K" << std::flush;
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

int run_plan(const PlanOptions& o) {
  const Scenario sc = o.scenario.empty() ? default_scenario() : load_scenario(o.scenario);
  PlannerSettings settings;
  settings.max_nodes = o.nodes;
  settings.time_budget = o.time_budget;
  settings.seed = o.seed;
  settings.min_spacing = o.min_spacing;
  settings.gamma = o.gamma;
  settings.choose_type_epsilon = o.epsilon;
  settings.rewire_rule = o.rewire == "node" ? RewireRule::node : RewireRule::subtree;
  settings.connect_candidates = o.connect_candidates;
  settings.rewire_lateness = o.rewire_lateness;
  settings.threads = o.threads;
  settings.validate();
  const std::vector<std::size_t> snapshots =
      o.snapshots.empty() ? std::vector<std::size_t>{} : parse_counts(o.snapshots);
  check_figure_options(o.figure, o.kind, o.html);

  std::ostringstream progress_lines;
  if (o.progress) progress_lines << "progress (best value as the tree grows)\n";
  Table progress_table({"nodes", "seconds", "escapes", "distance (m)"});
  ProgressBar bar(settings.max_nodes, settings.time_budget);
  const Plan result = plan(
      sc, settings,
      [&](const PlannerProgress& p) {
        bar.update(p);
        if (o.progress && p.improved)
          progress_table.add({std::to_string(p.nodes), fixed(p.seconds, 4),
                              std::to_string(p.best.escapes),
                              std::isfinite(p.best.distance) ? fixed(p.best.distance, 6) : "-"});
      },
      snapshots);

  const nlohmann::json j = plan_to_json(sc, result, o.tree || !snapshots.empty());
  std::ostringstream out;
  if (o.json) {
    out << j.dump() << "\n";
  } else {
    if (o.progress) {
      progress_table.print(progress_lines);
      out << progress_lines.str() << "\n";
    }
    const GameReport& r = result.report;
    out << "plan: " << outcome_text(r.value) << "\n";
    out << "order: ";
    for (std::size_t k = 0; k < r.order.size(); ++k) out << (k ? ", " : "") << r.order[k];
    out << order_note(r) << "\nwaypoints: " << result.waypoints.size() << "\n\n";
    print_events(out, r);
    out << "\n" << result.summary.brief_report() << "\n";
  }
  render_requested_figures(j, o.figure, o.kind, o.html);
  write_output(o.out, out.str());
  return 0;
}

}  // namespace

void register_plan_command(CLI::App& app) {
  static PlanOptions o;
  auto* cmd = app.add_subcommand(
      "plan", "Plan the pursuer's trajectory with the anytime tree planner (docs/planner.md)");
  cmd->add_option("scenario", o.scenario, "Scenario file (the built-in one when left out)");
  cmd->add_option("--nodes", o.nodes, "Stop at this many tree nodes (0: no node limit)")
      ->capture_default_str();
  cmd->add_option("--time-budget", o.time_budget, "Stop after this many seconds (0: none)")
      ->capture_default_str();
  cmd->add_option("--seed", o.seed, "Seed of every random choice")->capture_default_str();
  cmd->add_option("--min-spacing", o.min_spacing,
                  "Minimum sample spacing, m (0: automatic, shrinking as the tree grows)")
      ->capture_default_str();
  cmd->add_option("--gamma", o.gamma, "Near radius factor γ of γ·sqrt(log n / n), m (0: automatic)")
      ->capture_default_str();
  cmd->add_option("--epsilon", o.epsilon, "ε of ChooseType (thesis eq. 4.4)")
      ->capture_default_str();
  cmd->add_option("--rewire", o.rewire, "Rewire rule: subtree (thesis §4.4.2) or node (§4.3.4)")
      ->check(CLI::IsMember({"subtree", "node"}))
      ->capture_default_str();
  cmd->add_option("--connect-candidates", o.connect_candidates,
                  "Candidate parents steered per sample, earliest arrival first (0: all, as the "
                  "thesis)")
      ->capture_default_str();
  cmd->add_option("--rewire-lateness", o.rewire_lateness,
                  "Rewire only where the new parent arrives at most this many seconds later "
                  "(inf: always, as the thesis)")
      ->capture_default_str();
  cmd->add_option("--threads", o.threads, "Threads to use (0: every core; the plan is the same)")
      ->capture_default_str();
  cmd->add_flag("--json", o.json, "Print the plan as JSON");
  cmd->add_flag("--tree", o.tree, "Include every tree node in the JSON (and draw it in --figure)");
  cmd->add_option("--snapshots", o.snapshots,
                  "Also record the plan at these node counts, e.g. 80,200,280,400");
  cmd->add_flag("--progress", o.progress, "Print the best value against nodes and time");
  cmd->add_option("--out", o.out, "Write to this file instead of standard output");
  cmd->add_option("--figure", o.figure, "Draw the plan to this file (.svg, .png or .pdf)");
  cmd->add_option("--kind", o.kind,
                  "Figure kind: plan, tree, progression, convergence, timeseries (default: tree "
                  "with --tree, else plan)");
  cmd->add_option("--html", o.html, "Write the animated viewer to this HTML file");
  add_command(cmd, [] { return run_plan(o); });
}

}  // namespace sentinel::cli
