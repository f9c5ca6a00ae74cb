// Bad input on the command line (docs/model.md §1): every invalid scenario, file, waypoint, order
// or option must end the tool with exit status 2 and exactly one message on stderr that names the
// field, shows the offending value and says what is allowed; nothing goes to stdout and no --out
// file is created. Positive controls check that the valid inputs still work.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "run_sentinel.hpp"

namespace {

using namespace sentinel_cli_test;
namespace fs = std::filesystem;

/// The pieces of a scenario in the schema of docs/model.md §1; the defaults form the valid built-in
/// scenario. A test replaces one piece to break one rule.
struct ScenarioText {
  std::string arena = "{width: 5.0, height: 5.0}";
  std::string safe_house = "{center: [5.0, 2.5], radius: 1.25}";
  std::string pursuer = "{position: [3.5, 2.5], speed: 1.5, capture_radius: 0.0}";
  std::string evader_speed = "1.0";
  std::string positions = "[[0.0, 4.0], [0.0, 1.0]]";
  std::string evaders_extra = "";  ///< more lines inside `evaders:` (indented)
  std::string simulation = "{time_step: 0.01, time_limit: 200}";  ///< "" leaves it out
  std::string extra = "";                                         ///< more top-level lines

  std::string text() const {
    return "arena: " + arena + "\nsafe_house: " + safe_house + "\npursuer: " + pursuer +
           "\nevaders:\n  speed: " + evader_speed + "\n  positions: " + positions + "\n" +
           evaders_extra + (simulation.empty() ? "" : "simulation: " + simulation + "\n") + extra;
  }
};

const std::string kWaypoints = "[[3.0, 2.5], [2.0, 2.0]]\n";

/// A per-test scratch directory under testing::TempDir(), removed afterwards.
class CliTest : public testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::path(testing::TempDir()) / "sentinel_cli_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr) << "mkdtemp " << pattern;
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  std::string file(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    write_text(path, text);
    return path.string();
  }
  std::string waypoints() { return file("waypoints.json", kWaypoints); }
  std::string out_path() const { return (dir_ / "out.txt").string(); }
  RunResult run(const std::vector<std::string>& args) { return run_sentinel(args, dir_); }

  /// The contract for bad input: status 2, one line on stderr naming `field` (and `value`
  /// when not empty), nothing on stdout, and no output file (nor a temporary one) left.
  void expect_bad_input(const RunResult& r, const std::string& field, const std::string& value) {
    SCOPED_TRACE(r.describe());
    EXPECT_FALSE(r.timed_out);
    EXPECT_EQ(r.signal, 0) << "the tool crashed";
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "") << "nothing may be printed on stdout";
    EXPECT_NE(r.err.find(field), std::string::npos) << "stderr must name the field " << field;
    if (!value.empty()) {
      EXPECT_NE(r.err.find(value), std::string::npos) << "stderr must show the value " << value;
    }
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "exactly one message line";
    EXPECT_EQ(r.err.rfind("sentinel: ", 0), 0u) << "the message starts with 'sentinel: '";
    EXPECT_EQ(r.err.find("terminate called"), std::string::npos);
    EXPECT_FALSE(fs::exists(out_path())) << "--out file was created";
    for (const auto& entry : fs::directory_iterator(dir_))
      EXPECT_EQ(entry.path().filename().string().rfind(".sentinel-", 0), std::string::npos)
          << "temporary output left behind: " << entry.path();
  }

  /// Runs every command that reads a scenario on `scenario_file`: check, value --out,
  /// value --json --out and simulate --out; each must reject it the same way.
  void expect_scenario_rejected(const std::string& scenario_file, const std::string& field,
                                const std::string& value) {
    const std::string w = waypoints();
    const std::vector<std::vector<std::string>> commands = {
        {"check", scenario_file},
        {"value", scenario_file, "--out", out_path()},
        {"value", scenario_file, "--json", "--out", out_path()},
        {"simulate", scenario_file, "--waypoints", w, "--out", out_path()},
        {"simulate", scenario_file, "--waypoints", w, "--order", "1,0", "--json", "--out",
         out_path()},
    };
    for (const auto& args : commands) expect_bad_input(run(args), field, value);
  }

  fs::path dir_;
};

