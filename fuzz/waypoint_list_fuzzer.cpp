// Fuzz target: a plain waypoint list ([[x, y], ...]) as `simulate --waypoints` reads it,
// checked against the built-in arena and flown in the built-in game. A bad point is an
// InputError naming waypoints[k]; an accepted path replays to finite numbers.
#include <cstdint>

#include "cli/commands.hpp"
#include "fuzz/fuzz_support.hpp"
#include "sentinel/error.hpp"
#include "sentinel/flight.hpp"
#include "sentinel/io.hpp"
#include "sentinel/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sentinel;
  static const Scenario scenario = default_scenario();
  try {
    const cli::WaypointFile file = cli::parse_waypoint_text(fuzz::text_of(data, size), "fuzz");
    const std::vector<Vec2> waypoints =
        cli::checked_waypoints(file.points, scenario.arena, "waypoints");
    for (const Vec2& w : waypoints)
      if (!scenario.arena.contains(w, 0.0))
        fuzz::fail("checked_waypoints let a point outside the arena through");
    const Flight report = fly(scenario, PursuerPath(waypoints));
    fuzz::require_finite(report_to_json(scenario, report, "simulation"), "the replay");
  } catch (const InputError&) {
  }
  return 0;
}
