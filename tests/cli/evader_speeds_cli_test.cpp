// Scenarios beyond one common evader speed and 64 evaders through the command line (README
// "Scenarios", docs/model.md §1): every example scenario under docs/scenarios checks; a speed
// per evader is printed by `check`, valued, planned, written to the plan's JSON and replayed to
// its value, and refused by name by `optimize` (one common speed); a hundred evaders are valued
// and planned, with capture sets naming evaders past index 63 in the tree.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_sentinel.hpp"

namespace {

using namespace sentinel_cli_test;

class EvaderSpeedsCli : public ScratchTest {};

std::string example(const std::string& name) {
  return std::string(SENTINEL_SOURCE_DIR) + "/docs/scenarios/" + name;
}

TEST_F(EvaderSpeedsCli, EveryExampleScenarioChecks) {
  int checked = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(SENTINEL_SOURCE_DIR) + "/docs/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    const RunResult r = run({"check", entry.path().string()});
    EXPECT_EQ(r.status, 0) << r.describe();
    EXPECT_NE(r.out.find(": valid"), std::string::npos) << r.describe();
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

TEST_F(EvaderSpeedsCli, CheckPrintsEachEvadersSpeedAndRatio) {
  const RunResult r = run({"check", example("speed-per-evader.yaml")});
  ASSERT_EQ(r.status, 0) << r.describe();
  EXPECT_NE(r.out.find("a speed each"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("evader 0 at [0, 4], speed 0.5 m/s, k = 3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("evader 1 at [0, 2.5], speed 0.75 m/s, k = 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("evader 2 at [0, 0.8], speed 1.2 m/s, k = 1.25"), std::string::npos)
      << r.out;
}

TEST_F(EvaderSpeedsCli, ASpeedPerEvaderIsValuedPlannedAndReplayedToItsValue) {
  const nlohmann::json value = run_json({"value", example("speed-per-evader.yaml"), "--json"});
  ASSERT_TRUE(value["value"]["distance"].is_number()) << value;
  EXPECT_EQ(value["scenario"]["evaders"]["speeds"], nlohmann::json::parse("[0.5, 0.75, 1.2]"));

  const RunResult planned = run({"plan", example("speed-per-evader.yaml"), "--nodes", "150",
                                 "--seed", "4", "--json", "--out", path("plan.json")});
  ASSERT_EQ(planned.status, 0) << planned.describe();
  const nlohmann::json plan = nlohmann::json::parse(read_text(dir_ / "plan.json"));
  EXPECT_EQ(plan["scenario"]["evaders"]["speeds"], value["scenario"]["evaders"]["speeds"]);
  EXPECT_FALSE(plan["scenario"]["evaders"].contains("speed"));
  // Never worse than V from the start (the tree's root), docs/model.md §2's ranking.
  const nlohmann::json &pv = plan["value"], &vv = value["value"];
  ASSERT_LE(pv["escapes"].get<int>(), vv["escapes"].get<int>());
  if (pv["escapes"] == vv["escapes"]) {
    EXPECT_GE(pv["distance"].get<double>(), vv["distance"].get<double>() - 1e-6);
  }
  // Its own JSON flies to its value: the speeds were written and read back.
  const nlohmann::json replay = run_json({"simulate", "--waypoints", path("plan.json"), "--json"});
  EXPECT_EQ(replay["value"], plan["value"]);
}

TEST_F(EvaderSpeedsCli, OptimizeRefusesASpeedPerEvaderByName) {
  const RunResult r =
      run({"optimize", example("speed-per-evader.yaml"), "--json", "--out", path("opt.json")});
  EXPECT_EQ(r.status, 2) << r.describe();
  EXPECT_NE(r.err.find("evaders.speeds"), std::string::npos) << r.err;
  EXPECT_TRUE(files().empty()) << testing::PrintToString(files());
  // Equal speeds given one by one are one common speed: accepted.
  const std::string equal = file("equal.yaml", R"(
arena: {width: 5.0, height: 5.0}
safe_house: {center: [5.0, 2.5], radius: 1.25}
pursuer: {position: [3.5, 2.5], speed: 1.5, capture_radius: 0.2}
evaders:
  speeds: [1.0, 1.0]
  positions: [[0.0, 4.0], [0.0, 1.0]]
)");
  const RunResult same = run({"optimize", equal, "--nodes", "60", "--time-budget", "2", "--json"});
  EXPECT_EQ(same.status, 0) << same.describe();
}

TEST_F(EvaderSpeedsCli, AHundredEvadersAreValuedAndPlannedPastTheSixtyFourthIndex) {
  const nlohmann::json value = run_json({"value", example("hundred-evaders.yaml"), "--json"});
  ASSERT_EQ(value["order"].size(), 100u) << value;
  const RunResult planned = run({"plan", example("hundred-evaders.yaml"), "--nodes", "60", "--seed",
                                 "2", "--json", "--tree", "--out", path("plan.json")});
  ASSERT_EQ(planned.status, 0) << planned.describe();
  const nlohmann::json plan = nlohmann::json::parse(read_text(dir_ / "plan.json"));
  int highest = -1;
  for (const nlohmann::json& node : plan["tree"]["nodes"])
    for (const nlohmann::json& i : node["captured"]) highest = std::max(highest, i.get<int>());
  EXPECT_GT(highest, 63) << "no tree node names an evader past index 63";
  int highest_capture = -1;
  for (const nlohmann::json& c : plan["captures"])
    highest_capture = std::max(highest_capture, c["evader"].get<int>());
  EXPECT_GT(highest_capture, 63);
  const nlohmann::json replay = run_json({"simulate", "--waypoints", path("plan.json"), "--json"});
  EXPECT_EQ(replay["value"], plan["value"]);
}

}  // namespace
