// The viewer page is self-contained and carries the result as the library read it: every member
// a reader reads, written again by the library's writers. (That it runs is checked in a real
// browser by tests/viewer; a closed-loop run's extras are run in one here, when there is a
// Chromium.)
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "plot_test_support.hpp"
#include "sentinel/closed_loop.hpp"
#include "sentinel/error.hpp"
#include "sentinel/planner.hpp"
#include "sentinel/plot.hpp"

namespace sentinel {
namespace {

const std::string kDataOpen = R"(<script type="application/json" id="sentinel-result">)";

/// The JSON text embedded in the page.
std::string embedded_json(const std::string& page) {
  const std::size_t start = page.find(kDataOpen);
  if (start == std::string::npos) return "";
  const std::size_t from = start + kDataOpen.size();
  return page.substr(from, page.find("</script>", from) - from);
}

TEST(ViewerHtml, EmbedsTheResultIntact) {
  // A plan holding only members the readers read comes back whole: tree, progress, snapshots.
  const nlohmann::json result = plot_test::planner_result(3, 40);
  const std::string page = viewer_html(result);
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(nlohmann::json::parse(embedded_json(page)), result);
}

TEST(ViewerHtml, EmbedsWhatWasReadNotTheDocument) {
  // A member no reader reads is not on the page; a value the page shows is the one read.
  nlohmann::json result = plot_test::planner_result(2, 30);
  nlohmann::json extra = result;
  extra["note"] = "not part of any result";
  extra["settings"] = {{"seed", 7}};
  const nlohmann::json embedded = nlohmann::json::parse(embedded_json(viewer_html(extra)));
  EXPECT_EQ(embedded, result);
}

/// `document` without the members `keys` (where it has them).
nlohmann::json without(nlohmann::json document, std::initializer_list<const char*> keys) {
  for (const char* key : keys) document.erase(key);
  return document;
}

TEST(ViewerHtml, APlanTheLibraryWroteComesBackButForWhatNoReaderReads) {
  const Scenario scenario = default_scenario();
  PlannerSettings settings;
  settings.max_nodes = 60;
  PlanOptions options;
  options.snapshot_nodes = {20, 40};
  nlohmann::json written =
      plan_to_json(scenario, plan(scenario, settings, options), options.snapshot_nodes);
  const nlohmann::json embedded = nlohmann::json::parse(embedded_json(viewer_html(written)));
  // read_plan_record reads neither the settings nor the planner's counters in the stats.
  const auto read = [](nlohmann::json plan) {
    plan = without(plan, {"settings"});
    plan["stats"] =
        without(plan["stats"], {"value_evaluations", "bound_skips", "rewires", "cut_short"});
    return plan;
  };
  written = read(written);
  for (nlohmann::json& snapshot : written["snapshots"]) snapshot = read(snapshot);
  ASSERT_EQ(written["snapshots"].size(), 2u);
  EXPECT_EQ(embedded, written);
}

TEST(ViewerHtml, ARunTheLibraryWroteComesBackButForWhatNoReaderReads) {
  const Scenario scenario = default_robot_scenario();
  PlannerSettings settings;
  settings.max_nodes = 40;
  const Result planned = plan(scenario, settings).result;
  const ClosedLoopSettings loop;
  const nlohmann::json written =
      run_to_json(scenario, loop, run_closed_loop(scenario, planned, loop));
  const nlohmann::json embedded = nlohmann::json::parse(embedded_json(viewer_html(written)));
  // read_run_record reads the flown game, the plan's replay and the series only.
  EXPECT_EQ(embedded, without(written, {"comparison", "replans", "replans_skipped",
                                        "stationary_turns", "seconds", "closed_loop"}));
}

TEST(ViewerHtml, NeedsNothingFromTheNetwork) {
  const std::string page = viewer_html(plot_test::played_result(2));
  for (const char* external :
       {"http://", "https://", "//cdn", "<link", "src=", "@import", "url(", "@font-face"})
    EXPECT_EQ(page.find(external), std::string::npos) << external;
  EXPECT_NE(page.find("<canvas"), std::string::npos);
  EXPECT_NE(page.find("id=\"errors\""), std::string::npos);
  EXPECT_NE(page.find("id=\"selftest\""), std::string::npos);
}

TEST(ViewerHtml, TextInTheResultCannotEndTheDataBlock) {
  nlohmann::json result = plot_test::played_result(1);
  const std::string text = "</script><script>alert('x')</script><!--";
  result["warnings"].push_back(text);
  result["method"] = text;
  const std::string page = viewer_html(result);
  const std::string json = embedded_json(page);
  EXPECT_EQ(json.find('<'), std::string::npos);
  const nlohmann::json embedded = nlohmann::json::parse(json);
  EXPECT_EQ(embedded["warnings"], result["warnings"]);
  EXPECT_EQ(embedded["method"], text);
}

TEST(ViewerHtml, MalformedResultsAreInputErrors) {
  nlohmann::json result = plot_test::played_result(2);
  result.erase("trajectory");
  try {
    viewer_html(result);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "trajectory");
  }
  nlohmann::json bad_tree = plot_test::planner_result(2, 20);
  bad_tree["tree"]["nodes"][4]["parent"] = "root";
  EXPECT_THROW(viewer_html(bad_tree), InputError);
  EXPECT_THROW(viewer_html(nlohmann::json(3)), InputError);
}

TEST(ViewerHtml, EmbedsARunWithItsPlanAndSeriesAndHasTheirControls) {
  const nlohmann::json run = plot_test::run_result(2);
  const std::string page = viewer_html(run);
  // All but the count of stationary turns, which no reader reads (the series flags them).
  nlohmann::json read = run;
  read.erase("stationary_turns");
  const nlohmann::json embedded = nlohmann::json::parse(embedded_json(page));
  EXPECT_TRUE(embedded == read) << nlohmann::json::diff(read, embedded).dump(1);
  EXPECT_NE(page.find("id=\"show-planned\""), std::string::npos);
  EXPECT_NE(page.find("id=\"show-estimate\""), std::string::npos);
}

/// A Chromium to run pages in: $SENTINEL_CHROMIUM, else a usual install; "" when none.
std::string chromium() {
  if (const char* path = std::getenv("SENTINEL_CHROMIUM"))
    return access(path, X_OK) == 0 ? path : "";
  for (const char* path : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (access(path, X_OK) == 0) return path;
  return "";
}

/// The DOM of `html` after its #selftest ran in headless Chromium (5 s of virtual time).
std::string selftest_dom(const std::string& html) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("sentinel_viewer_html_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path page = dir / "run.html";
  std::ofstream(page) << html;
  const std::string command =
      "timeout 90 '" + chromium() +
      "' --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking"
      " --disable-component-update --disable-sync --user-data-dir='" +
      (dir / "profile").string() + "' --virtual-time-budget=5000 --dump-dom 'file://" +
      page.string() + "#selftest' 2>/dev/null";
  std::string dom;
  if (FILE* out = popen(command.c_str(), "r")) {
    char buffer[65536];
    for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, out)) > 0;) dom.append(buffer, n);
    pclose(out);
  }
  std::error_code ignored;
  fs::remove_all(dir, ignored);
  return dom;
}

