// What the feasibility figures show: the colour scale (capture distance, or the number of
// evaders that escape where no start captures everyone), its ticks, the axes and the legend.
// The maps are made by hand, cell by cell, so that each test chooses its outcomes.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "figures.hpp"
#include "plot_test_support.hpp"
#include "sentinel/feasibility_map.hpp"
#include "sentinel/plot.hpp"

namespace sentinel {
namespace {

/// A map of `columns` × `rows` pursuer starts (or of k and r values with `parameters`) over
/// the two-evader scenario, each cell's outcome chosen by `outcome(column, row)` (empty: the
/// cell is outside the model).
nlohmann::json map_of(
    std::size_t columns, std::size_t rows,
    const std::function<std::optional<Outcome>(std::size_t, std::size_t)>& outcome,
    std::vector<ParameterRange> parameters = {}) {
  FeasibilityMap map;
  map.scenario = plot_test::scenario_with(2);
  map.settings.columns = columns;
  map.settings.rows = rows;
  if (!parameters.empty()) {
    map.settings.vary = MapParameter::parameters;
    map.settings.parameters = std::move(parameters);
  }
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < columns; ++c) {
      MapCell cell;
      cell.at = map_cell_point(map.scenario, map.settings, c, r);
      cell.outcome = outcome(c, r);
      if (!cell.outcome) cell.invalid_reason = "an evader starts inside the safe house";
      map.cells.push_back(cell);
    }
  return map_to_json(map);
}

plot::FigureContent content_of(const nlohmann::json& map) {
  FigureOptions options;
  options.kind = FigureKind::feasibility;
  return plot::make_figure(map, options)->content(0);
}

bool has_entry(const plot::FigureContent& content, const std::string& text) {
  return std::any_of(content.legend.begin(), content.legend.end(), [&](const plot::LegendEntry& e) {
    return e.label.find(text) != std::string::npos;
  });
}

using Strings = std::vector<std::string>;

TEST(FeasibilityFigure, WhereEveryStartLetsSomeoneEscapeItShowsHowManyEscape) {
  // One, then two evaders escape, by column: no start captures everyone.
  const nlohmann::json map = map_of(4, 3, [](std::size_t c, std::size_t) {
    return Outcome{c < 2 ? 1 : 2, 0.5 + 0.1 * static_cast<double>(c)};
  });
  const plot::FigureContent content = content_of(map);
  ASSERT_TRUE(content.colour_bar);
  EXPECT_TRUE(content.colour_bar->discrete);
  EXPECT_EQ(content.colour_bar->label, "evaders that escape");
  EXPECT_EQ(content.colour_bar->tick_labels, (Strings{"1", "2"}));
  EXPECT_EQ(content.colour_bar->low, 0.5);
  EXPECT_EQ(content.colour_bar->high, 2.5);
  // Nothing is grey and no boundary is drawn, so the legend says neither.
  EXPECT_FALSE(has_entry(content, "boundary")) << "a legend line for a boundary not drawn";
  EXPECT_FALSE(has_entry(content, "an evader escapes"));
  // The same for a map over k and r.
  const plot::FigureContent kr =
      content_of(map_of(4, 2,
                        [](std::size_t, std::size_t r) {
                          return Outcome{int(r) + 1, 1.0};
                        },
                        {{ParameterRange::Name::speed_ratio, 1.2, 2.0},
                         {ParameterRange::Name::capture_radius, 0.0, 0.2}}));
  ASSERT_TRUE(kr.colour_bar);
  EXPECT_TRUE(kr.colour_bar->discrete);
  EXPECT_EQ(kr.colour_bar->tick_labels, (Strings{"1", "2"}));
  EXPECT_FALSE(has_entry(kr, "boundary"));
}

TEST(FeasibilityFigure, TheBoundaryAndTheGreyHaveLegendEntriesOnlyWhenDrawn) {
  const plot::FigureContent everyone = content_of(map_of(4, 4, [](std::size_t c, std::size_t) {
    return Outcome{0, 0.2 + 0.1 * double(c)};
  }));
  EXPECT_FALSE(has_entry(everyone, "boundary"));
  EXPECT_FALSE(has_entry(everyone, "an evader escapes"));
  ASSERT_TRUE(everyone.colour_bar);
  EXPECT_FALSE(everyone.colour_bar->discrete);
  const plot::FigureContent mixed = content_of(map_of(4, 4, [](std::size_t c, std::size_t) {
    return Outcome{c < 2 ? 0 : 1, 0.2 + 0.1 * double(c)};
  }));
  EXPECT_TRUE(has_entry(mixed, "boundary of everyone captured"));
  EXPECT_TRUE(has_entry(mixed, "an evader escapes"));
  EXPECT_FALSE(mixed.colour_bar->discrete);
  EXPECT_EQ(mixed.colour_bar->label, "closest capture distance (m)");
}

TEST(FeasibilityFigure, ColourBarTicksAreRoundWithOneFormatAndTheBarEndsOnOne) {
  const auto bar_for = [](double top) {
    return *content_of(map_of(3, 3, [top](std::size_t c, std::size_t r) {
              return Outcome{0, top * static_cast<double>(c + r) / 4.0};
            })).colour_bar;
  };
  // The largest distance 0.739: not 0, 0.185, 0.37, 0.554, 0.739.
  const plot::FigureContent::ColourBar small = bar_for(0.739);
  EXPECT_EQ(small.tick_labels, (Strings{"0.0", "0.2", "0.4", "0.6", "0.8"}));
  EXPECT_EQ(small.low, 0.0);
  EXPECT_DOUBLE_EQ(small.high, 0.8);
  // 1055 m: not "791" beside "1.05e+03".
  const plot::FigureContent::ColourBar large = bar_for(1055);
  EXPECT_EQ(large.tick_labels, (Strings{"0", "200", "400", "600", "800", "1000", "1200"}));
  EXPECT_DOUBLE_EQ(large.high, 1200);
  EXPECT_EQ(large.ticks.back(), large.high);
}

TEST(FeasibilityFigure, MapsOverTheArenaHaveAxesInMetres) {
  const plot::FigureContent content = content_of(map_of(4, 4, [](std::size_t, std::size_t) {
    return Outcome{0, 1.0};
  }));
  EXPECT_EQ(content.x_label, "x (m)");
  EXPECT_EQ(content.y_label, "y (m)");
  EXPECT_EQ(content.x_ticks, (Strings{"0", "1", "2", "3", "4", "5"}));  // a 5 m × 5 m arena
  EXPECT_EQ(content.y_ticks, (Strings{"0", "1", "2", "3", "4", "5"}));
}

TEST(FeasibilityFigure, CellsOutsideTheModelHaveALegendEntryWhenThereAreAny) {
  const auto outcome = [](std::size_t c, std::size_t r) -> std::optional<Outcome> {
    if (c == 3 && r == 1) return std::nullopt;
    return Outcome{c == 0 ? 1 : 0, 0.5};
  };
  EXPECT_TRUE(has_entry(content_of(map_of(4, 3, outcome)), "outside the model"));
  EXPECT_FALSE(has_entry(content_of(map_of(4, 3,
                                           [](std::size_t, std::size_t) {
                                             return Outcome{0, 0.5};
                                           })),
                         "outside the model"));
}

}  // namespace
}  // namespace sentinel
