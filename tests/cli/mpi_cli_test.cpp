// `mpirun -np N sentinel batch|map`: the same files as one process writes, for any rank count;
// a resumed sweep under MPI; and a failure on any process ends the job with one message, the
// status and nothing written, never a hang. Run when CMake found MPI (scripts/install-deps
// installs Open MPI, so the README's test command always runs them).
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdlib>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_sentinel.hpp"

namespace {

using namespace sentinel_cli_test;

const char* kMpiSpec = R"(
vary:
  k: {from: 1.1, to: 1.9, steps: 5}
  r: {from: 0, to: 0.3, steps: 4}
methods: [value, {plan: {nodes: 80, seed: 5}}]
)";

class MpiCli : public ScratchTest {
 protected:
  void SetUp() override {
    if (std::string(SENTINEL_MPIEXEC).empty()) GTEST_SKIP() << "built without MPI";
    // The sanitizers cannot check Open MPI's processes for leaks (below), and the batch and map
    // code these jobs run is checked on one process by the other tests; the mpirun jobs were
    // a minute of the sanitizer pass on 2 cores. The Release pass runs them.
    if (SENTINEL_TEST_SCALE > 1) GTEST_SKIP() << "run by the Release pass";
    ScratchTest::SetUp();
    // Open MPI refuses to start as root (CI containers) unless told, and by default refuses
    // more ranks than cores.
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
    setenv("OMPI_MCA_rmaps_base_oversubscribe", "1", 1);
    // Under the sanitizer pass: Open MPI keeps what MPI_Init allocates until exit, in modules
    // it has dlopen()ed and closed again, so LeakSanitizer can neither name nor suppress
    // them. Leaks are still checked on every other test, which run the same batch and map
    // code on one process.
    if (const char* asan = std::getenv("ASAN_OPTIONS"))
      setenv("ASAN_OPTIONS", (std::string(asan) + ":detect_leaks=0").c_str(), 1);
  }
  RunResult mpirun(int ranks, const std::vector<std::string>& args) {
    std::vector<std::string> all{"-np", std::to_string(ranks), SENTINEL_BINARY};
    all.insert(all.end(), args.begin(), args.end());
    return run_program(SENTINEL_MPIEXEC, all, dir_);
  }
  static std::size_t count_of(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = 0; (at = text.find(what, at)) != std::string::npos; at += what.size())
      ++n;
    return n;
  }
};

TEST_F(MpiCli, OneAndTwoRanksWriteTheSameResultsAsOneProcess) {
  const std::string spec = file("spec.yaml", kMpiSpec);
  const RunResult plain = run({"batch", spec, "--out", path("plain.jsonl"), "--threads", "2"});
  ASSERT_EQ(plain.status, 0) << plain.describe();
  const std::string whole = read_text(dir_ / "plain.jsonl");
  for (int ranks : {1, 2}) {
    const std::string out = path("ranks" + std::to_string(ranks) + ".jsonl");
    const RunResult r = mpirun(ranks, {"batch", spec, "--out", out, "--threads", "1"});
    ASSERT_EQ(r.status, 0) << r.describe();
    EXPECT_EQ(read_text(out), whole) << ranks << " ranks";
    // The summary is printed once, by the root, with each process's share.
    EXPECT_EQ(count_of(r.out, "batch: 40 cases"), 1u) << r.out;
    if (ranks == 2) {
      EXPECT_NE(r.out.find("cases per process:"), std::string::npos) << r.out;
    }
  }
}

TEST_F(MpiCli, TwoRanksResumeAnInterruptedSweep) {
  const std::string spec = file("spec.yaml", kMpiSpec);
  ASSERT_EQ(run({"batch", spec, "--out", path("whole.jsonl")}).status, 0);
  const std::string whole = read_text(dir_ / "whole.jsonl");
  // The header and 21 cases, then a torn line: what a killed run leaves.
  std::size_t end = 0;
  for (int line = 0; line < 22; ++line) end = whole.find('\n', end) + 1;
  write_text(dir_ / "part.jsonl", whole.substr(0, end) + whole.substr(end, 30));
  const RunResult r = mpirun(2, {"batch", spec, "--out", path("part.jsonl")});
  ASSERT_EQ(r.status, 0) << r.describe();
  EXPECT_NE(r.err.find("resuming"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(dir_ / "part.jsonl"), whole);
}

TEST_F(MpiCli, OneAndTwoRanksDrawTheSameMap) {
  const std::string scenario = file("three.yaml", kThreeEvaders);
  // A smaller grid under the sanitizers (tests/CMakeLists.txt), still two chunks of 16 cells:
  // work for both ranks.
  const std::string grid = SENTINEL_TEST_SCALE == 1 ? "7x5" : "5x4";
  const std::vector<std::string> map{"map",  scenario,  "--grid", grid,     "--method",
                                     "plan", "--nodes", "40",     "--seed", "2"};
  std::vector<std::string> args = map;
  args.insert(args.end(), {"--out", path("plain.json")});
  ASSERT_EQ(run(args).status, 0);
  args = map;
  args.insert(args.end(), {"--out", path("plain.csv")});
  ASSERT_EQ(run(args).status, 0);
  nlohmann::json whole = nlohmann::json::parse(read_text(dir_ / "plain.json"));
  whole["map"].erase("seconds");  // the one field that is the machine's, not the map's
  for (int ranks : {1, 2}) {
    for (const char* format : {"json", "csv"}) {
      const std::string out = path("ranks" + std::to_string(ranks) + "." + format);
      args = map;
      args.insert(args.end(), {"--out", out, "--threads", "1"});
      const RunResult r = mpirun(ranks, args);
      ASSERT_EQ(r.status, 0) << r.describe();
      if (std::string(format) == "csv") {
        EXPECT_EQ(read_text(out), read_text(dir_ / "plain.csv")) << ranks << " ranks";
      } else {
        nlohmann::json j = nlohmann::json::parse(read_text(out));
        j["map"].erase("seconds");
        EXPECT_EQ(j, whole) << ranks << " ranks";
      }
    }
  }
}

TEST_F(MpiCli, AFailureOnAnyProcessEndsTheJobWithOneMessageAndNothingWritten) {
  // Every process meets a bad spec; the root reports it once.
  const std::string bad = file("bad.yaml", "vary: {q: {from: 1, to: 2, steps: 3}}\n");
  RunResult r = mpirun(2, {"batch", bad, "--out", path("out.jsonl")});
  EXPECT_EQ(r.status, 2) << r.describe();
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(count_of(r.err, "vary.q"), 1u) << r.err;
  // Only the root can tell that its output is a directory: the others must not wait forever.
  fs::create_directory(dir_ / "a-directory");
  const std::string spec = file("spec.yaml", kMpiSpec);
  r = mpirun(2, {"batch", spec, "--out", path("a-directory")});
  EXPECT_EQ(r.status, 2) << r.describe();
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(count_of(r.err, "is a directory"), 1u) << r.err;
  r = mpirun(2, {"map", "--grid", "5", "--figure", path("map.gif")});
  EXPECT_EQ(r.status, 2) << r.describe();
  EXPECT_EQ(count_of(r.err, "--figure"), 1u) << r.err;
  // A command that is not spread over processes would run once per process.
  r = mpirun(2, {"plan", "--nodes", "10", "--out", path("plan.json")});
  EXPECT_EQ(r.status, 2) << r.describe();
  EXPECT_EQ(count_of(r.err, "command = plan"), 1u) << r.err;
  EXPECT_EQ(files(), (std::vector<std::string>{"a-directory", "bad.yaml", "spec.yaml"}));
}

}  // namespace
