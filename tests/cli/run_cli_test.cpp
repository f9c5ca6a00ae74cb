// `sentinel run` end to end: the built-in robot case, the planned and achieved outcome side by
// side, a plan that `sentinel simulate` replays to the reported planned value, reproducibility
// from the seed, the Monte Carlo, the scenario file's closed_loop section, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_sentinel.hpp"

namespace {

using namespace sentinel_cli_test;

const char* kRobotCase = R"(
arena: {width: 5.0, height: 5.0}
pursuer: {position: [4.0, 2.5], speed: 0.15, capture_radius: 0.5}
evaders:
  speed: 0.1
  positions: [[0.0, 1.5], [0.0, 4.0]]
)";

class RunCli : public ScratchTest {
 protected:
  nlohmann::json run_json(const std::vector<std::string>& args) {
    const RunResult r = run(args);
    EXPECT_EQ(r.status, 0) << r.describe();
    return r.status == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
  }
};

TEST_F(RunCli, FliesTheBuiltInRobotCase) {
  const RunResult r = run({"run"});
  ASSERT_EQ(r.status, 0) << r.describe();
  for (const char* text :
       {"built-in robot case", "planned (m)", "achieved (m)", "planned:  0 escapes",
        "achieved: ", "replanning: off", "stationary turns: "})
    EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
  EXPECT_EQ(r.err, "");
}

TEST_F(RunCli, TheJsonHoldsBothOutcomesAndTheSeriesAndItsPlanReplays) {
  const std::string out = path("run.json");
  const RunResult r = run({"run", "--json", "--out", out});
  ASSERT_EQ(r.status, 0) << r.describe();
  const nlohmann::json j = nlohmann::json::parse(read_text(out));
  EXPECT_EQ(j["kind"], "run");
  ASSERT_EQ(j["comparison"].size(), 2u);
  const auto& series = j["series"];
  const std::size_t samples = series["t"].size();
  ASSERT_GT(samples, 1000u);  // 50 Hz over a game of about 28 s
  EXPECT_EQ(j["trajectory"]["t"], series["t"]);
  for (const char* key : {"heading", "speed", "estimate", "speed_estimate", "stationary_turn"})
    EXPECT_EQ(series["pursuer"][key].size(), samples) << key;
  for (const auto& e : series["evaders"])
    for (const char* key : {"heading", "estimate", "speed_estimate"})
      EXPECT_EQ(e[key].size(), samples);
  // The achieved value is the closest of the achieved captures; the comparison lists them.
  double closest = 1e300;
  for (const auto& c : j["captures"]) {
    closest = std::min(closest, c["distance"].get<double>());
    EXPECT_EQ(j["comparison"][c["evader"].get<int>()]["achieved"]["distance"], c["distance"]);
  }
  EXPECT_DOUBLE_EQ(j["value"]["distance"].get<double>(), closest);
  // The planned value is the plan's own replay: `sentinel simulate` flies the file's legs and
  // order to the same value.
  const RunResult replay = run({"simulate", "--waypoints", out, "--json"});
  ASSERT_EQ(replay.status, 0) << replay.describe();
  const nlohmann::json s = nlohmann::json::parse(replay.out);
  EXPECT_EQ(s["value"], j["planned"]["value"]);
  // And the flown game is a different, worse one (a Create's turns, the noise).
  EXPECT_LT(j["value"]["distance"].get<double>(), j["planned"]["value"]["distance"].get<double>());
}

TEST_F(RunCli, TheSeedMakesTheRun) {
  const auto a = run_json({"run", "--json", "--noise", "0.01", "--seed", "4"});
  const auto b = run_json({"run", "--json", "--noise", "0.01", "--seed", "4"});
  const auto c = run_json({"run", "--json", "--noise", "0.01", "--seed", "5"});
  EXPECT_EQ(a["series"], b["series"]);
  EXPECT_EQ(a["value"], b["value"]);
  EXPECT_NE(a["series"]["pursuer"]["estimate"], c["series"]["pursuer"]["estimate"]);
}

