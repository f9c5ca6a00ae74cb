// Documents of the previous format (sentinel/1, written by the build before the format changed:
// tests/fixtures/sentinel-1) are still read, whole: docs/json.md "What changed in sentinel/2".
// Flown again by this build, their paths give the values they report.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "sentinel/flight.hpp"
#include "sentinel/json_reader.hpp"
#include "sentinel/planner.hpp"
#include "sentinel/result_json.hpp"
#include "sentinel/result_reader.hpp"

namespace sentinel {
namespace {

nlohmann::json fixture(const char* name) {
  std::ifstream in(std::string(SENTINEL_SOURCE_DIR) + "/tests/fixtures/sentinel-1/" + name);
  std::ostringstream text;
  text << in.rdbuf();
  return parse_json_text(text.str(), name);
}

TEST(PreviousFormat, APlanWithItsTreeAndSnapshotsIsReadWhole) {
  const nlohmann::json document = fixture("plan.json");
  ASSERT_EQ(document["format"], kJsonFormatPrevious);
  const PlanRecord read =
      read_plan_record(JsonField::root(document, "plan.json", "the test"),
                       {.result = {.scenario = true, .flight = true, .path = true},
                        .progress = true,
                        .tree = true,
                        .snapshots = true});
  const Result& result = read.document.result;
  EXPECT_EQ(result.method, "tree");
  EXPECT_EQ(result.value().distance, document["value"]["distance"].get<double>());
  EXPECT_EQ(result.order(), document["order"].get<std::vector<int>>());
  // sentinel/1 wrote the termination in words; the reader recovers its code.
  ASSERT_TRUE(read.document.stats);
  EXPECT_EQ(read.document.stats->termination, Termination::node_limit);
  EXPECT_EQ(read.document.stats->message, document["stats"]["termination"].get<std::string>());
  ASSERT_TRUE(read.tree);
  EXPECT_EQ(read.tree->nodes.size(), document["tree"]["nodes"].size());
  ASSERT_EQ(read.snapshots.size(), 1u);
  ASSERT_TRUE(read.snapshots[0].tree);
  EXPECT_EQ(read.snapshots[0].tree->nodes.size(), 20u);

  // Flown again by this build, its path gives the value it reports.
  const Flight again = fly(*read.document.scenario, result.path());
  EXPECT_EQ(again.value.escapes, result.value().escapes);
  EXPECT_EQ(again.value.distance, result.value().distance);
}

TEST(PreviousFormat, AValueDocumentIsReadAndItsFlightIsTodays) {
  const nlohmann::json document = fixture("value.json");
  const ResultDocument read = read_result(JsonField::root(document, "value.json", "the test"),
                                          {.scenario = true, .flight = true});
  EXPECT_EQ(read.kind, "value");
  EXPECT_EQ(read.result.method, "");  // sentinel/1 named no method for a value
  const Flight today =
      fly(*read.scenario, PursuerPath(std::vector<PursuerLeg>{}, read.result.order()));
  EXPECT_EQ(today.value.distance, read.result.value().distance);
  ASSERT_EQ(today.captures.size(), read.result.flight.captures.size());
  for (std::size_t k = 0; k < today.captures.size(); ++k) {
    EXPECT_EQ(today.captures[k].evader, read.result.flight.captures[k].evader);
    EXPECT_EQ(today.captures[k].time, read.result.flight.captures[k].time);
  }
}

}  // namespace
}  // namespace sentinel
