// `sentinel plan` end to end: the main job, its JSON, its honesty under replay by
// `sentinel simulate`, reproducibility, and its bad settings.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "run_sentinel.hpp"

namespace {

using namespace sentinel_cli_test;
namespace fs = std::filesystem;

class PlanCli : public testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "sentinel_plan_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  RunResult run(const std::vector<std::string>& args) { return run_sentinel(args, dir_); }
  nlohmann::json run_json(const std::vector<std::string>& args) {
    const RunResult r = run(args);
    EXPECT_EQ(r.status, 0) << r.describe();
    return nlohmann::json::parse(r.out);
  }
  fs::path dir_;
};

TEST_F(PlanCli, MainJobPlansTheBuiltInScenario) {
  const RunResult r = run({"plan"});
  ASSERT_EQ(r.status, 0) << r.describe();
  EXPECT_NE(r.out.find("plan: 0 escapes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("capture"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("nodes in"), std::string::npos) << r.out;
  EXPECT_EQ(r.err, "");
}

TEST_F(PlanCli, JsonCarriesTheReplayableFields) {
  const auto j = run_json({"plan", "--nodes", "150", "--json", "--tree"});
  for (const char* key :
       {"format", "kind", "scenario", "warnings", "value", "order", "captures", "escape_events",
        "trajectory", "waypoints", "settings", "stats", "progress", "tree"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["stats"]["nodes"].get<int>(), static_cast<int>(j["tree"]["nodes"].size()));
  EXPECT_EQ(j["tree"]["nodes"].size(), 150u);
  EXPECT_EQ(j["kind"], "plan");
  const auto& t = j["trajectory"];
  EXPECT_EQ(t["t"].size(), t["pursuer"].size());
  for (const auto& path : t["evaders"]) EXPECT_EQ(path.size(), t["t"].size());
  EXPECT_EQ(j["tree"]["nodes"][0]["parent"].get<int>(), -1);
}

TEST_F(PlanCli, ReplayThroughSimulateGivesTheSameOutcome) {
  const fs::path scenario = dir_ / "three.yaml";
  std::ofstream(scenario) << kThreeEvaders;
  const fs::path plan_file = dir_ / "plan.json";
  const RunResult planned =
      run({"plan", scenario.string(), "--nodes", "200", "--json", "--out", plan_file.string()});
  ASSERT_EQ(planned.status, 0) << planned.describe();
  std::ifstream in(plan_file);
  const nlohmann::json plan = nlohmann::json::parse(in);
  std::string order;
  for (const auto& i : plan["order"])
    order += (order.empty() ? "" : ",") + std::to_string(i.get<int>());
  const auto replay = run_json({"simulate", scenario.string(), "--waypoints", plan_file.string(),
                                "--order", order, "--json"});
  EXPECT_EQ(replay["value"]["escapes"], plan["value"]["escapes"]);
  EXPECT_NEAR(replay["value"]["distance"].get<double>(), plan["value"]["distance"].get<double>(),
              1e-6);
  ASSERT_EQ(replay["captures"].size(), plan["captures"].size());
  for (std::size_t k = 0; k < plan["captures"].size(); ++k) {
    EXPECT_EQ(replay["captures"][k]["evader"], plan["captures"][k]["evader"]);
    EXPECT_NEAR(replay["captures"][k]["time"].get<double>(),
                plan["captures"][k]["time"].get<double>(), 1e-6);
    EXPECT_NEAR(replay["captures"][k]["distance"].get<double>(),
                plan["captures"][k]["distance"].get<double>(), 1e-6);
  }
  EXPECT_EQ(replay["escape_events"], plan["escape_events"]);
  // The plan file alone replays the same: simulate takes its waypoints and its order.
  const auto same =
      run_json({"simulate", scenario.string(), "--waypoints", plan_file.string(), "--json"});
  EXPECT_EQ(same["order"], plan["order"]);
  EXPECT_EQ(same["captures"], replay["captures"]);
}

nlohmann::json without_timing(nlohmann::json j) {
  j["stats"].erase("seconds");
  for (auto& p : j["progress"]) p.erase("seconds");
  return j;
}

TEST_F(PlanCli, SameSeedSameJsonOtherSeedOtherTree) {
  const std::vector<std::string> args{"plan", "--nodes", "120", "--json", "--tree", "--seed", "4"};
  const auto a = without_timing(run_json(args));
  const auto b = without_timing(run_json(args));
  EXPECT_EQ(a.dump(), b.dump());
  auto other = args;
  other.back() = "5";
  const auto c = without_timing(run_json(other));
  EXPECT_NE(a["tree"].dump(), c["tree"].dump());
}

TEST_F(PlanCli, ProgressPrintsBestValueAgainstNodesAndTime) {
  const RunResult r = run({"plan", "--nodes", "200", "--progress"});
  ASSERT_EQ(r.status, 0) << r.describe();
  EXPECT_NE(r.out.find("progress (best value as the tree grows)"), std::string::npos);
  EXPECT_NE(r.out.find("seconds"), std::string::npos);
}

TEST_F(PlanCli, TimeBudgetStopsTheRun) {
  const auto j = run_json({"plan", "--nodes", "0", "--time-budget", "0.2", "--json"});
  // (How close to the budget it stops is a wall-clock matter, measured by the benchmark
  // BM_CorePlanTimeBudget, not asserted here: a loaded machine would make it flaky.)
  EXPECT_GT(j["stats"]["nodes"].get<int>(), 1);
  EXPECT_EQ(j["stats"]["termination"], "time_budget");
  EXPECT_NE(j["stats"]["message"].get<std::string>().find("time budget"), std::string::npos);
}

TEST_F(PlanCli, OutputIntoADirectoryIsBadInput) {
  const RunResult r = run({"value", "--out", dir_.string()});
  EXPECT_EQ(r.status, 2) << r.describe();
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.describe();
  EXPECT_EQ(r.out, "");
}

struct BadSetting {
  std::vector<std::string> args;
  std::string field;
};

class PlanBadSettings : public PlanCli, public testing::WithParamInterface<BadSetting> {};

TEST_P(PlanBadSettings, ExitTwoNamingTheFieldAndWriteNothing) {
  const fs::path out = dir_ / "plan.json";
  const fs::path figure = dir_ / "plan.svg";
  std::vector<std::string> args{"plan"};
  args.insert(args.end(), GetParam().args.begin(), GetParam().args.end());
  args.insert(args.end(), {"--out", out.string()});
  const RunResult r = run(args);
  EXPECT_EQ(r.status, 2) << r.describe();
  EXPECT_NE(r.err.find(GetParam().field), std::string::npos) << r.describe();
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(figure));
}

INSTANTIATE_TEST_SUITE_P(Plan, PlanBadSettings,
                         testing::Values(BadSetting{{"--nodes", "0"}, "--nodes = 0"},
                                         BadSetting{{"--nodes", "-5"}, "--nodes = -5"},
                                         BadSetting{{"--nodes", "20000000"}, "--nodes = 20000000"},
                                         BadSetting{{"--time-budget", "-1"}, "--time-budget = -1"},
                                         BadSetting{{"--gamma", "-2"}, "--gamma = -2"},
                                         BadSetting{{"--min-spacing", "-0.1"}, "--min-spacing"},
                                         BadSetting{{"--epsilon", "0"}, "--epsilon = 0"},
                                         BadSetting{{"--rewire", "sometimes"}, "--rewire"},
                                         BadSetting{{"--snapshots", "80,40"}, "--snapshots"},
                                         BadSetting{{"--snapshots", "0"}, "--snapshots"},
                                         BadSetting{{"--figure", "plan.bmp"}, "--figure"},
                                         BadSetting{{"--figure", "plan.svg", "--kind", "pie"},
                                                    "--kind"},
                                         BadSetting{{"no-such-scenario.yaml"}, "scenario file"}));

}  // namespace
