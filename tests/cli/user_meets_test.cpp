// What a new user meets (issue "What a user meets, round two"): a time limit that follows the
// game's scale and warns, no output that replaces an input, a progress line on every long
// command, flags without effect refused, a result given as a scenario named as one, strict JSON
// scenarios, --threads beyond the cores, check --json, the capture order as it happened, and
// derived numbers rounded for reading.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "run_sentinel.hpp"

namespace {

using namespace sentinel_cli_test;

/// The issue's 2 km arena at 30/15 m/s: under the old fixed 200 s limit both evaders "escaped"
/// by running out the clock.
const char* const kLargeArena = R"(
arena: {width: 2000.0, height: 2000.0}
pursuer: {position: [1400.0, 1000.0], speed: 30.0}
evaders:
  speed: 15.0
  positions: [[0.0, 1800.0], [0.0, 200.0]]
)";

class UserMeets : public ScratchTest {};

/// 2·(n·diagonal/vP + diagonal/vE), rounded up to two significant digits, at least 200 s:
/// written here from docs/model.md §2, not taken from the code.
double documented_time_limit(double w, double h, double n, double vp, double ve) {
  const double bound = 2.0 * (n * std::hypot(w, h) / vp + std::hypot(w, h) / ve);
  const double unit = std::pow(10.0, std::floor(std::log10(bound)) - 1.0);
  return std::max(200.0, std::ceil(bound / unit - 1e-9) * unit);
}

TEST_F(UserMeets, TheDefaultTimeLimitFollowsTheArenaAndTheSpeeds) {
  const std::string sc = file("large.yaml", kLargeArena);
  const RunResult check = run({"check", sc, "--json"});
  ASSERT_EQ(check.status, 0) << check.describe();
  const nlohmann::json j = nlohmann::json::parse(check.out);
  EXPECT_EQ(j["kind"], "check");
  EXPECT_NEAR(j["scenario"]["simulation"]["time_limit"].get<double>(),
              documented_time_limit(2000, 2000, 2, 30, 15), 1e-9);
  // The game now ends inside the limit: everyone caught, nobody "escapes" by the clock.
  const RunResult value = run({"value", sc, "--json"});
  ASSERT_EQ(value.status, 0) << value.describe();
  const nlohmann::json v = nlohmann::json::parse(value.out);
  EXPECT_EQ(v["value"]["escapes"], 0) << value.out.substr(0, 400);
  EXPECT_EQ(v["warnings"], nlohmann::json::array());
  EXPECT_EQ(j["scenario"]["simulation"]["time_limit"].dump(), "760.0");
  // The built-in scenario: 2·(2·√50/1.5 + √50/1) = 33 s, below the floor of 200 s; the robot
  // case (0.15/0.1 m/s): 2·(2·√50/0.15 + √50/0.1) = 329.9 s, 330 s.
  const RunResult builtin = run({"value", "--json"});
  EXPECT_EQ(nlohmann::json::parse(builtin.out)["scenario"]["simulation"]["time_limit"].dump(),
            "200.0");
  const RunResult robot = run({"check", file("robot.yaml", R"(
arena: {width: 5.0, height: 5.0}
pursuer: {position: [4.0, 2.5], speed: 0.15, capture_radius: 0.5}
evaders: {speed: 0.1, positions: [[0.0, 1.5], [0.0, 4.0]]}
)"),
                               "--json"});
  EXPECT_EQ(nlohmann::json::parse(robot.out)["scenario"]["simulation"]["time_limit"].dump(),
            "330.0");
}

