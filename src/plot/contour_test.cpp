// Marching squares against shapes whose boundary is known: the contour of a disk's indicator
// lies on the circle to within a grid step and closes on itself; and the feasibility figure
// draws it.
#include <gtest/gtest.h>

#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include "contour.hpp"
#include "plot_test_support.hpp"
#include "sentinel/error.hpp"
#include "sentinel/feasibility_map.hpp"
#include "sentinel/plot.hpp"

namespace sentinel::plot {
namespace {

TEST(Contour, TracesACircleAsOneClosedLoop) {
  const std::size_t n = 50;
  const double h = 0.1;
  const Vec2 centre(2.43, 2.61);  // off the grid's symmetry
  const double radius = 1.7;
  for (double smooth : {0.0, 1.0}) {
    std::vector<double> values(n * n);
    for (std::size_t r = 0; r < n; ++r)
      for (std::size_t c = 0; c < n; ++c) {
        const double distance = (Vec2(c * h, r * h) - centre).norm();
        // An indicator (0/1), or a smooth field with the same 0.5 level set.
        values[r * n + c] = smooth ? 0.5 + (radius - distance) : (distance < radius ? 1.0 : 0.0);
      }
    const auto segments = contour_segments(values, n, n, 0.5, {0, 0}, {h, h});
    ASSERT_FALSE(segments.empty());
    double worst = 0.0;
    std::map<std::pair<long, long>, int> ends;  // each end is shared by exactly two segments
    for (const auto& [a, b] : segments) {
      worst = std::max(
          {worst, std::abs((a - centre).norm() - radius), std::abs((b - centre).norm() - radius)});
      for (const Vec2& p : {a, b}) ++ends[{std::lround(p.x() * 1e6), std::lround(p.y() * 1e6)}];
    }
    // The indicator's crossings sit at edge midpoints: within a step of the circle; a smooth
    // field's linear interpolation comes far closer.
    EXPECT_LT(worst, smooth ? 0.01 : h) << "smooth " << smooth;
    for (const auto& [point, count] : ends) EXPECT_EQ(count, 2) << "an open end";
    // The loop's length is the circumference, to a few per cent.
    double length = 0.0;
    for (const auto& [a, b] : segments) length += (b - a).norm();
    EXPECT_NEAR(length, 2 * M_PI * radius, (smooth ? 0.01 : 0.1) * 2 * M_PI * radius);
  }
}

TEST(Contour, SaddlesAreSplitByTheirCentre) {
  // Two opposite corners above: the mean decides whether they join.
  for (const double high : {0.9, 2.0}) {
    const std::vector<double> values{high, 0.0, 0.0, high};  // 2 × 2, corners (0,0) and (1,1)
    const auto segments = contour_segments(values, 2, 2, 0.5, {0, 0}, {1, 1});
    ASSERT_EQ(segments.size(), 2u);
    // Joined (mean above 0.5) cuts off the low corners (1,0) and (0,1); else the high ones.
    const bool joined = (2 * high) / 4 > 0.5;
    for (const auto& [a, b] : segments) {
      const Vec2 mid = (a + b) / 2;
      const bool near_low_corner =
          (mid - Vec2(1, 0)).norm() < 0.6 || (mid - Vec2(0, 1)).norm() < 0.6;
      EXPECT_EQ(near_low_corner, joined) << "high " << high;
    }
  }
}

TEST(FeasibilityFigure, DrawsEveryFormatAndFitsTheArena) {
  Scenario sc = default_scenario();
  sc.arena = {10.0, 5.0};
  sc.safe_house = {{10.0, 2.5}, 1.25};
  sc.pursuer.speed = 1.2;
  sc.simulation.time_step = automatic_time_step(sc);
  MapSettings settings;
  settings.columns = 12;
  settings.rows = 6;
  const nlohmann::json map = map_to_json(compute_map(sc, settings));
  EXPECT_EQ(default_figure_kind(map), FigureKind::feasibility);
  std::string pattern =
      (std::filesystem::path(testing::TempDir()) / "sentinel_map_XXXXXX").string();
  ASSERT_NE(mkdtemp(pattern.data()), nullptr);
  const std::filesystem::path dir = pattern;
  const auto read = [](const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  FigureOptions options;
  options.kind = FigureKind::feasibility;
  for (const char* name : {"m.png", "m.svg", "m.pdf"})
    render_figure(map, (dir / name).string(), options);
  const auto [width, height] = plot_test::png_size(read(dir / "m.png"));
  EXPECT_EQ(width, 800);
  EXPECT_LT(height, 600) << "a 2:1 arena gets a wide canvas";
  EXPECT_EQ(plot_test::xml_error(read(dir / "m.svg")), "");
  EXPECT_EQ(read(dir / "m.pdf").rfind("%PDF", 0), 0u);
  // A result that is not a map names what the figure needs.
  EXPECT_THROW(render_figure(plot_test::played_result(2), (dir / "x.png").string(), options),
               InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sentinel::plot
