// Every figure kind, for one, two and three evaders, in every format, is a well-formed file;
// bad input is an InputError naming the field, and leaves nothing behind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <tuple>
#include <utility>

#include "figures.hpp"
#include "plot_test_support.hpp"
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
    it = cache
             .emplace(evaders,
                      plot_test::flight_json(scenario, PursuerPath(std::vector<Vec2>{{2.0, 2.0}})))
             .first;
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
  // The charts have fixed natural sizes; the maps' widths are fixed (the arena here is
  // square, so the width leads) and their heights follow the arena (FigureSize.*Fits*).
  const std::map<FigureKind, std::pair<long, long>> natural = {
      {FigureKind::plan, {800, 0}},           {FigureKind::tree, {800, 0}},
      {FigureKind::comparison, {800, 0}},     {FigureKind::progression, {1200, 0}},
      {FigureKind::convergence, {1000, 460}}, {FigureKind::timeseries, {900, 720}}};
  for (const auto& [kind, size] : natural) {
    const std::string path = dir.file(std::string(figure_kind_name(kind)) + ".png");
    render_figure(result_for(3), path, options_for(kind, 3));
    const auto [width, height] = plot_test::png_size(plot_test::read_file(path));
    EXPECT_EQ(width, size.first) << figure_kind_name(kind);
    if (size.second > 0) {
      EXPECT_EQ(height, size.second) << figure_kind_name(kind);
    } else {
      EXPECT_EQ(height,
                static_cast<long>(figure_layout(result_for(3), options_for(kind, 3)).image_height))
          << figure_kind_name(kind);
    }
  }
  FigureOptions both = options_for(FigureKind::plan, 2);
  both.width = 1000;
  both.height = 700;
  render_figure(result_for(2), dir.file("both.png"), both);
  EXPECT_EQ(plot_test::png_size(plot_test::read_file(dir.file("both.png"))),
            std::make_pair(1000L, 700L));
}

/// A played result on a `width` × `height` arena, the players placed in proportion.
nlohmann::json result_on_arena(double width, double height) {
  const nlohmann::json scenario = {
      {"arena", {{"width", width}, {"height", height}}},
      {"safe_house", {{"center", {width, height / 2}}, {"radius", 0.2 * std::min(width, height)}}},
      {"pursuer", {{"position", {0.6 * width, 0.5 * height}}, {"speed", 1.5}}},
      {"evaders", {{"speed", 1.0}, {"positions", {{0.0, 0.8 * height}, {0.0, 0.2 * height}}}}}};
  nlohmann::json result = plot_test::flight_json(parse_scenario(scenario.dump()), {}, "plan");
  result["tree"] = plot_test::synthetic_tree(result, 40, 5);
  const nlohmann::json played = result;
  result["snapshots"] = nlohmann::json::array();
  for (int nodes : {10, 40}) {
    // Each a plan of its own (docs/json.md "plan"), as plan_to_json writes it.
    nlohmann::json snapshot = played;
    snapshot["stats"]["nodes"] = nodes;
    snapshot["tree"] = plot_test::synthetic_tree(played, nodes, 5);
    snapshot["progress"] = nlohmann::json::array();
    result["snapshots"].push_back(snapshot);
  }
  return result;
}

/// Checks that a figure of `options` has no blank band beside its arena: rendered, the white
/// rows above and below everything drawn (looking within the arena's columns) and the white
/// columns left and right of it (within the arena's rows) take at most a tenth of the image's
/// height and width: just the margins. A 100 x 60 arena on a square canvas leaves a quarter.
void expect_arena_fits(const nlohmann::json& result, const FigureOptions& options,
                       const std::string& what) {
  TempDir dir;
  const std::string path = dir.file("fit.png");
  render_figure(result, path, options);
  const FigureLayout layout = figure_layout(result, options);
  cairo_surface_t* image = plot_test::load_png(path);
  const int width = cairo_image_surface_get_width(image);
  const int height = cairo_image_surface_get_height(image);
  ASSERT_EQ(width, static_cast<int>(layout.image_width));
  const Vec2 top_left = layout.to_image({0, layout.arena_height});
  const Vec2 bottom_right = layout.to_image({layout.arena_width, 0});
  const auto white = [&](int x, int y) {
    const plot_test::Pixel p = plot_test::pixel_at(image, x, y);
    return p.r > 250 && p.g > 250 && p.b > 250;
  };
  const auto blank_row = [&](int y) {
    for (int x = static_cast<int>(top_left.x()); x < static_cast<int>(bottom_right.x()); ++x)
      if (!white(x, y)) return false;
    return true;
  };
  const auto blank_column = [&](int x) {
    for (int y = static_cast<int>(top_left.y()); y < static_cast<int>(bottom_right.y()); ++y)
      if (!white(x, y)) return false;
    return true;
  };
  int rows = 0, columns = 0;
  for (int y = 0; y < height && blank_row(y); ++y) ++rows;
  for (int y = height - 1; y >= 0 && blank_row(y); --y) ++rows;
  for (int x = 0; x < width && blank_column(x); ++x) ++columns;
  for (int x = width - 1; x >= 0 && blank_column(x); --x) ++columns;
  cairo_surface_destroy(image);
  EXPECT_LE(rows, height / 10) << what << ": " << rows << " blank rows of " << width << " x "
                               << height;
  EXPECT_LE(columns, width / 10) << what << ": " << columns << " blank columns of " << width
                                 << " x " << height;
}

