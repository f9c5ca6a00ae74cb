// Pursuer drivers: waypoints, time-sampled trajectories, and the one-by-one policy.
#include <cassert>
#include <cmath>

#include "sentinel/error.hpp"
#include "sentinel/format.hpp"
#include "sentinel/simulation.hpp"

namespace sentinel {

bool WaypointDriver::command(const Game& game, const GameState& state,
                             std::span<const EvaderIntent>, PursuerCommand& out) {
  // Waypoints already reached (zero-length legs) are passed over.
  while (next_ < waypoints_.size() && (waypoints_[next_] - state.pursuer).norm() <= game.epsilon)
    ++next_;
  if (next_ >= waypoints_.size()) return false;
  const Vec2 leg = waypoints_[next_] - state.pursuer;
  const double length = leg.norm();
  out.velocity = (game.pursuer_speed / length) * leg;
  out.max_duration = length / game.pursuer_speed;
  out.straight_until_event = false;
  out.has_arrival = true;
  out.arrival = waypoints_[next_];
  return true;
}

void WaypointDriver::advanced(const GameState&, bool completed) {
  if (completed) ++next_;
}

TrajectoryDriver::TrajectoryDriver(const Game& game, std::vector<double> times,
                                   std::vector<Vec2> positions)
    : times_(std::move(times)), positions_(std::move(positions)) {
  if (times_.size() != positions_.size() || times_.size() < 2)
    throw InputError("trajectory",
                     std::to_string(times_.size()) + " times, " +
                         std::to_string(positions_.size()) + " positions",
                     "needs at least two samples, as many times as positions");
  for (std::size_t j = 0; j + 1 < times_.size(); ++j) {
    const double dt = times_[j + 1] - times_[j];
    if (!(dt > 0.0) || !std::isfinite(dt))
      throw InputError("trajectory.t[" + std::to_string(j + 1) + "]", format_number(times_[j + 1]),
                       "times must be finite and increase strictly");
    const std::string field = "trajectory.pursuer[" + std::to_string(j + 1) + "]";
    for (const Vec2& x : {positions_[j], positions_[j + 1]})
      if (!std::isfinite(x.x()) || !std::isfinite(x.y()) || !game.arena.contains(x, game.epsilon))
        throw InputError(field, format_point(x), "must be a finite point inside the arena");
    const double speed = (positions_[j + 1] - positions_[j]).norm() / dt;
    if (!(speed <= game.pursuer_speed * (1.0 + 1e-9)))
      throw InputError(field, format_point(positions_[j + 1]),
                       "implies speed " + format_number(speed) +
                           " m/s, above vP = " + format_number(game.pursuer_speed));
  }
}

bool TrajectoryDriver::command(const Game&, const GameState& state, std::span<const EvaderIntent>,
                               PursuerCommand& out) {
  const double t = state.time;
  std::size_t j = 0;
  while (j + 1 < times_.size() && times_[j + 1] <= t) ++j;
  if (j + 1 >= times_.size()) return false;
  const double span = times_[j + 1] - times_[j];
  out.velocity = (positions_[j + 1] - positions_[j]) / span;
  out.max_duration = times_[j + 1] - t;
  out.straight_until_event = false;
  return true;
}

PursuerCommand chase_command(const Game& game, const GameState& state,
                             std::span<const EvaderIntent> intents, int evader) {
  PursuerCommand out;
  const Vec2 to_target = intents[evader].target - state.pursuer;
  const double length = to_target.norm();
  assert(length > 0.0);
  out.velocity = (game.pursuer_speed / length) * to_target;
  // Ends no later than the pursuer reaching x*; the evader's capture comes first (or with it).
  out.max_duration = length / game.pursuer_speed;
  out.straight_until_event = state.free_count() == 1;
  out.chased_evader = evader;
  return out;
}

bool PolicyDriver::command(const Game& game, const GameState& state,
                           std::span<const EvaderIntent> intents, PursuerCommand& out) {
  while (next_ < order_.size()) {
    const int i = order_[next_];
    if (state.evaders[i].status == EvaderStatus::free && !intents[i].escaping) {
      if (chased_.empty() || chased_.back() != i) chased_.push_back(i);
      out = chase_command(game, state, intents, i);
      return true;
    }
    ++next_;  // captured, escaped, or escaping: the next evader in the order
  }
  return false;
}

}  // namespace sentinel
