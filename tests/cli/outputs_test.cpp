// A command writes all of its outputs or none, checks every output and option before any
// work, and refuses two outputs to one file. The runs that must fail early ask for ten
// million nodes: a check made after the planning run would time out instead.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_sentinel.hpp"

namespace {

using namespace sentinel_cli_test;

const std::string kHuge = "10000000";  // nodes: hours of planning

class Outputs : public ScratchTest {
 protected:
  /// Status 2, one message naming `flag` (and `text`, when given), nothing on stdout, and no
  /// file at all left in the scratch directory beyond `keep`.
  void expect_refused(const RunResult& r, const std::string& flag, const std::string& text = "",
                      const std::vector<std::string>& keep = {}) {
    SCOPED_TRACE(r.describe());
    EXPECT_FALSE(r.timed_out) << "the check came after the work";
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find(flag), std::string::npos) << "must name " << flag;
    if (!text.empty()) {
      EXPECT_NE(r.err.find(text), std::string::npos) << "must say " << text;
    }
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one message line";
    EXPECT_EQ(files(), keep) << "a failed command leaves nothing behind";
  }
};

TEST_F(Outputs, AFailedPlanWritesNoneOfItsOutputs) {
  expect_refused(run({"plan", "--nodes", kHuge, "--figure", path("good.png"), "--html",
                      "/nonexistent/x.html"}),
                 "--html", "/nonexistent");
  expect_refused(run({"plan", "--nodes", kHuge, "--figure", path("good.png"), "--json", "--out",
                      "/nonexistent/p.json"}),
                 "--out", "/nonexistent");
  expect_refused(run({"plan", "--nodes", kHuge, "--json", "--out", path("p.json"), "--figure",
                      "/nonexistent/f.svg"}),
                 "--figure", "/nonexistent");
  // Bad input found only after the run (here: a scenario file that does not parse is read
  // after the outputs are claimed) still leaves nothing.
  const std::string broken = file("broken.yaml", "arena: {width: 5.0\n");
  expect_refused(run({"plan", broken, "--figure", path("good.svg"), "--out", path("p.txt")}),
                 "broken.yaml", "", {"broken.yaml"});
}

TEST_F(Outputs, AFailedPlotWritesNothingAndSaysNothingWritten) {
  const std::string result = path("plan.json");
  ASSERT_EQ(run({"plan", "--nodes", "60", "--json", "--out", result}).status, 0);
  expect_refused(run({"plot", result, "-o", path("good2.png"), "--html", "/nonexistent/v.html"}),
                 "--html", "/nonexistent", {"plan.json"});
  // The figure fails while drawing (no tree in the result): the viewer is not written either.
  expect_refused(
      run({"plot", result, "-o", path("tree.svg"), "--kind", "tree", "--html", path("v.html")}),
      "tree", "", {"plan.json"});
}

TEST_F(Outputs, TwoOutputsToOneFileAreRefused) {
  expect_refused(run({"plan", "--nodes", kHuge, "--json", "--out", path("same.png"), "--figure",
                      path("same.png")}),
                 "--figure", "--out");
  // However the path is spelled.
  expect_refused(run({"plan", "--nodes", kHuge, "--figure", path("same.svg"), "--html",
                      (dir_ / "." / "same.svg").string()}),
                 "--html", "--figure");
  const std::string result = path("plan.json");
  ASSERT_EQ(run({"plan", "--nodes", "60", "--json", "--out", result}).status, 0);
  expect_refused(run({"plot", result, "-o", path("v.svg"), "--html", path("v.svg")}), "--html",
                 "--out", {"plan.json"});
}

TEST_F(Outputs, EveryOutputIsWrittenOnSuccessAndNoTemporaryRemains) {
  const RunResult r = run({"plan", "--nodes", "80", "--tree", "--json", "--out", path("p.json"),
                           "--figure", path("p.svg"), "--html", path("p.html")});
  ASSERT_EQ(r.status, 0) << r.describe();
  EXPECT_EQ(files(), (std::vector<std::string>{"p.html", "p.json", "p.svg"}));
  EXPECT_TRUE(nlohmann::json::accept(read_text(dir_ / "p.json")));
  EXPECT_NE(read_text(dir_ / "p.svg").find("<svg"), std::string::npos);
  EXPECT_NE(read_text(dir_ / "p.html").find("<html"), std::string::npos);
}

TEST_F(Outputs, OutputPathsAreCheckedBeforeTheRun) {
  for (const char* flag : {"--out", "--figure", "--html"}) {
    const std::string target =
        std::string("/nonexistent/dir/x.") + (std::string(flag) == "--html"     ? "html"
                                              : std::string(flag) == "--figure" ? "svg"
                                                                                : "txt");
    expect_refused(run({"plan", "--nodes", kHuge, flag, target}), flag, "does not exist");
  }
  expect_refused(run({"plan", "--nodes", kHuge, "--out", dir_.string()}), "--out", "directory");
  expect_refused(run({"value", "--out", "/nonexistent/v.txt"}), "--out", "/nonexistent");
  expect_refused(
      run({"simulate", "--waypoints", file("w.json", "[[1, 1]]"), "--out", "/nonexistent/s.txt"}),
      "--out", "", {"w.json"});
}

TEST_F(Outputs, FigureKindsAreCheckedAgainstTheOtherFlagsBeforeTheRun) {
  expect_refused(run({"plan", "--nodes", kHuge, "--figure", path("t.svg"), "--kind", "tree"}),
                 "--kind", "add --tree");
  expect_refused(
      run({"plan", "--nodes", kHuge, "--figure", path("p.svg"), "--kind", "progression"}), "--kind",
      "add --snapshots");
  const RunResult comparison =
      run({"plan", "--nodes", kHuge, "--figure", path("c.svg"), "--kind", "comparison"});
  expect_refused(comparison, "--kind", "sentinel plot");
  // It points to a command that has the flag, not to `plan --compare`.
  EXPECT_NE(comparison.err.find("--compare"), std::string::npos);
  EXPECT_EQ(run({"plan", "--compare", "x.json"}).status, 2) << "plan has no --compare";
}

}  // namespace