// ---------------------------------------------------------------------------------------
// Scenario rules, one parameterised case each.

struct BadScenario {
  std::string name;   ///< test name suffix
  std::string text;   ///< the scenario file's contents
  std::string field;  ///< what stderr must name
  std::string value;  ///< the offending value as stderr must show it ("" if not printable)
  std::string extension = "yaml";
};

void PrintTo(const BadScenario& c, std::ostream* os) {
  *os << c.name;
}

class BadScenarioTest : public CliTest, public testing::WithParamInterface<BadScenario> {};

TEST_P(BadScenarioTest, ExitsTwoNamingTheField) {
  const BadScenario& c = GetParam();
  const std::string path = file("scenario." + c.extension, c.text);
  SCOPED_TRACE("scenario:\n" + c.text);
  expect_scenario_rejected(path, c.field, c.value);
}

std::string name_of(const testing::TestParamInfo<BadScenario>& info) {
  return info.param.name;
}

// Helpers that build a scenario with one piece replaced.
std::string with_arena(std::string s) {
  ScenarioText t;
  t.arena = std::move(s);
  return t.text();
}
std::string with_safe(std::string s) {
  ScenarioText t;
  t.safe_house = std::move(s);
  return t.text();
}
std::string with_pursuer(std::string s) {
  ScenarioText t;
  t.pursuer = std::move(s);
  return t.text();
}
std::string with_evader_speed(std::string s) {
  ScenarioText t;
  t.evader_speed = std::move(s);
  return t.text();
}
std::string with_positions(std::string s) {
  ScenarioText t;
  t.positions = std::move(s);
  return t.text();
}
std::string with_sim(std::string s) {
  ScenarioText t;
  t.simulation = std::move(s);
  return t.text();
}
std::string pursuer_speed(const std::string& v) {
  return with_pursuer("{position: [3.5, 2.5], speed: " + v + ", capture_radius: 0.0}");
}
std::string speeds(const std::string& vp, const std::string& ve) {
  ScenarioText t;
  t.pursuer = "{position: [3.5, 2.5], speed: " + vp + "}";
  t.evader_speed = ve;
  return t.text();
}

// Rule: a non-finite number (.nan, .inf) anywhere.
INSTANTIATE_TEST_SUITE_P(
    NonFinite, BadScenarioTest,
    testing::Values(
        BadScenario{"ArenaWidthNan", with_arena("{width: .nan, height: 5.0}"), "arena.width",
                    "nan"},
        BadScenario{"ArenaHeightInf", with_arena("{width: 5.0, height: .inf}"), "arena.height",
                    "inf"},
        BadScenario{"SafeCenterNan", with_safe("{center: [5.0, .nan], radius: 1.25}"),
                    "safe_house.center", "nan"},
        BadScenario{"SafeRadiusInf", with_safe("{center: [5.0, 2.5], radius: .inf}"),
                    "safe_house.radius", "inf"},
        BadScenario{"PursuerPositionInf", with_pursuer("{position: [.inf, 2.5], speed: 1.5}"),
                    "pursuer.position", "inf"},
        BadScenario{"PursuerSpeedNan", pursuer_speed(".nan"), "pursuer.speed", "nan"},
        BadScenario{"CaptureRadiusMinusInf",
                    with_pursuer("{position: [3.5, 2.5], speed: 1.5, capture_radius: -.inf}"),
                    "pursuer.capture_radius", "-inf"},
        BadScenario{"EvaderSpeedInf", with_evader_speed(".inf"), "evaders.speed", "inf"},
        BadScenario{"EvaderPositionNan", with_positions("[[0.0, 4.0], [.nan, 1.0]]"),
                    "evaders.positions[1]", "nan"},
        BadScenario{"TimeStepNan", with_sim("{time_step: .nan, time_limit: 200}"),
                    "simulation.time_step", "nan"},
        BadScenario{"TimeLimitInf", with_sim("{time_step: 0.01, time_limit: .inf}"),
                    "simulation.time_limit", "inf"}),
    name_of);

