// `sentinel simulate --waypoints RESULT.json` replays a result on the scenario it was made
// for: the one the file carries, not the built-in one; a different scenario on the command
// line is refused unless the user asks for it (--scenario-override).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "run_sentinel.hpp"

namespace {

using namespace sentinel_cli_test;

// Two evaders like the built-in scenario, but the pursuer starts elsewhere.
const char* kOtherTwo = R"(
arena: {width: 5.0, height: 5.0}
pursuer: {position: [4.0, 1.0], speed: 1.5}
evaders:
  speed: 1.0
  positions: [[0.0, 4.5], [0.0, 0.5]]
)";

class ReplayScenario : public ScratchTest {
 protected:
  /// Plans `scenario_text` and returns the plan file's path.
  std::string plan_of(const std::string& scenario_text, const std::string& name) {
    const std::string scenario = file(name + ".yaml", scenario_text);
    const std::string plan = path(name + ".json");
    const RunResult r = run({"plan", scenario, "--nodes", "150", "--json", "--out", plan});
    EXPECT_EQ(r.status, 0) << r.describe();
    return plan;
  }
};

TEST_F(ReplayScenario, ResultReplaysOnItsOwnScenarioWhenNoneIsGiven) {
  const std::string plan_file = plan_of(kThreeEvaders, "three");
  const nlohmann::json plan = nlohmann::json::parse(read_text(plan_file));
  const RunResult r = run({"simulate", "--waypoints", plan_file, "--json"});
  ASSERT_EQ(r.status, 0) << r.describe();
  const nlohmann::json replay = nlohmann::json::parse(r.out);
  EXPECT_EQ(replay["scenario"], plan["scenario"]);
  EXPECT_EQ(replay["value"]["escapes"], plan["value"]["escapes"]);
  EXPECT_NEAR(replay["value"]["distance"].get<double>(), plan["value"]["distance"].get<double>(),
              1e-6);
  EXPECT_EQ(replay["order"], plan["order"]);
  // The text says which scenario it flew.
  const RunResult text = run({"simulate", "--waypoints", plan_file});
  ASSERT_EQ(text.status, 0) << text.describe();
  EXPECT_EQ(text.out.rfind("scenario: the one in " + plan_file + "\n", 0), 0u) << text.out;
}

TEST_F(ReplayScenario, ADifferentScenarioIsRefusedUnlessOverridden) {
  const std::string plan_file = plan_of(kOtherTwo, "other");
  const std::string builtin_like = file("builtin.yaml", R"(
arena: {width: 5.0, height: 5.0}
pursuer: {position: [3.5, 2.5], speed: 1.5}
evaders:
  speed: 1.0
  positions: [[0.0, 4.0], [0.0, 1.0]]
)");
  const std::string out = path("replay.txt");
  const RunResult refused = run({"simulate", builtin_like, "--waypoints", plan_file, "--out", out});
  EXPECT_EQ(refused.status, 2) << refused.describe();
  EXPECT_NE(refused.err.find("scenario = " + builtin_like), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("--scenario-override"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(out));

  const RunResult flown =
      run({"simulate", builtin_like, "--waypoints", plan_file, "--scenario-override", "--json"});
  ASSERT_EQ(flown.status, 0) << flown.describe();
  const nlohmann::json j = nlohmann::json::parse(flown.out);
  EXPECT_EQ(j["scenario"]["pursuer"]["position"], nlohmann::json::array({3.5, 2.5}));
  const RunResult text =
      run({"simulate", builtin_like, "--waypoints", plan_file, "--scenario-override"});
  EXPECT_EQ(text.out.rfind("scenario: " + builtin_like + "\n", 0), 0u) << text.out;

  // The same scenario spelled out on the command line is no conflict.
  const std::string same = file("same.yaml", kOtherTwo);
  EXPECT_EQ(run({"simulate", same, "--waypoints", plan_file}).status, 0);
  // And --scenario-override means nothing without a scenario to fly on.
  const RunResult lonely = run({"simulate", "--waypoints", plan_file, "--scenario-override"});
  EXPECT_EQ(lonely.status, 2) << lonely.describe();
  EXPECT_NE(lonely.err.find("--scenario-override"), std::string::npos);
}

TEST_F(ReplayScenario, ABareListOfPointsFliesOnTheBuiltInScenario) {
  const std::string points = file("points.json", "[[3.0, 2.5], [2.0, 2.0]]");
  const RunResult r = run({"simulate", "--waypoints", points});
  ASSERT_EQ(r.status, 0) << r.describe();
  EXPECT_EQ(r.out.rfind("scenario: built-in\n", 0), 0u) << r.out;
}

}  // namespace
