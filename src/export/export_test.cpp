// Exports (docs/export.md): the path simplification against brute force, timed poses against
// closed forms on lines and arcs, the local frame against the ellipsoid's closed-form radii,
// the formats' structure and the options' refusals. The geodesy is checked against an
// independent library (pyproj) in tests/python/test_export.py.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include "sentinel/error.hpp"
#include "sentinel/export.hpp"
#include "sentinel/flight.hpp"
#include "sentinel/result_json.hpp"

namespace sentinel {
// Named, not anonymous: unit tests are compiled in unity batches.
namespace export_test {

double distance_to_polyline(const Vec2& p, const std::vector<Vec2>& line) {
  double best = INFINITY;
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    const Vec2 a = line[k], ab = line[k + 1] - a;
    const double s =
        ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (a + s * ab)).norm());
  }
  return line.size() == 1 ? (p - line[0]).norm() : best;
}

TEST(ExportSimplify, EveryPointStaysWithinTheToleranceOfTheKeptPolyline) {
  // Oracle: the distance of every sample to the polyline through the kept ones, by brute force
  // over all its segments; random walks with turns and arcs, tolerances over four decades.
  std::mt19937_64 rng(5);
  std::normal_distribution<double> turn(0.0, 0.3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Vec2> path{{0.0, 0.0}};
    double heading = 0.0;
    const int n = 2 + static_cast<int>(u(rng) * 400);
    for (int k = 1; k < n; ++k) {
      heading += trial % 3 == 0 ? 0.05 : turn(rng);  // a third are smooth arcs
      path.push_back(path.back() + 0.1 * Vec2(std::cos(heading), std::sin(heading)));
    }
    const double tolerance = std::pow(10.0, -3.0 + 4.0 * u(rng));
    const std::vector<std::size_t> kept = simplify_path(path, tolerance);
    ASSERT_GE(kept.size(), 2u);
    EXPECT_EQ(kept.front(), 0u);
    EXPECT_EQ(kept.back(), path.size() - 1);
    for (std::size_t k = 1; k < kept.size(); ++k) ASSERT_LT(kept[k - 1], kept[k]);
    std::vector<Vec2> line;
    for (std::size_t k : kept) line.push_back(path[k]);
    for (const Vec2& p : path) EXPECT_LE(distance_to_polyline(p, line), tolerance + 1e-12);
  }
}

TEST(ExportSimplify, ALineKeepsItsEndsAndACornerKeepsTheCorner) {
  std::vector<Vec2> line;
  for (int k = 0; k <= 100; ++k) line.push_back({0.01 * k, 0.02 * k});
  EXPECT_EQ(simplify_path(line, 1e-9), (std::vector<std::size_t>{0, 100}));
  std::vector<Vec2> corner;
  for (int k = 0; k <= 10; ++k) corner.push_back({0.1 * k, 0.0});
  for (int k = 1; k <= 10; ++k) corner.push_back({1.0, 0.1 * k});
  EXPECT_EQ(simplify_path(corner, 1e-6), (std::vector<std::size_t>{0, 10, 20}));
}

