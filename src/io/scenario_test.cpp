#include <gtest/gtest.h>

#include "sentinel/error.hpp"
#include "sentinel/io.hpp"
#include "sentinel/scenario.hpp"

namespace sentinel {
namespace {

TEST(Scenario, DefaultIsValidAndThesisLike) {
  const Scenario sc = default_scenario();
  EXPECT_TRUE(validate(sc).empty());
  EXPECT_EQ(sc.evader_count(), 2u);
  EXPECT_DOUBLE_EQ(sc.speed_ratio(), 1.5);
}

TEST(Scenario, SafeHouseDefaultsToHalfDiskOnRightEdge) {
  const Scenario sc = parse_scenario(R"(
arena: {width: 8.0, height: 4.0}
pursuer: {position: [3.5, 2.5], speed: 1.5}
evaders: {speed: 1.0, positions: [[0.0, 3.0]]}
)");
  EXPECT_DOUBLE_EQ(sc.safe_house.center.x(), 8.0);
  EXPECT_DOUBLE_EQ(sc.safe_house.center.y(), 2.0);
  EXPECT_DOUBLE_EQ(sc.safe_house.radius, 2.0);
  EXPECT_DOUBLE_EQ(sc.pursuer.capture_radius, 0.0);
}

TEST(Scenario, JsonAndYamlReadTheSame) {
  const Scenario a = parse_scenario(scenario_to_json(default_scenario()).dump());
  const Scenario b = default_scenario();
  EXPECT_EQ(scenario_to_json(a), scenario_to_json(b));
}

TEST(Scenario, EvaderOffEntryBoundaryIsAWarning) {
  Scenario sc = default_scenario();
  sc.evaders.positions[0] = {2.0, 2.0};
  const auto warnings = validate(sc);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("evaders.positions[0]"), std::string::npos);
}

TEST(Scenario, ErrorNamesFieldValueAndRule) {
  Scenario sc = default_scenario();
  sc.pursuer.speed = 0.5;
  try {
    validate(sc);
    FAIL() << "k < 1 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "pursuer.speed / evaders.speed");
    EXPECT_EQ(e.value(), "0.5");
    EXPECT_NE(std::string(e.what()).find(">= 1"), std::string::npos);
  }
}

}  // namespace
}  // namespace sentinel
