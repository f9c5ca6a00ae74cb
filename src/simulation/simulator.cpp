// The game integrator of SPEC §2.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "sentinel/simulation.hpp"

namespace sentinel {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

double first_contact_time(const Vec2& rel, const Vec2& velocity, double radius, double tolerance,
                          double horizon) {
  // |rel + t v|² = radius²: a t² + 2 b t + c = 0, first root in the cancellation-free form.
  const double a = velocity.squaredNorm();
  if (a == 0.0) return kInf;
  const double b = rel.dot(velocity);
  if (b >= 0.0) return kInf;  // the distance only grows
  // Out of reach within the horizon: |rel| − radius − tolerance > |v|·horizon.
  const double reach = radius + tolerance + std::sqrt(a) * horizon;
  const double rel2 = rel.squaredNorm();
  if (rel2 > reach * reach) return kInf;
  const double c = rel2 - radius * radius;
  const double disc = b * b - a * c;
  if (disc >= 0.0 && c > 0.0) {
    const double t = c / (-b + std::sqrt(disc));
    return t <= horizon ? t : kInf;
  }
  // No crossing of the radius itself: a grazing approach within the tolerance still counts
  // (r = 0 capture is coincidence up to ε, SPEC §2).
  const double t_closest = std::min(-b / a, horizon);
  const double closest = (rel + t_closest * velocity).norm();
  return closest <= radius + tolerance ? t_closest : kInf;
}

void Simulator::intents(const GameState& state, std::vector<EvaderIntent>& out, int keep) const {
  out.resize(state.evaders.size());
  for (std::size_t i = 0; i < state.evaders.size(); ++i) {
    const EvaderState& ev = state.evaders[i];
    if (static_cast<int>(i) == keep && ev.status == EvaderStatus::free) continue;
    if (ev.status == EvaderStatus::free)
      out[i] = evader_intent(game_, state.pursuer, ev.position);
    else
      out[i] = {ev.position, false};
  }
}

double Simulator::step(GameState& state, const PursuerCommand& command,
                       std::span<const EvaderIntent> intents, double max_duration,
                       bool& command_completed) const {
  const Game& g = game_;
  const std::size_t n = state.evaders.size();
  double h = std::min({max_duration, command.max_duration, g.time_limit - state.time});
  h = std::max(h, 0.0);

  // Evader headings by the midpoint rule: each free evader's intent is re-evaluated at the
  // predicted mid-step state and held over the whole step, so every motion stays a straight
  // segment (exact event detection) while the error is O(dt²) instead of Euler's O(dt): at
  // the default 0.05 s capture distances are within ~1e-5 m of the converged ones.
  boost::container::small_vector<Vec2, 6> velocity(n, Vec2::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    if (state.evaders[i].status != EvaderStatus::free) continue;
    const Vec2 to_target = intents[i].target - state.evaders[i].position;
    const double distance = to_target.norm();
    if (distance <= g.epsilon) continue;
    velocity[i] = (g.evader_speed / distance) * to_target;
    h = std::min(h, distance / g.evader_speed);  // arrival at the target ends the step
  }
  const Vec2 pursuer_mid = state.pursuer + 0.5 * h * command.velocity;
  for (std::size_t i = 0; i < n; ++i) {
    if (velocity[i].isZero() || static_cast<int>(i) == command.chased_evader) continue;
    const Vec2 evader_mid = state.evaders[i].position + 0.5 * h * velocity[i];
    if ((evader_mid - pursuer_mid).norm() <= g.capture_radius) continue;
    const Vec2 to_target = evader_intent(g, pursuer_mid, evader_mid).target - evader_mid;
    const double distance = to_target.norm();
    if (distance > g.epsilon) velocity[i] = (g.evader_speed / distance) * to_target;
  }

  // The earliest capture or escape inside the step, exactly: all motion is straight.
  double tau = h;
  for (std::size_t i = 0; i < n; ++i) {
    if (state.evaders[i].status != EvaderStatus::free) continue;
    const Vec2& e = state.evaders[i].position;
    tau = std::min(tau, first_contact_time(e - state.pursuer, velocity[i] - command.velocity,
                                           g.capture_radius, g.epsilon, tau));
    tau = std::min(
        tau, first_contact_time(e - g.safe_center, velocity[i], g.safe_radius, g.epsilon, tau));
  }
  command_completed = tau >= command.max_duration;

  // Every player stays in X (SPEC §1): targets are in X, so only rounding could leave it.
  const auto inside = [&](const Vec2& x) {
    return Vec2(std::clamp(x.x(), 0.0, g.arena.width), std::clamp(x.y(), 0.0, g.arena.height));
  };
  if (command_completed && command.has_arrival)
    state.pursuer = command.arrival;
  else
    state.pursuer = inside(state.pursuer + tau * command.velocity);
  for (std::size_t i = 0; i < n; ++i)
    if (state.evaders[i].status == EvaderStatus::free)
      state.evaders[i].position = inside(state.evaders[i].position + tau * velocity[i]);
  state.time += tau;

  // Statuses at the step's end. A capture and an escape at the same instant count as a
  // capture (SPEC §2).
  const bool out_of_time = state.time >= g.time_limit;
  for (std::size_t i = 0; i < n; ++i) {
    EvaderState& ev = state.evaders[i];
    if (ev.status != EvaderStatus::free) continue;
    if ((ev.position - state.pursuer).norm() <= g.capture_radius + g.epsilon) {
      ev.status = EvaderStatus::captured;
      ev.event_time = state.time;
    } else if ((ev.position - g.safe_center).norm() <= g.safe_radius + g.epsilon || out_of_time) {
      ev.status = EvaderStatus::escaped;
      ev.event_time = state.time;
    }
  }
  return tau;
}

void Simulator::run(GameState& state, PursuerDriver& driver, const RunOptions& options) const {
  std::vector<EvaderIntent> current;
  if (options.trajectory && options.trajectory->t.empty()) options.trajectory->record(state);
  bool driving = true;
  // The evader pursued one-on-one keeps its x* (SPEC §3): its intent is computed when the
  // pursuit starts and held while it lasts, as pursuer and evader both head for that point.
  int held = -1;
  // Every step either reaches an event, a waypoint, a target, or lasts a full time step, so
  // the loop ends; the guard only turns a broken invariant into an assertion.
  for (std::size_t guard = 0; !state.over() && state.time < game_.time_limit; ++guard) {
    assert(guard < 100'000'000 && "simulation does not progress");
    intents(state, current, held);
    PursuerCommand command;
    if (driving) driving = driver.command(game_, state, current, command);
    if (!driving) {
      if (!options.until_game_over) return;
      command = PursuerCommand{};  // hold: only evaders that can no longer be caught remain
    }
    const double max_duration =
        options.fast_forward && command.straight_until_event ? kInf : game_.time_step;
    bool completed = false;
    step(state, command, current, max_duration, completed);
    if (driving) driver.advanced(state, completed);
    held = driving ? command.chased_evader : -1;
    if (options.trajectory) options.trajectory->record(state);
  }
}

void Trajectory::record(const GameState& state) {
  t.push_back(state.time);
  pursuer.push_back(state.pursuer);
  evaders.resize(state.evaders.size());
  for (std::size_t i = 0; i < state.evaders.size(); ++i)
    evaders[i].push_back(state.evaders[i].position);
}

}  // namespace sentinel
