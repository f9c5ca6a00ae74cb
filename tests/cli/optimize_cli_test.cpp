// `sentinel optimize`: the reported value is the exact replay of the written path (replayed
// here by `sentinel simulate`), a polished plan is never worse than that same plan made by
// `sentinel plan`, the JSON follows the schema, and bad flags name themselves.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_sentinel.hpp"

namespace {

using namespace sentinel_cli_test;

// Two evaders, a slow pursuer with a large radius: one order converges in a fraction of a
// second, the other does not (from the straight chase), so the iteration limit bounds it.
const char* kLargeRadius = R"(
arena: {width: 5.0, height: 5.0}
pursuer: {position: [4.0, 2.5], speed: 1.2, capture_radius: 0.5}
evaders:
  speed: 1.0
  positions: [[0.0, 1.0], [0.0, 3.0]]
)";

class OptimizeCli : public ScratchTest {};

TEST_F(OptimizeCli, TheReportedValueIsWhatSimulateReplaysAndNeverBelowThePlan) {
  const std::string sc = file("sc.yaml", kLargeRadius);
  const RunResult r =
      run({"optimize", sc, "--nodes", "100", "--seed", "4", "--intervals", "8", "--max-refinements",
           "1", "--max-iterations", "300", "--json", "--out", path("opt.json")});
  ASSERT_EQ(r.status, 0) << r.describe();
  const nlohmann::json opt = nlohmann::json::parse(read_text(dir_ / "opt.json"));
  EXPECT_EQ(opt["kind"], "optimization");
  // An independent replay of the written path by the simulator.
  const RunResult replay = run({"simulate", "--waypoints", path("opt.json"), "--json"});
  ASSERT_EQ(replay.status, 0) << replay.describe();
  EXPECT_EQ(nlohmann::json::parse(replay.out)["value"], opt["value"]);
  // The plan it started from is the plan `sentinel plan` makes with that seed.
  const RunResult plan = run({"plan", sc, "--nodes", "100", "--seed", "4", "--json"});
  ASSERT_EQ(plan.status, 0) << plan.describe();
  const nlohmann::json plan_value = nlohmann::json::parse(plan.out)["value"];
  EXPECT_EQ(opt["optimization"]["plan"]["value"], plan_value);
  ASSERT_EQ(opt["value"]["escapes"], 0);
  ASSERT_EQ(plan_value["escapes"], 0);
  EXPECT_GE(opt["value"]["distance"].get<double>(), plan_value["distance"].get<double>());
  // Each solve's replayed value is its own path's, flown by the simulator.
  for (const nlohmann::json& solve : opt["optimization"]["solves"]) {
    nlohmann::json path_only = {{"format", "sentinel/2"},
                                {"waypoints", solve["waypoints"]},
                                {"legs", solve["legs"]},
                                {"scenario", opt["scenario"]},
                                {"order", solve["order"]}};
    write_text(dir_ / "solve.json", path_only.dump());
    const RunResult again = run({"simulate", "--waypoints", path("solve.json"), "--json"});
    ASSERT_EQ(again.status, 0) << again.describe();
    EXPECT_EQ(nlohmann::json::parse(again.out)["value"], solve["replayed"]);
  }
  // The document follows the schema.
  const std::string validator = std::string(SENTINEL_SOURCE_DIR) + "/tests/json/validate.py";
  const std::string schema = std::string(SENTINEL_SOURCE_DIR) + "/docs/sentinel.schema.json";
  const RunResult valid =
      run_program("/usr/bin/python3", {validator, schema, path("opt.json")}, dir_);
  EXPECT_EQ(valid.status, 0) << valid.describe();
}

