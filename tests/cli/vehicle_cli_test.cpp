// A pursuer with a heading and a turn radius through the command line (docs/model.md §7): the
// scenario's fields are checked, printed and written back; `value` and `simulate` fly the
// vehicle, its trajectory carries a heading per sample and is flyable (recomputed here from the
// samples, not taken from the tool), and a replay of the result gives its value; a point
// pursuer's documents carry neither field; what does not yet steer a vehicle refuses it by
// name, writing nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_sentinel.hpp"

namespace {

using namespace sentinel_cli_test;

const char* kVehicle = R"(
arena: {width: 5, height: 5}
safe_house: {center: [5, 2.5], radius: 1.25}
pursuer: {position: [3.5, 2.5], speed: 1.5, capture_radius: 0.1, heading: 2.0, turn_radius: 0.4}
evaders: {speed: 1, positions: [[0, 4], [0.5, 1]]}
)";

class VehicleCli : public ScratchTest {};

TEST_F(VehicleCli, CheckPrintsTheVehicleAndItsJsonKeepsBothFields) {
  const std::string sc = file("v.yaml", kVehicle);
  const RunResult r = run({"check", sc});
  ASSERT_EQ(r.status, 0) << r.describe();
  EXPECT_NE(r.out.find("a vehicle: heading 2 rad, turn radius 0.4 m"), std::string::npos) << r.out;
  const nlohmann::json j = run_json({"check", sc, "--json"});
  EXPECT_EQ(j["scenario"]["pursuer"]["heading"], 2.0);
  EXPECT_EQ(j["scenario"]["pursuer"]["turn_radius"], 0.4);
}

TEST_F(VehicleCli, ValueFliesAFlyablePathWithHeadingsAndItsReplayGivesItsValue) {
  const std::string sc = file("v.yaml", kVehicle);
  ASSERT_EQ(run({"value", sc, "--json", "--out", path("value.json")}).status, 0);
  const nlohmann::json value = nlohmann::json::parse(read_text(dir_ / "value.json"));
  const nlohmann::json& tr = value["trajectory"];
  ASSERT_TRUE(tr.contains("heading")) << "no heading in a vehicle's trajectory";
  ASSERT_EQ(tr["heading"].size(), tr["t"].size());
  EXPECT_EQ(tr["heading"][0], 2.0);
  // Flyable, from the samples alone: speed 1.5, each sample's heading along its chord to within
  // the arc's half-angle, and no more turn between samples than vP·dt/ρ (+ the facing snap).
  const double speed = 1.5, rho = 0.4;
  for (std::size_t k = 1; k < tr["t"].size(); ++k) {
    const double dt = tr["t"][k].get<double>() - tr["t"][k - 1].get<double>();
    const double dx = tr["pursuer"][k][0].get<double>() - tr["pursuer"][k - 1][0].get<double>();
    const double dy = tr["pursuer"][k][1].get<double>() - tr["pursuer"][k - 1][1].get<double>();
    const double chord = std::hypot(dx, dy);
    ASSERT_LE(chord, speed * dt * (1.0 + 1e-9) + 1e-12) << "sample " << k;
    double turn = tr["heading"][k].get<double>() - tr["heading"][k - 1].get<double>();
    turn = std::remainder(turn, 2.0 * M_PI);
    ASSERT_LE(std::abs(turn), speed * dt / rho * (1.0 + 1e-9) + 2e-6) << "sample " << k;
    if (chord > 1e-9) {
      const double mid = tr["heading"][k - 1].get<double>() + 0.5 * turn;
      const double off = std::remainder(std::atan2(dy, dx) - mid, 2.0 * M_PI);
      ASSERT_LE(std::abs(off), 1e-6) << "sample " << k << ": the chord is not along the arc";
    }
  }
  ASSERT_TRUE(value["value"]["distance"].is_number()) << value["value"];
  const nlohmann::json replay = run_json({"simulate", "--waypoints", path("value.json"), "--json"});
  EXPECT_EQ(replay["value"], value["value"]);
  EXPECT_EQ(replay["trajectory"]["heading"], tr["heading"]);
}

TEST_F(VehicleCli, APlanOfPosesReplaysToItsValueFromItsJson) {
  const std::string sc = file("v.yaml", kVehicle);
  ASSERT_EQ(
      run({"plan", sc, "--nodes", "150", "--json", "--quiet", "--out", path("plan.json")}).status,
      0);
  const nlohmann::json plan = nlohmann::json::parse(read_text(dir_ / "plan.json"));
  ASSERT_FALSE(plan["legs"].empty());
  for (const nlohmann::json& leg : plan["legs"])
    EXPECT_EQ(leg["headings"].size(), leg["waypoints"].size()) << leg;
  const nlohmann::json replay = run_json({"simulate", "--waypoints", path("plan.json"), "--json"});
  EXPECT_EQ(replay["value"], plan["value"]);
  // Never worse than V from the start (the tree's root).
  const nlohmann::json value = run_json({"value", sc, "--json"});
  ASSERT_LE(plan["value"]["escapes"].get<int>(), value["value"]["escapes"].get<int>());
  // A map of plans over the pursuer's start, the heading the scenario's.
  const RunResult map = run({"map", sc, "--grid", "3", "--method", "plan", "--nodes", "20",
                             "--quiet", "--out", path("map.json")});
  EXPECT_EQ(map.status, 0) << map.describe();
}

