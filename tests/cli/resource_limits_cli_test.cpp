// Inputs that would take unbounded time or memory are refused up front, with one message
// naming the field and exit status 2 (docs/hardening.md "Resource limits"), and what the
// fuzz targets found stays fixed (fuzz/corpus/*/regression-*).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "run_sentinel.hpp"

namespace {

using namespace sentinel_cli_test;
namespace fs = std::filesystem;

class ResourceLimits : public ScratchTest {
 protected:
  /// A file of `bytes` bytes that takes no disk: a hole after one line of text.
  std::string sparse_file(const std::string& name, const std::string& text, std::uintmax_t bytes) {
    const std::string p = file(name, text);
    fs::resize_file(p, bytes);
    return p;
  }
  void expect_refused(const RunResult& r, const std::string& field, const std::string& rule) {
    EXPECT_EQ(r.status, 2) << r.describe();
    EXPECT_TRUE(r.out.empty()) << r.describe();
    EXPECT_NE(r.err.find(field), std::string::npos) << r.describe();
    EXPECT_NE(r.err.find(rule), std::string::npos) << r.describe();
    EXPECT_EQ(r.err.find("error:"), std::string::npos) << "bad input is not an internal error\n"
                                                       << r.describe();
  }
};

const std::string kScenario =
    "arena: {width: 5.0, height: 5.0}\n"
    "safe_house: {center: [5.0, 2.5], radius: 1.25}\n"
    "pursuer: {position: [3.5, 2.5], speed: 1.5, capture_radius: 0.0}\n"
    "evaders: {speed: 1.0, positions: [[0.0, 4.0], [0.0, 1.0]]}\n";

TEST_F(ResourceLimits, AScenarioFileOfAGigabyteIsRefusedBeforeItIsRead) {
  const std::string big = sparse_file("big.yaml", kScenario, std::uintmax_t{1} << 30);
  expect_refused(run({"check", big}), "scenario file", "is too large (1073741824 bytes)");
  // Just under the limit still parses (the hole reads as NULs, which YAML refuses by name).
  const std::string under = sparse_file("under.yaml", kScenario, (std::uintmax_t{16} << 20) - 1);
  const RunResult r = run({"check", under});
  EXPECT_EQ(r.status, 2) << r.describe();
  EXPECT_EQ(r.err.find("too large"), std::string::npos) << r.describe();
}

TEST_F(ResourceLimits, AWaypointFileLargerThanAResultCanBeIsRefused) {
  const std::string big = sparse_file("big.json", "[[3, 2.5]]", (std::uintmax_t{512} << 20) + 1);
  expect_refused(run({"simulate", "--waypoints", big}), "--waypoints",
                 "is too large (536870913 bytes): at most 512 MiB");
}

TEST_F(ResourceLimits, AGameOfMoreThanABillionStepsIsRefused) {
  expect_refused(run({"check", file("long.yaml", kScenario + "simulation: {time_step: 0.1, "
                                                             "time_limit: 1e12}\n")}),
                 "simulation.time_step = 0.1", "a game may take 1e+13 steps; at most 1e9");
  // At the limit it is a valid scenario, and the game still ends when the evaders do.
  const RunResult r = run({"value", file("ok.yaml", kScenario + "simulation: {time_step: 0.1, "
                                                                "time_limit: 1e8}\n")});
  EXPECT_EQ(r.status, 0) << r.describe();
  EXPECT_NE(r.out.find("value: 0 escapes"), std::string::npos) << r.describe();
}

TEST_F(ResourceLimits, AClosedLoopOfMoreThanTenMillionControlPeriodsIsRefused) {
  const std::string robots =
      "arena: {width: 5.0, height: 5.0}\n"
      "safe_house: {center: [5.0, 2.5], radius: 1.25}\n"
      "pursuer: {position: [3.5, 2.5], speed: 0.15, capture_radius: 0.5}\n"
      "evaders: {speed: 0.1, positions: [[0.0, 4.0], [0.0, 1.0]]}\n";
  expect_refused(
      run({"run", file("long.yaml", robots + "simulation: {time_limit: 1e6}\n"), "--nodes", "20"}),
      "simulation.time_limit = 1e+06", "is 5e+07 control periods");
  const RunResult r = run({"run", file("ok.yaml", robots + "simulation: {time_limit: 1e5}\n"),
                           "--nodes", "20", "--control-rate", "10"});
  EXPECT_EQ(r.status, 0) << r.describe();
}

// Found by the waypoint_list and result_reader fuzz targets: a number too large for a double
// ended the tool as an internal error (status 1) instead of naming the file.
TEST_F(ResourceLimits, ANumberTooLargeForADoubleIsBadJsonNamingTheFile) {
  const std::string wp = file("huge.json", "[[3, 2.5], [1e999, 2]]");
  expect_refused(run({"simulate", "--waypoints", wp}), "--waypoints " + wp,
                 "is not valid JSON: number overflow parsing '1e999'");
  const std::string plot_in = file("huge-result.json", "{\"kind\": \"plan\", \"x\": -1e400}");
  expect_refused(run({"plot", plot_in, "-o", path("out.svg")}), plot_in, "is not valid JSON");
  EXPECT_FALSE(fs::exists(path("out.svg")));
}

// Found by the Python module's tests: a document nested 10^5 deep overflowed the stack when
// it was written back or converted (a crash, in the tool as in the module).
TEST_F(ResourceLimits, AJsonDocumentNestedTooDeepIsRefusedNotACrash) {
  const std::string deep = file("deep.json", std::string(100000, '[') + std::string(100000, ']'));
  expect_refused(run({"simulate", "--waypoints", deep}), "--waypoints " + deep,
                 "nested more than 256 levels deep");
  expect_refused(run({"plot", deep, "-o", path("out.svg")}), deep, "nested more than 256");
  // Sentinel's own documents nest far less: a 256-deep list is still read (and refused as
  // what it is, not as too deep).
  const RunResult r = run(
      {"simulate", "--waypoints", file("ok.json", std::string(256, '[') + std::string(256, ']'))});
  EXPECT_EQ(r.status, 2) << r.describe();
  EXPECT_EQ(r.err.find("levels deep"), std::string::npos) << r.describe();
}

}  // namespace