TEST(FigureSize, MapCanvasFitsTheArenasShape) {
  const nlohmann::json wide = result_on_arena(100, 60), tall = result_on_arena(80, 100);
  for (FigureKind kind :
       {FigureKind::plan, FigureKind::tree, FigureKind::comparison, FigureKind::progression}) {
    FigureOptions options = kind_options(kind);
    const nlohmann::json other_wide = wide, other_tall = tall;
    options.compare = &other_wide;
    const std::string name(figure_kind_name(kind));
    const FigureLayout wide_layout = figure_layout(wide, options);
    if (kind != FigureKind::progression) {
      EXPECT_EQ(wide_layout.image_width, 800) << name;
      EXPECT_LT(wide_layout.image_height, 800) << name << ": a 100 x 60 arena on a tall canvas";
    }
    expect_arena_fits(wide, options, name + ", 100 x 60");
    options.compare = &other_tall;
    // A tall arena: the maps keep their height and fit the width; the progression's panels
    // stand side by side, so its width still leads.
    const bool maps = kind != FigureKind::progression;
    if (maps) {
      const FigureLayout tall_layout = figure_layout(tall, options);
      EXPECT_EQ(tall_layout.image_height, 800) << name;
      EXPECT_LT(tall_layout.image_width, 800) << name << ": an 80 x 100 arena on a wide canvas";
    }
    expect_arena_fits(tall, options, name + ", 80 x 100");
  }
}