// Rule: W, H, rs, vP, vE <= 0.
INSTANTIATE_TEST_SUITE_P(
    NotPositive, BadScenarioTest,
    testing::Values(
        BadScenario{"ArenaWidthZero", with_arena("{width: 0, height: 5.0}"), "arena.width", "0"},
        BadScenario{"ArenaWidthNegative", with_arena("{width: -5.5, height: 5.0}"), "arena.width",
                    "-5.5"},
        BadScenario{"ArenaHeightZero", with_arena("{width: 5.0, height: 0.0}"), "arena.height",
                    "0"},
        BadScenario{"ArenaHeightNegative", with_arena("{width: 5.0, height: -2.5}"), "arena.height",
                    "-2.5"},
        BadScenario{"SafeRadiusZero", with_safe("{center: [5.0, 2.5], radius: 0}"),
                    "safe_house.radius", "0"},
        BadScenario{"SafeRadiusNegative", with_safe("{center: [5.0, 2.5], radius: -1.25}"),
                    "safe_house.radius", "-1.25"},
        BadScenario{"PursuerSpeedZero", pursuer_speed("0"), "pursuer.speed", "0"},
        BadScenario{"PursuerSpeedNegative", pursuer_speed("-1.5"), "pursuer.speed", "-1.5"},
        BadScenario{"EvaderSpeedZero", with_evader_speed("0"), "evaders.speed", "0"},
        BadScenario{"EvaderSpeedNegative", with_evader_speed("-0.75"), "evaders.speed", "-0.75"}),
    name_of);

// Rule: r < 0.
INSTANTIATE_TEST_SUITE_P(
    NegativeCaptureRadius, BadScenarioTest,
    testing::Values(BadScenario{
        "Negative", with_pursuer("{position: [3.5, 2.5], speed: 1.5, capture_radius: -0.25}"),
        "pursuer.capture_radius", "-0.25"}),
    name_of);

// Rule: k = vP / vE < 1.
INSTANTIATE_TEST_SUITE_P(SpeedRatioBelowOne, BadScenarioTest,
                         testing::Values(BadScenario{"Half", speeds("0.5", "1.0"),
                                                     "pursuer.speed / evaders.speed", "0.5"},
                                         BadScenario{"PointEight", speeds("1.0", "1.25"),
                                                     "pursuer.speed / evaders.speed", "0.8"}),
                         name_of);

// Rule: a player (pursuer, any evader) outside X.
INSTANTIATE_TEST_SUITE_P(
    PlayerOutsideArena, BadScenarioTest,
    testing::Values(BadScenario{"PursuerRight", with_pursuer("{position: [5.5, 2.5], speed: 1.5}"),
                                "pursuer.position", "5.5"},
                    BadScenario{"PursuerBelow",
                                with_pursuer("{position: [3.5, -0.25], speed: 1.5}"),
                                "pursuer.position", "-0.25"},
                    BadScenario{"FirstEvaderLeft", with_positions("[[-0.5, 4.0], [0.0, 1.0]]"),
                                "evaders.positions[0]", "-0.5"},
                    BadScenario{"SecondEvaderBelow", with_positions("[[0.0, 4.0], [0.0, -0.5]]"),
                                "evaders.positions[1]", "-0.5"},
                    BadScenario{"ThirdEvaderAbove",
                                with_positions("[[0.0, 4.0], [0.0, 1.0], [1.0, 5.75]]"),
                                "evaders.positions[2]", "5.75"}),
    name_of);

