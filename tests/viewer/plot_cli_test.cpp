// `sentinel plot` from the outside: what it writes, and exit status 2 with a message naming
// the option for bad input.
#include <gtest/gtest.h>

#include <regex>

#include "plot/plot_test_support.hpp"
#include "run_support.hpp"

namespace sentinel::viewer_test {
namespace {

/// A planner-style result (tree, progress, snapshots) written to `dir`.
std::string planner_file(const TempDir& dir) {
  const std::string path = dir.file("plan.json");
  write_text(path, plot_test::planner_result(2, 50).dump());
  return path;
}

std::string value_file(const TempDir& dir) {
  const std::string path = dir.file("value.json");
  const RunResult value = sentinel("value --json --out " + quoted(path), dir);
  EXPECT_EQ(value.status, 0) << value.err;
  return path;
}

TEST(PlotCli, DrawsAPlanByDefaultAndATreeWhenThereIsOne) {
  TempDir dir;
  const RunResult plan =
      sentinel("plot " + quoted(value_file(dir)) + " -o " + quoted(dir.file("v.png")), dir);
  ASSERT_EQ(plan.status, 0) << plan.err;
  EXPECT_NE(plan.out.find("plan figure"), std::string::npos);
  // 800 px across; the height follows the square arena plus the legend below it.
  const auto [width, height] = plot_test::png_size(read_text(dir.file("v.png")));
  EXPECT_EQ(width, 800L);
  EXPECT_GT(height, 800L);
  EXPECT_LT(height, 1000L);

  const RunResult tree = sentinel("plot " + quoted(planner_file(dir)) + " -o " +
                                      quoted(dir.file("t.svg")) + " --width 640 --height 480",
                                  dir);
  ASSERT_EQ(tree.status, 0) << tree.err;
  EXPECT_NE(tree.out.find("tree figure"), std::string::npos);
  EXPECT_EQ(plot_test::xml_error(read_text(dir.file("t.svg"))), "");
}

TEST(PlotCli, EveryKindByName) {
  TempDir dir;
  const std::string plan = planner_file(dir);
  for (const char* kind : {"plan", "tree", "progression", "convergence", "timeseries"}) {
    const std::string out = dir.file(std::string(kind) + ".pdf");
    const RunResult r =
        sentinel("plot " + quoted(plan) + " --kind " + kind + " -o " + quoted(out), dir);
    EXPECT_EQ(r.status, 0) << kind << ": " << r.err;
    EXPECT_EQ(read_text(out).rfind("%PDF", 0), 0u) << kind;
  }
}

TEST(PlotCli, CompareImpliesTheComparisonKind) {
  TempDir dir;
  const std::string value = value_file(dir);
  const RunResult r =
      sentinel("plot " + quoted(planner_file(dir)) + " --compare " + quoted(value) +
                   " --label RRT --compare-label GPOPS -o " + quoted(dir.file("c.png")),
               dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("comparison figure"), std::string::npos);
}

TEST(PlotCli, ReadsStandardInputAndWritesTheViewer) {
  TempDir dir;
  const RunResult r =
      run(quoted(SENTINEL_BINARY) + " value --json | " + quoted(SENTINEL_BINARY) + " plot - -o " +
              quoted(dir.file("in.svg")) + " --html " + quoted(dir.file("run.html")),
          dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(plot_test::xml_error(read_text(dir.file("in.svg"))), "");
  EXPECT_NE(read_text(dir.file("run.html")).find("sentinel-result"), std::string::npos);
}

/// The width and height attributes of an SVG's root element, in points.
std::pair<double, double> svg_size(const std::string& svg) {
  auto attribute = [&](const std::string& name) {
    const std::size_t at = svg.find(" " + name + "=\"", svg.find("<svg"));
    return at == std::string::npos ? 0.0 : std::stod(svg.substr(at + name.size() + 3));
  };
  return {attribute("width"), attribute("height")};
}

TEST(PlotCli, TheCanvasFollowsTheArenaAndOneGivenSideKeepsTheShape) {
  // A 100 m x 60 m arena: the default canvas is wide, not square with a blank quarter.
  TempDir dir;
  write_text(dir.file("wide.yaml"), R"(
arena: {width: 100.0, height: 60.0}
safe_house: {center: [100.0, 30.0], radius: 15.0}
pursuer: {position: [70.0, 30.0], speed: 1.6}
evaders: {speed: 1.0, positions: [[0.0, 50.0], [0.0, 10.0]]}
)");
  const std::string value = dir.file("wide.json");
  ASSERT_EQ(
      sentinel("value " + quoted(dir.file("wide.yaml")) + " --json --out " + quoted(value), dir)
          .status,
      0);
  ASSERT_EQ(sentinel("plot " + quoted(value) + " -o " + quoted(dir.file("wide.png")), dir).status,
            0);
  const auto [width, height] = plot_test::png_size(read_text(dir.file("wide.png")));
  EXPECT_EQ(width, 800L);
  EXPECT_LT(height, 0.9 * width) << "a wide arena gets a wide canvas";
  // --width alone: the height follows the arena (60/100 of the width, plus room for the
  // legend), never the default height of another width.
  ASSERT_EQ(
      sentinel("plot " + quoted(value) + " -o " + quoted(dir.file("w.svg")) + " --width 400", dir)
          .status,
      0);
  const auto [w, h] = svg_size(read_text(dir.file("w.svg")));
  EXPECT_EQ(w, 400.0);
  EXPECT_GT(h, 0.6 * w) << w << " x " << h;
  EXPECT_LT(h, 0.9 * w) << w << " x " << h;
}

struct BadCall {
  std::string args;       // after `sentinel plot RESULT`
  std::string mentioned;  // in the message
};

TEST(PlotCli, TheFigureIsWrittenToOutAsInEveryCommandWithOAsItsShortForm) {
  TempDir dir;
  const std::string value = value_file(dir);
  const RunResult out =
      sentinel("plot " + quoted(value) + " --out " + quoted(dir.file("long.svg")), dir);
  ASSERT_EQ(out.status, 0) << out.err;
  const RunResult o =
      sentinel("plot " + quoted(value) + " -o " + quoted(dir.file("short.svg")), dir);
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(read_text(dir.file("long.svg")), read_text(dir.file("short.svg")));
  // Messages, help and the README name it --out, the flag every other command writes with.
  const RunResult none = sentinel("plot " + quoted(value), dir);
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("--out = missing"), std::string::npos) << none.err;
  const RunResult bad = sentinel("plot " + quoted(value) + " -o " + quoted(dir.file("f.gif")), dir);
  EXPECT_NE(bad.err.find("--out = "), std::string::npos) << bad.err;
  EXPECT_EQ(bad.err.find("-o = "), std::string::npos) << bad.err;
}

TEST(PlotCli, ARunIsDrawnAsRunFigureDrawsItWhenNoKindIsGiven) {
  TempDir dir;
  const RunResult run = sentinel("run --nodes 60 --json --out " + quoted(dir.file("run.json")) +
                                     " --figure " + quoted(dir.file("run.svg")),
                                 dir);
  ASSERT_EQ(run.status, 0) << run.err;
  const RunResult plot = sentinel(
      "plot " + quoted(dir.file("run.json")) + " --out " + quoted(dir.file("plot.svg")), dir);
  ASSERT_EQ(plot.status, 0) << plot.err;
  EXPECT_NE(plot.out.find("(plan figure)"), std::string::npos) << plot.out;
  // Cairo numbers its SVG surfaces per process; the drawing is the same.
  const auto drawing = [](std::string svg) {
    return std::regex_replace(svg, std::regex("surface[0-9]+"), "surface");
  };
  EXPECT_EQ(drawing(read_text(dir.file("run.svg"))), drawing(read_text(dir.file("plot.svg"))));
}

TEST(PlotCli, BadInputExitsWithStatusTwoNamingTheOption) {
  TempDir dir;
  const std::string value = value_file(dir);
  const std::string plan = planner_file(dir);
  const std::vector<std::pair<std::string, BadCall>> cases = {
      {value, {"-o " + quoted(dir.file("f.jpg")), ".svg, .png or .pdf"}},
      {value, {"-o " + quoted(dir.file("f.jpg")), "--out = "}},
      {value, {"--kind pie -o " + quoted(dir.file("f.png")), "--kind"}},
      {value, {"--kind tree -o " + quoted(dir.file("f.png")), "tree = missing"}},
      {value, {"--kind progression -o " + quoted(dir.file("f.png")), "snapshots"}},
      {value, {"--kind convergence -o " + quoted(dir.file("f.png")), "progress"}},
      {value, {"--kind comparison -o " + quoted(dir.file("f.png")), "--compare"}},
      {value,
       {"--kind plan --compare " + quoted(plan) + " -o " + quoted(dir.file("f.png")), "--compare"}},
      {value,
       {"--compare " + quoted(dir.file("nothing.json")) + " -o " + quoted(dir.file("f.png")),
        "cannot be read"}},
      {value, {"--width 5 -o " + quoted(dir.file("f.png")), "width"}},
      {value, {"-o " + quoted(dir.file("no/such/dir/f.png")), "cannot be written"}},
      {value, {"", "--html"}},
      {dir.file("missing.json"), {"-o " + quoted(dir.file("f.png")), "cannot be read"}},
  };
  for (const auto& [input, call] : cases) {
    const RunResult r = sentinel("plot " + quoted(input) + " " + call.args, dir);
    EXPECT_EQ(r.status, 2) << call.args << "\n" << r.err;
    EXPECT_NE(r.err.find(call.mentioned), std::string::npos) << call.args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(dir.file("f.png")));
  EXPECT_FALSE(fs::exists(dir.file("f.jpg")));

  write_text(dir.file("broken.json"), "{\"scenario\": ");
  const RunResult broken =
      sentinel("plot " + quoted(dir.file("broken.json")) + " -o " + quoted(dir.file("f.png")), dir);
  EXPECT_EQ(broken.status, 2);
  EXPECT_NE(broken.err.find("not valid JSON"), std::string::npos) << broken.err;
}

}  // namespace
}  // namespace sentinel::viewer_test
