// The figures put things where the scenario says: a rendered PNG is read back pixel by pixel
// at the image positions that figure_layout gives for world points.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "figures.hpp"
#include "painter.hpp"
#include "plot_test_support.hpp"
#include "sentinel/error.hpp"
#include "sentinel/plot.hpp"

namespace sentinel {
namespace {

namespace fs = std::filesystem;
using plot_test::Pixel;

/// A plan whose safe house, captures and paths are all known.
nlohmann::json known_result() {
  const Scenario scenario = parse_scenario(R"({"arena": {"width": 6, "height": 4},
      "safe_house": {"center": [6, 2], "radius": 1.2},
      "pursuer": {"position": [4.0, 2.0], "speed": 1.5},
      "evaders": {"speed": 1.0, "positions": [[0.0, 3.5], [0.0, 0.5]]}})");
  return plot_test::flight_json(scenario, {});
}

std::vector<Vec2> points_of(const nlohmann::json& list) {
  std::vector<Vec2> points;
  for (const auto& p : list) points.push_back({p[0].get<double>(), p[1].get<double>()});
  return points;
}

/// Everything drawn on the map of `result` apart from the arena: every trajectory sample and
/// every capture point (the places that other colours may cover).
std::vector<Vec2> drawn_points(const nlohmann::json& result) {
  std::vector<Vec2> points = points_of(result["trajectory"]["pursuer"]);
  for (const auto& path : result["trajectory"]["evaders"]) {
    const std::vector<Vec2> samples = points_of(path);
    points.insert(points.end(), samples.begin(), samples.end());
  }
  for (const auto& c : result["captures"])
    points.push_back(points_of(nlohmann::json::array({c["point"]}))[0]);
  return points;
}

double distance_to(const std::vector<Vec2>& points, const Vec2& x) {
  double best = 1e300;
  for (const Vec2& p : points) best = std::min(best, (p - x).norm());
  return best;
}

bool close_to(Pixel p, plot::Rgb colour, int tolerance) {
  return std::abs(p.r - static_cast<int>(colour.r * 255 + 0.5)) <= tolerance &&
         std::abs(p.g - static_cast<int>(colour.g * 255 + 0.5)) <= tolerance &&
         std::abs(p.b - static_cast<int>(colour.b * 255 + 0.5)) <= tolerance;
}
bool dark(Pixel p) {
  return p.r < 80 && p.g < 80 && p.b < 80;
}
bool white(Pixel p) {
  return p.r > 250 && p.g > 250 && p.b > 250;
}

/// Renders `result` to a PNG and keeps it open for reading pixels at world points.
class RenderedMap {
 public:
  RenderedMap(const nlohmann::json& result, const FigureOptions& options, std::size_t panel = 0) {
    path_ = (fs::temp_directory_path() / ("sentinel_geometry_" + std::to_string(getpid()) + "_" +
                                          std::string(figure_kind_name(options.kind)) + ".png"))
                .string();
    render_figure(result, path_, options);
    layout_ = figure_layout(result, options, panel);
    image_ = plot_test::load_png(path_);
  }
  ~RenderedMap() {
    cairo_surface_destroy(image_);
    std::error_code ignored;
    fs::remove(path_, ignored);
  }
  RenderedMap(const RenderedMap&) = delete;
  RenderedMap& operator=(const RenderedMap&) = delete;

  const FigureLayout& layout() const { return layout_; }
  /// The pixel drawn at world point x, shifted by (dx, dy) image pixels.
  Pixel at(const Vec2& x, int dx = 0, int dy = 0) const {
    const Vec2 image = layout_.to_image(x);
    return plot_test::pixel_at(image_, static_cast<int>(std::floor(image.x())) + dx,
                               static_cast<int>(std::floor(image.y())) + dy);
  }
  /// The pixel at image position (x, y).
  Pixel pixel(int x, int y) const { return plot_test::pixel_at(image_, x, y); }
  int width() const { return cairo_image_surface_get_width(image_); }
  int height() const { return cairo_image_surface_get_height(image_); }