TEST_F(UserMeets, AnEvaderStillFreeAtTheLimitIsAWarningOnStderrAndInTheJson) {
  const std::string sc =
      file("short.yaml", std::string(kLargeArena) + "simulation: {time_limit: 60}\n");
  const RunResult value = run({"value", sc, "--json"});
  ASSERT_EQ(value.status, 0) << value.describe();
  const nlohmann::json v = nlohmann::json::parse(value.out);
  ASSERT_GT(v["value"]["escapes"].get<int>(), 0);
  ASSERT_FALSE(v["warnings"].empty());
  EXPECT_NE(v["warnings"][0].get<std::string>().find("still free at the time limit"),
            std::string::npos);
  EXPECT_NE(value.err.find("sentinel: warning: evader "), std::string::npos) << value.err;
  EXPECT_NE(value.err.find("simulation.time_limit = 60 s"), std::string::npos) << value.err;
  // And on the text report, with the plan and the optimiser too.
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"value", sc},
           {"plan", sc, "--nodes", "20"},
           {"optimize", sc, "--nodes", "20", "--max-iterations", "3"},
           {"compare", sc, "--nodes", "20", "--max-iterations", "3"}}) {
    const RunResult r = run(args);
    EXPECT_NE(r.err.find("still free at the time limit"), std::string::npos) << r.describe();
  }
  // A map and a sweep count the games the clock ended, on stderr and in what they write.
  const RunResult map = run({"map", sc, "--grid", "3", "--json"});
  ASSERT_EQ(map.status, 0) << map.describe();
  const nlohmann::json m = nlohmann::json::parse(map.out);
  ASSERT_FALSE(m["warnings"].empty()) << map.out.substr(0, 300);
  EXPECT_NE(m["warnings"].back().get<std::string>().find(
                " of 9 cells ended at the time limit with an evader still free"),
            std::string::npos)
      << m["warnings"];
  EXPECT_NE(map.err.find("cells ended at the time limit"), std::string::npos) << map.describe();
  const RunResult batch =
      run({"batch", file("spec.yaml", "scenarios: [short.yaml]\nmethods: [value]\n"), "--out",
           path("r.jsonl")});
  ASSERT_EQ(batch.status, 0) << batch.describe();
  EXPECT_NE(batch.err.find("1 of 1 cases ended at the time limit"), std::string::npos)
      << batch.describe();
  const std::string lines = read_text(path("r.jsonl"));
  EXPECT_GT(nlohmann::json::parse(lines.substr(lines.find('\n') + 1))["time_limited"].get<int>(),
            0);
}

TEST_F(UserMeets, NoOutputMayReplaceAnInputHoweverSpelled) {
  const std::string sc = file("s3.yaml", kThreeEvaders);
  ASSERT_EQ(symlink("s3.yaml", path("link.yaml").c_str()), 0);
  ASSERT_EQ(link(sc.c_str(), path("hard.yaml").c_str()), 0);
  ASSERT_EQ(run({"plan", sc, "--nodes", "20", "--json", "--out", path("p.json")}).status, 0);
  const std::string plan_text = read_text(path("p.json"));
  struct Case {
    std::vector<std::string> args;
    std::string flag;
  };
  for (const Case& c : std::vector<Case>{
           {{"plan", sc, "--json", "--out", sc}, "--out"},
           {{"plan", sc, "--out", path("./s3.yaml")}, "--out"},
           {{"plan", sc, "--out", path("sub/../s3.yaml")}, "--out"},
           {{"plan", path("link.yaml"), "--out", sc}, "--out"},
           {{"plan", sc, "--out", path("hard.yaml")}, "--out"},
           {{"value", sc, "--out", path("link.yaml")}, "--out"},
           {{"plan", sc, "--figure", path("s3.yaml")}, "--figure"},
           {{"simulate", "--waypoints", path("p.json"), "--json", "--out", path("p.json")},
            "--out"},
           {{"run", "--plan", path("p.json"), "--json", "--out", path("p.json")}, "--out"},
           {{"plot", path("p.json"), "--html", path("p.json")}, "--html"},
           {{"optimize", sc, "--out", sc}, "--out"},
           {{"compare", sc, "--out", sc}, "--out"},
           {{"map", sc, "--out", sc}, "--out"}}) {
    fs::create_directories(dir_ / "sub");
    const RunResult r = run(c.args);
    EXPECT_EQ(r.status, 2) << r.describe();
    EXPECT_EQ(r.err.rfind("sentinel: " + c.flag + " = ", 0), 0u) << r.describe();
    EXPECT_NE(r.err.find("must not replace what is read"), std::string::npos) << r.describe();
    EXPECT_EQ(read_text(sc), kThreeEvaders) << "the input was touched: " << r.describe();
    EXPECT_EQ(read_text(path("p.json")), plan_text) << r.describe();
  }
  // A batch's results file is neither its spec nor a scenario it names.
  const std::string spec = file("spec.yaml", "scenarios: [s3.yaml]\nmethods: [value]\n");
  for (const std::string& out : {spec, sc}) {
    const RunResult r = run({"batch", spec, "--out", out});
    EXPECT_EQ(r.status, 2) << r.describe();
    EXPECT_NE(r.err.find("must not replace what is read"), std::string::npos) << r.describe();
  }
  EXPECT_EQ(read_text(spec), "scenarios: [s3.yaml]\nmethods: [value]\n");
  EXPECT_EQ(read_text(sc), kThreeEvaders);
}

