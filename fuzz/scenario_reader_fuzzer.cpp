// Fuzz target: the scenario reader (YAML and JSON, one parser), and the closed-loop settings
// that a scenario file may carry. Whatever it accepts must be a valid scenario that writes
// and reads back to itself; whatever it refuses must be an InputError, never a crash.
#include <cstdint>

#include "fuzz/fuzz_support.hpp"
#include "sentinel/closed_loop.hpp"
#include "sentinel/error.hpp"
#include "sentinel/io.hpp"
#include "sentinel/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sentinel;
  const std::string text = fuzz::text_of(data, size);
  Scenario scenario;
  try {
    scenario = parse_scenario(text, "fuzz");
  } catch (const InputError&) {
    return 0;
  }
  try {
    validate(scenario);
  } catch (const InputError& e) {
    fuzz::fail(std::string("parse_scenario accepted a scenario validate() refuses: ") + e.what());
  }
  const nlohmann::json written = scenario_to_json(scenario);
  fuzz::require_finite(written, "scenario_to_json");
  Scenario again;
  try {
    again = parse_scenario(written.dump(), "written");
  } catch (const InputError& e) {
    fuzz::fail(std::string("a written scenario does not read back: ") + e.what());
  }
  if (scenario_to_json(again) != written) fuzz::fail("a written scenario reads back changed");
  try {
    (void)read_closed_loop_settings(text, "fuzz");
  } catch (const InputError&) {
  }
  return 0;
}