TEST_F(RunCli, FliesAPlanFileMadeForItsScenario) {
  const std::string sc = file("robot.yaml", kRobotCase);
  const std::string plan = path("plan.json");
  ASSERT_EQ(run({"plan", sc, "--nodes", "120", "--json", "--out", plan}).status, 0);
  const nlohmann::json p = nlohmann::json::parse(read_text(plan));
  const auto j = run_json({"run", sc, "--plan", plan, "--json"});
  EXPECT_EQ(j["planned"]["value"], p["value"]);
  EXPECT_EQ(j["waypoints"], p["waypoints"]);
  // With no SCENARIO the plan's own is flown; another one is refused.
  EXPECT_EQ(run_json({"run", "--plan", plan, "--json"})["planned"]["value"], p["value"]);
  std::string moved = kRobotCase;
  moved.replace(moved.find("[0.0, 4.0]"), 10, "[0.0, 3.5]");
  const RunResult other = run({"run", file("other.yaml", moved), "--plan", plan});
  EXPECT_EQ(other.status, 2) << other.describe();
  EXPECT_NE(other.err.find("--plan"), std::string::npos) << other.describe();
}

TEST_F(RunCli, TrialsReportTheDistributionOverSeeds) {
  const auto j = run_json({"run", "--json", "--trials", "8", "--seed", "3", "--noise", "0.01"});
  const auto& t = j["trials"];
  ASSERT_EQ(t["count"], 8);
  ASSERT_EQ(t["outcomes"].size(), 8u);
  // Trial 0 is the run itself (seed 3).
  EXPECT_EQ(t["outcomes"][0], j["value"]);
  const double p5 = t["p5"]["distance"], median = t["median"]["distance"],
               p95 = t["p95"]["distance"];
  EXPECT_LE(p5, median);
  EXPECT_LE(median, p95);
  EXPECT_EQ(t["escape_rate"], 0.0);
  const RunResult text = run({"run", "--trials", "4"});
  ASSERT_EQ(text.status, 0) << text.describe();
  EXPECT_NE(text.out.find("trials: 4 (seeds 1 to 4)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("95th percentile"), std::string::npos) << text.out;
}

TEST_F(RunCli, TheScenarioFilesSectionAppliesAndFlagsOverrideIt) {
  const std::string sc = file("robot.yaml", std::string(kRobotCase) + R"(
closed_loop:
  replan: {rate: 0.5, budget: 1, nodes: 30}
  evader_policies: ["0=straight"]
)");
  const auto j = run_json({"run", sc, "--json", "--nodes", "60"});
  EXPECT_GE(j["replans"].size(), 5u);
  EXPECT_EQ(j["closed_loop"]["evader_policies"], nlohmann::json::array({"0=straight"}));
  EXPECT_EQ(j["closed_loop"]["replan"]["nodes"], 30);
  const auto off = run_json(
      {"run", sc, "--json", "--nodes", "60", "--replan-hz", "0", "--evader-policy", "1=noisy:0.2"});
  EXPECT_EQ(off["replans"].size(), 0u);
  EXPECT_EQ(off["closed_loop"]["evader_policies"], nlohmann::json::array({"1=noisy:0.2:0.5"}));
}

TEST_F(RunCli, DrawsTheTimeSeriesAndTheViewer) {
  const std::string figure = path("run.svg"), html = path("run.html");
  const RunResult r = run({"run", "--figure", figure, "--html", html});
  ASSERT_EQ(r.status, 0) << r.describe();
  EXPECT_NE(read_text(figure).find("<svg"), std::string::npos);
  EXPECT_NE(read_text(html).find("<canvas"), std::string::npos);
}

TEST_F(RunCli, BadInputNamesTheFieldAndWritesNothing) {
  const std::string plan = file("plan.json", R"({"format": "sentinel/2", "waypoints": [[3, 3]]})");
  const std::string tight = file("tight.yaml", std::string(kRobotCase) + R"(
closed_loop:
  replan: {rate: 1, budget: 5}
)");
  const std::string touching = file("touching.yaml", R"(
arena: {width: 5.0, height: 5.0}
pursuer: {position: [4.0, 2.5], speed: 0.15, capture_radius: 0.2}
evaders: {speed: 0.1, positions: [[0.0, 1.5]]}
)");
  const std::string typo =
      file("typo.yaml", std::string(kRobotCase) + "closed_loop: {contrl_rate: 5}\n");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--replan-hz", "1", "--replan-budget", "2"}, "--replan-budget"},
      {{"--replan-hz", "-1"}, "--replan-hz"},
      {{"--replan-hz", "1", "--replan-nodes", "1"}, "--replan-nodes"},
      {{"--noise", "-1"}, "--noise"},
      {{"--noise", "nan"}, "--noise"},
      // Beyond the arena (or pi for a heading) noise is no measurement, and it overflowed the
      // Kalman filter into a NaN (found by the Python module's tests).
      {{"--noise", "1e308"}, "--noise"},
      {{"--heading-noise", "3.2"}, "--heading-noise"},
      {{"--control-rate", "0"}, "--control-rate"},
      {{"--dropout", "1"}, "--dropout"},
      {{"--latency", "-0.1"}, "--latency"},
      {{"--evader-policy", "0=zigzag"}, "--evader-policy"},
      {{"--evader-policy", "7=straight"}, "--evader-policy"},
      {{"--evader-policy", "0=noisy:-1"}, "--evader-policy"},
      {{"--trials", "0"}, "--trials"},
      {{"--seed", "-2"}, "--seed"},
      {{"--figure", "run.gif"}, "--figure"},
      {{"--figure", "run.svg", "--kind", "pie"}, "--kind"},
      {{"--figure", "run.svg", "--kind", "tree"}, "--kind"},
      {{"--kind", "plan"}, "--kind"},
      {{"--threads", "2"}, "--threads"},
      {{"--plan", plan, "--nodes", "50"}, "--nodes"},
      {{tight}, "closed_loop.replan.budget"},
      {{touching}, "pursuer.capture_radius"},
      {{typo}, "closed_loop.contrl_rate"},
  };
  for (const auto& [flags, name] : cases) {
    std::vector<std::string> args{"run", "--out", path("out.txt"), "--html", path("out.html")};
    args.insert(args.end(), flags.begin(), flags.end());
    const RunResult r = run(args);
    EXPECT_EQ(r.status, 2) << r.describe();
    EXPECT_NE(r.err.find(name + " = "), std::string::npos) << r.describe();
    EXPECT_FALSE(std::filesystem::exists(path("out.txt"))) << r.describe();
    EXPECT_FALSE(std::filesystem::exists(path("out.html"))) << r.describe();
  }
}

TEST_F(RunCli, SimulateReplaysAPlanAgainstAnEvaderThatDeviates) {
  const std::string plan = path("plan.json");
  ASSERT_EQ(run({"plan", "--nodes", "50", "--json", "--out", plan}).status, 0);
  const auto j =
      run_json({"simulate", "--waypoints", plan, "--evader-policy", "0=straight", "--json"});
  EXPECT_EQ(j["evader_policies"], nlohmann::json::array({"0=straight"}));
  // Evader 0 runs straight for the nearest point of the safe house at 1 m/s while free.
  const auto& t = j["trajectory"]["t"];
  const auto& path0 = j["trajectory"]["evaders"][0];
  const double x0 = path0[0][0], y0 = path0[0][1];
  const double cx = j["scenario"]["safe_house"]["center"][0],
               cy = j["scenario"]["safe_house"]["center"][1];
  const double ux = (cx - x0) / std::hypot(cx - x0, cy - y0),
               uy = (cy - y0) / std::hypot(cx - x0, cy - y0);
  for (std::size_t k = 0; k < 5; ++k) {
    const double tk = t[k];
    EXPECT_NEAR(path0[k][0].get<double>(), x0 + tk * ux, 1e-9) << k;
    EXPECT_NEAR(path0[k][1].get<double>(), y0 + tk * uy, 1e-9) << k;
  }
  const auto model = run_json({"simulate", "--waypoints", plan, "--json"});
  EXPECT_FALSE(model.contains("evader_policies"));
  EXPECT_NE(model["trajectory"]["evaders"][0], path0);
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--evader-policy", "2=straight"},
        {"--evader-policy", "0=straight", "--evader-policy", "0=isaacs"},
        {"--evader-policy", "0=scripted:9,9"},
        {"--evader-policy", "0=noisy", "--seed", "x"}}) {
    std::vector<std::string> args{"simulate", "--waypoints", plan, "--out", path("out.txt")};
    args.insert(args.end(), bad.begin(), bad.end());
    const RunResult r = run(args);
    EXPECT_EQ(r.status, 2) << r.describe();
    EXPECT_TRUE(r.err.find("--evader-policy = ") != std::string::npos ||
                r.err.find("--seed = ") != std::string::npos)
        << r.describe();
    EXPECT_FALSE(std::filesystem::exists(path("out.txt")));
  }
}

}  // namespace
