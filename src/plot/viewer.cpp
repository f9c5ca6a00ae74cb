// viewer_html: the replay page with its data embedded in it.
#include <memory>
#include <string>

#include "figures.hpp"
#include "sentinel/closed_loop.hpp"
#include "sentinel/error.hpp"
#include "sentinel/planner.hpp"
#include "sentinel/plot.hpp"
#include "sentinel/result_json.hpp"
#include "viewer_page.hpp"

namespace sentinel {
namespace {

void replace_all(std::string& text, std::string_view from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}

std::string escape_html(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// The page's data is written from what the library's readers read, by the library's writers,
// under the names a result has (docs/json.md), so that the page's script reads checked values
// only. A member no reader reads (a plan's settings, a run's replans) is not on the page.

/// The members every result has: result_to_json of what was read, with the document's own
/// warnings (the writer would make them anew) and its stats only when it had some.
nlohmann::json common_data(const ResultDocument& document) {
  nlohmann::json data = result_to_json(*document.scenario, document.result, document.kind);
  data["warnings"] = document.warnings;
  if (!document.stats) data.erase("stats");
  return data;
}

/// A plan (or any result but a run): the common members, and a plan's own as plan_to_json
/// writes them — the progress, the tree, the size (stats.nodes, and a snapshot's
/// stats.requested_nodes) and the snapshots, each a plan.
nlohmann::json plan_data(const PlanRecord& record) {
  const ResultDocument& document = record.document;
  nlohmann::json data = common_data(document);
  if (document.kind != "plan" && !record.tree && record.progress.empty() &&
      record.snapshots.empty())
    return data;
  Plan plan;
  plan.result = document.result;
  plan.progress = record.progress;
  if (record.tree) plan.tree = std::make_shared<const PlanTree>(*record.tree);
  nlohmann::json written = plan_to_json(*document.scenario, plan);
  data["progress"] = std::move(written["progress"]);
  if (record.tree) data["tree"] = std::move(written["tree"]);
  if (record.nodes) data["stats"]["nodes"] = *record.nodes;
  if (record.requested_nodes) data["stats"]["requested_nodes"] = *record.requested_nodes;
  if (!record.snapshots.empty()) {
    data["snapshots"] = nlohmann::json::array();
    for (const PlanRecord& snapshot : record.snapshots)
      data["snapshots"].push_back(plan_data(snapshot));
  }
  return data;
}

/// A closed-loop run: the common members (the flown game), and the run's plan as its model
/// replays it ("planned") and the controllers' view ("series") as run_to_json writes them.
nlohmann::json run_data(const RunRecord& run) {
  nlohmann::json data = common_data(run.document);
  if (!run.planned && run.series.empty()) return data;
  ClosedLoopResult flown;
  if (run.planned) flown.planned = *run.planned;
  flown.series = run.series;
  flown.result = run.document.result;
  nlohmann::json written = run_to_json(*run.document.scenario, ClosedLoopSettings{}, flown);
  if (run.planned) data["planned"] = std::move(written["planned"]);
  if (!run.series.empty()) data["series"] = std::move(written["series"]);
  return data;
}

}  // namespace

std::string viewer_html(const nlohmann::json& result) {
  // Read whole (every member present is checked) by the reader of the document's kind, so
  // that a malformed result is an InputError instead of a page that fails in the browser.
  const JsonField root = JsonField::root(result, "", "the viewer");
  const ResultNeeds needs{.scenario = true, .flight = true};
  const PlanRecord plan =
      plot::read_checked([&] { return read_plan_record(root, {.result = needs}); });
  const Scenario& scenario = *plan.document.scenario;
  const nlohmann::json data =
      plan.document.kind == "run"
          ? run_data(plot::read_checked([&] { return read_run_record(root, needs); }))
          : plan_data(plan);

  // Inside <script> only "</script" could end the block early; JSON allows "<" to be written
  // as \u003c in strings, the only place it can occur, so no "<" is left at all.
  std::string json = data.dump();
  replace_all(json, "<", "\\u003c");
  const std::string title = "Sentinel replay: " + std::to_string(scenario.evader_count()) +
                            " evader" + (scenario.evader_count() == 1 ? "" : "s") +
                            ", k = " + plot::short_number(scenario.speed_ratio()) +
                            ", r = " + plot::short_number(scenario.pursuer.capture_radius) + " m";

  std::string page(plot::kViewerPage);
  replace_all(page, plot::kTitlePlaceholder, escape_html(title));
  // The JSON last: it must not be searched for placeholders.
  const std::size_t at = page.find(plot::kResultPlaceholder);
  page.replace(at, plot::kResultPlaceholder.size(), json);
  return page;
}

}  // namespace sentinel