// Rule: an evader starting inside Xsafe.
INSTANTIATE_TEST_SUITE_P(
    EvaderInSafeHouse, BadScenarioTest,
    testing::Values(BadScenario{"Inside", with_positions("[[0.0, 4.0], [4.5, 2.5]]"),
                                "evaders.positions[1]", "4.5"},
                    BadScenario{"OnRim", with_positions("[[3.75, 2.5], [0.0, 1.0]]"),
                                "evaders.positions[0]", "3.75"},
                    BadScenario{"MovedSafeHouse",
                                [] {
                                  ScenarioText t;
                                  t.safe_house = "{center: [2.5, 0.0], radius: 1.0}";
                                  t.positions = "[[0.0, 4.0], [2.25, 0.0]]";
                                  return t.text();
                                }(),
                                "evaders.positions[1]", "2.25"},
                    BadScenario{"DefaultSafeHouse",
                                "arena: {width: 5.0, height: 5.0}\n"
                                "pursuer: {position: [3.5, 2.5], speed: 1.5}\n"
                                "evaders: {speed: 1.0, positions: [[0.0, 4.0], [4.25, 2.75]]}\n",
                                "evaders.positions[1]", "4.25"}),
    name_of);

// Rule: safe_house.center outside the arena.
INSTANTIATE_TEST_SUITE_P(
    SafeHouseOutsideArena, BadScenarioTest,
    testing::Values(BadScenario{"Right", with_safe("{center: [6.5, 2.5], radius: 1.25}"),
                                "safe_house.center", "6.5"},
                    BadScenario{"Below", with_safe("{center: [2.5, -1.5], radius: 1.25}"),
                                "safe_house.center", "-1.5"}),
    name_of);

// Rule: simulation.time_step / time_limit <= 0, and time_step > time_limit.
INSTANTIATE_TEST_SUITE_P(
    SimulationSettings, BadScenarioTest,
    testing::Values(BadScenario{"TimeStepZero", with_sim("{time_step: 0, time_limit: 200}"),
                                "simulation.time_step", "0"},
                    BadScenario{"TimeStepNegative", with_sim("{time_step: -0.01, time_limit: 200}"),
                                "simulation.time_step", "-0.01"},
                    BadScenario{"TimeLimitZero", with_sim("{time_step: 0.01, time_limit: 0}"),
                                "simulation.time_limit", "0"},
                    BadScenario{"TimeLimitNegative",
                                with_sim("{time_step: 0.01, time_limit: -5.5}"),
                                "simulation.time_limit", "-5.5"},
                    BadScenario{"StepLongerThanLimit",
                                with_sim("{time_step: 2.5, time_limit: 1.5}"),
                                "simulation.time_step", "2.5"}),
    name_of);

// Rule: no evaders.
INSTANTIATE_TEST_SUITE_P(
    NoEvaders, BadScenarioTest,
    testing::Values(BadScenario{"EmptyList", with_positions("[]"), "evaders.positions", ""},
                    BadScenario{"PositionsMissing",
                                "arena: {width: 5.0, height: 5.0}\n"
                                "pursuer: {position: [3.5, 2.5], speed: 1.5}\n"
                                "evaders: {speed: 1.0}\n",
                                "evaders.positions", ""},
                    BadScenario{"EvadersMissing",
                                "arena: {width: 5.0, height: 5.0}\n"
                                "pursuer: {position: [3.5, 2.5], speed: 1.5}\n",
                                "evaders", ""}),
    name_of);

// Rule: an unknown key at any level (a typo must not be ignored).
INSTANTIATE_TEST_SUITE_P(
    UnknownKey, BadScenarioTest,
    testing::Values(
        BadScenario{"ArenaWidthTypo", with_arena("{widht: 5, height: 5.0}"), "arena.widht", "5"},
        BadScenario{"ArenaExtra", with_arena("{width: 5.0, height: 5.0, depth: 3}"), "arena.depth",
                    "3"},
        BadScenario{"SafeHouseCentre", with_safe("{centre: [5.0, 2.5], radius: 1.25}"),
                    "safe_house.centre", ""},
        BadScenario{"PursuerCaptureRaduis",
                    with_pursuer("{position: [3.5, 2.5], speed: 1.5, capture_raduis: 0.5}"),
                    "pursuer.capture_raduis", "0.5"},
        BadScenario{"EvadersCount",
                    [] {
                      ScenarioText t;
                      t.evaders_extra = "  count: 2\n";
                      return t.text();
                    }(),
                    "evaders.count", "2"},
        BadScenario{"SimulationDt", with_sim("{dt: 0.01, time_limit: 200}"), "simulation.dt",
                    "0.01"},
        BadScenario{"TopLevelTypo",
                    "arena: {width: 5.0, height: 5.0}\n"
                    "pursuerr: {position: [3.5, 2.5], speed: 1.5}\n"
                    "evaders: {speed: 1.0, positions: [[0.0, 4.0]]}\n",
                    "pursuerr", ""},
        BadScenario{"TopLevelExtra",
                    [] {
                      ScenarioText t;
                      t.extra = "seed: 42\n";
                      return t.text();
                    }(),
                    "seed", "42"},
        // A key that is not a scalar (YAML allows complex keys) is still an unknown key.
        BadScenario{"NonScalarKeyInArena", with_arena("{[1, 2]: 5, width: 5.0, height: 5.0}"),
                    "arena", ""},
        BadScenario{"NonScalarKeyTopLevel",
                    [] {
                      ScenarioText t;
                      t.extra = "? [1, 2]\n: 3\n";
                      return t.text();
                    }(),
                    "scenario", ""}),
    name_of);

