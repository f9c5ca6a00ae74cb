// Ctrl-C and SIGTERM on the command line (docs/architecture.md "Stopping"): the first signal
// stops the computation with its best result so far; `plan` and `optimize` write it
// (termination "cancelled"), `map` and `run` write nothing, `batch` keeps its complete lines to
// resume; every temporary file is removed and the exit status is 130 (143 for SIGTERM).
//
// Each case waits until the command has claimed its outputs (the temporary files beside them,
// README "Command line": written to a temporary file and renamed at the end) and then a second
// or two, so that the signal falls in the middle of the work; the commands chosen would run
// for minutes if the signal were ignored, and the 60 s limit of the wait is only a backstop.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "run_sentinel.hpp"

namespace {

using namespace sentinel_cli_test;

class InterruptCli : public ScratchTest {
 protected:
  /// The temporary files (".sentinel-*") in the scratch directory.
  std::vector<std::string> temporaries() const {
    std::vector<std::string> found;
    for (const std::string& name : files())
      if (name.rfind(".sentinel-", 0) == 0) found.push_back(name);
    return found;
  }
  /// Waits until the command has claimed an output (its temporary exists), then `settle`
  /// more, so that the work is under way.
  void wait_for_work(BackgroundSentinel& process, std::chrono::milliseconds settle) {
    ASSERT_TRUE(process.started());
    ASSERT_TRUE(process.wait_until([&] { return !temporaries().empty(); }))
        << "no temporary output appeared; stderr: " << process.err_so_far();
    std::this_thread::sleep_for(settle);
    ASSERT_TRUE(process.running())
        << "it ended before the signal; stderr: " << process.err_so_far();
  }
  nlohmann::json read_json(const std::string& name) {
    return nlohmann::json::parse(read_text(dir_ / name));
  }
};

std::string source(const std::string& relative) {
  return std::string(SENTINEL_SOURCE_DIR) + "/" + relative;
}

// Three evaders, k = 1.5, r = 0: the optimiser's six orders ran over 300 s
// (docs/optimal_control.md "Measured").
const char* const kLongOptimization = "bench/scenarios/e03_k1.5_r0.0_thesis.yaml";

TEST_F(InterruptCli, OptimizeWritesItsBestResultSoFarAndExits130) {
  BackgroundSentinel optimize({"optimize", source(kLongOptimization), "--nodes", "200", "--json",
                               "--out", path("opt.json")},
                              dir_);
  wait_for_work(optimize, std::chrono::milliseconds(2000));
  ASSERT_TRUE(optimize.send(SIGINT));
  const RunResult r = optimize.wait();
  EXPECT_EQ(r.status, 130) << r.describe();
  EXPECT_NE(r.err.find("interrupted (SIGINT)"), std::string::npos) << r.err;
  ASSERT_TRUE(fs::exists(dir_ / "opt.json")) << r.describe();
  const nlohmann::json doc = read_json("opt.json");
  EXPECT_EQ(doc["kind"], "optimization");
  EXPECT_EQ(doc["stats"]["termination"], "cancelled");
  // Still the best so far: never worse than the plan it started from (docs/model.md §2's
  // ranking: fewer escapes, then the larger distance).
  const nlohmann::json& plan_value = doc["optimization"]["plan"]["value"];
  const nlohmann::json& value = doc["value"];
  ASSERT_TRUE(value["distance"].is_number()) << value;
  EXPECT_LE(value["escapes"].get<int>(), plan_value["escapes"].get<int>());
  if (value["escapes"] == plan_value["escapes"]) {
    EXPECT_GE(value["distance"].get<double>(), plan_value["distance"].get<double>());
  }
  EXPECT_TRUE(temporaries().empty());
  EXPECT_EQ(files(), std::vector<std::string>{"opt.json"});
}

TEST_F(InterruptCli, PlanWritesTheTreeGrownSoFarAndExits130) {
  // A minute of planning that the signal cuts to a second or two.
  BackgroundSentinel plan(
      {"plan", "--time-budget", "60", "--seed", "3", "--json", "--out", path("plan.json")}, dir_);
  wait_for_work(plan, std::chrono::milliseconds(1500));
  ASSERT_TRUE(plan.send(SIGINT));
  const RunResult r = plan.wait();
  EXPECT_EQ(r.status, 130) << r.describe();
  ASSERT_TRUE(fs::exists(dir_ / "plan.json")) << r.describe();
  const nlohmann::json doc = read_json("plan.json");
  EXPECT_EQ(doc["kind"], "plan");
  EXPECT_EQ(doc["stats"]["termination"], "cancelled");
  EXPECT_GT(doc["stats"]["nodes"].get<int>(), 1);
  EXPECT_TRUE(temporaries().empty());
  // The plan written is a plan: replayed, it gives its own value (README "Command line").
  const RunResult replay = run({"simulate", "--waypoints", path("plan.json"), "--json"});
  ASSERT_EQ(replay.status, 0) << replay.describe();
  EXPECT_EQ(nlohmann::json::parse(replay.out)["value"], doc["value"]);
}

/// A map of 100 x 100 plans of 1000 nodes: many minutes of work.
std::vector<std::string> long_map(const std::string& json, const std::string& figure) {
  return {"map",  "--method", "plan",  "--grid", "100",      "--nodes",
          "1000", "--json",   "--out", json,     "--figure", figure};
}

TEST_F(InterruptCli, MapWritesNothingAndExits130OnSigint) {
  BackgroundSentinel map(long_map(path("map.json"), path("map.svg")), dir_);
  wait_for_work(map, std::chrono::milliseconds(1000));
  ASSERT_TRUE(map.send(SIGINT));
  const RunResult r = map.wait();
  EXPECT_EQ(r.status, 130) << r.describe();
  EXPECT_NE(r.err.find("interrupted (SIGINT)"), std::string::npos) << r.err;
  // "a part of a map is no map": neither output, and no temporary of either.
  EXPECT_TRUE(files().empty()) << testing::PrintToString(files());
}

TEST_F(InterruptCli, MapWritesNothingAndExits143OnSigterm) {
  BackgroundSentinel map(long_map(path("map.json"), path("map.svg")), dir_);
  wait_for_work(map, std::chrono::milliseconds(1000));
  ASSERT_TRUE(map.send(SIGTERM));
  const RunResult r = map.wait();
  EXPECT_EQ(r.status, 143) << r.describe();
  EXPECT_NE(r.err.find("interrupted (SIGTERM)"), std::string::npos) << r.err;
  EXPECT_TRUE(files().empty()) << testing::PrintToString(files());
}

TEST_F(InterruptCli, RunTrialsWriteNothingAndExit130) {
  // 100,000 closed-loop trials: minutes on two cores.
  BackgroundSentinel trials({"run", "--trials", "100000", "--json", "--out", path("run.json")},
                            dir_);
  wait_for_work(trials, std::chrono::milliseconds(1000));
  ASSERT_TRUE(trials.send(SIGINT));
  const RunResult r = trials.wait();
  EXPECT_EQ(r.status, 130) << r.describe();
  EXPECT_TRUE(files().empty()) << testing::PrintToString(files());
}

/// The lines of a results file, each parsed; fails the test on a line that does not parse.
std::vector<nlohmann::json> parse_lines(const std::string& text) {
  std::vector<nlohmann::json> lines;
  std::size_t start = 0;
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1) {
    const std::string line = text.substr(start, end - start);
    EXPECT_TRUE(nlohmann::json::accept(line)) << "a torn line: " << line;
    if (nlohmann::json::accept(line)) lines.push_back(nlohmann::json::parse(line));
  }
  return lines;
}