TEST(ExportPoses, APointPursuersHeadingIsItsDirectionOfTravelAndItsSpeedTheSegments) {
  const std::vector<double> t{0.0, 1.0, 3.0, 4.0, 5.0};
  const std::vector<Vec2> path{{0, 0}, {1, 0}, {1, 4}, {1, 4}, {0, 4}};
  const std::vector<TimedPose> poses = timed_poses(t, path, {});
  ASSERT_EQ(poses.size(), 5u);
  EXPECT_DOUBLE_EQ(poses[0].heading, 0.0);
  EXPECT_DOUBLE_EQ(poses[0].speed, 1.0);
  EXPECT_DOUBLE_EQ(poses[1].heading, std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(poses[1].speed, 2.0);
  // Standing still keeps the last direction of travel; the last sample keeps the one before.
  EXPECT_DOUBLE_EQ(poses[2].heading, std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(poses[2].speed, 0.0);
  EXPECT_DOUBLE_EQ(poses[3].heading, std::numbers::pi);
  EXPECT_DOUBLE_EQ(poses[4].heading, std::numbers::pi);
  EXPECT_DOUBLE_EQ(poses[4].speed, 1.0);
}

TEST(ExportPoses, AVehiclesSpeedOnAnArcIsItsSpeedNotTheChordsRate) {
  // A circle of radius ρ flown at v, sampled coarsely: a chord over dt would read
  // v·sin(Δθ/2)/(Δθ/2), 1.6 % slow at these steps.
  const double rho = 0.3, v = 1.5, dt = 0.2;
  std::vector<double> t, heading;
  std::vector<Vec2> path;
  for (int k = 0; k < 40; ++k) {
    const double theta = v * dt * k / rho;
    t.push_back(dt * k);
    path.push_back({rho * std::sin(theta), rho * (1.0 - std::cos(theta))});
    heading.push_back(std::remainder(theta, 2 * std::numbers::pi));
  }
  for (const TimedPose& p : timed_poses(t, path, heading)) EXPECT_NEAR(p.speed, v, 1e-12);
}

TEST(ExportFrame, SmallOffsetsMatchTheEllipsoidsRadiiOfCurvature) {
  // WGS 84 (a, f) and the closed forms of the meridian radius M = a(1−e²)/(1−e² sin²φ)^{3/2}
  // and the prime vertical N = a/(1−e² sin²φ)^{1/2}: 1 m east and north near the origin.
  const double a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f);
  for (const double lat : {0.0, 30.0, 47.3977, -60.0}) {
    const LocalFrame frame({lat, 8.5, 100.0});
    const double phi = lat * std::numbers::pi / 180, w = 1 - e2 * std::sin(phi) * std::sin(phi);
    const double M = a * (1 - e2) / std::pow(w, 1.5) + 100.0, N = a / std::sqrt(w) + 100.0;
    const GeoPoint north = frame.to_geodetic({0.0, 1.0});
    const GeoPoint east = frame.to_geodetic({1.0, 0.0});
    EXPECT_NEAR((north.latitude - lat) * std::numbers::pi / 180 * M, 1.0, 1e-6) << lat;
    EXPECT_NEAR((east.longitude - 8.5) * std::numbers::pi / 180 * N * std::cos(phi), 1.0, 1e-6)
        << lat;
    EXPECT_NEAR(frame.course({0.0, 0.0}, std::numbers::pi / 2), 0.0, 1e-9);
    EXPECT_NEAR(frame.course({0.0, 0.0}, 0.0), 90.0, 1e-9);
    EXPECT_NEAR(frame.course({0.0, 0.0}, std::numbers::pi), 270.0, 1e-9);
  }
}

TEST(ExportFrame, AwayFromTheOriginTrueNorthTurnsByTheMeridiansConvergence) {
  // A meridian x metres east of the origin leans towards the pole: true north there is turned
  // from the arena's y axis by γ ≈ Δλ·sin φ (Δλ = x / (N cos φ)), so a course along +y reads γ
  // degrees, and one along −x 270 + γ (north of the equator; south, the other way).
  const double a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f);
  for (const double lat : {60.0, -33.9}) {
    const LocalFrame frame({lat, 10.0, 0.0});
    const double phi = lat * std::numbers::pi / 180;
    const double N = a / std::sqrt(1 - e2 * std::sin(phi) * std::sin(phi));
    const double x = 5000.0;
    const double gamma = x / (N * std::cos(phi)) * std::sin(phi) * 180 / std::numbers::pi;
    const double north = frame.course({x, 0.0}, std::numbers::pi / 2);
    EXPECT_NEAR(std::remainder(north, 360.0), gamma, 1e-3 * std::abs(gamma)) << lat;
    EXPECT_NEAR(frame.course({x, 0.0}, std::numbers::pi), 270.0 + gamma, 1e-3 * std::abs(gamma))
        << lat;
  }
}

TEST(ExportFrame, LocalToGeodeticAndBackOverTenKilometres) {
  const LocalFrame frame({-33.9, 151.2, 20.0});
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-10000.0, 10000.0);
  for (int k = 0; k < 500; ++k) {
    const Vec2 xy(u(rng), u(rng));
    const Vec2 back = frame.to_local(frame.to_geodetic(xy));
    EXPECT_LT((back - xy).norm(), 1e-6);
  }
}

ResultDocument played_document(const Scenario& sc) {
  ResultDocument d;
  d.kind = "value";
  d.scenario = sc;
  d.result.flight = fly(sc, PursuerPath());
  d.has_flight = true;
  return d;
}