// Rule: a number given as a string (or another non-number).
INSTANTIATE_TEST_SUITE_P(
    NotANumber, BadScenarioTest,
    testing::Values(
        BadScenario{"ArenaWidthAbc", with_arena("{width: abc, height: 5.0}"), "arena.width", "abc"},
        BadScenario{"PursuerSpeedQuotedAbc", pursuer_speed("\"abc\""), "pursuer.speed", "abc"},
        BadScenario{"SafeRadiusWithUnit", with_safe("{center: [5.0, 2.5], radius: 1.25m}"),
                    "safe_house.radius", "1.25m"},
        BadScenario{"EvaderCoordinate", with_positions("[[0.0, 4.0], [0.0, one]]"),
                    "evaders.positions[1]", "one"},
        BadScenario{"EvaderSpeedList", with_evader_speed("[1.0]"), "evaders.speed", ""},
        BadScenario{"TimeStepBool", with_sim("{time_step: yes, time_limit: 200}"),
                    "simulation.time_step", "yes"}),
    name_of);

// Rule: a point with other than 2 coordinates.
INSTANTIATE_TEST_SUITE_P(
    PointShape, BadScenarioTest,
    testing::Values(BadScenario{"PursuerThreeCoordinates",
                                with_pursuer("{position: [3.5, 2.5, 0.75], speed: 1.5}"),
                                "pursuer.position", "0.75"},
                    BadScenario{"EvaderThreeCoordinates",
                                with_positions("[[0.0, 4.0], [0.0, 1.0, 0.75]]"),
                                "evaders.positions[1]", "0.75"},
                    BadScenario{"SafeCenterThreeCoordinates",
                                with_safe("{center: [5.0, 2.5, 0.75], radius: 1.25}"),
                                "safe_house.center", "0.75"},
                    BadScenario{"EvaderOneCoordinate", with_positions("[[0.0, 4.0], [0.5]]"),
                                "evaders.positions[1]", "0.5"},
                    BadScenario{"PursuerScalar", with_pursuer("{position: 3.5, speed: 1.5}"),
                                "pursuer.position", "3.5"}),
    name_of);

// Rule: malformed YAML / JSON; the message names the file.
INSTANTIATE_TEST_SUITE_P(
    Malformed, BadScenarioTest,
    testing::Values(
        BadScenario{
            "UnclosedFlowMap",
            "arena: {width: 5.0, height: 5.0\npursuer: {position: [3.5, 2.5], speed: 1.5}\n",
            "scenario.yaml", ""},
        BadScenario{
            "BadIndentation",
            "arena:\n  width: 5.0\n height: 5.0\npursuer: {position: [3.5, 2.5], speed: 1.5}\n",
            "scenario.yaml", ""},
        BadScenario{"TruncatedJson", "{\"arena\": {\"width\": 5.0, \"height\": 5.0}, \"pursuer\": ",
                    "scenario.json", "", "json"},
        BadScenario{"NotAMapping", "- 1\n- 2\n", "scenario.yaml", ""},
        BadScenario{"EmptyFile", "", "scenario.yaml", ""},
        // The same schema read from JSON reports fields the same way.
        BadScenario{"JsonNegativeWidth",
                    R"({"arena": {"width": -5.5, "height": 5.0},
                        "pursuer": {"position": [3.5, 2.5], "speed": 1.5},
                        "evaders": {"speed": 1.0, "positions": [[0.0, 4.0]]}})",
                    "arena.width", "-5.5", "json"}),
    name_of);