TEST_F(VehicleCli, HandWrittenPosesAreFlownAndPointsAreRefusedForAVehicle) {
  const std::string sc = file("v.yaml", kVehicle);
  const nlohmann::json flown =
      run_json({"simulate", sc, "--waypoints", file("poses.json", "[[2, 1.5, -2.5], [1, 1, 3.0]]"),
                "--json"});
  EXPECT_EQ(flown["legs"][0]["headings"], nlohmann::json::parse("[-2.5, 3.0]"));
  const nlohmann::json& tr = flown["trajectory"];
  bool reached = false;
  for (std::size_t k = 0; k < tr["t"].size(); ++k)
    reached |= tr["pursuer"][k] == nlohmann::json::parse("[2.0, 1.5]") &&
               std::abs(tr["heading"][k].get<double>() + 2.5) < 1e-12;
  EXPECT_TRUE(reached) << "the first pose is not a sample of the flown path";
  const RunResult points = run({"simulate", sc, "--waypoints", file("w.json", "[[1, 1]]")});
  EXPECT_EQ(points.status, 2) << points.describe();
  EXPECT_NE(points.err.find("[x, y, heading] each"), std::string::npos) << points.describe();
  const RunResult mixed =
      run({"simulate", sc, "--waypoints", file("m.json", "[[1, 1, 0], [2, 2]]")});
  EXPECT_EQ(mixed.status, 2) << mixed.describe();
  EXPECT_NE(mixed.err.find("waypoints[1] = [2,2]: must be a pose"), std::string::npos)
      << mixed.describe();
  const RunResult on_point = run({"simulate", "--waypoints", file("p.json", "[[1, 1, 0]]")});
  EXPECT_EQ(on_point.status, 2) << on_point.describe();
  EXPECT_NE(on_point.err.find("only a pursuer with a turn radius"), std::string::npos)
      << on_point.describe();
}

TEST_F(VehicleCli, APointPursuersDocumentsCarryNoHeading) {
  const nlohmann::json value = run_json({"value", "--json"});
  EXPECT_FALSE(value["trajectory"].contains("heading"));
  EXPECT_FALSE(value["scenario"]["pursuer"].contains("heading"));
  EXPECT_FALSE(value["scenario"]["pursuer"].contains("turn_radius"));
}

TEST_F(VehicleCli, WhatDoesNotYetSteerAVehicleRefusesItByNameWritingNothing) {
  const std::string sc = file("v.yaml", kVehicle);
  const std::string points = file("w.json", "[[1, 1]]");
  const std::vector<std::vector<std::string>> refused{
      {"optimize", sc, "--nodes", "20", "--json", "--out", path("out.json")},
      {"run", sc, "--nodes", "20", "--json", "--out", path("out.json")},
      {"simulate", sc, "--waypoints", file("none.json", "[]"), "--evader-policy", "0=straight",
       "--json", "--out", path("out.json")},
  };
  for (const auto& args : refused) {
    const RunResult r = run(args);
    EXPECT_EQ(r.status, 2) << r.describe();
    EXPECT_NE(r.err.find("pursuer.turn_radius = 0.4"), std::string::npos) << r.describe();
    EXPECT_FALSE(std::filesystem::exists(dir_ / "out.json")) << r.describe();
  }
}

TEST_F(VehicleCli, BadHeadingsAndTurnRadiiAreNamed) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"heading: 2.0, turn_radius: 0", "pursuer.turn_radius = 0: must be at least 1e-6"},
      {"heading: 2.0, turn_radius: .nan", "pursuer.turn_radius = nan: must be a finite number"},
      {"heading: 7, turn_radius: 0.4", "pursuer.heading = 7: must be in [-2*pi, 2*pi]"},
      {"turn_radius: 0.4", "pursuer.heading = missing: is required with pursuer.turn_radius"},
      {"heading: 2.0, turn_radius: fast", "pursuer.turn_radius = fast: must be a number"}};
  for (const auto& [fields, message] : cases) {
    std::string text = kVehicle;
    text.replace(text.find("heading: 2.0, turn_radius: 0.4"), 30, fields);
    const RunResult r = run({"value", file("bad.yaml", text)});
    EXPECT_EQ(r.status, 2) << r.describe();
    EXPECT_NE(r.err.find(message), std::string::npos) << fields << "\n" << r.describe();
  }
}

}  // namespace