TEST_F(UserMeets, AReportFileMustBeNamedForWhatItHolds) {
  for (const auto& [args, rule] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"plan", "--nodes", "20", "--out", path("plan.csv")}, "not a table"},
           {{"plan", "--nodes", "20", "--out", path("plan.json")}, "add --json"},
           {{"value", "--out", path("v.png")}, "--figure"},
           {{"run", "--nodes", "20", "--out", path("r.html")}, "--html"},
           {{"optimize", "--out", path("o.yaml")}, "scenario's extension"}}) {
    const RunResult r = run(args);
    EXPECT_EQ(r.status, 2) << r.describe();
    EXPECT_EQ(r.err.rfind("sentinel: --out = ", 0), 0u) << r.describe();
    EXPECT_NE(r.err.find(rule), std::string::npos) << r.describe();
    EXPECT_EQ(files(), std::vector<std::string>{}) << r.describe();
  }
  EXPECT_EQ(run({"plan", "--nodes", "20", "--out", path("plan.txt")}).status, 0);
  EXPECT_EQ(run({"plan", "--nodes", "20", "--json", "--out", path("plan.json")}).status, 0);
}

TEST_F(UserMeets, FlagsThatWouldDoNothingAreRefusedWithWhatToDo) {
  ASSERT_EQ(run({"value", "--json", "--out", path("v.json")}).status, 0);
  for (const auto& [args, flag] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"plot", path("v.json"), "-o", path("f.svg"), "--label", "foo"}, "--label"},
           {{"plot", path("v.json"), "-o", path("f.svg"), "--compare-label", "bar"},
            "--compare-label"},
           {{"simulate", "--waypoints", path("v.json"), "--seed", "5"}, "--seed"},
           {{"simulate", "--waypoints", path("v.json"), "--seed", "5", "--evader-policy",
             "0=straight"},
            "--seed"},
           {{"run", "--nodes", "20", "--replan-budget", "1"}, "--replan-budget"},
           {{"run", "--nodes", "20", "--replan-nodes", "30"}, "--replan-nodes"}}) {
    const RunResult r = run(args);
    EXPECT_EQ(r.status, 2) << r.describe();
    EXPECT_EQ(r.err.rfind("sentinel: " + flag + " = ", 0), 0u) << r.describe();
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.describe();
  }
  EXPECT_EQ(files(), std::vector<std::string>{"v.json"});
  // With what they need, the same flags are taken.
  EXPECT_EQ(run({"simulate", "--waypoints", path("v.json"), "--seed", "5", "--evader-policy",
                 "0=noisy:0.2"})
                .status,
            0);
}

