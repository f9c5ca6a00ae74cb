#include <algorithm>
#include <cassert>

#include "sentinel/game_state.hpp"

namespace sentinel {

GameState GameState::initial(const Scenario& scenario, const Game& game) {
  GameState state;
  state.pursuer = scenario.pursuer.position;
  for (const Vec2& e : scenario.evaders.positions) {
    EvaderState ev{e, EvaderStatus::free, 0.0};
    if ((e - state.pursuer).norm() <= game.capture_radius + game.epsilon)
      ev.status = EvaderStatus::captured;
    state.evaders.push_back(ev);
  }
  return state;
}

Continuation continuation(const Scenario& scenario, const GameState& state) {
  assert(state.free_count() > 0 && state.time < scenario.simulation.time_limit);
  Continuation out;
  out.scenario = scenario;
  out.scenario.pursuer.position = state.pursuer;
  out.scenario.evaders.positions.clear();
  for (std::size_t i = 0; i < state.evaders.size(); ++i) {
    if (state.evaders[i].status != EvaderStatus::free) continue;
    out.scenario.evaders.positions.push_back(state.evaders[i].position);
    out.evaders.push_back(static_cast<int>(i));
  }
  out.scenario.simulation.time_limit = scenario.simulation.time_limit - state.time;
  return out;
}

std::size_t GameState::free_count() const {
  return std::count_if(evaders.begin(), evaders.end(),
                       [](const EvaderState& e) { return e.status == EvaderStatus::free; });
}

std::uint64_t GameState::captured_mask() const {
  std::uint64_t mask = 0;
  for (std::size_t i = 0; i < evaders.size(); ++i)
    if (evaders[i].status == EvaderStatus::captured) mask |= std::uint64_t{1} << i;
  return mask;
}

std::uint64_t GameState::escaped_mask() const {
  std::uint64_t mask = 0;
  for (std::size_t i = 0; i < evaders.size(); ++i)
    if (evaders[i].status == EvaderStatus::escaped) mask |= std::uint64_t{1} << i;
  return mask;
}

Outcome outcome_of(const Game& game, const GameState& state, int doomed_free) {
  Outcome outcome;
  outcome.escapes = doomed_free;
  for (const EvaderState& ev : state.evaders) {
    if (ev.status == EvaderStatus::escaped) ++outcome.escapes;
    if (ev.status == EvaderStatus::captured)
      outcome.distance = std::min(outcome.distance, game.capture_distance(ev.position));
  }
  return outcome;
}

std::vector<CaptureEvent> captures_of(const Game& game, const GameState& state) {
  std::vector<CaptureEvent> out;
  for (std::size_t i = 0; i < state.evaders.size(); ++i) {
    const EvaderState& ev = state.evaders[i];
    if (ev.status == EvaderStatus::captured)
      out.push_back({static_cast<int>(i), ev.event_time, ev.position,
                     game.capture_distance(ev.position), ev.knife_edge});
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const CaptureEvent& a, const CaptureEvent& b) { return a.time < b.time; });
  return out;
}

std::vector<int> evaders_out_of_game(const GameState& state) {
  std::vector<int> out;
  for (std::size_t i = 0; i < state.evaders.size(); ++i)
    if (state.evaders[i].status != EvaderStatus::free) out.push_back(static_cast<int>(i));
  std::stable_sort(out.begin(), out.end(), [&](int a, int b) {
    return state.evaders[a].event_time < state.evaders[b].event_time;
  });
  return out;
}

std::vector<int> escapes_of(const GameState& state) {
  std::vector<int> out = evaders_out_of_game(state);
  std::erase_if(out, [&](int i) { return state.evaders[i].status != EvaderStatus::escaped; });
  return out;
}

}  // namespace sentinel
