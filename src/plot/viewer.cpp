// viewer_html: the replay page with the result embedded in it.
#include <string>

#include "figures.hpp"
#include "result_view.hpp"
#include "viewer_page.hpp"
#include "sentinel/error.hpp"
#include "sentinel/plot.hpp"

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

}  // namespace

std::string viewer_html(const nlohmann::json& result) {
  if (!result.is_object())
    throw InputError("result", result.type_name(), "must be a JSON object written by Sentinel");
  // The page trusts its data; checking it here turns a malformed result into an InputError
  // instead of a page that fails in the browser.
  const plot::Field root(result, "", "the viewer");
  const plot::ScenarioView scenario = plot::read_scenario(root);
  plot::read_plan(root, scenario, root.has("tree"));
  if (!root.has("tree") && root.has("snapshots") && root.at("snapshots").size() > 0)
    plot::read_plan(root.at("snapshots").at(root.at("snapshots").size() - 1), scenario, true);
  // A closed-loop run's plan and its filters' estimates, drawn beside the flown chase.
  plot::read_planned(root, scenario);
  plot::read_series(root, scenario.evader_count());

  // Inside <script> only "</script" could end the block early; JSON allows "<" to be written
  // as \u003c in strings, the only place it can occur, so no "<" is left at all.
  std::string json = result.dump();
  replace_all(json, "<", "\\u003c");
  const std::string title = "Sentinel replay: " + std::to_string(scenario.evader_count()) +
                            " evader" + (scenario.evader_count() == 1 ? "" : "s") +
                            ", k = " + plot::short_number(scenario.speed_ratio()) +
                            ", r = " + plot::short_number(scenario.capture_radius) + " m";

  std::string page(plot::kViewerPage);
  replace_all(page, plot::kTitlePlaceholder, escape_html(title));
  // The JSON last: it must not be searched for placeholders.
  const std::size_t at = page.find(plot::kResultPlaceholder);
  page.replace(at, plot::kResultPlaceholder.size(), json);
  return page;
}

}  // namespace sentinel
