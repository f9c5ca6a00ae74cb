// Numbers on the command line, budgets, and flags that would otherwise do nothing: every
// error names the flag as typed, its value and the rule; nothing is silently dropped.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_sentinel.hpp"

namespace {

using namespace sentinel_cli_test;

struct BadFlag {
  std::vector<std::string> args;
  std::string message;  ///< what stderr must hold: "flag = value" as typed
};
void PrintTo(const BadFlag& c, std::ostream* os) {
  for (const std::string& a : c.args) *os << a << ' ';
}

class BadNumberFlag : public ScratchTest, public testing::WithParamInterface<BadFlag> {};

TEST_P(BadNumberFlag, NamesTheFlagAsTypedItsValueAndTheRule) {
  const RunResult r = run(GetParam().args);
  SCOPED_TRACE(r.describe());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("sentinel: " + GetParam().message + ": must be", 0), 0u);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  EXPECT_EQ(r.err.find("= 18446744073709551"), std::string::npos) << "a wrapped negative number";
}

INSTANTIATE_TEST_SUITE_P(
    Plan, BadNumberFlag,
    testing::Values(BadFlag{{"plan", "--nodes", "-5"}, "--nodes = -5"},
                    BadFlag{{"plan", "--nodes", "1e3"}, "--nodes = 1e3"},
                    BadFlag{{"plan", "--nodes", "ten"}, "--nodes = ten"},
                    BadFlag{{"plan", "--nodes", "20000000"}, "--nodes = 20000000"},
                    BadFlag{{"plan", "--seed", "-1"}, "--seed = -1"},
                    BadFlag{{"plan", "--seed", "1.5"}, "--seed = 1.5"},
                    BadFlag{{"plan", "--seed", "99999999999999999999"},
                            "--seed = 99999999999999999999"},
                    BadFlag{{"plan", "--time-budget", "-1"}, "--time-budget = -1"},
                    BadFlag{{"plan", "--time-budget", "soon"}, "--time-budget = soon"},
                    BadFlag{{"plan", "--time-budget", "inf"}, "--time-budget = inf"},
                    BadFlag{{"plan", "--gamma", "nan"}, "--gamma = nan"},
                    BadFlag{{"plan", "--epsilon", "0"}, "--epsilon = 0"},
                    BadFlag{{"plan", "--threads", "-1"}, "--threads = -1"},
                    BadFlag{{"plan", "--connect-candidates", "-2"}, "--connect-candidates = -2"},
                    BadFlag{{"plan", "--rewire-lateness", "-1"}, "--rewire-lateness = -1"},
                    BadFlag{{"plan", "--rewire", "sometimes"}, "--rewire = sometimes"}));

INSTANTIATE_TEST_SUITE_P(
    Plot, BadNumberFlag,
    testing::Values(BadFlag{{"plot", "r.json", "-o", "f.svg", "--width", "-10"}, "--width = -10"},
                    BadFlag{{"plot", "r.json", "-o", "f.svg", "--height", "0"}, "--height = 0"},
                    BadFlag{{"plot", "r.json", "-o", "f.svg", "--width", "12.5"},
                            "--width = 12.5"}));

class Flags : public ScratchTest {};

TEST_F(Flags, GoodNumbersInEveryNotationTheRulesAllow) {
  const RunResult r = run({"plan", "--nodes", "40", "--seed", "18446744073709551615",
                           "--rewire-lateness", "inf", "--gamma", "2.5e0", "--json"});
  ASSERT_EQ(r.status, 0) << r.describe();
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["settings"]["seed"].get<std::uint64_t>(), 18446744073709551615ull);
  EXPECT_TRUE(j["settings"]["rewire_lateness"].is_null()) << "inf: no limit";
  EXPECT_EQ(j["settings"]["gamma"], 2.5);
}

TEST_F(Flags, AnHtmlPathThatCannotBeWrittenIsReportedAsHtml) {
  const RunResult r = run({"plan", "--nodes", "40", "--html", "/nonexistent/x.html"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("sentinel: --html = /nonexistent/x.html: ", 0), 0u) << r.err;
}

TEST_F(Flags, ATimeBudgetAloneRunsThatLongWithoutANodeLimit) {
  const RunResult r = run({"plan", "--time-budget", "0.3", "--json"});
  ASSERT_EQ(r.status, 0) << r.describe();
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["settings"]["max_nodes"], 0) << "no default node limit under a time budget";
  EXPECT_EQ(j["settings"]["time_budget"], 0.3);
  EXPECT_EQ(j["stats"]["termination"], "time_budget");
  EXPECT_NE(j["stats"]["message"].get<std::string>().find("time budget"), std::string::npos);
  // Both given: both apply.
  const RunResult both = run({"plan", "--time-budget", "30", "--nodes", "50", "--json"});
  ASSERT_EQ(both.status, 0) << both.describe();
  EXPECT_EQ(nlohmann::json::parse(both.out)["stats"]["nodes"], 50);
}