// ---------------------------------------------------------------------------------------
// Files and options.

TEST_F(CliTest, MissingScenarioFile) {
  const std::string missing = (dir_ / "no_such_scenario.yaml").string();
  expect_scenario_rejected(missing, "no_such_scenario.yaml", "");
}

TEST_F(CliTest, ScenarioArgumentMissingForCheck) {
  expect_bad_input(run({"check"}), "scenario", "");
}

TEST_F(CliTest, MissingWaypointsFile) {
  const std::string missing = (dir_ / "no_such_waypoints.json").string();
  expect_bad_input(run({"simulate", "--waypoints", missing, "--out", out_path()}), "--waypoints",
                   "no_such_waypoints.json");
  expect_bad_input(run({"simulate", "--waypoints", missing, "--json", "--out", out_path()}),
                   "--waypoints", "no_such_waypoints.json");
}

TEST_F(CliTest, WaypointsOptionMissing) {
  expect_bad_input(run({"simulate", "--out", out_path()}), "--waypoints", "");
}

struct BadWaypoints {
  std::string name, text, field, value;
};
void PrintTo(const BadWaypoints& c, std::ostream* os) {
  *os << c.name;
}
class BadWaypointsTest : public CliTest, public testing::WithParamInterface<BadWaypoints> {};

TEST_P(BadWaypointsTest, ExitsTwoNamingTheWaypoint) {
  const BadWaypoints& c = GetParam();
  SCOPED_TRACE("waypoints: " + c.text);
  const std::string w = file("bad_waypoints.json", c.text);
  expect_bad_input(run({"simulate", "--waypoints", w, "--out", out_path()}), c.field, c.value);
  expect_bad_input(run({"simulate", "--waypoints", w, "--json", "--out", out_path()}), c.field,
                   c.value);
}

INSTANTIATE_TEST_SUITE_P(
    Waypoints, BadWaypointsTest,
    testing::Values(
        BadWaypoints{"OutsideRight", "[[1.0, 1.0], [5.5, 2.0]]", "waypoints[1]", "5.5"},
        BadWaypoints{"OutsideBelow", "[[1.0, -0.25]]", "waypoints[0]", "-0.25"},
        BadWaypoints{"OutsideInPlan",
                     R"({"format": "sentinel/2", "waypoints": [[1.0, 1.0], [2.0, 7.5]]})",
                     "waypoints[1]", "7.5"},
        BadWaypoints{"ObjectWithoutFormat", R"({"waypoints": [[1.0, 1.0]]})", "--waypoints",
                     "format"},
        BadWaypoints{"OtherFormatVersion",
                     R"({"format": "sentinel/99", "waypoints": [[1.0, 1.0]]})", "format",
                     "sentinel/99"},
        BadWaypoints{"ThreeCoordinates", "[[1.0, 1.0, 0.75]]", "waypoints[0]", "0.75"},
        BadWaypoints{"NotNumbers", R"([["abc", 1.0]])", "waypoints[0]", "abc"},
        BadWaypoints{"NotAList", R"({"points": [[1.0, 1.0]]})", "--waypoints", ""},
        BadWaypoints{"MalformedJson", "[[1.0, 1.0]", "--waypoints", "bad_waypoints.json"}),
    [](const testing::TestParamInfo<BadWaypoints>& info) { return info.param.name; });

struct BadOrder {
  std::string name, order;
};
void PrintTo(const BadOrder& c, std::ostream* os) {
  *os << c.name;
}
class BadOrderTest : public CliTest, public testing::WithParamInterface<BadOrder> {};

