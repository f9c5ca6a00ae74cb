// What the tool prints: warnings on stderr for every command and in the JSON, clean text on a
// terminal, honest wording (time limit, plurals), readable errors for unreadable files, and a
// versioned JSON that the schema in docs/ describes exactly.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_sentinel.hpp"

namespace {

using namespace sentinel_cli_test;

// Evader 0 starts inside the arena, off the entry boundary: valid, with a warning.
const char* kOffBoundary = R"(
arena: {width: 5.0, height: 5.0}
pursuer: {position: [3.5, 2.5], speed: 1.5}
evaders:
  speed: 1.0
  positions: [[2.0, 2.0], [0.0, 1.0]]
)";

// The game ends at the time limit with both evaders still running.
const char* kShortGame = R"(
arena: {width: 5.0, height: 5.0}
pursuer: {position: [4.5, 0.5], speed: 1.5}
evaders:
  speed: 1.0
  positions: [[0.0, 4.0], [0.0, 1.0]]
simulation: {time_limit: 0.5}
)";

// Evader 1 starts 0.25 m from the safe house and far from the pursuer: it escapes whatever
// the pursuer does; evader 0 is caught.
const char* kOneEscapes = R"(
arena: {width: 5.0, height: 5.0}
pursuer: {position: [0.5, 0.5], speed: 1.5}
evaders:
  speed: 1.0
  positions: [[0.0, 1.0], [5.0, 4.0]]
)";

class Reports : public ScratchTest {};

TEST_F(Reports, ScenarioWarningsReachStandardErrorAndTheJsonOfEveryCommand) {
  const std::string sc = file("off.yaml", kOffBoundary);
  const std::string points = file("w.json", "[[3.0, 2.5]]");
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"check", sc},
                                             {"value", sc},
                                             {"value", sc, "--json"},
                                             {"simulate", sc, "--waypoints", points},
                                             {"simulate", sc, "--waypoints", points, "--json"},
                                             {"plan", sc, "--nodes", "30"},
                                             {"plan", sc, "--nodes", "30", "--json"}}) {
    const RunResult r = run(args);
    SCOPED_TRACE(r.describe().substr(0, 600));
    ASSERT_EQ(r.status, 0);
    EXPECT_NE(r.err.find("sentinel: warning: evaders.positions[0]"), std::string::npos);
    if (args.back() != "--json") {
      EXPECT_EQ(r.out.find("warning"), std::string::npos) << "warnings go to stderr";
    } else {
      const nlohmann::json j = nlohmann::json::parse(r.out);
      ASSERT_EQ(j["warnings"].size(), 1u);
      EXPECT_NE(j["warnings"][0].get<std::string>().find("evaders.positions[0]"),
                std::string::npos);
    }
  }
  // A scenario without anything to warn about prints nothing on stderr.
  const RunResult quiet = run({"value", "--json"});
  EXPECT_EQ(quiet.err, "");
  EXPECT_EQ(nlohmann::json::parse(quiet.out)["warnings"], nlohmann::json::array());
}

TEST_F(Reports, TheProgressBarIsClearedBeforeTheReportStarts) {
  // On a terminal the bar appears after a second; the report must start on a clean line.
  const RunResult r = run_sentinel_on_terminal({"plan", "--time-budget", "1.6"});
  ASSERT_EQ(r.status, 0) << r.describe();
  const std::size_t bar = r.out.find("\r[");
  ASSERT_NE(bar, std::string::npos) << "no progress bar was shown: " << r.describe();
  const std::size_t report = r.out.find("plan: ");
  ASSERT_NE(report, std::string::npos) << r.describe();
  EXPECT_GT(report, bar);
  EXPECT_EQ(r.out.substr(report - 4, 4), "\r\033[K")
      << "the line before the report: " << r.out.substr(bar, report - bar);
  EXPECT_EQ(r.out.find("[", report), std::string::npos) << "no bar after the report";
}

TEST_F(Reports, NumbersArePrintedAsTheReadmeStatesThem) {
  // The built-in scenario's automatic step is 0.03 · 5 m / 1.5 m/s: exactly 0.1 s.
  const RunResult j = run({"value", "--json"});
  ASSERT_EQ(j.status, 0) << j.describe();
  EXPECT_EQ(nlohmann::json::parse(j.out)["scenario"]["simulation"]["time_step"].dump(), "0.1");
  const std::string sc = file("auto.yaml", kOffBoundary);
  const RunResult check = run({"check", sc});
  EXPECT_NE(check.out.find("simulation step 0.1 s,"), std::string::npos) << check.out;
}

TEST_F(Reports, OneEscapeIsSingularAndNoLineEndsInSpaces) {
  const std::string sc = file("one.yaml", kOneEscapes);
  const RunResult r = run({"plan", sc, "--nodes", "60"});
  ASSERT_EQ(r.status, 0) << r.describe();
  EXPECT_NE(r.out.find("plan: 1 escape,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("best 1 escape,"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("1 escapes"), std::string::npos) << r.out;
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"value"}, {"value", sc}, {"plan", "--nodes", "60", "--progress"}, {"check", sc}}) {
    const RunResult text = run(args);
    ASSERT_EQ(text.status, 0) << text.describe();
    std::size_t start = 0;
    for (std::size_t end; (end = text.out.find('\n', start)) != std::string::npos; start = end + 1)
      EXPECT_TRUE(end == start || text.out[end - 1] != ' ')
          << "trailing space in: '" << text.out.substr(start, end - start) << "'";
  }
}