TEST_F(Flags, ANodeLimitIsExactEvenWhereSamplesSpawnCaptureNodes) {
  const std::string sc = file("three.yaml", kThreeEvaders);
  for (const char* nodes : {"200", "201", "37"}) {
    const RunResult r = run({"plan", sc, "--nodes", nodes, "--json", "--tree"});
    ASSERT_EQ(r.status, 0) << r.describe();
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["stats"]["nodes"], std::stoi(nodes));
    EXPECT_EQ(j["tree"]["nodes"].size(), std::stoul(nodes));
    bool spawned = false;
    for (const auto& n : j["tree"]["nodes"]) spawned = spawned || n["kind"] == "spawn";
    EXPECT_TRUE(spawned) << "the scenario must exercise spawning";
  }
}

TEST_F(Flags, ATimedRunIsReproducedByItsNodeCountAndSeed) {
  const std::string sc = file("three.yaml", kThreeEvaders);
  const RunResult timed =
      run({"plan", sc, "--time-budget", "0.25", "--seed", "7", "--json", "--tree"});
  ASSERT_EQ(timed.status, 0) << timed.describe();
  nlohmann::json a = nlohmann::json::parse(timed.out);
  const std::string nodes = std::to_string(a["stats"]["nodes"].get<int>());
  const RunResult again = run({"plan", sc, "--nodes", nodes, "--seed", "7", "--json", "--tree"});
  ASSERT_EQ(again.status, 0) << again.describe();
  nlohmann::json b = nlohmann::json::parse(again.out);
  EXPECT_FALSE(b["stats"]["cut_short"].get<bool>()) << "only a deadline cuts short";
  if (a["stats"]["cut_short"].get<bool>()) {
    // A loaded machine made the last iteration outlast the grace period: it alone may differ
    // (reported so). Its sample may get another parent and bring fewer spawned nodes along, so
    // the nodes from its sample on may differ; every node before it, drawn from the seed, is
    // the same.
    ASSERT_EQ(a["tree"]["nodes"].size(), b["tree"]["nodes"].size());
    std::size_t last_sample = 0;
    for (std::size_t i = 0; i < a["tree"]["nodes"].size(); ++i)
      if (a["tree"]["nodes"][i]["kind"] == "sample") last_sample = i;
    for (std::size_t i = 0; i < last_sample; ++i)
      EXPECT_EQ(a["tree"]["nodes"][i]["position"], b["tree"]["nodes"][i]["position"]) << i;
    return;
  }
  for (const char* key : {"tree", "waypoints", "value", "order", "captures", "trajectory"})
    EXPECT_EQ(a[key].dump(), b[key].dump()) << key << " differs at " << nodes << " nodes";
}

TEST_F(Flags, SnapshotsBeyondTheNodeLimitAreRefused) {
  const RunResult r = run({"plan", "--nodes", "1000", "--snapshots", "500,5000", "--json"});
  EXPECT_EQ(r.status, 2) << r.describe();
  EXPECT_NE(r.err.find("--snapshots = 500,5000"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("5000"), std::string::npos);
}

TEST_F(Flags, ASnapshotATimedRunDidNotReachIsAWarningNotASilentDrop) {
  const RunResult r =
      run({"plan", "--time-budget", "0.2", "--snapshots", "20,9000000", "--json", "--tree"});
  ASSERT_EQ(r.status, 0) << r.describe();
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["snapshots"].size(), 1u);
  ASSERT_EQ(j["warnings"].size(), 1u) << j["warnings"];
  EXPECT_NE(j["warnings"][0].get<std::string>().find("9000000"), std::string::npos);
  EXPECT_NE(r.err.find("sentinel: warning: snapshot at 9000000 nodes: not taken"),
            std::string::npos)
      << r.err;
}

TEST_F(Flags, FlagsThatWouldDoNothingAreRefused) {
  for (const auto& [args, flag] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"plan", "--tree"}, "--tree"},
           {{"plan", "--snapshots", "10"}, "--snapshots"},
           {{"plan", "--kind", "plan"}, "--kind"},
           {{"plan", "--json", "--kind", "tree", "--tree"}, "--kind"},
           {{"plot", "r.json", "--html", "v.html", "--width", "300"}, "--width"},
           {{"plot", "r.json", "--html", "v.html", "--kind", "plan"}, "--kind"}}) {
    const RunResult r = run(args);
    EXPECT_EQ(r.status, 2) << r.describe();
    EXPECT_EQ(r.err.rfind("sentinel: " + flag, 0), 0u) << r.describe();
    EXPECT_EQ(files(), std::vector<std::string>{});
  }
}

TEST_F(Flags, ProgressWithJsonGoesToStandardError) {
  const RunResult r = run({"plan", "--nodes", "100", "--progress", "--json"});
  ASSERT_EQ(r.status, 0) << r.describe();
  EXPECT_TRUE(nlohmann::json::accept(r.out)) << "stdout stays pure JSON";
  EXPECT_NE(r.err.find("progress (best value as the tree grows)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nodes  seconds"), std::string::npos) << r.err;
}

}  // namespace