TEST_P(BadOrderTest, ExitsTwoNamingTheOrder) {
  const BadOrder& c = GetParam();
  const std::string w = waypoints();
  // The built-in scenario has two evaders (indices 0 and 1); so does the file.
  const std::string sc = file("scenario.yaml", ScenarioText{}.text());
  expect_bad_input(run({"simulate", "--waypoints", w, "--order", c.order, "--out", out_path()}),
                   "--order", "");
  expect_bad_input(
      run({"simulate", sc, "--waypoints", w, "--order", c.order, "--json", "--out", out_path()}),
      "--order", "");
  // The value is shown, in the user's spelling or as the parsed list.
  const RunResult r = run({"simulate", "--waypoints", w, "--order", c.order});
  EXPECT_TRUE(r.err.find(c.order) != std::string::npos ||
              r.err.find("[" + c.order + "]") != std::string::npos)
      << r.describe();
}

INSTANTIATE_TEST_SUITE_P(
    Order, BadOrderTest,
    testing::Values(BadOrder{"NotANumber", "1,x"}, BadOrder{"Duplicate", "0,0"},
                    BadOrder{"OutOfRange", "0,2"}, BadOrder{"Negative", "-1,0"},
                    BadOrder{"Incomplete", "1"}, BadOrder{"TooLong", "0,1,0"},
                    BadOrder{"EmptyItem", "1,,0"}, BadOrder{"Fraction", "1.0,0"},
                    BadOrder{"Huge", "99999999999,0"}),
    [](const testing::TestParamInfo<BadOrder>& info) { return info.param.name; });

TEST_F(CliTest, UnknownOption) {
  const std::string sc = file("scenario.yaml", ScenarioText{}.text());
  const std::string w = waypoints();
  expect_bad_input(run({"check", sc, "--bogus"}), "--bogus", "");
  expect_bad_input(run({"value", "--bogus", "--out", out_path()}), "--bogus", "");
  expect_bad_input(run({"value", sc, "--jsn", "--out", out_path()}), "--jsn", "");
  expect_bad_input(run({"simulate", "--waypoints", w, "--oder", "1,0", "--out", out_path()}),
                   "--oder", "");
  expect_bad_input(run({"--bogus", "value"}), "--bogus", "");
  // An option of another subcommand is unknown here.
  expect_bad_input(run({"value", "--order", "1,0", "--out", out_path()}), "--order", "");
}

TEST_F(CliTest, UnknownSubcommand) {
  expect_bad_input(run({"vaule"}), "vaule", "");
}

TEST_F(CliTest, NoSubcommand) {
  const RunResult r = run({});
  SCOPED_TRACE(r.describe());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err, "");
}

// ---------------------------------------------------------------------------------------
// Positive controls.

TEST_F(CliTest, ValidScenarioChecks) {
  const std::string sc = file("scenario.yaml", ScenarioText{}.text());
  const RunResult r = run({"check", sc});
  SCOPED_TRACE(r.describe());
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out, "");
  EXPECT_EQ(r.out.find("warning"), std::string::npos);
}

TEST_F(CliTest, ValidJsonScenarioChecks) {
  const std::string sc = file("scenario.json", R"({"arena": {"width": 5.0, "height": 5.0},
      "pursuer": {"position": [3.5, 2.5], "speed": 1.5},
      "evaders": {"speed": 1.0, "positions": [[0.0, 4.0], [0.0, 1.0]]}})");
  const RunResult r = run({"check", sc});
  SCOPED_TRACE(r.describe());
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.err, "");
}

TEST_F(CliTest, EvaderOffEntryBoundaryIsOnlyAWarning) {
  ScenarioText t;
  t.positions = "[[2.0, 2.0], [0.0, 1.0]]";
  const std::string sc = file("scenario.yaml", t.text());
  const RunResult r = run({"check", sc});
  SCOPED_TRACE(r.describe());
  EXPECT_EQ(r.status, 0);
  const std::string all = r.out + r.err;
  EXPECT_NE(all.find("warning"), std::string::npos);
  EXPECT_NE(all.find("evaders.positions[0]"), std::string::npos);
  EXPECT_EQ(all.find("evaders.positions[1]"), std::string::npos);
  // The other commands accept it too.
  EXPECT_EQ(run({"value", sc, "--out", out_path()}).status, 0);
  EXPECT_EQ(run({"simulate", sc, "--waypoints", waypoints()}).status, 0);
}