TEST_F(UserMeets, AResultGivenAsAScenarioIsNamedAsOneWithTheFlagsThatTakeIt) {
  ASSERT_EQ(run({"plan", file("s3.yaml", kThreeEvaders), "--nodes", "20", "--json", "--out",
                 path("s3.plan.json")})
                .status,
            0);
  for (const char* command : {"plan", "value", "check", "optimize", "map", "run"}) {
    const RunResult r = run({command, path("s3.plan.json")});
    EXPECT_EQ(r.status, 2) << r.describe();
    EXPECT_NE(r.err.find("is a Sentinel result (kind plan), not a scenario"), std::string::npos)
        << r.describe();
    EXPECT_NE(r.err.find("--waypoints"), std::string::npos) << r.describe();
    EXPECT_NE(r.err.find("--plan"), std::string::npos) << r.describe();
    EXPECT_LT(r.err.size(), 600u) << "the document is not dumped: " << r.describe();
    EXPECT_EQ(r.err.find("captures"), std::string::npos) << r.describe();
  }
  // A map is only drawn; a check's document holds its scenario: no flag that would refuse it.
  ASSERT_EQ(run({"map", "--grid", "3", "--out", path("m.json")}).status, 0);
  const RunResult map = run({"value", path("m.json")});
  EXPECT_NE(map.err.find("(kind map), not a scenario"), std::string::npos) << map.describe();
  EXPECT_NE(map.err.find("draw it with sentinel plot"), std::string::npos) << map.describe();
  EXPECT_EQ(map.err.find("--waypoints"), std::string::npos) << map.describe();
}

TEST_F(UserMeets, BatchErrorsNameTheFileAndTheField) {
  file("bad.yaml",
       "arena: {width: 5, height: 5}\npursuer: {position: [1, 1], speed: -1}\n"
       "evaders: {speed: 1, positions: [[0, 1]]}\n");
  file("good.yaml", kThreeEvaders);
  const RunResult bad =
      run({"batch", file("spec.yaml", "scenarios: [good.yaml, bad.yaml]\nmethods: [value]\n"),
           "--out", path("r.jsonl")});
  EXPECT_EQ(bad.status, 2) << bad.describe();
  EXPECT_EQ(bad.err.rfind("sentinel: pursuer.speed = -1: ", 0), 0u) << bad.describe();
  EXPECT_NE(bad.err.find("scenarios[1] = bad.yaml"), std::string::npos) << bad.describe();
  // random: draws its points; a grid's steps beside it would be ignored.
  const RunResult steps =
      run({"batch",
           file("random.yaml", "vary: {k: {from: 1.2, to: 2, steps: 5}}\nrandom: {samples: 3}\n"),
           "--out", path("r2.jsonl")});
  EXPECT_EQ(steps.status, 2) << steps.describe();
  EXPECT_EQ(steps.err.rfind("sentinel: vary.k.steps = 5: has no effect with random:", 0), 0u)
      << steps.describe();
  // A file that does not parse is named too, its message kept as the reader words it.
  file("broken.yaml", "arena: [1, 2\n");
  const RunResult broken =
      run({"batch", file("spec2.yaml", "scenarios: [broken.yaml]\n"), "--out", path("r3.jsonl")});
  EXPECT_EQ(broken.status, 2) << broken.describe();
  EXPECT_NE(broken.err.find("broken.yaml: is not valid YAML or JSON"), std::string::npos)
      << broken.describe();
  EXPECT_EQ(broken.err.find("= :"), std::string::npos) << broken.describe();
  EXPECT_NE(broken.err.find("(in scenarios[0] = broken.yaml"), std::string::npos)
      << broken.describe();
  EXPECT_EQ(files(), (std::vector<std::string>{"bad.yaml", "broken.yaml", "good.yaml",
                                               "random.yaml", "spec.yaml", "spec2.yaml"}));
}

TEST_F(UserMeets, AJsonScenarioIsReadAsStrictJson) {
  const std::string trailing = file("t.json",
                                    R"({"arena": {"width": 5, "height": 5},
 "pursuer": {"position": [3.5, 2.5], "speed": 1.5},
 "evaders": {"speed": 1, "positions": [[0, 1]],},
})");
  const RunResult r = run({"check", trailing});
  EXPECT_EQ(r.status, 2) << r.describe();
  EXPECT_EQ(r.err.rfind("sentinel: " + trailing + ": is not valid JSON: ", 0), 0u) << r.describe();
  // The same text named .yaml is YAML, which allows it.
  EXPECT_EQ(run({"check", file("t.yaml", read_text(trailing))}).status, 0);
}

