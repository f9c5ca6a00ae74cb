// Fuzz target: a plain waypoint list ([[x, y], ...]) as `simulate --waypoints` reads it,
// checked against the built-in arena and flown in the built-in game. A bad point is an
// InputError naming waypoints[k]; an accepted path replays to finite numbers.
#include <cstdint>

#include "cli/commands.hpp"
#include "fuzz/fuzz_support.hpp"
#include "sentinel/error.hpp"
#include "sentinel/flight.hpp"
#include "sentinel/io.hpp"
#include "sentinel/result_json.hpp"
#include "sentinel/result_reader.hpp"
#include "sentinel/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sentinel;
  static const Scenario scenario = default_scenario();
  try {
    const std::string text = fuzz::text_of(data, size);
    const ResultDocument file = read_path_document(parse_json_text(text, "fuzz"), "fuzz");
    const std::vector<PursuerLeg> legs = legs_in_arena(file, scenario.arena, "");
    for (const PursuerLeg& leg : legs)
      for (const Vec2& w : leg.waypoints)
        if (!scenario.arena.contains(w, 0.0))
          fuzz::fail("legs_in_arena let a point outside the arena through");
    const Result replay = flown_result(scenario, "file", PursuerPath(legs));
    fuzz::require_finite(result_to_json(scenario, replay, "simulation"), "the replay");
  } catch (const InputError&) {
  }
  return 0;
}
