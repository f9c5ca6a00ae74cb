// Oracle tests of feasibility maps: each cell is the game of its own scenario (played or planned
// independently here), one evader's map agrees with the closed-form Apollonius criterion away
// from the boundary, and the thread count changes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "sentinel/batch.hpp"
#include "sentinel/error.hpp"
#include "sentinel/feasibility_map.hpp"
#include "sentinel/flight.hpp"
#include "sentinel/format.hpp"

namespace sentinel {
namespace {

Scenario two_evaders() {
  Scenario sc = default_scenario();
  sc.pursuer.speed = 1.25;  // slow enough that some starts let an evader escape
  sc.simulation.time_step = automatic_time_step(sc);
  return sc;
}

TEST(FeasibilityMap, EveryCellIsTheValueOfItsOwnScenario) {
  const Scenario sc = two_evaders();
  MapSettings settings;
  settings.columns = 7;
  settings.rows = 5;
  const FeasibilityMap map = compute_map(sc, settings);
  ASSERT_EQ(map.cells.size(), 35u);
  int escapes = 0, captures = 0;
  for (std::size_t row = 0; row < settings.rows; ++row) {
    for (std::size_t column = 0; column < settings.columns; ++column) {
      const MapCell& cell = map.at(column, row);
      // The cell's start, and its game built here from scratch.
      const Vec2 start{(column + 0.5) * 5.0 / 7.0, (row + 0.5) * 5.0 / 5.0};
      EXPECT_NEAR((cell.at - start).norm(), 0.0, 1e-12);
      Scenario own = sc;
      own.pursuer.position = start;
      const Outcome expected = fly(own).value;
      ASSERT_TRUE(cell.outcome) << format_point(start);
      EXPECT_EQ(cell.outcome->escapes, expected.escapes) << format_point(start);
      if (std::isfinite(expected.distance)) {
        EXPECT_EQ(cell.outcome->distance, expected.distance) << format_point(start);
      }
      (expected.escapes > 0 ? escapes : captures)++;
    }
  }
  EXPECT_GT(escapes, 0) << "the scenario must show both outcomes";
  EXPECT_GT(captures, 0);
}

TEST(FeasibilityMap, PlanCellsAreThePlannersPlanWithTheSameSeed) {
  const Scenario sc = two_evaders();
  MapSettings settings;
  settings.columns = 3;
  settings.rows = 2;
  settings.method = MapMethod::plan;
  settings.planner.max_nodes = 40;
  settings.planner.seed = 9;
  const FeasibilityMap map = compute_map(sc, settings);
  for (const MapCell& cell : map.cells) {
    Scenario own = sc;
    own.pursuer.position = cell.at;
    const Outcome expected = plan(own, settings.planner).result.flight.value;
    ASSERT_TRUE(cell.outcome);
    EXPECT_EQ(cell.outcome->escapes, expected.escapes) << format_point(cell.at);
    if (std::isfinite(expected.distance)) {
      EXPECT_EQ(cell.outcome->distance, expected.distance) << format_point(cell.at);
    }
  }
}

/// One evader, r = 0, k > 1: its dominance region is the Apollonius disk of centre
/// c = (k²e − p)/(k² − 1) and radius ρ = k|e − p|/(k² − 1); the evader escapes exactly when it
/// reaches the safe disk, i.e. when F = |c − d| − ρ − rs < 0, and is otherwise caught at the
/// disk's point nearest the safe house, at capture distance F (docs/model.md §3).
struct Apollonius {
  double F;
  Vec2 nearest;  ///< the disk's point nearest the safe house's centre
};
Apollonius apollonius(const Scenario& sc, const Vec2& p) {
  const double k = sc.speed_ratio(), k2 = k * k;
  const Vec2 e = sc.evaders.positions[0], d = sc.safe_house.center;
  const Vec2 c = (k2 * e - p) / (k2 - 1.0);
  const double rho = k * (e - p).norm() / (k2 - 1.0);
  return {(c - d).norm() - rho - sc.safe_house.radius, c + rho * (d - c).normalized()};
}

TEST(FeasibilityMap, OneEvaderAgreesWithTheClosedFormBeyondOneGridStep) {
  Scenario sc = default_scenario();
  sc.evaders.positions = {{2.5, 0.0}};  // near enough the safe house to escape from some starts
  sc.simulation.time_step = automatic_time_step(sc);
  MapSettings settings;
  settings.columns = settings.rows = 40;
  const FeasibilityMap map = compute_map(sc, settings);
  // F changes by at most |∇F| ≤ 1/(k − 1) per metre of pursuer start: a cell is predicted when
  // F keeps its sign over a whole grid step (diagonal) around its centre.
  const double step = std::hypot(5.0 / 40, 5.0 / 40);
  const double margin = step / (sc.speed_ratio() - 1.0);
  int predicted_escapes = 0, predicted_captures = 0;
  for (const MapCell& cell : map.cells) {
    const Apollonius a = apollonius(sc, cell.at);
    // The criterion ignores the arena; where the nearest point leaves it, it does not apply.
    if (!sc.arena.contains(a.nearest, 0.0) || std::abs(a.F) <= margin) continue;
    ASSERT_TRUE(cell.outcome);
    if (a.F > 0) {
      ++predicted_captures;
      EXPECT_EQ(cell.outcome->escapes, 0) << format_point(cell.at) << " F = " << a.F;
      EXPECT_NEAR(cell.outcome->distance, a.F, 1e-6) << format_point(cell.at);
    } else {
      ++predicted_escapes;
      EXPECT_EQ(cell.outcome->escapes, 1) << format_point(cell.at) << " F = " << a.F;
    }
  }
  EXPECT_GT(predicted_escapes, 100);
  EXPECT_GT(predicted_captures, 100);
}

TEST(FeasibilityMap, ParameterCellsAreTheGameWithThoseParameters) {
  const Scenario sc = default_scenario();
  MapSettings settings;
  settings.vary = MapParameter::parameters;
  settings.parameters = {{ParameterRange::Name::speed_ratio, 1.1, 1.7},
                         {ParameterRange::Name::capture_radius, 0.0, 0.3}};
  settings.columns = 5;
  settings.rows = 4;
  const FeasibilityMap map = compute_map(sc, settings);
  // Both ends of each range are on the map.
  EXPECT_EQ(map.at(0, 0).at, Vec2(1.1, 0.0));
  EXPECT_EQ(map.at(4, 3).at, Vec2(1.7, 0.3));
  int escapes = 0;
  for (const MapCell& cell : map.cells) {
    Scenario own = sc;
    own.pursuer.speed = cell.at.x() * sc.evaders.speed;
    own.pursuer.capture_radius = cell.at.y();
    const Outcome expected = fly(own).value;
    ASSERT_TRUE(cell.outcome) << format_point(cell.at);
    EXPECT_EQ(cell.outcome->escapes, expected.escapes) << format_point(cell.at);
    if (std::isfinite(expected.distance)) {
      EXPECT_EQ(cell.outcome->distance, expected.distance) << format_point(cell.at);
    }
    escapes += expected.escapes > 0;
  }
  EXPECT_GT(escapes, 0);
  EXPECT_LT(escapes, 20);
  // One parameter: one row.
  settings.parameters.pop_back();
  settings.rows = 1;
  const FeasibilityMap row = compute_map(sc, settings);
  ASSERT_EQ(row.cells.size(), 5u);
  EXPECT_EQ(row.cells[2].at, Vec2(1.4, 0.0));
  EXPECT_EQ(row.cells[2].outcome->escapes, map.at(2, 0).outcome->escapes);
  EXPECT_EQ(row.cells[2].outcome->distance, map.at(2, 0).outcome->distance);
}

TEST(FeasibilityMap, WithASpeedPerEvaderKIsTheFastestEvadersRatio) {
  // docs/maps.md: k varies the pursuer's speed, vP = k·max vE_i, so that k = 1 is the
  // fastest evader's equal-speed game and every cell is a valid scenario. (The common
  // `speed` field is left at its default: a scenario built in code need not restate it.)
  Scenario sc = default_scenario();
  sc.evaders.speeds = {0.5, 0.8};
  MapSettings settings;
  settings.vary = MapParameter::parameters;
  settings.parameters = {{ParameterRange::Name::speed_ratio, 1.0, 2.0}};
  settings.columns = 3;
  settings.rows = 1;
  const FeasibilityMap map = compute_map(sc, settings);
  for (const MapCell& cell : map.cells) {
    Scenario own = sc;
    own.pursuer.speed = cell.at.x() * 0.8;
    ASSERT_TRUE(cell.outcome) << format_point(cell.at) << ": " << cell.invalid_reason;
    const Outcome expected = fly(own).value;
    EXPECT_EQ(cell.outcome->escapes, expected.escapes) << format_point(cell.at);
    EXPECT_EQ(cell.outcome->distance, expected.distance) << format_point(cell.at);
  }
}

TEST(FeasibilityMap, ParameterRangesNearTheLimitsGiveFiniteCellPoints) {
  // column·(to − from) overflowed for to near the largest double (found by the Python
  // module's tests); k beyond 1e12 is refused as the scenario refuses it.
  const Scenario sc = default_scenario();
  MapSettings settings;
  settings.vary = MapParameter::parameters;
  settings.parameters = {{ParameterRange::Name::capture_radius, 0.0, 1e308}};
  settings.columns = 3;
  settings.rows = 1;
  EXPECT_EQ(map_cell_point(sc, settings, 2, 0).x(), 1e308);
  EXPECT_EQ(map_cell_point(sc, settings, 1, 0).x(), 5e307);
  settings.parameters = {{ParameterRange::Name::speed_ratio, 1.1, 1e13}};
  EXPECT_THROW(settings.validate(sc), InputError);
  settings.parameters[0].to = 1e12;
  EXPECT_NO_THROW(settings.validate(sc));
}

TEST(FeasibilityMap, TheThreadCountChangesNothing) {
  const Scenario sc = two_evaders();
  MapSettings settings;
  settings.columns = 9;
  settings.rows = 8;
  settings.threads = 1;
  nlohmann::json one = map_to_json(compute_map(sc, settings));
  settings.threads = 2;
  nlohmann::json two = map_to_json(compute_map(sc, settings));
  one["map"].erase("seconds");
  two["map"].erase("seconds");
  EXPECT_EQ(one.dump(), two.dump());
}

TEST(FeasibilityMap, StartsOutsideTheModelAreBlankWithTheReason) {
  const Scenario sc = default_scenario();
  MapSettings settings;
  settings.vary = MapParameter::evader;
  settings.evader = 1;
  settings.columns = settings.rows = 10;
  const FeasibilityMap map = compute_map(sc, settings);
  int blank = 0;
  for (const MapCell& cell : map.cells) {
    const bool inside = (cell.at - sc.safe_house.center).norm() <= sc.safe_house.radius;
    EXPECT_EQ(!cell.outcome, inside) << format_point(cell.at);
    if (!cell.outcome) {
      ++blank;
      EXPECT_NE(cell.invalid_reason.find("evaders.positions[1]"), std::string::npos)
          << cell.invalid_reason;
    }
  }
  EXPECT_GT(blank, 0);
  // The CSV says so too, quoted.
  const std::string csv = map_to_csv(map);
  EXPECT_EQ(csv.rfind("column,row,x,y,escapes,distance,invalid\n", 0), 0u);
  EXPECT_NE(csv.find(",,\"evaders.positions[1]"), std::string::npos);
}

TEST(FeasibilityMap, BadSettingsNameTheField) {
  const Scenario sc = default_scenario();
  const auto message = [&](MapSettings s) {
    try {
      s.validate(sc);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  MapSettings s;
  EXPECT_EQ(message(s), "accepted");
  s.columns = 1;
  EXPECT_EQ(message(s).rfind("map.columns = 1", 0), 0u);
  s = {};
  s.rows = 1001;
  EXPECT_EQ(message(s).rfind("map.rows = 1001", 0), 0u);
  s = {};
  s.vary = MapParameter::evader;
  s.evader = 2;
  EXPECT_EQ(message(s).rfind("map.evader = 2", 0), 0u);
  s = {};
  s.vary = MapParameter::parameters;
  EXPECT_EQ(message(s).rfind("map.parameters = 0", 0), 0u);
  s.parameters = {{ParameterRange::Name::speed_ratio, 0.5, 2.0}};
  s.rows = 1;
  EXPECT_EQ(message(s).rfind("map.k = 0.5:2", 0), 0u);
  s.parameters = {{ParameterRange::Name::capture_radius, 0.3, 0.3}};
  EXPECT_EQ(message(s).rfind("map.r = 0.3:0.3", 0), 0u);
  s.parameters = {{ParameterRange::Name::capture_radius, 0.0, 0.3}};
  s.rows = 5;
  EXPECT_EQ(message(s).rfind("map.rows = 5", 0), 0u);
  s = {};
  s.method = MapMethod::plan;
  s.planner.max_nodes = 0;
  EXPECT_NE(message(s).find("planner.max_nodes"), std::string::npos);
}

TEST(FeasibilityMap, AMapReadBackHasItsRangesInOrder) {
  const Scenario sc = default_scenario();
  MapSettings settings;
  settings.vary = MapParameter::parameters;
  settings.parameters = {{ParameterRange::Name::speed_ratio, 1.2, 1.6}};
  settings.columns = 3;
  settings.rows = 1;
  nlohmann::json map = map_to_json(compute_map(sc, settings));
  const FeasibilityMap read = read_map(map, "", "the test");
  ASSERT_EQ(read.settings.parameters.size(), 1u);
  EXPECT_EQ(read.settings.parameters[0].from, 1.2);
  EXPECT_EQ(read.settings.parameters[0].to, 1.6);
  // A range validate() refuses (an axis running backwards, or of no length) is refused as read.
  for (double to : {1.2, 1.0}) {
    map["map"]["parameters"][0]["to"] = to;
    try {
      read_map(map, "", "the test");
      ADD_FAILURE() << "accepted to = " << to;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "map.parameters[0]") << e.what();
      EXPECT_EQ(e.rule(), "must have from < to");
    }
  }
}

TEST(FeasibilityMap, TurnRadiusCellsAreTheVehiclesGames) {
  // docs/maps.md: turn_radius=FROM:TO varies a vehicle's turn radius ρ (docs/model.md §7); 0 is
  // the pursuer that turns on the spot. Each cell is flown here from a scenario built by hand.
  Scenario sc = default_scenario();
  sc.pursuer.capture_radius = 0.1;
  sc.pursuer.heading = 3.14159265;
  MapSettings settings;
  settings.vary = MapParameter::parameters;
  settings.parameters = {{ParameterRange::Name::turn_radius, 0.0, 0.6},
                         {ParameterRange::Name::speed_ratio, 1.3, 1.9}};
  settings.columns = 4;
  settings.rows = 3;
  const FeasibilityMap map = compute_map(sc, settings);
  std::set<int> escapes;
  for (const MapCell& cell : map.cells) {
    Scenario own = sc;
    own.pursuer.speed = cell.at.y() * sc.evaders.speed;
    if (cell.at.x() > 0.0) own.pursuer.turn_radius = cell.at.x();
    ASSERT_TRUE(cell.outcome) << format_point(cell.at) << ": " << cell.invalid_reason;
    const Outcome expected = fly(own).value;
    EXPECT_EQ(cell.outcome->escapes, expected.escapes) << format_point(cell.at);
    EXPECT_EQ(cell.outcome->distance, expected.distance) << format_point(cell.at);
    escapes.insert(expected.escapes);
  }
  EXPECT_GT(escapes.size(), 1u) << "the map should cross the boundary of everyone captured";
  // ρ = 0 is the point pursuer itself, and its column the plain k map's.
  MapSettings point = settings;
  point.parameters = {{ParameterRange::Name::speed_ratio, 1.3, 1.9}};
  point.columns = 3;
  point.rows = 1;
  const FeasibilityMap k_only = compute_map(sc, point);
  for (std::size_t row = 0; row < 3; ++row)
    EXPECT_EQ(*map.at(0, row).outcome, *k_only.cells[row].outcome) << row;
  // The map file names the parameter and reads back.
  const FeasibilityMap read = read_map(map_to_json(map), "the map", "the test");
  ASSERT_EQ(read.settings.parameters.size(), 2u);
  EXPECT_EQ(read.settings.parameters[0].name, ParameterRange::Name::turn_radius);
}

TEST(FeasibilityMap, ATurnRadiusNeedsAHeadingAndASize) {
  const auto refused = [](const Scenario& sc, double from, double to, std::size_t n) {
    MapSettings settings;
    settings.vary = MapParameter::parameters;
    settings.parameters = {{ParameterRange::Name::turn_radius, from, to}};
    settings.columns = n;
    settings.rows = 1;
    try {
      settings.validate(sc);
    } catch (const InputError& e) {
      return e.field() + ": " + e.rule();
    }
    return std::string();
  };
  Scenario sc = default_scenario();
  EXPECT_NE(refused(sc, 0.0, 1.0, 5).find("pursuer.heading = missing"), std::string::npos);
  sc.pursuer.heading = 0.0;
  EXPECT_EQ(refused(sc, 0.0, 1.0, 5), "");
  EXPECT_NE(refused(sc, -0.1, 1.0, 5).find("at least 0"), std::string::npos);
  // 5 m arena: the smallest turn radius is 5e-6 m; 0:1e-5 over 5 cells tries 2.5e-6.
  EXPECT_NE(refused(sc, 0.0, 1e-5, 5).find("1e-6 of the arena"), std::string::npos);
  EXPECT_EQ(refused(sc, 0.0, 2e-5, 5), "");
}

TEST(Batch, ASweepOverTheTurnRadiusFliesEachCasesVehicle) {
  const BatchSpec spec = parse_batch_spec(
      "scenarios: [vehicle.yaml]\nvary: {turn_radius: {from: 0, to: 0.5, steps: 3}}\n", "spec",
      std::string(SENTINEL_SOURCE_DIR) + "/docs/scenarios");
  ASSERT_EQ(spec.case_count(), 3u);
  const Scenario base = spec.scenarios[0].scenario;
  for (std::size_t i = 0; i < 3; ++i) {
    const nlohmann::json line = run_batch_case(spec, i, {});
    const double rho = line["parameters"]["turn_radius"];
    EXPECT_EQ(rho, 0.25 * static_cast<double>(i));
    Scenario own = base;
    if (rho > 0)
      own.pursuer.turn_radius = rho;
    else
      own.pursuer.turn_radius.reset();
    const Outcome expected = fly(own).value;
    EXPECT_EQ(line["value"]["escapes"], expected.escapes) << rho;
    if (std::isfinite(expected.distance)) {
      EXPECT_EQ(line["value"]["distance"], expected.distance) << rho;
    }
  }
  // A scenario without a heading cannot take a turn radius.
  EXPECT_THROW(
      (void)parse_batch_spec("vary: {turn_radius: {from: 0, to: 0.5, steps: 3}}\n", "spec", "."),
      InputError);
}

}  // namespace
}  // namespace sentinel
