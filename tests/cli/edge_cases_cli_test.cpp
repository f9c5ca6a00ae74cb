// Numerical edge cases through the command line (issue 13, hardening): k = 1 exactly, a 1 mm and a
// 1,000 km arena, the pursuer on an evader, the pursuer inside the safe house, players at the
// corners: exit status 0 and JSON whose numbers are all numbers (nlohmann writes a NaN as null),
// with the closed-form value where there is one; a speed ratio a hair below 1 and an evader
// exactly on the safe-house rim: exit status 2 naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_sentinel.hpp"

namespace {

using namespace sentinel_cli_test;

class EdgeCasesCli : public ScratchTest {};

/// A scenario file's text: the thesis arena's pieces scaled by `length` (lengths) and `speed`
/// (speeds), with the time step and the limit scaled by length / speed.
std::string edge_cli_scenario(double length, double speed, const std::string& pursuer, double vp,
                              const std::string& evaders, double r = 0.0) {
  const auto n = [](double v) {
    char text[64];
    std::snprintf(text, sizeof text, "%.17g", v);
    return std::string(text);
  };
  const auto scaled_points = [&](const std::string& points) {
    // "x y; x y" in thesis units → "[[x, y], [x, y]]" scaled.
    std::string out = "[";
    std::size_t at = 0;
    while (at < points.size()) {
      const std::size_t end = std::min(points.find(';', at), points.size());
      double x = 0.0, y = 0.0;
      std::sscanf(points.substr(at, end - at).c_str(), "%lf %lf", &x, &y);
      if (out.size() > 1) out += ", ";
      out += "[" + n(x * length) + ", " + n(y * length) + "]";
      at = end + 1;
    }
    return out + "]";
  };
  const std::string p = scaled_points(pursuer);
  return "arena: {width: " + n(5.0 * length) + ", height: " + n(5.0 * length) +
         "}\nsafe_house: {center: [" + n(5.0 * length) + ", " + n(2.5 * length) +
         "], radius: " + n(1.25 * length) + "}\npursuer: {position: " + p.substr(1, p.size() - 2) +
         ", speed: " + n(vp * speed) + ", capture_radius: " + n(r * length) +
         "}\nevaders:\n  speed: " + n(speed) + "\n  positions: " + scaled_points(evaders) +
         "\nsimulation: {time_step: " + n(0.1 * length / speed) +
         ", time_limit: " + n(200.0 * length / speed) + "}\n";
}

/// Every number of the result's trajectory, captures and waypoints is a number (a NaN would be
/// null), and the value's distance is a number whenever something is captured.
void edge_cli_expect_numbers(const nlohmann::json& j) {
  ASSERT_TRUE(j.is_object());
  int nulls = 0;
  std::function<void(const nlohmann::json&)> walk = [&](const nlohmann::json& v) {
    if (v.is_null()) ++nulls;
    if (v.is_number_float()) {
      EXPECT_TRUE(std::isfinite(v.get<double>()));
    }
    if (v.is_object()) {
      for (const auto& [key, item] : v.items())
        if (key != "chasing") walk(item);  // null by design: no chase on the waypoints
    } else if (v.is_array()) {
      for (const auto& item : v) walk(item);
    }
  };
  for (const char* key : {"trajectory", "captures", "waypoints", "escape_events"})
    if (j.contains(key)) walk(j[key]);
  EXPECT_EQ(nulls, 0) << "null numbers in the result";
  if (!j["captures"].empty()) {
    EXPECT_TRUE(j["value"]["distance"].is_number()) << j["value"];
  }
}

// p = (3.5, 2.5), e = (0, 2.5), k = 1, r = 0: the bisector x = 1.75, d's projection on it
// (1.75, 2.5), the one-on-one value |x* − d| − rs = 3.25 − 1.25 = 2 (docs/model.md §3), in every
// unit of length and speed.
TEST_F(EdgeCasesCli, EqualSpeedsGiveTheBisectorsValueInEveryUnit) {
  for (const double length : {2e-4, 1.0, 2e5})
    for (const double speed : {1e-3, 1e3}) {
      SCOPED_TRACE("length x " + std::to_string(length) + ", speed x " + std::to_string(speed));
      const std::string sc =
          file("k1.yaml", edge_cli_scenario(length, speed, "3.5 2.5", 1.0, "0 2.5"));
      const nlohmann::json j = run_json({"value", sc, "--json"});
      edge_cli_expect_numbers(j);
      EXPECT_EQ(j["value"]["escapes"], 0);
      ASSERT_TRUE(j["value"]["distance"].is_number()) << j["value"];
      EXPECT_NEAR(j["value"]["distance"].get<double>() / length, 2.0, 1e-6);
    }
}

TEST_F(EdgeCasesCli, PlanAndSimulateInATinyAndAHugeArena) {
  for (const double length : {2e-4, 2e5}) {
    SCOPED_TRACE("length x " + std::to_string(length));
    const std::string sc = file(
        "three.yaml", edge_cli_scenario(length, 1e3, "4 2.5", 1.7, "0 4.5; 0 2.5; 0 0.5", 0.2));
    const nlohmann::json planned = run_json({"plan", sc, "--nodes", "15", "--json"});
    edge_cli_expect_numbers(planned);
    EXPECT_EQ(planned["value"]["escapes"], 0);
    const std::string waypoints = file("w.json", "[[" + std::to_string(2.5 * length) + ", " +
                                                     std::to_string(2.5 * length) + "]]\n");
    const nlohmann::json flown = run_json({"simulate", sc, "--waypoints", waypoints, "--json"});
    edge_cli_expect_numbers(flown);
  }
}

TEST_F(EdgeCasesCli, ThePursuerOnAnEvaderOrInsideTheSafeHouseIsAValidStart) {
  // On the evader at a corner: captured at t = 0 (a warning says so), the other evader chased.
  const std::string on = file("on.yaml", edge_cli_scenario(1.0, 1.0, "0 5", 1.5, "0 5; 0 0"));
  const RunResult r = run({"simulate", on, "--waypoints", file("w.json", "[[0, 4]]\n"), "--json"});
  ASSERT_EQ(r.status, 0) << r.describe();
  EXPECT_NE(r.err.find("captured at t = 0"), std::string::npos) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  edge_cli_expect_numbers(j);
  ASSERT_EQ(j["captures"].size(), 2u) << j["captures"];
  EXPECT_EQ(j["captures"][0]["time"], 0.0);
  // Inside the safe house (docs/model.md §1: anywhere in X), nearer it than either evader.
  const std::string inside =
      file("in.yaml", edge_cli_scenario(1.0, 1.0, "4.5 2.5", 1.5, "0 4; 0 1"));
  const nlohmann::json planned = run_json({"plan", inside, "--nodes", "15", "--json"});
  edge_cli_expect_numbers(planned);
  EXPECT_EQ(planned["value"]["escapes"], 0);
}

/// Runs `args` expecting exit status 2 and one message naming `field` on stderr, nothing on stdout.
void edge_cli_expect_refused(const RunResult& r, const std::string& field) {
  EXPECT_EQ(r.status, 2) << r.describe();
  EXPECT_EQ(r.out, "") << r.describe();
  EXPECT_NE(r.err.find("sentinel: " + field + " = "), std::string::npos) << r.describe();
}

TEST_F(EdgeCasesCli, OutsideTheModelExitsTwoNamingTheField) {
  // k a hair below 1.
  const std::string slow =
      file("slow.yaml", edge_cli_scenario(1.0, 1.0, "3.5 2.5", 1.0 - 1e-12, "0 4"));
  edge_cli_expect_refused(run({"value", slow}), "pursuer.speed / evaders.speed");
  edge_cli_expect_refused(run({"plan", slow, "--nodes", "10"}), "pursuer.speed / evaders.speed");
  // An evader exactly on the rim of the safe house (its lowest point, on the arena's edge).
  const std::string rim = file("rim.yaml", edge_cli_scenario(1.0, 1.0, "3.5 2.5", 1.5, "5 1.25"));
  edge_cli_expect_refused(run({"value", rim}), "evaders.positions[0]");
}

// Speeds whose ratio overflows to infinity: finite numbers, but no speed ratio. Not refused yet
// (validate() in src/game/scenario.cpp checks k >= 1 only): enable once it refuses a ratio that
// is not finite.
TEST_F(EdgeCasesCli, ASpeedRatioThatOverflowsExitsTwo) {
  const std::string fast = file("fast.yaml",
                                "arena: {width: 5, height: 5}\n"
                                "pursuer: {position: [3.5, 2.5], speed: 1e300}\n"
                                "evaders: {speed: 1e-300, positions: [[0, 4]]}\n");
  edge_cli_expect_refused(run({"value", fast}), "pursuer.speed / evaders.speed");
}

}  // namespace