TEST(ExportFormats, CsvRowsAreTheTrajectoryReadBackExactly) {
  const Scenario sc = default_scenario();
  const ResultDocument d = played_document(sc);
  const Trajectory& tr = d.result.flight.trajectory;
  ExportOptions o;
  o.evaders = true;
  std::istringstream in(export_result(d, o));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "player,t,x,y,heading,speed");
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::string player, t, x, y;
    std::getline(cells, player, ',');
    std::getline(cells, t, ',');
    std::getline(cells, x, ',');
    std::getline(cells, y, ',');
    const std::size_t k = rows % tr.t.size();
    const Vec2 expected = player == "P" ? tr.pursuer[k] : tr.evaders[player[1] - '0'][k];
    EXPECT_EQ(std::stod(t), tr.t[k]);
    EXPECT_EQ(std::stod(x), expected.x());
    EXPECT_EQ(std::stod(y), expected.y());
    ++rows;
  }
  EXPECT_EQ(rows, tr.t.size() * (1 + tr.evaders.size()));
}

TEST(ExportFormats, GeoJsonIsLongitudeFirstWithClosedCounterClockwiseRings) {
  const Scenario sc = default_scenario();
  const ResultDocument d = played_document(sc);
  ExportOptions o;
  o.format = ExportFormat::geojson;
  o.origin = GeoOrigin{47.3977, 8.5456, 488.0};
  const nlohmann::json j = nlohmann::json::parse(export_result(d, o));
  EXPECT_EQ(j["type"], "FeatureCollection");
  const LocalFrame frame(*o.origin);
  int polygons = 0, captures = 0;
  for (const nlohmann::json& f : j["features"]) {
    const std::string role = f["properties"]["role"];
    const nlohmann::json& g = f["geometry"];
    if (g["type"] == "Polygon") {
      ++polygons;
      const nlohmann::json& ring = g["coordinates"][0];
      EXPECT_EQ(ring.front(), ring.back()) << role;
      double area = 0.0;  // the shoelace formula: > 0 counter-clockwise (east, north)
      for (std::size_t k = 0; k + 1 < ring.size(); ++k)
        area += ring[k][0].get<double>() * ring[k + 1][1].get<double>() -
                ring[k + 1][0].get<double>() * ring[k][1].get<double>();
      EXPECT_GT(area, 0.0) << role;
    }
    if (role == "pursuer") {
      const GeoPoint start = frame.to_geodetic(sc.pursuer.position);
      EXPECT_EQ(g["coordinates"][0][0], start.longitude);
      EXPECT_EQ(g["coordinates"][0][1], start.latitude);
      EXPECT_EQ(g["coordinates"].size(), d.result.flight.trajectory.t.size());
    }
    captures += role == "capture";
  }
  EXPECT_EQ(polygons, 2);
  EXPECT_EQ(captures, static_cast<int>(d.result.flight.captures.size()));
}

TEST(ExportFormats, AMissionStartsAtThePursuerAndStaysWithinItsTolerance) {
  Scenario sc = default_scenario();
  sc.pursuer.heading = std::numbers::pi;
  sc.pursuer.turn_radius = 0.4;  // arcs, which the mission approximates by legs
  const ResultDocument d = played_document(sc);
  const Trajectory& tr = d.result.flight.trajectory;
  ExportOptions o;
  o.format = ExportFormat::qgc;
  o.origin = GeoOrigin{-33.9, 151.2, 20.0};
  o.tolerance = 0.02;
  o.altitude = 30.0;
  const nlohmann::json j = nlohmann::json::parse(export_result(d, o));
  EXPECT_EQ(j["fileType"], "Plan");
  const nlohmann::json& mission = j["mission"];
  EXPECT_EQ(mission["vehicleType"], 1);
  EXPECT_EQ(mission["plannedHomePosition"], nlohmann::json({-33.9, 151.2, 20.0}));
  const nlohmann::json& items = mission["items"];
  EXPECT_EQ(items[0]["command"], 178);
  EXPECT_EQ(items[0]["params"][1], sc.pursuer.speed);
  const LocalFrame frame(*o.origin);
  std::vector<Vec2> legs;
  for (std::size_t k = 1; k < items.size(); ++k) {
    EXPECT_EQ(items[k]["command"], 16);
    EXPECT_EQ(items[k]["doJumpId"], static_cast<int>(k + 1));
    EXPECT_EQ(items[k]["params"][1], 0.02);
    EXPECT_EQ(items[k]["params"][6], 30.0);
    legs.push_back(frame.to_local({items[k]["params"][4], items[k]["params"][5], 20.0}));
  }
  ASSERT_GE(legs.size(), 3u) << "an arc needs more than two waypoints";
  EXPECT_LT((legs.front() - sc.pursuer.position).norm(), 1e-6);
  EXPECT_LT((legs.back() - tr.pursuer.back()).norm(), 1e-6);
  for (const Vec2& p : tr.pursuer) EXPECT_LE(distance_to_polyline(p, legs), 0.02 + 1e-6);
}

