// Pursuer drivers: waypoints, time-sampled trajectories, and the one-by-one policy.
#include <algorithm>
#include <cassert>
#include <cmath>

#include "sentinel/error.hpp"
#include "sentinel/format.hpp"
#include "sentinel/simulation.hpp"

namespace sentinel {

bool WaypointDriver::command(const GameConstants& game, const GameState& state,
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
  out.leg = next_ + 1;
  return true;
}

void WaypointDriver::advanced(const GameState&, bool completed) {
  if (completed) ++next_;
}

TrajectoryDriver::TrajectoryDriver(const GameConstants& game, std::vector<double> times,
                                   std::vector<Vec2> positions, double start,
                                   const TrajectoryNames& names)
    : times_(std::move(times)), positions_(std::move(positions)), start_(start) {
  if (times_.size() != positions_.size() || times_.size() < 2)
    throw InputError(names.times,
                     std::to_string(times_.size() - names.skipped) + " times, " +
                         std::to_string(positions_.size() - names.skipped) + " positions",
                     "needs at least two samples, as many times as positions");
  const auto index = [&](std::size_t j) {
    std::string text = "[";  // piece by piece: GCC 12 warns falsely on "lit" + std::string
    text += std::to_string(j - names.skipped);
    text += ']';
    return text;
  };
  for (std::size_t j = 0; j + 1 < times_.size(); ++j) {
    const double dt = times_[j + 1] - times_[j];
    if (!(dt > 0.0) || !std::isfinite(dt))
      throw InputError(names.times + index(j + 1), format_number(times_[j + 1]),
                       "times must be finite and increase strictly");
    const std::string field = names.points + index(j + 1);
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

bool TrajectoryDriver::command(const GameConstants&, const GameState& state,
                               std::span<const EvaderIntent>, PursuerCommand& out) {
  const double t = state.time - start_;
  // A sample is reached too when the time left to it no longer moves the game's clock:
  // state.time − start rounds, and a remainder below the clock's resolution would be a step of
  // no length, taken again and again (found by the optimiser's replay of a stopped solve).
  const auto reached = [&](double sample) {
    return sample <= t || state.time + (sample - t) <= state.time;
  };
  std::size_t j = 0;
  while (j + 1 < times_.size() && reached(times_[j + 1])) ++j;
  if (j + 1 >= times_.size()) return false;
  const double span = times_[j + 1] - times_[j];
  out.velocity = (positions_[j + 1] - positions_[j]) / span;
  out.max_duration = times_[j + 1] - t;
  out.straight_until_event = false;
  out.leg = j + 1;
  return true;
}

PursuerCommand chase_command(const GameConstants& game, const GameState& state,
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
  out.leg = (std::uint64_t{1} << 32) + static_cast<std::uint64_t>(evader);
  return out;
}

std::optional<Vec2> chase_waypoint(const GameConstants& game, const GameState& state, int evader) {
  const EvaderState& target = state.evaders[evader];
  if (target.status != EvaderStatus::free || game.capture_radius <= 0.0) return std::nullopt;
  const OneOnOne& duel = game.one_on_one(static_cast<std::size_t>(evader));
  const EvaderIntent intent = evader_intent(duel, state.pursuer, target.position);
  if (intent.escaping) return std::nullopt;
  // Both head for x*, which stays put (docs/model.md §3): the evader arrives there after T_e (and
  // waits if x* is inside D, on an arena edge), the pursuer comes within r of it at the capture.
  const Vec2 p = state.pursuer, e = target.position, x = intent.target;
  const double to_x = (x - p).norm();
  if (!(to_x > 0.0)) return std::nullopt;
  const Vec2 u_p = (x - p) / to_x;
  const double t_e = (x - e).norm() / duel.evader_speed;
  const Vec2 v_e = t_e > 0.0 ? Vec2((x - e) / t_e) : Vec2::Zero();
  double t_c = first_contact_time(e - p, v_e - game.pursuer_speed * u_p, game.capture_radius,
                                  game.epsilon, t_e);
  if (!std::isfinite(t_c)) t_c = std::max((to_x - game.capture_radius) / game.pursuer_speed, t_e);
  const Vec2 c = e + std::min(t_c, t_e) * v_e;  // the capture point
  const Vec2 p_c = p + game.pursuer_speed * t_c * u_p;
  // Fly on past the capture until the pursuer is 2·depth inside r of the captured evader: a
  // replay that starts from a slightly different state still captures it (docs/model.md).
  const double inner = game.capture_radius - 2.0 * robust_capture_depth(game);
  if (inner <= 0.0) return std::nullopt;
  const Vec2 rel = p_c - c;
  const double b = rel.dot(u_p), cc = rel.squaredNorm() - inner * inner;
  const double disc = b * b - cc;
  if (disc < 0.0) return std::nullopt;         // the line never comes that close: no robust capture
  const double beyond = -b - std::sqrt(disc);  // both roots > 0 when approaching, < 0 if not
  if (beyond < 0.0 || game.pursuer_speed * t_c + beyond > to_x + game.epsilon) return std::nullopt;
  return Vec2(p_c + beyond * u_p);
}

bool PolicyDriver::command(const GameConstants& game, const GameState& state,
                           std::span<const EvaderIntent> intents, PursuerCommand& out) {
  while (next_ < order_.size()) {
    const int i = order_[next_];
    if (state.evaders[i].status == EvaderStatus::free && !intents[i].escaping) {
      if (chased_.empty() || chased_.back() != i) chased_.push_back(i);
      if (starts_.empty() || starts_.back().evader != i) starts_.push_back({state.time, i});
      out = chase_command(game, state, intents, i);
      return true;
    }
    ++next_;  // captured, escaped, or escaping: the next evader in the order
  }
  if (starts_.empty() || starts_.back().evader != -1) starts_.push_back({state.time, -1});
  return false;
}

}  // namespace sentinel
