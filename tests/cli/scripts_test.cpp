// The project's scripts run from a clone with their defaults (README "Development"): the
// benchmark suite finds its scenarios where the repository keeps them (bench/scenarios; the
// folder was renamed once and the default had gone stale).
#include <gtest/gtest.h>

#include <string>

#include "run_sentinel.hpp"

namespace {

using namespace sentinel_cli_test;

class ScriptsCli : public ScratchTest {};

TEST_F(ScriptsCli, TheBenchmarkSuiteRunsOnItsDefaultScenarios) {
  const RunResult r = run_program(std::string(SENTINEL_SOURCE_DIR) + "/scripts/benchmark-suite",
                                  {"--sentinel", SENTINEL_BINARY, "--filter", "e02_k1.0_r0.0",
                                   "--nodes", "30", "--no-time-budget", "--out", path("table.md")},
                                  dir_);
  ASSERT_EQ(r.status, 0) << r.describe();
  const std::string table = read_text(dir_ / "table.md");
  EXPECT_NE(table.find("e02_k1.0_r0.0_thesis"), std::string::npos) << table;
  EXPECT_NE(table.find("<!-- suite:begin -->"), std::string::npos) << table;
}

}  // namespace