// docs/maps.md "Resumable": "Running the same command again continues after the last
// complete line"; an interrupted run keeps only complete lines (docs/architecture.md).
TEST_F(InterruptCli, BatchKeepsCompleteLinesAndResumesToTheUninterruptedFile) {
  // 48 cases, half of them in the sanitizer pass (whose binary is several times slower):
  // enough for a signal to come after the first lines and well before the last.
  const std::string steps = SENTINEL_TEST_SCALE > 1 ? "4" : "8";
  const std::string spec = file("spec.yaml", R"(
vary:
  k: {from: 1.2, to: 1.8, steps: )" + steps + R"(}
  r: {from: 0.05, to: 0.3, steps: 6}
methods: [{plan: {nodes: 150, seed: 2}}]
)");
  const RunResult whole_run = run({"batch", spec, "--out", path("whole.jsonl"), "--threads", "2"});
  ASSERT_EQ(whole_run.status, 0) << whole_run.describe();
  const std::string whole = read_text(dir_ / "whole.jsonl");

  BackgroundSentinel batch({"batch", spec, "--out", path("part.jsonl"), "--threads", "1"}, dir_);
  ASSERT_TRUE(batch.started());
  // Once the header and a first chunk of cases are in (the file is appended to in place).
  ASSERT_TRUE(batch.wait_until([&] {
    const std::string text = read_text(dir_ / "part.jsonl");
    return std::count(text.begin(), text.end(), '\n') >= 2;
  })) << batch.err_so_far();
  ASSERT_TRUE(batch.send(SIGINT)) << "the batch ended before the signal";
  const RunResult r = batch.wait();
  EXPECT_EQ(r.status, 130) << r.describe();
  const std::string partial = read_text(dir_ / "part.jsonl");
  ASSERT_LT(partial.size(), whole.size()) << "the run had finished before the signal";
  ASSERT_FALSE(partial.empty());
  EXPECT_EQ(partial.back(), '\n') << "the last line is torn";
  const std::vector<nlohmann::json> lines = parse_lines(partial);
  ASSERT_GE(lines.size(), 2u);
  EXPECT_EQ(lines[0]["kind"], "batch");
  EXPECT_EQ(whole.compare(0, partial.size(), partial), 0)
      << "what was kept is not the start of the uninterrupted file";
  EXPECT_TRUE(temporaries().empty());

  const RunResult resumed = run({"batch", spec, "--out", path("part.jsonl"), "--threads", "2"});
  ASSERT_EQ(resumed.status, 0) << resumed.describe();
  EXPECT_NE(resumed.err.find("resuming"), std::string::npos) << resumed.err;
  EXPECT_EQ(read_text(dir_ / "part.jsonl"), whole);
}

}  // namespace