TEST_F(OptimizeCli, TheTextNamesEverySolveAndTheResult) {
  const std::string sc = file("sc.yaml", kLargeRadius);
  const RunResult r =
      run({"optimize", sc, "--init", "straight", "--intervals", "8", "--max-refinements", "1",
           "--max-iterations", "300", "--figure", path("opt.svg")});
  ASSERT_EQ(r.status, 0) << r.describe();
  EXPECT_NE(r.out.find("0,1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1,0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("value (exact model, re-simulated)"), std::string::npos) << r.out;
  EXPECT_NE(read_text(dir_ / "opt.svg").find("<svg"), std::string::npos);
}

TEST_F(OptimizeCli, BadFlagsNameThemselvesAndWriteNothing) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--init", "random"}, "--init"},
      {{"--sharpness", "0"}, "--sharpness"},
      {{"--sharpness", "-3"}, "--sharpness"},
      {{"--sharpness", "nan"}, "--sharpness"},
      {{"--intervals", "0"}, "--intervals"},
      {{"--intervals", "1"}, "--intervals"},
      {{"--mesh-tolerance", "0"}, "--mesh-tolerance"},
      {{"--max-iterations", "0"}, "--max-iterations"},
      {{"--max-refinements", "21"}, "--max-refinements"},
      {{"--init", "straight", "--nodes", "50"}, "--nodes"},
      {{"--nodes", "0"}, "--nodes"},
      {{"--figure", "opt.gif"}, "--figure"},
  };
  for (const auto& [flags, name] : cases) {
    std::vector<std::string> args{"optimize", "--out", path("out.txt")};
    args.insert(args.end(), flags.begin(), flags.end());
    const RunResult r = run(args);
    EXPECT_EQ(r.status, 2) << r.describe();
    EXPECT_NE(r.err.find(name + " = "), std::string::npos) << r.describe();
    EXPECT_TRUE(files().empty()) << r.describe();
  }
}

TEST_F(OptimizeCli, SimulateFliesLegsWithTheirChasesAndRefusesBadOnes) {
  // Chase evader 1 after a waypoint, fly on, chase evader 0: a path with two certain r = 0
  // captures, which plain waypoints cannot express.
  const std::string legs = file("legs.json", R"({"format": "sentinel/2", "order": [1, 0],
      "waypoints": [[3, 2], [2.5, 3.5]],
      "legs": [{"waypoints": [[3, 2]], "chase": 1}, {"waypoints": [[2.5, 3.5]], "chase": 0}]})");
  const RunResult r = run({"simulate", "--waypoints", legs, "--json"});
  ASSERT_EQ(r.status, 0) << r.describe();
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["captures"].size(), 2u);
  EXPECT_EQ(j["captures"][0]["evader"], 1);
  EXPECT_EQ(j["captures"][0]["knife_edge"], false);
  EXPECT_EQ(j["legs"].size(), 2u);
  // Without the legs the same waypoints fly past both evaders and the policy captures them.
  const std::string plain = file("plain.json", R"({"format": "sentinel/2", "order": [1, 0],
      "waypoints": [[3, 2], [2.5, 3.5]]})");
  const RunResult p = run({"simulate", "--waypoints", plain, "--json"});
  ASSERT_EQ(p.status, 0) << p.describe();
  EXPECT_NE(nlohmann::json::parse(p.out)["value"], j["value"]);
  for (const char* bad : {R"({"format": "sentinel/2", "waypoints": [], "legs": {}})",
                          R"({"format": "sentinel/2", "waypoints": [], "legs": [{"chase": 0}]})",
                          R"({"format": "sentinel/2", "waypoints": [],
                              "legs": [{"waypoints": [], "chase": 7}]})",
                          R"({"format": "sentinel/2", "waypoints": [],
                              "legs": [{"waypoints": [[9, 9]], "chase": null}]})"}) {
    const RunResult refused = run({"simulate", "--waypoints", file("bad.json", bad)});
    EXPECT_EQ(refused.status, 2) << bad << "\n" << refused.describe();
    EXPECT_NE(refused.err.find("legs"), std::string::npos) << refused.describe();
  }
}