TEST_F(UserMeets, MoreThreadsThanCoresIsOneWarningOfOurs) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"plan", "--nodes", "300", "--threads", "999"},
           {"map", "--grid", "3", "--threads", "999"},
           {"run", "--nodes", "20", "--trials", "2", "--threads", "999"}}) {
    const RunResult r = run(args);
    ASSERT_EQ(r.status, 0) << r.describe();
    EXPECT_EQ(r.err, "sentinel: warning: --threads 999 is more than this machine's " +
                         std::to_string(cores) + (cores == 1 ? " core" : " cores") + "; using " +
                         std::to_string(cores) + " (the results are the same)\n")
        << r.describe();
  }
}

TEST_F(UserMeets, DerivedNumbersAreRoundedForReading) {
  // vP = 1.1: the automatic step 3·5/(100·1.1) = 0.13636... s, k = 1.1/0.9 = 1.2222...
  const std::string sc = file("r.yaml", R"(
arena: {width: 5.0, height: 5.0}
pursuer: {position: [3.5, 2.5], speed: 1.1}
evaders: {speed: 0.9, positions: [[0.0, 4.0], [0.0, 1.0]]}
)");
  const RunResult check = run({"check", sc});
  ASSERT_EQ(check.status, 0) << check.describe();
  EXPECT_NE(check.out.find("simulation step 0.136364 s"), std::string::npos) << check.out;
  EXPECT_NE(check.out.find("k = 1.22222"), std::string::npos) << check.out;
  const RunResult map = run({"map", "--grid", "41x3"});
  ASSERT_EQ(map.status, 0) << map.describe();
  const std::size_t best = map.out.find("best start [");
  ASSERT_NE(best, std::string::npos) << map.out;
  const std::size_t open = best + std::string("best start [").size();
  const std::size_t comma = map.out.find(", ", open), close = map.out.find(']', open);
  for (const std::string& number :
       {map.out.substr(open, comma - open), map.out.substr(comma + 2, close - comma - 2)})
    EXPECT_LE(number.size(), 9u) << "at most six significant digits: " << map.out;
  EXPECT_NE(map.out.find("best start [0.0609756, "), std::string::npos) << map.out;
}

/// n evaders on the left edge of the thesis arena.
std::string evaders_on_the_edge(int n) {
  std::string positions;
  for (int i = 0; i < n; ++i)
    positions +=
        (i ? ", " : "") + std::string("[0.0, ") + std::to_string(0.3 + 4.4 * i / (n - 1)) + "]";
  return "arena: {width: 5.0, height: 5.0}\npursuer: {position: [3.5, 2.5], speed: 1.5}\n"
         "evaders: {speed: 1.0, positions: [" +
         positions + "]}\n";
}

TEST_F(UserMeets, APlanOfManyEvadersIsBoundedByDefault) {
  // Without --nodes or --time-budget: 1000 nodes up to 7 evaders, 300 nodes (or 20 s) beyond.
  // A snapshot beyond the limit is refused before any work, naming the limit the run has.
  const RunResult seven =
      run({"plan", file("seven.yaml", evaders_on_the_edge(7)), "--json", "--snapshots", "1001"});
  EXPECT_EQ(seven.status, 2) << seven.describe();
  EXPECT_NE(seven.err.find("more than the 1000 the run will grow"), std::string::npos)
      << seven.describe();
  const RunResult eight =
      run({"plan", file("eight.yaml", evaders_on_the_edge(8)), "--json", "--snapshots", "301"});
  EXPECT_EQ(eight.status, 2) << eight.describe();
  EXPECT_NE(eight.err.find("more than the 300 the run will grow"), std::string::npos)
      << eight.describe();
  // Given limits are the user's: no default replaces them.
  const RunResult given = run({"plan", path("eight.yaml"), "--nodes", "2000", "--json",
                               "--snapshots", "1500", "--time-budget", "0.001"});
  EXPECT_EQ(given.status, 0) << given.describe();
}