TEST(FigureSize, OneSideGivenAloneKeepsTheKindsShape) {
  TempDir dir;
  // The charts keep their natural aspect: 900 x 720 and 1000 x 460.
  FigureOptions options = kind_options(FigureKind::timeseries);
  options.width = 400;
  render_figure(result_for(2), dir.file("t.png"), options);
  EXPECT_EQ(plot_test::png_size(plot_test::read_file(dir.file("t.png"))),
            std::make_pair(400L, 320L));
  options = kind_options(FigureKind::convergence);
  options.height = 230;
  render_figure(result_for(2), dir.file("c.png"), options);
  EXPECT_EQ(plot_test::png_size(plot_test::read_file(dir.file("c.png"))),
            std::make_pair(500L, 230L));
  // The maps fit the arena: `--width 400` alone is not 400 x 800.
  for (FigureKind kind :
       {FigureKind::plan, FigureKind::tree, FigureKind::comparison, FigureKind::progression}) {
    const std::string name(figure_kind_name(kind));
    options = options_for(kind, 2);
    options.width = 400;
    const std::string svg = dir.file(name + ".svg");
    render_figure(result_for(2), svg, options);
    const FigureLayout layout = figure_layout(result_for(2), options);
    EXPECT_EQ(layout.image_width, 400) << name;
    EXPECT_NE(plot_test::read_file(svg).find(
                  "height=\"" + std::to_string(static_cast<long>(layout.image_height)) + "\""),
              std::string::npos)
        << name << ": the SVG has the layout's height " << layout.image_height;
    expect_arena_fits(result_for(2), options, name + " --width 400");
    options.width = 0;
    options.height = 450;
    if (kind != FigureKind::progression) {
      EXPECT_EQ(figure_layout(result_for(2), options).image_height, 450) << name;
      expect_arena_fits(result_for(2), options, name + " --height 450");
    }
  }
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
    EXPECT_EQ(figure_kind_name(parse_figure_kind(name, "kind")), name);
  EXPECT_EQ(figure_kind_names().size(), 7u);
  try {
    parse_figure_kind("histogram", "kind");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "kind");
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
  const FigureLayout layout = figure_layout(result_for(1), {});
  EXPECT_EQ(plot_test::png_size(plot_test::read_file(dir.file("figure.PNG"))),
            std::make_pair(static_cast<long>(layout.image_width),
                           static_cast<long>(layout.image_height)));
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
  expect_input_error(dir, "compare: scenario",
                     [&] { render_figure(result_for(2), dir.file("c.pdf"), options); });
  nlohmann::json broken = other_result_for(2);
  broken.erase("captures");
  options.compare = &broken;
  expect_input_error(dir, "compare: captures",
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

/// The figure `render_figure` would draw, to look at what it shows.
std::unique_ptr<plot::Figure> figure_of(const nlohmann::json& result,
                                        const FigureOptions& options) {
  return plot::make_figure(result, options);
}

bool has_capture_radius_entry(const std::vector<plot::LegendEntry>& legend, const char* radius) {
  return std::any_of(legend.begin(), legend.end(), [&](const plot::LegendEntry& entry) {
    return entry.symbol == plot::LegendEntry::Symbol::dotted_ring &&
           entry.label.find(radius) != std::string::npos;
  });
}

TEST(FigureLegend, CaptureRadiusCirclesHaveAnEntryWhenRIsPositive) {
  // Three evaders: r = 0.2; one and two: r = 0.
  ASSERT_FALSE(result_for(3)["captures"].empty());
  for (FigureKind kind :
       {FigureKind::plan, FigureKind::tree, FigureKind::progression, FigureKind::comparison}) {
    const std::string name(figure_kind_name(kind));
    EXPECT_TRUE(has_capture_radius_entry(
        figure_of(result_for(3), options_for(kind, 3))->content(0).legend, "r = 0.2 m"))
        << name;
    for (std::size_t evaders : {1, 2}) {
      const std::vector<plot::LegendEntry> legend =
          figure_of(result_for(evaders), options_for(kind, evaders))->content(0).legend;
      EXPECT_FALSE(std::any_of(legend.begin(), legend.end(), [](const plot::LegendEntry& e) {
        return e.symbol == plot::LegendEntry::Symbol::dotted_ring;
      })) << name;
    }
  }
}

/// A played game with six evaders, all caught.
const nlohmann::json& six_evader_result() {
  static const nlohmann::json result = [] {
    const Scenario scenario = parse_scenario(R"({"arena": {"width": 10, "height": 10},
        "pursuer": {"position": [5.0, 5.0], "speed": 3.0, "capture_radius": 0.3},
        "evaders": {"speed": 1.0,
                    "positions": [[0, 1], [0, 2.6], [0, 4.2], [0, 5.8], [0, 7.4], [0, 9]]}})");
    return plot_test::flight_json(scenario, {});
  }();
  return result;
}

TEST(FigureTimeseries, CaptureTimeLinesSayWhichEvaderAndTheirLabelsDoNotOverlap) {
  nlohmann::json result = six_evader_result();
  ASSERT_GE(result["captures"].size(), 2u);
  // Two captures at the same instant: their lines coincide, their labels must not.
  result["captures"][1]["time"] = result["captures"][0]["time"];
  const auto figure = figure_of(result, kind_options(FigureKind::timeseries));
  for (std::size_t panel : {0, 1}) {
    const std::vector<plot::PlacedLabel> labels = figure->content(panel).labels;
    for (const auto& capture : result["captures"]) {
      const std::string text = "capture E" + std::to_string(capture["evader"].get<int>());
      EXPECT_EQ(std::count_if(labels.begin(), labels.end(),
                              [&](const plot::PlacedLabel& l) { return l.text == text; }),
                1)
          << text << " in panel " << panel;
    }
    // Each label sits beside its own line: the lines of one time share an x.
    for (const plot::PlacedLabel& label : labels) {
      EXPECT_LE(std::min(std::abs(label.box.left - label.anchor.x()),
                         std::abs(label.box.right - label.anchor.x())),
                10.0)
          << label.text;
      EXPECT_GE(label.box.left, 0);
      EXPECT_LE(label.box.right, figure->width());
    }
    for (std::size_t i = 0; i < labels.size(); ++i)
      for (std::size_t j = i + 1; j < labels.size(); ++j)
        EXPECT_FALSE(labels[i].box.overlaps(labels[j].box))
            << labels[i].text << " and " << labels[j].text << " in panel " << panel;
  }
}

/// Whether segment a-b passes through `box` (sampled finely: a test's own, not the figure's).
bool passes_through(const Vec2& a, const Vec2& b, const plot::ImageBox& box) {
  for (int i = 0; i <= 200; ++i) {
    const Vec2 p = a + (b - a) * (i / 200.0);
    if (p.x() > box.left && p.x() < box.right && p.y() > box.top && p.y() < box.bottom) return true;
  }
  return false;
}

TEST(FigureTimeseries, AGamesTimeseriesShowsEachEvadersDistancesAndItsLabelsCrossNothing) {
  // A plan flies at constant speeds: its speeds and distances travelled are straight lines.
  // What it shows instead: each evader's distance from the pursuer, and to the safe house.
  for (const nlohmann::json* result : {&result_for(3), &six_evader_result()}) {
    const auto figure = figure_of(*result, kind_options(FigureKind::timeseries));
    const plot::FigureContent from_p = figure->content(0), to_safety = figure->content(1);
    EXPECT_EQ(from_p.y_label, "distance from P (m)");
    EXPECT_EQ(to_safety.y_label, "distance to the safe house (m)");
    EXPECT_EQ(from_p.title, "Distances over time");
    const std::size_t evaders = (*result)["trajectory"]["evaders"].size();
    ASSERT_EQ(to_safety.curves.size(), evaders);
    // Each captured evader's curve ends at its capture, at its distance to the safe house.
    for (const nlohmann::json& capture : (*result)["captures"]) {
      const plot::Curve& c = to_safety.curves[capture["evader"].get<std::size_t>()];
      EXPECT_NEAR(c.points.back().x(), capture["time"].get<double>(), 1e-9) << c.name;
      EXPECT_NEAR(c.points.back().y(), capture["distance"].get<double>(), 1e-6) << c.name;
      const std::string distance = plot::fixed_text(capture["distance"].get<double>(), 3) + " m";
      EXPECT_EQ(std::count_if(
                    to_safety.labels.begin(), to_safety.labels.end(),
                    [&](const plot::PlacedLabel& l) { return l.text == c.name + " " + distance; }),
                1)
          << c.name << " " << distance;
    }
    // No label overlaps another, leaves its panel, or has a curve through it.
    for (const plot::FigureContent* panel : {&from_p, &to_safety}) {
      ASSERT_TRUE(panel->chart);
      const plot::ChartFrame& f = *panel->chart;
      for (std::size_t i = 0; i < panel->labels.size(); ++i) {
        const plot::PlacedLabel& label = panel->labels[i];
        EXPECT_TRUE(label.box.inside({f.left, f.top, f.left + f.width, f.top + f.height}))
            << label.text;
        for (std::size_t j = i + 1; j < panel->labels.size(); ++j)
          EXPECT_FALSE(label.box.overlaps(panel->labels[j].box))
              << label.text << " and " << panel->labels[j].text;
        for (const plot::Curve& c : panel->curves)
          for (std::size_t k = 1; k < c.points.size(); ++k)
            EXPECT_FALSE(passes_through(f.to_image(c.points[k - 1].x(), c.points[k - 1].y()),
                                        f.to_image(c.points[k].x(), c.points[k].y()), label.box))
                << c.name << " runs through the label " << label.text;
      }
    }
  }
}

TEST(FigureTimeseries, LegendShowsEachCurveWithItsOwnWidthAndDash) {
  for (const nlohmann::json* result : {&result_for(3), &six_evader_result()}) {
    const plot::FigureContent content =
        figure_of(*result, kind_options(FigureKind::timeseries))->content(0);
    // A game's timeseries: one distance curve per evader.
    ASSERT_EQ(content.curves.size(), (*result)["trajectory"]["evaders"].size());
    ASSERT_GE(content.legend.size(), content.curves.size());
    for (std::size_t i = 0; i < content.curves.size(); ++i) {
      const plot::Curve& curve = content.curves[i];
      const plot::LegendEntry& entry = content.legend[i];
      EXPECT_NE(entry.label.find(curve.name), std::string::npos) << entry.label;
      EXPECT_EQ(entry.symbol, plot::LegendEntry::Symbol::line) << curve.name;
      EXPECT_TRUE(entry.line == curve.line)
          << curve.name << ": legend width " << entry.line.width << ", curve width "
          << curve.line.width << "; dashes " << entry.line.dash.size() << " and "
          << curve.line.dash.size();
    }
  }
}

/// A result with `evaders` evaders: six_evader_result's paths repeated, and its scenario's
/// evaders with them (a result holds one path per evader of its scenario).
nlohmann::json with_evaders(std::size_t evaders) {
  nlohmann::json result = six_evader_result();
  const nlohmann::json paths = result["trajectory"]["evaders"];
  const nlohmann::json starts = result["scenario"]["evaders"]["positions"];
  result["trajectory"]["evaders"] = nlohmann::json::array();
  result["scenario"]["evaders"]["positions"] = nlohmann::json::array();
  for (std::size_t e = 0; e < evaders; ++e) {
    result["trajectory"]["evaders"].push_back(paths[e % paths.size()]);
    result["scenario"]["evaders"]["positions"].push_back(starts[e % starts.size()]);
  }
  return result;
}

TEST(FigureTimeseries, EveryEvaderHasItsOwnColourAndDash) {
  // Six evaders: all within the palette, so colours and dashes each tell them apart.
  const std::vector<plot::Curve> six =
      figure_of(with_evaders(6), kind_options(FigureKind::timeseries))->content(0).curves;
  ASSERT_EQ(six.size(), 6u);
  auto same_colour = [](const plot::Rgb& a, const plot::Rgb& b) {
    return a.r == b.r && a.g == b.g && a.b == b.b;
  };
  for (std::size_t i = 0; i < six.size(); ++i)
    for (std::size_t j = i + 1; j < six.size(); ++j) {
      EXPECT_FALSE(same_colour(six[i].colour, six[j].colour)) << six[i].name << ", " << six[j].name;
      EXPECT_NE(six[i].line.dash, six[j].line.dash) << six[i].name << ", " << six[j].name;
    }
  // Past the palette's size colours repeat, but no two evaders share colour and dash.
  const std::vector<plot::Curve> many =
      figure_of(with_evaders(20), kind_options(FigureKind::timeseries))->content(0).curves;
  ASSERT_EQ(many.size(), 20u);
  for (std::size_t i = 0; i < many.size(); ++i)
    for (std::size_t j = i + 1; j < many.size(); ++j)
      EXPECT_FALSE(same_colour(many[i].colour, many[j].colour) &&
                   many[i].line.dash == many[j].line.dash)
          << many[i].name << " and " << many[j].name << " look alike";
}

// ---- closed-loop runs ("kind": "run"): thesis Fig. 6.5 (speed, with the Kalman estimate)
// and Figs. 6.4/6.6 (the flown paths thick over the planned ones, thin).

using plot_test::RunFixture;

const nlohmann::json& run_for(std::size_t evaders) {
  static std::map<std::size_t, nlohmann::json> cache;
  auto it = cache.find(evaders);
  if (it == cache.end()) it = cache.emplace(evaders, plot_test::run_result(evaders)).first;
  return it->second;
}

/// The curve named `name`, or nullptr.
const plot::Curve* curve_named(const plot::FigureContent& content, const std::string& name) {
  const auto it = std::find_if(content.curves.begin(), content.curves.end(),
                               [&](const plot::Curve& c) { return c.name == name; });
  return it == content.curves.end() ? nullptr : &*it;
}

/// The legend entry whose label contains `text`, or nullptr.
const plot::LegendEntry* entry_saying(const plot::FigureContent& content, const std::string& text) {
  const auto it = std::find_if(
      content.legend.begin(), content.legend.end(),
      [&](const plot::LegendEntry& e) { return e.label.find(text) != std::string::npos; });
  return it == content.legend.end() ? nullptr : &*it;
}

Vec2 point_of(const nlohmann::json& xy) {
  return {xy[0].get<double>(), xy[1].get<double>()};
}

bool same_colour(const plot::Rgb& a, const plot::Rgb& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b;
}

TEST(FigureRun, EveryKindThatDrawsARunIsAWellFormedFile) {
  TempDir dir;
  for (FigureKind kind : {FigureKind::plan, FigureKind::timeseries, FigureKind::comparison})
    for (const char* extension : {"svg", "png", "pdf"}) {
      const std::string path = dir.file(std::string(figure_kind_name(kind)) + "." + extension);
      render_figure(run_for(3), path, options_for(kind, 3));
      const std::string bytes = plot_test::read_file(path);
      ASSERT_GT(bytes.size(), 1000u) << path;
      if (std::string(extension) == "svg") {
        EXPECT_EQ(plot_test::xml_error(bytes), "") << path;
      }
    }
}

TEST(FigureRun, TimeseriesDrawsTheKalmanSpeedEstimateDashedInEachPlayersColour) {
  const nlohmann::json& run = run_for(2);
  const plot::FigureContent speed =
      figure_of(run, kind_options(FigureKind::timeseries))->content(0);
  const std::vector<double> t = run["series"]["t"];
  ASSERT_GT(t.size(), RunFixture::kTurnLast + 2);
  const plot::Curve* truth = curve_named(speed, "P");
  const plot::Curve* estimate = curve_named(speed, "P Kalman estimate");
  ASSERT_NE(truth, nullptr);
  ASSERT_NE(estimate, nullptr);
  // Every sample of the estimate, in order: the curve is the series, not a recomputation.
  ASSERT_EQ(estimate->points.size(), t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(estimate->points[i].x(), t[i]);
    EXPECT_DOUBLE_EQ(estimate->points[i].y(), RunFixture::pursuer_speed_estimate(t[i])) << i;
  }
  EXPECT_TRUE(same_colour(estimate->colour, truth->colour));
  EXPECT_FALSE(estimate->line.dash.empty());
  EXPECT_LT(estimate->line.width, truth->line.width) << "the true speed stays in front";
  // The true speed is still the trajectory's, as for any result.
  EXPECT_TRUE(truth->line.dash.empty());
  EXPECT_FALSE(truth->points.empty());
  for (std::size_t e = 0; e < 2; ++e) {
    const plot::Curve* evader = curve_named(speed, plot::evader_name(e) + " Kalman estimate");
    ASSERT_NE(evader, nullptr) << e;
    EXPECT_TRUE(same_colour(evader->colour, plot::evader_colour(e))) << e;
    for (const Vec2& p : evader->points) EXPECT_EQ(p.y(), RunFixture::kEvaderSpeedEstimate);
  }
  // The legend tells the true curves from the estimates, with the strokes drawn.
  for (const plot::Curve& curve : speed.curves) {
    const auto entry =
        std::find_if(speed.legend.begin(), speed.legend.end(), [&](const plot::LegendEntry& e) {
          return e.label.find(curve.name) != std::string::npos && e.line == curve.line &&
                 same_colour(e.colour, curve.colour);
        });
    EXPECT_NE(entry, speed.legend.end()) << curve.name << " has no legend entry of its stroke";
  }
  ASSERT_NE(entry_saying(speed, "pursuer P (true"), nullptr);
  ASSERT_NE(entry_saying(speed, "P Kalman estimate"), nullptr);
  // The estimate is not drawn into the distance panel.
  EXPECT_EQ(curve_named(figure_of(run, kind_options(FigureKind::timeseries))->content(1),
                        "P Kalman estimate"),
            nullptr);
}

TEST(FigureRun, TimeseriesShadesThePursuersStationaryTurns) {
  const nlohmann::json& run = run_for(2);
  const auto figure = figure_of(run, kind_options(FigureKind::timeseries));
  const std::vector<double> t = run["series"]["t"];
  const std::vector<std::pair<double, double>> turn{
      {t[RunFixture::kTurnFirst], t[RunFixture::kTurnLast + 1]}};
  for (std::size_t panel : {0, 1}) EXPECT_EQ(figure->content(panel).spans, turn) << panel;
  const plot::FigureContent speed = figure->content(0);  // (entry points into it)
  const plot::LegendEntry* entry = entry_saying(speed, "turning on the spot");
  ASSERT_NE(entry, nullptr);
  EXPECT_EQ(entry->symbol, plot::LegendEntry::Symbol::patch);

  // A turn running to the last sample ends there; none flagged, none shaded.
  nlohmann::json to_the_end = run;
  nlohmann::json& flags = to_the_end["series"]["pursuer"]["stationary_turn"];
  for (auto& flag : flags) flag = false;
  flags.back() = true;
  EXPECT_EQ(figure_of(to_the_end, kind_options(FigureKind::timeseries))->content(0).spans,
            (std::vector<std::pair<double, double>>{{t.back(), t.back()}}));
  flags.back() = false;
  const plot::FigureContent none =
      figure_of(to_the_end, kind_options(FigureKind::timeseries))->content(0);
  EXPECT_TRUE(none.spans.empty());
  EXPECT_EQ(entry_saying(none, "turning on the spot"), nullptr);
}

TEST(FigureRun, TimeseriesDrawsThePlannedDistanceBesideTheFlownOne) {
  const nlohmann::json& run = run_for(2);
  const plot::FigureContent distance =
      figure_of(run, kind_options(FigureKind::timeseries))->content(1);
  const plot::Curve* flown = curve_named(distance, "P");
  const plot::Curve* planned = curve_named(distance, "P planned");
  ASSERT_NE(flown, nullptr);
  ASSERT_NE(planned, nullptr);
  // The fixture's plan flies straight from the start to the end: one leg.
  const Vec2 start = point_of(run["trajectory"]["pursuer"].front());
  const Vec2 end = point_of(run["trajectory"]["pursuer"].back());
  ASSERT_EQ(planned->points.size(), 2u);
  EXPECT_DOUBLE_EQ(planned->points.back().y(), (end - start).norm());
  EXPECT_EQ(planned->points.back().x(), run["trajectory"]["t"].back().get<double>());
  EXPECT_GT(flown->points.back().y(), planned->points.back().y() + 1e-6)
      << "the fixture's flight is no straight line";
  EXPECT_TRUE(same_colour(planned->colour, flown->colour));
  EXPECT_FALSE(planned->line.dash.empty());
  EXPECT_LT(planned->line.width, flown->line.width);
  ASSERT_NE(entry_saying(distance, "P planned (model"), nullptr);
  EXPECT_TRUE(entry_saying(distance, "P planned (model")->line == planned->line);
  ASSERT_NE(entry_saying(distance, "pursuer P (true, flown)"), nullptr);
  EXPECT_EQ(
      curve_named(figure_of(run, kind_options(FigureKind::timeseries))->content(0), "P planned"),
      nullptr);
}

TEST(FigureRun, ResultsWithoutSeriesOrPlanDrawNoExtras) {
  const auto has_extra = [](const plot::FigureContent& content, const std::string& what) {
    return std::any_of(
               content.curves.begin(), content.curves.end(),
               [&](const plot::Curve& c) { return c.name.find(what) != std::string::npos; }) ||
           std::any_of(
               content.legend.begin(), content.legend.end(),
               [&](const plot::LegendEntry& e) { return e.label.find(what) != std::string::npos; });
  };
  for (std::size_t panel : {0, 1}) {
    const plot::FigureContent plain =
        figure_of(result_for(2), kind_options(FigureKind::timeseries))->content(panel);
    EXPECT_EQ(plain.curves.size(), 2u);  // a game's: each evader's distance
    for (const char* what : {"Kalman", "planned", "true", "flown", "turning"})
      EXPECT_FALSE(has_extra(plain, what)) << what << " in panel " << panel;
    EXPECT_TRUE(plain.spans.empty());
    EXPECT_EQ(plain.legend.front().label, "evader E0");
  }
  // Each extra follows its own field: a run without "series" keeps its plan, and vice versa.
  nlohmann::json no_series = run_for(2);
  no_series.erase("series");
  const auto without_series = figure_of(no_series, kind_options(FigureKind::timeseries));
  EXPECT_FALSE(has_extra(without_series->content(0), "Kalman"));
  EXPECT_TRUE(without_series->content(0).spans.empty());
  EXPECT_TRUE(has_extra(without_series->content(1), "P planned"));
  nlohmann::json no_plan = run_for(2);
  no_plan.erase("planned");
  const auto without_plan = figure_of(no_plan, kind_options(FigureKind::timeseries));
  EXPECT_TRUE(has_extra(without_plan->content(0), "Kalman"));
  EXPECT_FALSE(has_extra(without_plan->content(1), "planned"));
  EXPECT_FALSE(has_extra(figure_of(no_plan, {})->content(0), "planned"));
}

TEST(FigurePlan, ARunDrawsThePlannedPathsThinAndDashedUnderTheFlownOnes) {
  const nlohmann::json& run = run_for(2);
  const plot::FigureContent content = figure_of(run, {})->content(0);
  // Drawing order: the plan's three paths first (beneath), then the flown ones.
  std::vector<std::string> names;
  for (const plot::Curve& c : content.curves) names.push_back(c.name);
  EXPECT_EQ(names,
            (std::vector<std::string>{"E0 planned", "E1 planned", "P planned", "E0", "E1", "P"}));
  ASSERT_EQ(content.curves.size(), 6u);
  for (std::size_t i = 0; i < 3; ++i) {
    const plot::Curve& planned = content.curves[i];
    const plot::Curve& flown = content.curves[i + 3];
    EXPECT_TRUE(same_colour(planned.colour, flown.colour)) << planned.name;
    EXPECT_FALSE(planned.line.dash.empty()) << planned.name;
    EXPECT_TRUE(flown.line.dash.empty()) << flown.name;
    EXPECT_LT(planned.line.width, flown.line.width) << planned.name;
  }
  // The planned paths are the plan's ("planned.trajectory"), not the flight's.
  const nlohmann::json& plan = run["planned"]["trajectory"]["pursuer"];
  ASSERT_EQ(content.curves[2].points.size(), plan.size());
  EXPECT_EQ(content.curves[2].points.back(), point_of(plan.back()));
  EXPECT_EQ(content.curves[5].points.size(), run["trajectory"]["t"].size());
  const plot::LegendEntry* flown = entry_saying(content, "flown");
  const plot::LegendEntry* planned = entry_saying(content, "planned (model)");
  ASSERT_NE(flown, nullptr);
  ASSERT_NE(planned, nullptr);
  EXPECT_TRUE(planned->line == content.curves[0].line);
  EXPECT_TRUE(flown->line == content.curves[3].line);

  // A plan (no "planned") draws its own paths only, with no such legend entries.
  const plot::FigureContent plain = figure_of(result_for(2), {})->content(0);
  EXPECT_EQ(plain.curves.size(), 3u);
  EXPECT_EQ(entry_saying(plain, "planned"), nullptr);
  EXPECT_EQ(entry_saying(plain, "flown"), nullptr);
}

TEST(FigureLegend, TheTreeHasARowPerKindOfNodeNotPerCaptureSet) {
  // Three evaders: up to seven capture sets, each a colour; the legend stays two tree rows.
  const nlohmann::json result = planner_result(3, 400);
  std::set<std::vector<int>> sets;
  for (const nlohmann::json& node : result["tree"]["nodes"])
    if (!node["captured"].empty()) sets.insert(node["captured"].get<std::vector<int>>());
  ASSERT_GE(sets.size(), 3u) << "the test needs a tree with several capture sets";
  for (FigureKind kind : {FigureKind::tree, FigureKind::progression}) {
    const plot::FigureContent content = figure_of(result, kind_options(kind))->content(0);
    const auto tree_rows =
        std::count_if(content.legend.begin(), content.legend.end(),
                      [](const plot::LegendEntry& e) { return e.label.rfind("tree:", 0) == 0; });
    EXPECT_LE(tree_rows, 2) << figure_kind_name(kind);
    const plot::LegendEntry* subtrees = entry_saying(content, "tree: some captured");
    ASSERT_NE(subtrees, nullptr) << figure_kind_name(kind);
    if (kind == FigureKind::tree) {
      EXPECT_EQ(subtrees->colours.size(), sets.size());
    }
    EXPECT_LE(content.legend.size(), 16u) << figure_kind_name(kind);
  }
}

TEST(FigurePlan, AnOptimisationIsTitledAsOneAndItsMeshNodesAreNotMarked) {
  // A collocation path's waypoints are its mesh nodes (some sixty): the path shows them.
  nlohmann::json optimised = plot_test::played_result(2);
  optimised["kind"] = "optimization";
  optimised["method"] = "collocation";
  const plot::FigureContent content = figure_of(optimised, {})->content(0);
  EXPECT_EQ(content.title.rfind("Optimised by collocation · ", 0), 0u) << content.title;
  EXPECT_EQ(entry_saying(content, "waypoint"), nullptr);
  // Markers: the three starts (circle and name each) and the captures, no waypoint.
  const nlohmann::json& captures = optimised["captures"];
  EXPECT_EQ(content.markers.size(), 2 * 3 + captures.size());
  // A plan keeps its title and its waypoints, which are the tree's nodes it steers through.
  const plot::FigureContent plan = figure_of(plot_test::played_result(2), {})->content(0);
  EXPECT_NE(entry_saying(plan, "waypoint"), nullptr);
  nlohmann::json planned = plot_test::played_result(2);
  planned["kind"] = "plan";
  EXPECT_EQ(figure_of(planned, {})->content(0).title.rfind("Plan · ", 0), 0u);
  // An optimisation that kept the tree plan says so.
  optimised["method"] = "tree";
  EXPECT_EQ(figure_of(optimised, {})->content(0).title.rfind("Optimisation kept the tree plan", 0),
            0u);
}

TEST(FigureErrors, MalformedRunSeriesAndPlansAreNamed) {
  TempDir dir;
  const std::string svg = dir.file("figure.svg");
  const auto broken = [](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json run = run_for(2);
    edit(run);
    return run;
  };
  const std::vector<std::pair<std::string, nlohmann::json>> cases = {
      {"series.pursuer.speed_estimate",
       broken([](nlohmann::json& r) { r["series"]["pursuer"]["speed_estimate"].erase(0); })},
      {"series.pursuer.speed_estimate",
       broken([](nlohmann::json& r) { r["series"]["pursuer"].erase("speed_estimate"); })},
      {"series.pursuer.speed_estimate[3]",
       broken([](nlohmann::json& r) { r["series"]["pursuer"]["speed_estimate"][3] = "fast"; })},
      {"series.pursuer.stationary_turn[1]",
       broken([](nlohmann::json& r) { r["series"]["pursuer"]["stationary_turn"][1] = 1; })},
      {"series.pursuer.heading",
       broken([](nlohmann::json& r) { r["series"]["pursuer"]["heading"].push_back(0.0); })},
      {"series.evaders[1].estimate",
       broken([](nlohmann::json& r) { r["series"]["evaders"][1].erase("estimate"); })},
      {"series.evaders[0].estimate[2]",
       broken([](nlohmann::json& r) { r["series"]["evaders"][0]["estimate"][2] = {1.0}; })},
      {"series.evaders", broken([](nlohmann::json& r) { r["series"]["evaders"].erase(1); })},
      {"series.t[2]", broken([](nlohmann::json& r) { r["series"]["t"][2] = -1.0; })},
      {"series.t", broken([](nlohmann::json& r) { r["series"].erase("t"); })},
      {"planned.trajectory.pursuer",
       broken([](nlohmann::json& r) { r["planned"]["trajectory"]["pursuer"].erase(0); })},
      {"planned.trajectory.evaders",
       broken([](nlohmann::json& r) { r["planned"]["trajectory"]["evaders"].erase(0); })},
      {"planned.captures", broken([](nlohmann::json& r) { r["planned"].erase("captures"); })},
  };
  for (const auto& named_case : cases) {
    // Not a structured binding: clang 14 (the sanitizer and fuzzing compiler) cannot capture
    // one in a lambda.
    const std::string& field = named_case.first;
    const nlohmann::json& run = named_case.second;
    SCOPED_TRACE(field);
    expect_input_error(dir, field,
                       [&] { render_figure(run, svg, kind_options(FigureKind::timeseries)); });
    // The plan figure draws "planned" only; the viewer checks both.
    if (field.rfind("planned", 0) == 0)
      expect_input_error(dir, field, [&] { render_figure(run, svg, {}); });
    try {
      viewer_html(run);
      ADD_FAILURE() << "viewer_html: expected InputError naming " << field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
    }
  }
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
      const FigureKind kind = parse_figure_kind(name, "kind");
      if (kind == FigureKind::feasibility) continue;  // a map's, not a game's (map_of tests)
      for (const char* extension : {"png", "svg"})
        render_figure(result_for(evaders),
                      target + "/" + name + "_" + std::to_string(evaders) + "." + extension,
                      options_for(kind, evaders));
    }
  std::ofstream(target + "/viewer_3.html") << viewer_html(result_for(3));
}

}  // namespace
}  // namespace sentinel