TEST_F(OptimizeCli, SimulateFliesTimedLegsOnTheirScheduleAndRefusesImpossibleOnes) {
  // The built-in scenario's pursuer starts at (3.5, 2.5) with vP = 1.5: (3.5, 4) is 1.5 m away,
  // reached at 2 s (half speed), then (2, 4) at 4 s (1.5 m in 2 s).
  const std::string timed = file("timed.json", R"({"format": "sentinel/2", "order": [1, 0],
      "waypoints": [[3.5, 4], [2, 4]],
      "legs": [{"waypoints": [[3.5, 4], [2, 4]], "t": [2, 4], "chase": null}]})");
  const RunResult r = run({"simulate", "--waypoints", timed, "--json"});
  ASSERT_EQ(r.status, 0) << r.describe();
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["legs"][0]["t"], nlohmann::json::parse("[2.0, 4.0]"));
  bool at_first = false, at_second = false;
  const nlohmann::json& t = j["trajectory"]["t"];
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double x = j["trajectory"]["pursuer"][k][0], y = j["trajectory"]["pursuer"][k][1];
    if (std::abs(t[k].get<double>() - 2.0) < 1e-9) at_first = std::hypot(x - 3.5, y - 4) < 1e-9;
    if (std::abs(t[k].get<double>() - 4.0) < 1e-9) at_second = std::hypot(x - 2, y - 4) < 1e-9;
  }
  EXPECT_TRUE(at_first && at_second) << r.out.substr(0, 2000);
  for (const auto& [bad, field] : std::vector<std::pair<std::string, std::string>>{
           {R"("t": [0.5, 4])", "legs[0].waypoints[0]"},  // 3 m/s > vP
           {R"("t": [2, 2])", "legs[0].t[1]"},
           {R"("t": [2])", "legs[0].t"},
           {R"("t": [2, "x"])", "legs[0].t[1]"}}) {
    const std::string doc = R"({"format": "sentinel/2", "waypoints": [],
        "legs": [{"waypoints": [[3.5, 4], [2, 4]], )" +
                            bad + R"(, "chase": null}]})";
    const RunResult refused = run({"simulate", "--waypoints", file("bad.json", doc)});
    EXPECT_EQ(refused.status, 2) << doc << "\n" << refused.describe();
    EXPECT_NE(refused.err.find(field), std::string::npos) << field << "\n" << refused.describe();
  }
}

TEST_F(OptimizeCli, CompareTabulatesBothGuessesBesideThePlan) {
  // One evader: a single order, solved in a few iterations (the test runs under the sanitizers
  // too).
  const std::string sc = file("sc.yaml", R"(
arena: {width: 5.0, height: 5.0}
pursuer: {position: [4.0, 2.5], speed: 1.2, capture_radius: 0.5}
evaders: {speed: 1.0, positions: [[0.0, 1.0]]}
)");
  const RunResult r = run({"compare", sc, "--nodes", "60", "--json"});
  ASSERT_EQ(r.status, 0) << r.describe();
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["scenarios"].size(), 1u);
  const nlohmann::json& row = j["scenarios"][0];
  // The polished value is what `sentinel optimize` reports from the same plan.
  const RunResult polished = run({"optimize", sc, "--nodes", "60", "--json"});
  ASSERT_EQ(polished.status, 0) << polished.describe();
  EXPECT_EQ(row["from_plan"]["value"], nlohmann::json::parse(polished.out)["value"]);
  const RunResult straight = run({"optimize", sc, "--init", "straight", "--json"});
  ASSERT_EQ(straight.status, 0) << straight.describe();
  EXPECT_EQ(row["from_straight"]["value"], nlohmann::json::parse(straight.out)["value"]);
  const double plan = row["plan"]["value"]["distance"],
               from_plan = row["from_plan"]["value"]["distance"];
  EXPECT_GE(from_plan, plan);
  EXPECT_DOUBLE_EQ(row["polish_gain"].get<double>(), from_plan - plan);
  EXPECT_EQ(run({"compare", sc, "--nodes", "0"}).status, 2);
  EXPECT_EQ(run({"compare", sc, "--max-iterations", "0"}).status, 2);
  EXPECT_EQ(run({"compare"}).status, 2);
}

}  // namespace