/// The text of the page's #selftest element (its report), "" when missing.
std::string selftest_report(const std::string& dom) {
  const std::size_t start = dom.find("<pre id=\"selftest\"");
  if (start == std::string::npos) return "";
  return dom.substr(start, dom.find("</pre>", start) - start);
}

TEST(ViewerHtml, ARunsPlannedPathsAndKalmanEstimatesAreDrawnInABrowser) {
  if (chromium().empty()) GTEST_SKIP() << "no Chromium: the run's drawing was NOT tested";
  // The page's self-test hides each extra and expects the canvas to change, then shows it
  // again and expects the first drawing back: so each is drawn, and drawn from the data.
  const std::string run = selftest_report(selftest_dom(viewer_html(plot_test::run_result(2))));
  EXPECT_NE(run.find("data-result=\"pass\""), std::string::npos) << run;
  for (const char* check : {"ok hiding the planned paths redraws",
                            "ok showing the planned paths again restores the drawing",
                            "ok hiding the Kalman estimates redraws",
                            "ok showing the Kalman estimates again restores the drawing",
                            "ok tree controls hidden without a tree",
                            "ok run controls shown for a run", "ok no script errors"})
    EXPECT_NE(run.find(check), std::string::npos) << check << "\n" << run;
  // Without the fields there is nothing to hide, and the page says nothing about it.
  nlohmann::json plain = plot_test::run_result(2);
  plain.erase("planned");
  plain.erase("series");
  const std::string report = selftest_report(selftest_dom(viewer_html(plain)));
  EXPECT_NE(report.find("data-result=\"pass\""), std::string::npos) << report;
  EXPECT_EQ(report.find("planned"), std::string::npos) << report;
  EXPECT_EQ(report.find("Kalman"), std::string::npos) << report;
}

}  // namespace
}  // namespace sentinel