namespace sentinel {
namespace {

TEST(FigureProgression, ASnapshotIsTitledByTheCountAskedForAndWhatCameWithIt) {
  // --snapshots ...,40 may hold 41 nodes: the 40th sample's spawned capture node stays with
  // it. The panel says "N = 40 (+1 spawned)", not a count nobody asked for.
  nlohmann::json result = result_on_arena(5, 5);
  result["snapshots"][0]["stats"]["requested_nodes"] = 10;
  result["snapshots"][1]["stats"]["nodes"] = 41;
  result["snapshots"][1]["stats"]["requested_nodes"] = 40;
  const auto figure = plot::make_figure(result, kind_options(FigureKind::progression));
  EXPECT_EQ(figure->content(0).title.rfind("N = 10 · ", 0), 0u) << figure->content(0).title;
  EXPECT_EQ(figure->content(1).title.rfind("N = 40 (+1 spawned) · ", 0), 0u)
      << figure->content(1).title;
  // A document written before requested_nodes: its size, as it is.
  result["snapshots"][1]["stats"].erase("requested_nodes");
  EXPECT_EQ(plot::make_figure(result, kind_options(FigureKind::progression))
                ->content(1)
                .title.rfind("N = 41 · ", 0),
            0u);
}

}  // namespace
}  // namespace sentinel