 private:
  std::string path_;
  FigureLayout layout_;
  cairo_surface_t* image_ = nullptr;
};

TEST(FigureGeometry, LayoutMapsTheArenaIntoTheImageKeepingItsShape) {
  const nlohmann::json result = known_result();
  FigureOptions options;
  const FigureLayout layout = figure_layout(result, options);
  EXPECT_EQ(layout.image_width, 800);
  EXPECT_EQ(layout.arena_width, 6);
  EXPECT_EQ(layout.arena_height, 4);
  const Vec2 top_left = layout.to_image({0, 4}), bottom_right = layout.to_image({6, 0});
  EXPECT_GT(top_left.x(), 0);
  EXPECT_GT(top_left.y(), 0);
  EXPECT_LT(bottom_right.x(), 800);
  EXPECT_LT(bottom_right.y(), 800);
  EXPECT_NEAR((bottom_right.x() - top_left.x()) / (bottom_right.y() - top_left.y()), 1.5, 1e-9);
  const Vec2 x{1.25, 3.5};
  EXPECT_NEAR((layout.to_world(layout.to_image(x)) - x).norm(), 0, 1e-12);
}

TEST(FigureGeometry, SafeHouseIsFilledWhereTheScenarioPutsItAndClippedToTheArena) {
  const nlohmann::json result = known_result();
  RenderedMap map(result, {});
  ASSERT_EQ(map.width(), 800);
  // The point of the safe house farthest from anything else drawn.
  const std::vector<Vec2> drawn = drawn_points(result);
  Vec2 inside{0, 0};
  for (double dx = -1.1; dx <= 0; dx += 0.05)
    for (double dy = -1.1; dy <= 1.1; dy += 0.05) {
      const Vec2 x{6 + dx, 2 + dy};
      if (std::hypot(dx, dy) < 1.0 && distance_to(drawn, x) > distance_to(drawn, inside))
        inside = x;
    }
  ASSERT_GT(distance_to(drawn, inside), 0.2);
  EXPECT_TRUE(close_to(map.at(inside), plot::safe_house_fill(), 2))
      << "at " << inside.transpose() << ": " << map.at(inside).r << "," << map.at(inside).g << ","
      << map.at(inside).b;
  // Just right of the arena's edge the disk goes on, but the safe house does not.
  EXPECT_TRUE(white(map.at({6.1, 2.0})));
  EXPECT_TRUE(white(map.at({6.1, 2.8})));
}

TEST(FigureGeometry, CaptureCrossesSitAtTheCapturePoints) {
  const nlohmann::json result = known_result();
  ASSERT_EQ(result["captures"].size(), 2u);
  RenderedMap map(result, {});
  for (const auto& capture : result["captures"]) {
    const Vec2 point{capture["point"][0].get<double>(), capture["point"][1].get<double>()};
    EXPECT_TRUE(dark(map.at(point))) << "centre of the cross at " << point.transpose();
    // The two strokes of the cross: its four arms, 4 pixels out along the diagonals.
    int arms = 0;
    for (int sx : {-1, 1})
      for (int sy : {-1, 1}) arms += dark(map.at(point, 4 * sx, 4 * sy));
    EXPECT_EQ(arms, 4) << "cross arms at " << point.transpose();
    // Well away from the cross (8 pixels straight up or down), no cross.
    EXPECT_FALSE(dark(map.at(point, 0, 9)) && dark(map.at(point, 0, -9)));
  }
}

TEST(FigureGeometry, EntryBoundaryIsDashedOnTheLeftOnly) {
  const nlohmann::json result = known_result();
  RenderedMap map(result, {});
  const plot::Rgb entry = plot::entry_boundary_colour();
  int left = 0, samples = 0, right = 0;
  for (double y = 0.05; y < 3.95; y += 0.01) {
    ++samples;
    left += close_to(map.at({0, y}), entry, 40);
    if (y < 0.7 || y > 3.3) right += close_to(map.at({6, y}), entry, 40);
  }
  EXPECT_GT(left, samples * 4 / 10) << "the left edge is Xenter";
  EXPECT_LT(left, samples * 9 / 10) << "and dashed";
  EXPECT_EQ(right, 0);
  // The top edge is Xenter up to x = W/2 only.
  int top_left = 0, top_right = 0;
  for (double x = 0.2; x < 2.8; x += 0.01) top_left += close_to(map.at({x, 4}), entry, 40);
  for (double x = 3.2; x < 5.8; x += 0.01) top_right += close_to(map.at({x, 4}), entry, 40);
  EXPECT_GT(top_left, 50);
  EXPECT_EQ(top_right, 0);
}

TEST(FigureGeometry, PursuerPathPassesThroughItsSamples) {
  const nlohmann::json result = known_result();
  RenderedMap map(result, {});
  const std::vector<Vec2> path = points_of(result["trajectory"]["pursuer"]);
  for (double fraction : {0.3, 0.6}) {
    const Vec2 sample = path[static_cast<std::size_t>(fraction * static_cast<double>(path.size()))];
    bool found = false;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        found = found || close_to(map.at(sample, dx, dy), plot::pursuer_colour(), 40);
    EXPECT_TRUE(found) << "pursuer colour near " << sample.transpose();
  }
}

TEST(FigureGeometry, TreeNodesAreDotsInTheirCaptureSetColour) {
  nlohmann::json result = known_result();
  result["tree"] = plot_test::synthetic_tree(result, 60, 3);
  FigureOptions options;
  options.kind = FigureKind::tree;
  RenderedMap map(result, options);
  const std::vector<Vec2> drawn = drawn_points(result);
  std::vector<Vec2> nodes;
  for (const auto& node : result["tree"]["nodes"])
    nodes.push_back(points_of(nlohmann::json::array({node["position"]}))[0]);
  int checked = 0;
  for (const auto& node : result["tree"]["nodes"]) {
    const Vec2 x = points_of(nlohmann::json::array({node["position"]}))[0];
    // Only nodes clear of paths, labels and other nodes, and not the best node's ring.
    std::vector<Vec2> others;
    for (const Vec2& n : nodes)
      if ((n - x).norm() > 0) others.push_back(n);
    if (distance_to(drawn, x) < 0.25 || distance_to(others, x) < 0.1 || x.x() < 0.3 ||
        node["id"] == result["tree"]["best"] || (x - Vec2(6, 2)).norm() < 1.3)
      continue;
    if (!node["captured"].empty()) continue;  // the empty set's colour is fixed: cyan
    EXPECT_TRUE(close_to(map.at(x), plot::empty_capture_set_colour(), 40)) << x.transpose();
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

TEST(FigureGeometry, ProgressionPanelsSitSideBySide) {
  nlohmann::json result = plot_test::planner_result(2, 60);
  FigureOptions options;
  options.kind = FigureKind::progression;
  const std::size_t panels = result["snapshots"].size();
  double right_of_previous = 0;
  for (std::size_t i = 0; i < panels; ++i) {
    const FigureLayout layout = figure_layout(result, options, i);
    EXPECT_GT(layout.arena_left, right_of_previous);
    right_of_previous = layout.to_image({layout.arena_width, 0}).x();
  }
  EXPECT_LT(right_of_previous, figure_layout(result, options, 0).image_width);
  EXPECT_THROW(figure_layout(result, options, panels), InputError);
  options.kind = FigureKind::convergence;
  EXPECT_THROW(figure_layout(result, options), InputError);
}

/// Where `label` lies in words, for messages.
std::string box_text(const plot::ImageBox& box) {
  return "[" + std::to_string(box.left) + ", " + std::to_string(box.right) + "] x [" +
         std::to_string(box.top) + ", " + std::to_string(box.bottom) + "]";
}

TEST(FigureGeometry, ComparisonCaptureLabelsNeverOverlap) {
  // Both results catch the same evader at nearly the same point: one cross a few pixels from
  // the other in every direction, in the middle of the arena and near each of its edges.
  const nlohmann::json first = known_result();
  nlohmann::json second = first;
  ASSERT_EQ(first["captures"].size(), 2u);
  FigureOptions options;
  options.kind = FigureKind::comparison;
  options.compare = &second;
  const FigureLayout layout = figure_layout(first, options);
  const double metre = 1 / layout.pixels_per_metre;
  int layouts = 0;
  for (const Vec2& point : {Vec2{3, 2}, Vec2{3, 3.95}, Vec2{3, 0.05}, Vec2{5.9, 2}, Vec2{0.1, 2}})
    for (int dx : {-24, 0, 24})
      for (int dy = -30; dy <= 30; dy += 3) {
        nlohmann::json a = first;
        a["captures"][0]["point"] = {point.x(), point.y()};
        a["captures"][0]["distance"] = 1.234;
        second = first;
        second["captures"][0]["point"] = {point.x() + dx * metre, point.y() - dy * metre};
        second["captures"][0]["distance"] = 1.25;
        const std::vector<plot::PlacedLabel> labels =
            plot::make_figure(a, options)->content(0).labels;
        ASSERT_EQ(labels.size(), 4u);
        ++layouts;
        for (std::size_t i = 0; i < labels.size(); ++i) {
          // Beside its own cross, not pushed far away.
          const Vec2 centre{(labels[i].box.left + labels[i].box.right) / 2,
                            (labels[i].box.top + labels[i].box.bottom) / 2};
          EXPECT_LT((centre - labels[i].anchor).norm(), 120) << labels[i].text;
          for (std::size_t j = i + 1; j < labels.size(); ++j)
            EXPECT_FALSE(labels[i].box.overlaps(labels[j].box))
                << "'" << labels[i].text << "' " << box_text(labels[i].box) << " and '"
                << labels[j].text << "' " << box_text(labels[j].box) << " with the crosses at "
                << point.transpose() << " offset (" << dx << ", " << dy << ") px";
        }
      }
  EXPECT_EQ(layouts, 5 * 3 * 21);
}

TEST(FigureGeometry, BestNodeRingLeavesCaptureLabelsReadable) {
  nlohmann::json result = known_result();
  result["tree"] = plot_test::synthetic_tree(result, 60, 3);
  FigureOptions options;
  options.kind = FigureKind::tree;
  options.width = options.height = 800;
  // Put the best node where the first capture's label goes when nothing is in its way.
  const int best = result["tree"]["best"];
  result["tree"]["nodes"][best]["position"] = {0.5, 0.5};
  const FigureLayout layout = figure_layout(result, options);
  const plot::PlacedLabel free = plot::make_figure(result, options)->content(0).labels.at(0);
  const Vec2 spot =
      layout.to_world({(free.box.left + free.box.right) / 2, (free.box.top + free.box.bottom) / 2});
  result["tree"]["nodes"][best]["position"] = {spot.x(), spot.y()};
  const plot::FigureContent content = plot::make_figure(result, options)->content(0);
  // The ring's box: the marker box centred on the best node.
  const Vec2 ring = layout.to_image(spot);
  const auto found =
      std::find_if(content.markers.begin(), content.markers.end(), [&](const plot::ImageBox& b) {
        return std::abs((b.left + b.right) / 2 - ring.x()) < 1e-9 &&
               std::abs((b.top + b.bottom) / 2 - ring.y()) < 1e-9;
      });
  ASSERT_NE(found, content.markers.end()) << "no marker box around the best node";
  const plot::ImageBox ring_box = *found;
  for (const plot::PlacedLabel& label : content.labels)
    for (const plot::ImageBox& marker : content.markers)
      EXPECT_FALSE(label.box.overlaps(marker))
          << "'" << label.text << "' " << box_text(label.box) << " under the marker "
          << box_text(marker) << (&marker == &*found ? " (the best node's ring)" : "");
  // The box is the ring's: the drawn ring runs just inside it (1 pixel: half its stroke).
  RenderedMap map(result, options);
  const double radius = (ring_box.right - ring_box.left) / 2 - 1;
  int dark_samples = 0;
  for (int i = 0; i < 16; ++i) {
    const double angle = 2 * 3.14159265358979 * i / 16;
    const Vec2 at = ring + radius * Vec2{std::cos(angle), std::sin(angle)};
    dark_samples +=
        dark(map.pixel(static_cast<int>(std::floor(at.x())), static_cast<int>(std::floor(at.y()))));
  }
  EXPECT_GE(dark_samples, 10) << "the ring is not where its marker box is";
}

TEST(FigureLegend, LineSymbolsAreStrokedLikeTheirCurves) {
  // Two legend rows, one line each: 1 and 3 line widths, the second dashed.
  cairo_surface_t* image = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 200, 80);
  cairo_t* cr = cairo_create(image);
  plot::paint_background(cr, 200, 80);
  const plot::Style style;  // line() = 2
  const plot::Rgb red{1, 0, 0}, blue{0, 0, 1};
  const std::vector<plot::LegendEntry> entries = {
      {plot::LegendEntry::Symbol::line, red, "thin", {1, {}}},
      {plot::LegendEntry::Symbol::line, blue, "wide", {3, {2, 2}}}};
  plot::draw_legend(cr, entries, 0, 0, 10, style);  // 10 wide: one entry a row
  cairo_destroy(cr);
  // The symbol's column and each row's stroke: count the pixels of the colour down the column.
  const double symbol = 2.4 * style.font();
  // A stroke's thickness down a column: its antialiased coverage summed over the rows (the
  // red line lowers green, the blue one red).
  auto thickness = [&](int x, bool blue) {
    double sum = 0;
    for (int y = 0; y < 80; ++y) {
      const Pixel p = plot_test::pixel_at(image, x, y);
      const bool other = blue ? p.b > p.r + 20 : p.r > p.b + 20;
      if (other) sum += 1 - (blue ? p.r : p.g) / 255.0;
    }
    return sum;
  };
  // The row of an entry wider than the legend starts at x = 0: its symbol spans [0, symbol].
  double thin = 0, wide = 0;
  int wide_gaps = 0;
  for (int x = 1; x < static_cast<int>(symbol) - 1; ++x) {
    thin = std::max(thin, thickness(x, false));
    const double w = thickness(x, true);
    wide = std::max(wide, w);
    wide_gaps += w < 0.1;
  }
  cairo_surface_destroy(image);
  EXPECT_NEAR(thin, 2, 0.25);
  EXPECT_NEAR(wide, 6, 0.25);
  EXPECT_GT(wide_gaps, 4) << "the dash of the wide line is not drawn";
}

}  // namespace
}  // namespace sentinel