TEST_F(Reports, AnEvaderFreeAtTheTimeLimitIsNotCalledAnEscapeInTheText) {
  const std::string sc = file("short.yaml", kShortGame);
  const RunResult text = run({"value", sc});
  ASSERT_EQ(text.status, 0) << text.describe();
  EXPECT_NE(text.out.find("time limit"), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find(" escape "), std::string::npos) << text.out;
  const RunResult json = run({"value", sc, "--json"});
  const nlohmann::json j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["value"]["escapes"], 2) << "still counted as escaped (docs/model.md §2)";
  ASSERT_EQ(j["escape_events"].size(), 2u);
  for (const auto& e : j["escape_events"]) EXPECT_EQ(e["reason"], "time_limit");
  // And a real escape says so.
  const RunResult real = run({"value", file("one.yaml", kOneEscapes), "--json"});
  const nlohmann::json k = nlohmann::json::parse(real.out);
  ASSERT_EQ(k["escape_events"].size(), 1u);
  EXPECT_EQ(k["escape_events"][0]["reason"], "safe_house");
}

TEST_F(Reports, UnreadableAndMalformedFilesSayWhyInPlainWords) {
  const RunResult missing = run({"simulate", "--waypoints", path("none.json")});
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("No such file or directory"), std::string::npos) << missing.err;
  const RunResult directory = run({"plot", dir_.string(), "-o", path("f.svg")});
  EXPECT_EQ(directory.status, 2);
  EXPECT_NE(directory.err.find("directory"), std::string::npos) << directory.err;
  const std::string broken = file("broken.json", "[[1.0, 2.0], [3.0");
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"simulate", "--waypoints", broken}, {"plot", broken, "-o", path("f.svg")}}) {
    const RunResult r = run(args);
    EXPECT_EQ(r.status, 2) << r.describe();
    EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("is not valid JSON: line 1, column"), std::string::npos) << r.err;
  }
  // A result of another format version is refused by name.
  const std::string future = file("future.json", R"({"format": "sentinel/3"})");
  const RunResult v2 = run({"plot", future, "-o", path("f.svg")});
  EXPECT_EQ(v2.status, 2);
  EXPECT_NE(v2.err.find("format = \"sentinel/3\""), std::string::npos) << v2.err;
}

TEST_F(Reports, EveryJsonKindMatchesTheSchemaInDocs) {
  // The schema is checked by an independent validator (Python's jsonschema, Debian's
  // python3-jsonschema), against every kind of JSON the tool writes.
  const std::string sc = file("three.yaml", R"(
arena: {width: 5.0, height: 5.0}
pursuer: {position: [4.0, 2.5], speed: 1.7, capture_radius: 0.2}
evaders:
  speed: 1.0
  positions: [[0.0, 4.5], [0.0, 2.5], [0.0, 0.5]]
)");
  const std::vector<std::vector<std::string>> runs{
      {"value", "--json", "--out", path("value.json")},
      {"value", file("short.yaml", kShortGame), "--json", "--out", path("short.json")},
      {"plan", "--nodes", "50", "--json", "--out", path("plan.json")},
      {"plan", sc, "--nodes", "90", "--json", "--tree", "--snapshots", "30,60", "--out",
       path("tree.json")},
      {"simulate", "--waypoints", path("plan.json"), "--json", "--out", path("replay.json")},
      {"value", file("off.yaml", kOffBoundary), "--json", "--out", path("warned.json")},
      {"map", "--grid", "4x3", "--out", path("map.json")},
      {"map", "--vary", "k=1:2,r=0:0.2", "--grid", "3", "--out", path("kr.json")},
      {"map", "--vary", "k=1:2", "--grid", "3", "--out", path("k.json")},
      {"map", "--vary", "evader:1", "--grid", "6", "--method", "plan", "--nodes", "20", "--out",
       path("evader_map.json")},
      {"run", "--nodes", "60", "--replan-hz", "0.5", "--replan-nodes", "20", "--trials", "2",
       "--evader-policy", "1=scripted:1,4;2,4", "--json", "--out", path("run.json")},
      {"value", std::string(SENTINEL_SOURCE_DIR) + "/docs/scenarios/vehicle.yaml", "--json",
       "--out", path("vehicle.json")}};
  for (const auto& args : runs) ASSERT_EQ(run(args).status, 0) << run(args).describe();
  const std::string validator = std::string(SENTINEL_SOURCE_DIR) + "/tests/json/validate.py";
  const std::string schema = std::string(SENTINEL_SOURCE_DIR) + "/docs/sentinel.schema.json";
  std::vector<std::string> args{validator, schema};
  for (const char* name :
       {"value.json", "short.json", "plan.json", "tree.json", "replay.json", "warned.json",
        "map.json", "evader_map.json", "kr.json", "k.json", "run.json", "vehicle.json"})
    args.push_back(path(name));
  const RunResult r = run_program("/usr/bin/python3", args, dir_);
  EXPECT_EQ(r.status, 0) << r.describe();
  // The validator itself must reject what the schema does not describe.
  nlohmann::json bad = nlohmann::json::parse(read_text(dir_ / "plan.json"));
  bad["escapes"] = nlohmann::json::array();
  write_text(dir_ / "bad.json", bad.dump());
  const RunResult rejected =
      run_program("/usr/bin/python3", {validator, schema, path("bad.json")}, dir_);
  EXPECT_EQ(rejected.status, 1) << rejected.describe();
}

}  // namespace
