// Every figure kind, for one, two and three evaders, in every format, is a well-formed file;
// bad input is an InputError naming the field, and leaves nothing behind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <tuple>

#include "plot/plot_test_support.hpp"
#include "sentinel/error.hpp"
#include "sentinel/plot.hpp"

namespace sentinel {

// Names the kind in test listings (instead of its bytes).
void PrintTo(FigureKind kind, std::ostream* out) {
  *out << figure_kind_name(kind);
}

namespace {

namespace fs = std::filesystem;
using plot_test::planner_result;

/// A fresh directory per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    path_ = fs::temp_directory_path() /
            ("sentinel_plot_test_" + std::to_string(getpid()) + "_" + std::to_string(++counter));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  /// Every entry of the directory (temporary files included).
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(path_))
      names.push_back(entry.path().filename());
    return names;
  }

 private:
  fs::path path_;
};

/// Results are played once per evader count and shared by the tests.
const nlohmann::json& result_for(std::size_t evaders) {
  static std::map<std::size_t, nlohmann::json> cache;
  auto it = cache.find(evaders);
  if (it == cache.end()) it = cache.emplace(evaders, planner_result(evaders)).first;
  return it->second;
}

/// The same game flown differently, as the second result of a comparison.
const nlohmann::json& other_result_for(std::size_t evaders) {
  static std::map<std::size_t, nlohmann::json> cache;
  auto it = cache.find(evaders);
  if (it == cache.end()) {
    const Scenario scenario = plot_test::scenario_with(evaders);
    it = cache.emplace(evaders, report_to_json(scenario, play(scenario, {{2.0, 2.0}}))).first;
  }
  return it->second;
}

FigureOptions kind_options(FigureKind kind) {
  FigureOptions options;
  options.kind = kind;
  return options;
}

FigureOptions options_for(FigureKind kind, std::size_t evaders) {
  FigureOptions options;
  options.kind = kind;
  if (kind == FigureKind::comparison) options.compare = &other_result_for(evaders);
  return options;
}

using FigureCase = std::tuple<FigureKind, std::size_t, std::string>;

class EveryFigure : public ::testing::TestWithParam<FigureCase> {};

TEST_P(EveryFigure, IsAWellFormedFile) {
  const auto& [kind, evaders, extension] = GetParam();
  TempDir dir;
  const std::string path = dir.file("figure." + extension);
  FigureOptions options = options_for(kind, evaders);
  options.width = 640;
  options.height = 560;
  render_figure(result_for(evaders), path, options);
  const std::string bytes = plot_test::read_file(path);
  ASSERT_GT(bytes.size(), 1000u);
  if (extension == "svg") {
    EXPECT_EQ(plot_test::xml_error(bytes), "");
    EXPECT_NE(bytes.find("<svg"), std::string::npos);
    EXPECT_NE(bytes.find("width=\"640"), std::string::npos);
  } else if (extension == "png") {
    EXPECT_EQ(plot_test::png_size(bytes), std::make_pair(640L, 560L));
  } else {
    EXPECT_EQ(bytes.compare(0, 5, "%PDF-"), 0);
    EXPECT_NE(bytes.find("%%EOF", bytes.size() - 16), std::string::npos);
  }
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"figure." + extension})
      << "temporary file left";
}

std::string case_name(const ::testing::TestParamInfo<FigureCase>& info) {
  const auto& [kind, evaders, extension] = info.param;
  return std::string(figure_kind_name(kind)) + "_" + std::to_string(evaders) + "_evaders_" +
         extension;
}

INSTANTIATE_TEST_SUITE_P(
    KindsEvadersFormats, EveryFigure,
    ::testing::Combine(
        ::testing::Values(FigureKind::plan, FigureKind::tree, FigureKind::progression,
                          FigureKind::comparison, FigureKind::convergence, FigureKind::timeseries),
        ::testing::Values(std::size_t{1}, std::size_t{2}, std::size_t{3}),
        ::testing::Values(std::string("svg"), std::string("png"), std::string("pdf"))),
    case_name);

TEST(FigureSize, EachKindHasItsOwnSizeUnlessGiven) {
  TempDir dir;
  const std::map<FigureKind, std::pair<long, long>> natural = {
      {FigureKind::plan, {800, 800}},         {FigureKind::tree, {800, 800}},
      {FigureKind::comparison, {800, 800}},   {FigureKind::progression, {1200, 540}},
      {FigureKind::convergence, {1000, 460}}, {FigureKind::timeseries, {900, 720}}};
  for (const auto& [kind, size] : natural) {
    const std::string path = dir.file(std::string(figure_kind_name(kind)) + ".png");
    render_figure(result_for(3), path, options_for(kind, 3));
    EXPECT_EQ(plot_test::png_size(plot_test::read_file(path)), size) << figure_kind_name(kind);
  }
  FigureOptions wide = options_for(FigureKind::plan, 2);
  wide.width = 1000;
  render_figure(result_for(2), dir.file("wide.png"), wide);
  EXPECT_EQ(plot_test::png_size(plot_test::read_file(dir.file("wide.png"))),
            std::make_pair(1000L, 800L));
}