TEST(ExportOptionsTest, EachMisplacedOrMissingFieldIsRefusedByName) {
  const auto refused = [](const ExportOptions& o) -> std::string {
    try {
      validate_export_options(o);
    } catch (const InputError& e) {
      return e.field();
    }
    return "";
  };
  ExportOptions o;
  EXPECT_EQ(refused(o), "");
  o.altitude = 20.0;
  EXPECT_EQ(refused(o), "export.altitude");  // csv has no altitude
  o = {};
  o.format = ExportFormat::geojson;
  EXPECT_EQ(refused(o), "export.origin");
  o.origin = GeoOrigin{91.0, 0.0, 0.0};
  EXPECT_EQ(refused(o), "export.origin latitude");
  o.origin = GeoOrigin{45.0, 180.5, 0.0};
  EXPECT_EQ(refused(o), "export.origin longitude");
  o.origin = GeoOrigin{45.0, 10.0, 0.0};
  o.evaders = true;
  EXPECT_EQ(refused(o), "export.evaders");
  o = {};
  o.format = ExportFormat::qgc;
  o.origin = GeoOrigin{45.0, 10.0, 0.0};
  o.tolerance = 0.0;
  EXPECT_EQ(refused(o), "export.tolerance");
  o.tolerance = 1.0;
  EXPECT_EQ(refused(o), "");
  EXPECT_THROW((void)parse_geo_origin("--origin", "45"), InputError);
  EXPECT_THROW((void)parse_geo_origin("--origin", "45,10,"), InputError);
  EXPECT_THROW((void)parse_geo_origin("--origin", "45,10,5,6"), InputError);
  const GeoOrigin parsed = parse_geo_origin("--origin", "-33.9,151.2,20");
  EXPECT_EQ(parsed.latitude, -33.9);
  EXPECT_EQ(parsed.longitude, 151.2);
  EXPECT_EQ(parsed.altitude, 20.0);
  EXPECT_THROW((void)parse_export_format("--format", "kml"), InputError);
}

TEST(ExportFormats, AGameOverAtItsStartIsAPointNotALineString) {
  // Every evader inside r at the start: a trajectory of one sample. A LineString needs two
  // positions (RFC 7946 §3.1.4).
  Scenario sc = default_scenario();
  sc.pursuer.capture_radius = 4.0;
  sc.evaders.positions = {{0.5, 2.5}};
  const ResultDocument d = played_document(sc);
  ASSERT_EQ(d.result.flight.trajectory.t.size(), 1u);
  ExportOptions o;
  o.format = ExportFormat::geojson;
  o.origin = GeoOrigin{10.0, 20.0, 0.0};
  const nlohmann::json j = nlohmann::json::parse(export_result(d, o));
  int paths = 0;
  for (const nlohmann::json& f : j["features"]) {
    const std::string role = f["properties"]["role"];
    if (role != "pursuer" && role != "evader") continue;
    EXPECT_EQ(f["geometry"]["type"], "Point") << role;
    ++paths;
  }
  EXPECT_EQ(paths, 2);
}

TEST(ExportFormats, AnArenaAcrossTheAntimeridianOrAtAPoleIsRefused) {
  const ResultDocument d = played_document(default_scenario());
  ExportOptions o;
  o.format = ExportFormat::geojson;
  o.origin = GeoOrigin{0.0, 179.99999, 0.0};
  EXPECT_THROW((void)export_result(d, o), InputError);
  o.origin = GeoOrigin{0.0, 179.9, 0.0};
  EXPECT_NO_THROW((void)export_result(d, o));
  EXPECT_THROW((void)parse_geo_origin("--origin", "90,10"), InputError);
  EXPECT_EQ(parse_geo_origin("--origin", " 45, 10 ").longitude, 10.0);
}

TEST(ExportFormats, AResultWithoutAPathIsRefused) {
  ResultDocument d;
  d.kind = "map";
  d.scenario = default_scenario();
  try {
    (void)export_result(d, ExportOptions{});
    FAIL() << "a map was exported";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "trajectory");
  }
}

}  // namespace export_test
}  // namespace sentinel