TEST_F(CliTest, ValueOfDefaultAndOfFile) {
  const RunResult builtin = run({"value"});
  SCOPED_TRACE(builtin.describe());
  EXPECT_EQ(builtin.status, 0);
  EXPECT_EQ(builtin.err, "");
  EXPECT_NE(builtin.out, "");
  const std::string sc = file("scenario.yaml", ScenarioText{}.text());
  const RunResult from_file = run({"value", sc});
  EXPECT_EQ(from_file.status, 0) << from_file.describe();
  EXPECT_EQ(from_file.err, "");
  // Without a simulation section the file is the built-in scenario, simulator defaults and all.
  ScenarioText defaults;
  defaults.simulation = "";
  const RunResult same = run({"value", file("defaults.yaml", defaults.text())});
  EXPECT_EQ(same.status, 0) << same.describe();
  EXPECT_EQ(same.out, builtin.out) << "the file spells out the built-in scenario";
}

void expect_result_json(const std::string& text) {
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(text)) << text.substr(0, 200);
  ASSERT_TRUE(j.is_object());
  ASSERT_TRUE(j.contains("value"));
  EXPECT_TRUE(j["value"].contains("escapes"));
  EXPECT_TRUE(j["value"].contains("distance"));
  EXPECT_TRUE(j["value"]["escapes"].is_number_integer());
  ASSERT_TRUE(j.contains("order"));
  EXPECT_TRUE(j["order"].is_array());
  EXPECT_TRUE(j.contains("captures") && j["captures"].is_array());
  EXPECT_EQ(j["format"], "sentinel/2");
  EXPECT_TRUE(j.contains("escape_events") && j["escape_events"].is_array());
  EXPECT_FALSE(j.contains("escapes")) << "a count in \"value\", never a list beside it";
  ASSERT_TRUE(j.contains("trajectory"));
  ASSERT_TRUE(j["trajectory"].contains("t"));
  EXPECT_TRUE(j["trajectory"]["t"].is_array());
  EXPECT_FALSE(j["trajectory"]["t"].empty());
}

TEST_F(CliTest, ValueJsonIsParseable) {
  const RunResult r = run({"value", "--json"});
  SCOPED_TRACE(r.describe().substr(0, 2000));
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.err, "");
  expect_result_json(r.out);
  const nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
  if (j.is_object()) {
    EXPECT_EQ(j["order"].size(), 2u);
    EXPECT_EQ(j["value"]["escapes"], 0);
    EXPECT_TRUE(j["value"]["distance"].is_number());
  }
}

TEST_F(CliTest, ValueJsonToOutFile) {
  const RunResult r = run({"value", "--json", "--out", out_path()});
  SCOPED_TRACE(r.describe());
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "");
  ASSERT_TRUE(fs::exists(out_path()));
  expect_result_json(read_text(out_path()));
}

TEST_F(CliTest, SimulateWithWaypoints) {
  const std::string w = waypoints();
  const RunResult plain = run({"simulate", "--waypoints", w});
  EXPECT_EQ(plain.status, 0) << plain.describe();
  EXPECT_EQ(plain.err, "");
  const std::string sc = file("scenario.yaml", ScenarioText{}.text());
  const RunResult r = run({"simulate", sc, "--waypoints", w, "--order", "1,0", "--json"});
  SCOPED_TRACE(r.describe().substr(0, 2000));
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.err, "");
  expect_result_json(r.out);
  const nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
  if (j.is_object()) {
    EXPECT_EQ(j["order"], nlohmann::json::array({1, 0}));
    EXPECT_EQ(j["waypoints"].size(), 2u);
  }
  // A Sentinel plan (an object with "waypoints") is accepted as well.
  const std::string plan =
      file("plan.json", "{\"format\": \"sentinel/1\", \"waypoints\": " + kWaypoints + "}");
  EXPECT_EQ(run({"simulate", "--waypoints", plan}).status, 0);
}

}  // namespace
