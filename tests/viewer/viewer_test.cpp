// The viewer page in a real headless Chromium. The page's own #selftest mode moves its sliders
// with input events, compares hashes of the canvas pixels before and after, plays and pauses,
// and writes "SELFTEST: pass|fail" into the DOM, which Chromium dumps for us to read; script
// errors are counted in #errors. No Chromium: every test here is skipped, saying why.
#include <cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <regex>
#include <set>

#include "plot/plot_test_support.hpp"
#include "run_support.hpp"
#include "sentinel/plot.hpp"

namespace sentinel::viewer_test {
namespace {

/// The Chromium to use: $SENTINEL_CHROMIUM, else the one CMake found; "" when there is none.
std::string chromium() {
  const char* from_environment = std::getenv("SENTINEL_CHROMIUM");
  const std::string path = from_environment ? from_environment : SENTINEL_CHROMIUM;
  return !path.empty() && access(path.c_str(), X_OK) == 0 ? path : "";
}

#define REQUIRE_CHROMIUM()                                                               \
  do {                                                                                   \
    if (chromium().empty())                                                              \
      GTEST_SKIP() << "no Chromium found (looked for chromium at configure time and in " \
                      "$SENTINEL_CHROMIUM): the viewer was NOT tested in a browser";     \
  } while (false)

/// Chromium with a profile of its own and nothing that could reach the network.
std::string chromium_command(const TempDir& dir) {
  static int profiles = 0;
  const std::string profile = dir.file("profile" + std::to_string(++profiles));
  fs::create_directories(profile);
  return "timeout 90 " + quoted(chromium()) +
         " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
         " --disable-background-networking --disable-component-update --disable-sync"
         " --hide-scrollbars --user-data-dir=" +
         quoted(profile);
}

std::string file_url(const std::string& path, const std::string& fragment) {
  return "file://" + fs::absolute(path).string() + fragment;
}

/// What the page reported after its self-test: the verdict and the script errors.
struct PageReport {
  std::string selftest;  ///< text of #selftest
  std::string verdict;   ///< its data-result: "pass", "fail", or "" when it never ran
  int error_count = -1;  ///< data-error-count of #errors; -1 when the element is missing
  std::string errors;    ///< text of #errors
  std::string chromium_stderr;
};

std::string element_text(const std::string& dom, const std::string& id) {
  const std::regex pattern("<pre id=\"" + id + "\"[^>]*>([^<]*)</pre>");
  std::smatch match;
  return std::regex_search(dom, match, pattern) ? match[1].str() : "";
}

std::string attribute_of(const std::string& dom, const std::string& id,
                         const std::string& attribute) {
  const std::regex pattern("<pre id=\"" + id + "\"[^>]*\\b" + attribute + "=\"([^\"]*)\"");
  std::smatch match;
  return std::regex_search(dom, match, pattern) ? match[1].str() : "";
}

/// Opens `page#selftest`, lets it run for up to 5 s of virtual time and reads the dumped DOM.
PageReport run_selftest(const std::string& page, const TempDir& dir) {
  const RunResult result = run(chromium_command(dir) + " --virtual-time-budget=5000 --dump-dom " +
                                   quoted(file_url(page, "#selftest")),
                               dir);
  PageReport report;
  report.chromium_stderr = result.err;
  const std::string& dom = result.out;
  report.selftest = element_text(dom, "selftest");
  report.verdict = attribute_of(dom, "selftest", "data-result");
  const std::string count = attribute_of(dom, "errors", "data-error-count");
  report.error_count = count.empty() ? -1 : std::stoi(count);
  report.errors = element_text(dom, "errors");
  return report;
}

std::string describe(const PageReport& report) {
  return "selftest:\n" + report.selftest + "\nerrors (" + std::to_string(report.error_count) +
         "):\n" + report.errors + "\nchromium stderr (tail):\n" +
         report.chromium_stderr.substr(
             report.chromium_stderr.size() > 2000 ? report.chromium_stderr.size() - 2000 : 0);
}

TEST(Viewer, SelfTestPassesForAPlanWithItsTree) {
  REQUIRE_CHROMIUM();
  TempDir dir;
  const std::string page = dir.file("plan.html");
  write_text(page, viewer_html(plot_test::planner_result(3, 80)));
  const PageReport report = run_selftest(page, dir);
  EXPECT_EQ(report.verdict, "pass") << describe(report);
  EXPECT_NE(report.selftest.find("SELFTEST: pass"), std::string::npos) << describe(report);
  EXPECT_NE(report.selftest.find("ok tree slider to the root redraws"), std::string::npos)
      << describe(report);
  EXPECT_NE(report.selftest.find("ok tree controls shown with a tree"), std::string::npos)
      << describe(report);
  // The paths are drawn over the tree, which must not hide them before the replay starts.
  EXPECT_NE(report.selftest.find("ok at t = 0 the paths stand out over the tree"),
            std::string::npos)
      << describe(report);
  EXPECT_EQ(report.error_count, 0) << describe(report);
}

TEST(Viewer, SelfTestPassesForAResultWrittenByTheTool) {
  REQUIRE_CHROMIUM();
  TempDir dir;
  ASSERT_EQ(sentinel("value --json --out " + quoted(dir.file("value.json")), dir).status, 0);
  const RunResult plotted = sentinel(
      "plot " + quoted(dir.file("value.json")) + " --html " + quoted(dir.file("run.html")), dir);
  ASSERT_EQ(plotted.status, 0) << plotted.err;
  const PageReport report = run_selftest(dir.file("run.html"), dir);
  EXPECT_EQ(report.verdict, "pass") << describe(report);
  EXPECT_NE(report.selftest.find("ok time slider to the middle redraws"), std::string::npos)
      << describe(report);
  EXPECT_NE(report.selftest.find("ok play advances time"), std::string::npos) << describe(report);
  // A value has no tree: its row of tree controls is not shown.
  EXPECT_NE(report.selftest.find("ok tree controls hidden without a tree"), std::string::npos)
      << describe(report);
  EXPECT_EQ(report.error_count, 0) << describe(report);
}

TEST(Viewer, SelfTestPassesForAVehiclePlanAndItsArrowFollowsTheHeading) {
  // A Dubins vehicle's plan, written by the tool: its pursuer is an arrow along the recorded
  // heading (checked in the page against trajectory.heading), its tree nodes poses.
  REQUIRE_CHROMIUM();
  TempDir dir;
  const std::string scenario = std::string(SENTINEL_SOURCE_DIR) + "/docs/scenarios/vehicle.yaml";
  ASSERT_EQ(sentinel("plan " + quoted(scenario) + " --nodes 60 --seed 3 --tree --json --out " +
                         quoted(dir.file("plan.json")),
                     dir)
                .status,
            0);
  const RunResult plotted = sentinel(
      "plot " + quoted(dir.file("plan.json")) + " --html " + quoted(dir.file("plan.html")), dir);
  ASSERT_EQ(plotted.status, 0) << plotted.err;
  EXPECT_NE(read_text(dir.file("plan.html")).find("turn radius"), std::string::npos);
  const PageReport report = run_selftest(dir.file("plan.html"), dir);
  EXPECT_EQ(report.verdict, "pass") << describe(report);
  EXPECT_NE(report.selftest.find("ok the pursuer's arrow points along its heading"),
            std::string::npos)
      << describe(report);
  EXPECT_NE(report.selftest.find("ok tree controls shown with a tree"), std::string::npos)
      << describe(report);
  EXPECT_EQ(report.error_count, 0) << describe(report);
}

TEST(Viewer, ScriptErrorsShowInThePageAndFailTheSelfTest) {
  // The control for the two tests above: an error in the page must not go unnoticed.
  REQUIRE_CHROMIUM();
  TempDir dir;
  std::string html = viewer_html(plot_test::played_result(1));
  html.insert(html.rfind("</body>"), "<script>callingSomethingUndefined();</script>\n");
  const std::string page = dir.file("broken.html");
  write_text(page, html);
  const PageReport report = run_selftest(page, dir);
  EXPECT_GE(report.error_count, 1) << describe(report);
  EXPECT_NE(report.errors.find("callingSomethingUndefined"), std::string::npos) << describe(report);
  EXPECT_EQ(report.verdict, "fail") << describe(report);
}

TEST(Viewer, ScreenshotShowsTheDrawing) {
  REQUIRE_CHROMIUM();
  TempDir dir;
  const std::string page = dir.file("plan.html");
  write_text(page, viewer_html(plot_test::planner_result(2, 60)));
  const std::string shot = dir.file("shot.png");
  const RunResult result = run(chromium_command(dir) +
                                   " --window-size=1200,1000 --virtual-time-budget=3000"
                                   " --screenshot=" +
                                   quoted(shot) + " " + quoted(file_url(page, "#t=2")),
                               dir);
  ASSERT_TRUE(fs::exists(shot)) << result.err;
  EXPECT_EQ(plot_test::png_size(read_text(shot)), std::make_pair(1200L, 1000L));
  cairo_surface_t* image = plot_test::load_png(shot);
  ASSERT_EQ(cairo_surface_status(image), CAIRO_STATUS_SUCCESS);
  std::set<int> colours;
  long coloured = 0, total = 0;
  for (int y = 0; y < 1000; y += 2)
    for (int x = 0; x < 1200; x += 2) {
      const plot_test::Pixel p = plot_test::pixel_at(image, x, y);
      colours.insert((p.r << 16) | (p.g << 8) | p.b);
      ++total;
      // Saturated pixels: the safe house, trajectories, tree nodes (not the grey page).
      coloured += std::max({p.r, p.g, p.b}) - std::min({p.r, p.g, p.b}) > 40;
    }
  cairo_surface_destroy(image);
  EXPECT_GT(colours.size(), 50u) << "a blank or nearly blank screenshot";
  EXPECT_GT(coloured, total / 50) << "too little of the arena's colour on screen";
}

}  // namespace
}  // namespace sentinel::viewer_test