namespace sentinel {
namespace {

// A vehicle's plan figure (docs/model.md §7): a heading arrow at the start and at each pose of
// its legs, pointing the way the result says, and the turn radius in the legend; a point
// pursuer's figure has neither.
TEST(FigureVehicle, HeadingArrowsAtTheStartAndEachPoseAndTheTurnRadiusInTheLegend) {
  nlohmann::json result = result_for(2);
  result["scenario"]["pursuer"]["heading"] = 1.25;
  result["scenario"]["pursuer"]["turn_radius"] = 0.4;
  result["legs"] = nlohmann::json::parse(
      R"([{"waypoints": [[2.0, 1.5], [1.0, 1.0]], "headings": [-2.5, 3.0], "chase": null}])");
  result["waypoints"] = nlohmann::json::parse("[[2.0, 1.5], [1.0, 1.0]]");
  const plot::FigureContent content = figure_of(result, {})->content(0);
  ASSERT_EQ(content.headings.size(), 3u);
  EXPECT_EQ(content.headings[0].heading, 1.25);
  EXPECT_EQ(content.headings[1].heading, -2.5);
  EXPECT_EQ(content.headings[2].position, Vec2(1.0, 1.0));
  const plot::LegendEntry* entry = entry_saying(content, "turn radius ρ = 0.4 m");
  ASSERT_NE(entry, nullptr);
  EXPECT_EQ(entry->symbol, plot::LegendEntry::Symbol::arrow);
  const plot::FigureContent point = figure_of(result_for(2), {})->content(0);
  EXPECT_TRUE(point.headings.empty());
  EXPECT_EQ(entry_saying(point, "turn radius"), nullptr);
}

}  // namespace
}  // namespace sentinel
