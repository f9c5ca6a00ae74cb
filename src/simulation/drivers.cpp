// Pursuer drivers: waypoints, time-sampled trajectories, and the one-by-one policy.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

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

bool PosePathDriver::command(const GameConstants& game, const GameState& state,
                             std::span<const EvaderIntent>, PursuerCommand& out) {
  assert(game.turn_radius > 0.0);
  // The time left on the segment, or nothing once it no longer moves the game's clock (a
  // remainder below its resolution would be a step of no length, again and again).
  const auto left = [&] {
    const double remaining = segment_end_time_ - state.time;
    return state.time + remaining > state.time ? remaining : 0.0;
  };
  while (!planned_ || left() <= 0.0) {
    if (planned_) {  // the segment is done: the next one, or the next pose
      planned_ = ++segment_ < 3;
      if (!planned_) ++next_;
    }
    if (!planned_) {
      if (next_ >= poses_.size()) return false;
      // From where the pursuer is: the pose it reached exactly, or the leg's start.
      path_start_ = {state.pursuer, state.pursuer_heading};
      path_ = shortest_dubins_path(path_start_, poses_[next_], game.turn_radius);
      segment_ = 0;
      planned_ = true;
    }
    // Segments of no length (a word that needs only one or two) are passed over.
    if (path_.lengths[segment_] <= game.epsilon) {
      segment_end_time_ = state.time;
      continue;
    }
    double before = 0.0;
    for (int k = 0; k < segment_; ++k) before += path_.lengths[k];
    const double length = path_.lengths[segment_];
    const bool last = segment_ == 2 || path_.lengths[segment_ + 1] + path_.lengths[2] <= 0.0;
    segment_end_ = last ? Pose{poses_[next_].position, wrap_angle(poses_[next_].heading)}
                        : pose_along(path_start_, path_, before + length);
    segment_end_time_ = state.time + length / game.pursuer_speed;
  }
  const Turn turn = turns_of(path_.word)[segment_];
  out = PursuerCommand{};
  // From the state (the segment may be under way): along its heading, at the segment's turn.
  out.velocity =
      game.pursuer_speed * Vec2(std::cos(state.pursuer_heading), std::sin(state.pursuer_heading));
  const double omega = game.pursuer_speed / game.turn_radius;
  out.turn_rate = turn == Turn::left ? omega : turn == Turn::right ? -omega : 0.0;
  out.max_duration = left();
  out.has_arrival = true;
  out.arrival = segment_end_.position;
  out.arrival_heading = segment_end_.heading;
  out.leg = (std::uint64_t{4} << 32) + 3 * static_cast<std::uint64_t>(next_) +
            static_cast<std::uint64_t>(segment_);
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
      if (!chase_ || chase_->evader() != i) chase_.emplace(i);
      out = chase_->command(game, state, intents);
      return true;
    }
    ++next_;  // captured, escaped, or escaping: the next evader in the order
  }
  if (starts_.empty() || starts_.back().evader != -1) starts_.push_back({state.time, -1});
  return false;
}

void OneOnOneChase::advanced(bool command_completed) {
  if (!command_completed) return;
  if (phase_ == Phase::clear)
    phase_ = Phase::face;
  else if (phase_ == Phase::face)
    phase_ = Phase::faced;
}

void PolicyDriver::advanced(const GameState&, bool completed) {
  if (chase_) chase_->advanced(completed);
}

PursuerCommand OneOnOneChase::command(const GameConstants& game, const GameState& state,
                                      std::span<const EvaderIntent> intents) {
  const double rho = game.turn_radius;
  if (rho <= 0.0) return chase_command(game, state, intents, evader_);
  // docs/model.md §7, "The chase": the shortest bounded-curvature path to x* with the arrival
  // heading free (Bui et al. 1994) is a turn towards x* then a line (CS), or, for x* inside
  // the turning circle on its side, a turn away and back (CC); re-aimed as x* moves.
  const Vec2 p = state.pursuer, target = intents[evader_].target, to_target = target - p;
  const Vec2 ahead(std::cos(state.pursuer_heading), std::sin(state.pursuer_heading));
  const double bearing = std::atan2(cross(ahead, to_target), ahead.dot(to_target));
  const double clearance = kClearance * rho;
  // Facing x* (or at it): both head for x*, which then stays put (docs/model.md §3), and the
  // pursuit is the point pursuer's straight line.
  if (to_target.norm() <= game.epsilon ||
      (phase_ != Phase::clear && std::abs(bearing) <= kFacing)) {
    phase_ = Phase::straight;
    return chase_command(game, state, intents, evader_);
  }
  const double side = bearing >= 0.0 ? 1.0 : -1.0;  // x*'s side: +1 left
  const Vec2 centre = p + side * rho * Vec2(-ahead.y(), ahead.x());
  const double depth = rho - (target - centre).norm();  // > 0: x* inside that circle
  // The margin μ is a hysteresis: a moving x* that sits on the turning circle would otherwise
  // ask for slivers of the two turns in turn, for ever (found on a running evader's x*).
  switch (phase_) {
    case Phase::start:
    case Phase::faced:     // (a turn that ended short of facing: at x*'s depth, or a whole circle)
    case Phase::straight:  // (x* moved off dead ahead: decide afresh)
      phase_ = depth > 0.0 ? Phase::clear : Phase::face;
      break;
    case Phase::face:
      if (depth > clearance) phase_ = Phase::clear;
      break;
    case Phase::clear:
      if (depth <= -clearance) phase_ = Phase::face;
      break;
  }
  PursuerCommand out;
  out.velocity = game.pursuer_speed * ahead;
  out.turn_target = evader_;
  out.clearance = clearance;
  const double omega = game.pursuer_speed / rho;
  if (phase_ == Phase::face) {
    out.turn_rate = side * omega;
    out.turn_end = PursuerCommand::TurnEnd::facing;
    // (At most a whole circle before the chase looks again: x* may have moved inside it.)
    out.max_duration = 2.0 * std::numbers::pi / omega;
    out.leg = (std::uint64_t{2} << 32) + static_cast<std::uint64_t>(evader_);
  } else {
    out.turn_rate = -side * omega;
    out.turn_end = PursuerCommand::TurnEnd::clear;
    out.max_duration = std::numbers::pi / omega;
    out.leg = (std::uint64_t{3} << 32) + static_cast<std::uint64_t>(evader_);
  }
  return out;
}

}  // namespace sentinel