TEST(FigureSize, OutOfRangeIsAnInputError) {
  TempDir dir;
  FigureOptions options;
  options.width = 20;
  try {
    render_figure(result_for(1), dir.file("small.png"), options);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "width");
    EXPECT_EQ(e.value(), "20");
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(FigureKinds, NamesRoundTripAndBadOnesAreErrors) {
  for (const std::string& name : figure_kind_names())
    EXPECT_EQ(figure_kind_name(parse_figure_kind(name)), name);
  EXPECT_EQ(figure_kind_names().size(), 6u);
  try {
    parse_figure_kind("histogram", "--kind");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--kind");
    EXPECT_NE(std::string(e.what()).find("progression"), std::string::npos);
  }
}

TEST(FigureKinds, DefaultIsTreeWhenTheResultHasOne) {
  EXPECT_EQ(default_figure_kind(result_for(2)), FigureKind::tree);
  nlohmann::json plain = result_for(2);
  plain.erase("tree");
  EXPECT_EQ(default_figure_kind(plain), FigureKind::plan);
}

/// Runs `render` expecting an InputError on `field`; checks that the directory stays empty
/// (no figure, no temporary file).
template <typename Render>
void expect_input_error(const TempDir& dir, const std::string& field, Render render) {
  try {
    render();
    ADD_FAILURE() << "expected InputError naming " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
  }
  EXPECT_TRUE(dir.entries().empty()) << "a file was left behind";
}

TEST(FigureErrors, UnknownExtensionNamesThePathAndTheAllowedOnes) {
  TempDir dir;
  FigureOptions options;
  options.output_field = "-o";
  const std::string path = dir.file("figure.jpg");
  try {
    render_figure(result_for(2), path, options);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "-o");
    EXPECT_EQ(e.value(), path);
    const std::string message = e.what();
    for (const char* allowed : {".svg", ".png", ".pdf"})
      EXPECT_NE(message.find(allowed), std::string::npos) << message;
  }
  EXPECT_TRUE(dir.entries().empty());
  expect_input_error(dir, "-o", [&] { render_figure(result_for(2), dir.file("figure"), options); });
}

TEST(FigureErrors, UpperCaseExtensionsAreFine) {
  TempDir dir;
  render_figure(result_for(1), dir.file("figure.PNG"), {});
  EXPECT_EQ(plot_test::png_size(plot_test::read_file(dir.file("figure.PNG"))),
            std::make_pair(800L, 800L));
}

TEST(FigureErrors, MissingFieldsAreNamed) {
  TempDir dir;
  const std::string png = dir.file("figure.png");
  nlohmann::json no_tree = result_for(2);
  no_tree.erase("tree");
  expect_input_error(dir, "tree",
                     [&] { render_figure(no_tree, png, kind_options(FigureKind::tree)); });

  nlohmann::json no_snapshots = result_for(2);
  no_snapshots.erase("snapshots");
  expect_input_error(dir, "snapshots", [&] {
    render_figure(no_snapshots, png, kind_options(FigureKind::progression));
  });
  no_snapshots["snapshots"] = nlohmann::json::array();
  expect_input_error(dir, "snapshots", [&] {
    render_figure(no_snapshots, png, kind_options(FigureKind::progression));
  });

  nlohmann::json no_progress = result_for(2);
  no_progress.erase("progress");
  expect_input_error(dir, "progress", [&] {
    render_figure(no_progress, png, kind_options(FigureKind::convergence));
  });

  expect_input_error(dir, "compare", [&] {
    render_figure(result_for(2), png, kind_options(FigureKind::comparison));
  });

  nlohmann::json no_trajectory = result_for(1);
  no_trajectory.erase("trajectory");
  for (FigureKind kind : {FigureKind::plan, FigureKind::timeseries})
    expect_input_error(dir, "trajectory",
                       [&] { render_figure(no_trajectory, png, kind_options(kind)); });

  nlohmann::json no_arena = result_for(1);
  no_arena["scenario"].erase("arena");
  expect_input_error(dir, "scenario.arena", [&] { render_figure(no_arena, png, {}); });

  expect_input_error(dir, "result", [&] { render_figure(nlohmann::json::array(), png, {}); });
}

