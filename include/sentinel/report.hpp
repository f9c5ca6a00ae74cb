// A replayable account of one game: the pursuer flies waypoints, then the one-by-one policy.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "sentinel/simulation.hpp"
#include "sentinel/value.hpp"

namespace sentinel {

struct GameReport {
  Outcome value;  ///< of the finished game (docs/model.md §2 ranking)
  /// Every evader once: those out of the game when the policy starts, by event time, then
  /// the policy's order.
  std::vector<int> order;
  std::vector<CaptureEvent> captures;
  std::vector<int> escapes;
  Trajectory trajectory;  ///< every player at every simulation step
  GameState final_state;
  /// Whether the policy's order is proven the best one for the state where the policy starts
  /// (ValueResult::exact of the V that chose it); empty when the caller gave the order.
  std::optional<bool> exact;
};

/// Plays the game (docs/model.md §2, §4): the pursuer flies `waypoints` at full speed, then
/// captures the evaders one by one in `order` (a permutation of all evader indices; evaders no
/// longer free at their turn are skipped), or in the best order V finds when `order` is empty.
/// Throws InputError when `order` is not a permutation of 0..n-1.
GameReport play(const Scenario& scenario, const std::vector<Vec2>& waypoints,
                const std::vector<int>& order = {});

/// Checks that `order` lists every evader index exactly once; `field` names it in messages.
void validate_order(const std::vector<int>& order, std::size_t evader_count,
                    const std::string& field);

/// {"escapes": n, "distance": JP or null when no evader is captured}
nlohmann::json outcome_to_json(const Outcome& outcome);
/// value, order, captures, escapes, trajectory and the scenario itself (for replay).
nlohmann::json report_to_json(const Scenario& scenario, const GameReport& report);

}  // namespace sentinel