TEST_F(UserMeets, ASnapshotRecordsTheCountItWasAskedAt) {
  // thesis Fig. 6.10's game, seed 6: the 80th sample spawns a capture node, so the snapshot
  // asked at 80 holds 81 nodes; the JSON keeps both, and the figure's panel says so.
  const RunResult r = run(
      {"plan", std::string(SENTINEL_SOURCE_DIR) + "/docs/scenarios/thesis-fig6.10.yaml", "--seed",
       "6", "--nodes", "200", "--json", "--snapshots", "80,200", "--out", path("p.json")});
  ASSERT_EQ(r.status, 0) << r.describe();
  const nlohmann::json j = nlohmann::json::parse(read_text(path("p.json")));
  ASSERT_EQ(j["snapshots"].size(), 2u);
  EXPECT_EQ(j["snapshots"][0]["stats"]["requested_nodes"], 80);
  EXPECT_EQ(j["snapshots"][0]["stats"]["nodes"], 81);
  EXPECT_EQ(j["snapshots"][1]["stats"]["requested_nodes"], 200);
}

TEST_F(UserMeets, TheOrderIsTheOrderOfTheCapturesWithIncidentalOnesMarked) {
  // Chasing evader 2 after 0, the pursuer passes within r of evader 3 and catches it first.
  const std::string sc = file("s4.yaml", R"(
arena: {width: 5, height: 5}
pursuer: {position: [3.24, 2.30], speed: 1.5, capture_radius: 0.4}
evaders: {speed: 0.5, positions: [[0.0, 0.82], [0.0, 4.1], [0.0, 3.71], [0.0, 1.37]]}
)");
  const RunResult text = run({"value", sc});
  ASSERT_EQ(text.status, 0) << text.describe();
  EXPECT_NE(text.out.find("order: 0, 3 (incidental: caught chasing 2), 2, 1\n"), std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("chase order: 0, 2, 1, 3 (proven best of all orders)\n"),
            std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("3       capture (incidental)"), std::string::npos) << text.out;
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"value", sc, "--json", "--out", path("v.json")},
           {"plan", sc, "--nodes", "60", "--json", "--out", path("p.json")}}) {
    ASSERT_EQ(run(args).status, 0);
    const nlohmann::json j = nlohmann::json::parse(read_text(args[args.size() - 1]));
    // The marks, from the definition (docs/json.md): the policy chases the first evader of
    // `order` not yet out of the game; a capture of any other is incidental.
    std::map<int, double> left;
    for (const auto& c : j["captures"]) left[c["evader"]] = c["time"];
    for (const auto& e : j["escape_events"]) left[e["evader"]] = e["time"];
    std::vector<std::pair<double, int>> by_time;
    for (const auto& [i, t] : left) by_time.push_back({t, i});
    std::sort(by_time.begin(), by_time.end());
    std::vector<int> expected_order;
    for (const auto& [t, i] : by_time) expected_order.push_back(i);
    EXPECT_EQ(j["capture_order"].get<std::vector<int>>(), expected_order);
    for (const auto& c : j["captures"]) {
      if (c["chasing"].is_null()) continue;  // on the plan's waypoints
      const double t = c["time"];
      int chased = -1;
      for (int i : j["order"].get<std::vector<int>>())
        if (!(left.count(i) && left[i] < t)) {
          chased = i;
          break;
        }
      EXPECT_EQ(c["chasing"], chased) << c.dump();
      EXPECT_EQ(c["incidental"], chased != c["evader"].get<int>()) << c.dump();
    }
  }
  // An evader that can escape is passed over by the policy: the one chased next is not
  // "incidental" for being second in the order (evader 0 runs home; 1 is chased and caught).
  const std::string escaping = file("esc.yaml", R"(
arena: {width: 5, height: 5}
pursuer: {position: [0.2, 0.3], speed: 2, capture_radius: 0.05}
evaders: {speed: 1, positions: [[3.0, 4.8], [0.5, 0.6]]}
)");
  const RunResult passed_over = run(
      {"simulate", escaping, "--waypoints", file("none.json", "[]"), "--order", "0,1", "--json"});
  ASSERT_EQ(passed_over.status, 0) << passed_over.describe();
  const nlohmann::json p = nlohmann::json::parse(passed_over.out);
  ASSERT_EQ(p["captures"].size(), 1u) << passed_over.out.substr(0, 300);
  EXPECT_EQ(p["captures"][0]["evader"], 1);
  EXPECT_EQ(p["captures"][0]["chasing"], 1);
  EXPECT_EQ(p["captures"][0]["incidental"], false);
  EXPECT_EQ(p["capture_order"], (nlohmann::json{1, 0}));

  // The chase order is still what a replay follows: the value's JSON replays to itself.
  const RunResult replay = run({"simulate", "--waypoints", path("v.json"), "--json"});
  ASSERT_EQ(replay.status, 0) << replay.describe();
  const nlohmann::json v = nlohmann::json::parse(read_text(path("v.json")));
  const nlohmann::json again = nlohmann::json::parse(replay.out);
  EXPECT_EQ(again["captures"], v["captures"]);
  EXPECT_EQ(again["capture_order"], (nlohmann::json{0, 3, 2, 1}));
}