TEST(FigureErrors, MalformedFieldsAreNamedWithTheirPath) {
  TempDir dir;
  const std::string svg = dir.file("figure.svg");
  nlohmann::json bad_node = result_for(3);
  bad_node["tree"]["nodes"][3]["position"] = {1.0};
  expect_input_error(dir, "tree.nodes[3].position",
                     [&] { render_figure(bad_node, svg, kind_options(FigureKind::tree)); });

  nlohmann::json bad_parent = result_for(3);
  bad_parent["tree"]["nodes"][2]["parent"] = 100000;
  expect_input_error(dir, "tree.nodes[2].parent",
                     [&] { render_figure(bad_parent, svg, kind_options(FigureKind::tree)); });

  nlohmann::json short_path = result_for(2);
  short_path["trajectory"]["pursuer"].erase(0);
  expect_input_error(dir, "trajectory.pursuer", [&] { render_figure(short_path, svg, {}); });

  nlohmann::json bad_capture = result_for(2);
  bad_capture["captures"][0]["evader"] = 7;
  expect_input_error(dir, "captures[0].evader", [&] { render_figure(bad_capture, svg, {}); });

  nlohmann::json bad_snapshot = result_for(2);
  bad_snapshot["snapshots"][1].erase("stats");
  expect_input_error(dir, "snapshots[1].stats", [&] {
    render_figure(bad_snapshot, svg, kind_options(FigureKind::progression));
  });

  nlohmann::json bad_progress = result_for(2);
  bad_progress["progress"][2]["distance"] = "far";
  expect_input_error(dir, "progress[2].distance", [&] {
    render_figure(bad_progress, svg, kind_options(FigureKind::convergence));
  });
}

TEST(FigureErrors, ComparisonNeedsTheSameArena) {
  TempDir dir;
  nlohmann::json other = other_result_for(2);
  other["scenario"]["arena"]["width"] = 8.0;
  FigureOptions options = kind_options(FigureKind::comparison);
  options.compare = &other;
  expect_input_error(dir, "compare.scenario",
                     [&] { render_figure(result_for(2), dir.file("c.pdf"), options); });
  nlohmann::json broken = other_result_for(2);
  broken.erase("captures");
  options.compare = &broken;
  expect_input_error(dir, "compare.captures",
                     [&] { render_figure(result_for(2), dir.file("c.pdf"), options); });
}

TEST(FigureErrors, AnUnwritablePathIsAnInputErrorAndAnOldFileSurvivesBadInput) {
  TempDir dir;
  FigureOptions options;
  options.output_field = "--figure";
  for (const char* extension : {"svg", "png", "pdf"}) {
    const std::string path = dir.file("missing-dir/figure.") + extension;
    try {
      render_figure(result_for(1), path, options);
      ADD_FAILURE() << "expected InputError for " << path;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "--figure");
      EXPECT_EQ(e.value(), path);
    }
  }
  const std::string existing = dir.file("keep.svg");
  { std::ofstream(existing) << "old figure"; }
  nlohmann::json broken = result_for(1);
  broken["trajectory"]["t"][1] = -5.0;
  EXPECT_THROW(render_figure(broken, existing, options), InputError);
  EXPECT_EQ(plot_test::read_file(existing), "old figure");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"keep.svg"});
}

TEST(FigureContent, SvgCarriesTheCaptureLabelsAsGlyphsAndPlanHasText) {
  // Cairo draws text as glyph outlines, so the labels are checked through their effect: a
  // capture's label makes the SVG larger than the same plan without captures.
  TempDir dir;
  nlohmann::json result = result_for(2);
  render_figure(result, dir.file("with.svg"), {});
  result["captures"] = nlohmann::json::array();
  render_figure(result, dir.file("without.svg"), {});
  EXPECT_GT(plot_test::read_file(dir.file("with.svg")).size(),
            plot_test::read_file(dir.file("without.svg")).size());
}

TEST(XmlCheck, CatchesWhatIsNotWellFormed) {
  EXPECT_EQ(plot_test::xml_error(
                "<?xml version=\"1.0\"?>\n<svg a='1' b=\"&amp;&#x41;\"><g/><!-- c --></svg>\n"),
            "");
  EXPECT_NE(plot_test::xml_error("<svg><g></svg>"), "");
  EXPECT_NE(plot_test::xml_error("<svg a=1></svg>"), "");
  EXPECT_NE(plot_test::xml_error("<svg a='1' a='2'></svg>"), "");
  EXPECT_NE(plot_test::xml_error("<svg>&nbsp;</svg>"), "");
  EXPECT_NE(plot_test::xml_error("<svg></svg><svg></svg>"), "");
  EXPECT_NE(plot_test::xml_error("<svg>"), "");
  EXPECT_NE(plot_test::xml_error("text<svg/>"), "");
}

/// Not a check: writes every kind for 1, 2 and 3 evaders, and a viewer page, into
/// $SENTINEL_PLOT_SAMPLES (default /tmp/sentinel-plot-samples) to look at. Run it with
///   sentinel_tests --gtest_also_run_disabled_tests --gtest_filter='*WriteSamples'
TEST(FigureSamples, DISABLED_WriteSamples) {
  const char* from_environment = std::getenv("SENTINEL_PLOT_SAMPLES");
  const std::string target = from_environment ? from_environment : "/tmp/sentinel-plot-samples";
  fs::create_directories(target);
  for (std::size_t evaders : {1, 2, 3})
    for (const std::string& name : figure_kind_names()) {
      const FigureKind kind = parse_figure_kind(name);
      for (const char* extension : {"png", "svg"})
        render_figure(result_for(evaders),
                      target + "/" + name + "_" + std::to_string(evaders) + "." + extension,
                      options_for(kind, evaders));
    }
  std::ofstream(target + "/viewer_3.html") << viewer_html(result_for(3));
}

}  // namespace
}  // namespace sentinel