TEST_F(UserMeets, EveryLongCommandShowsProgressWithAnEtaOnATerminalAndNotWithQuiet) {
  // A terminal's view, not memory errors: the Release pass checks it (the sanitizers' build
  // is several times slower, and the terminal runner allows a minute).
  if (SENTINEL_TEST_SCALE > 1) GTEST_SKIP() << "run by the Release pass";
  // Work that lasts 2–4 s here (Release, 2 cores): the line appears after a second, and each
  // command reports several times before it ends.
  const std::string sc = file("s3.yaml", kThreeEvaders);
  const std::string spec = file("spec.yaml",
                                "scenarios: [s3.yaml]\nvary: {k: {from: 1.2, to: "
                                "2, steps: 24}}\nmethods: [{plan: {nodes: 300}}]\n");
  struct Case {
    std::vector<std::string> args;
    std::string unit;
  };
  for (const Case& c : std::vector<Case>{
           {{"map", sc, "--method", "plan", "--nodes", "150", "--grid", "8", "--threads", "1"},
            "cells"},
           {{"run", "--nodes", "60", "--trials", "600", "--threads", "1"}, "trials"},
           {{"batch", spec, "--out", path("b.jsonl"), "--threads", "1"}, "cases"},
           {{"optimize", "--nodes", "20000", "--time-budget", "4"}, "plan nodes"},
           {{"compare", sc, "--nodes", "5000", "--max-iterations", "5"}, "optimisations"}}) {
    const RunResult r = run_sentinel_on_terminal(c.args);
    ASSERT_EQ(r.status, 0) << r.describe();
    EXPECT_NE(r.out.find("\r["), std::string::npos) << "no progress line: " << r.describe();
    EXPECT_NE(r.out.find(" " + c.unit + ", "), std::string::npos) << r.describe();
    EXPECT_NE(r.out.find(", ETA "), std::string::npos) << r.describe();
    // --quiet turns the one line off (every command draws it through one ProgressLine, and
    // plan its own bar): checked on the two kinds, a per-chunk and a per-callback line.
    if (c.unit != "cells" && c.unit != "plan nodes") continue;
    std::vector<std::string> quiet = c.args;
    quiet.push_back("--quiet");
    const RunResult q = run_sentinel_on_terminal(quiet);
    ASSERT_EQ(q.status, 0) << q.describe();
    EXPECT_EQ(q.out.find("\r["), std::string::npos) << "--quiet drew a line: " << q.describe();
  }
  const RunResult plan = run_sentinel_on_terminal({"plan", "--time-budget", "1.5", "--quiet"});
  ASSERT_EQ(plan.status, 0) << plan.describe();
  EXPECT_EQ(plan.out.find("\r["), std::string::npos) << "--quiet drew a bar: " << plan.describe();
  // Not on a terminal: nothing.
  const RunResult piped = run({"map", sc, "--method", "plan", "--nodes", "150", "--grid", "8"});
  EXPECT_EQ(piped.err.find("\r["), std::string::npos);
}

}  // namespace
