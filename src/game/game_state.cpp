#include <algorithm>
#include <bit>
#include <cassert>

#include "sentinel/game_state.hpp"

namespace sentinel {

GameState GameState::initial(const Scenario& scenario, const GameConstants& game) {
  GameState state;
  state.pursuer = scenario.pursuer.position;
  state.pursuer_heading = wrap_angle(scenario.pursuer.heading.value_or(0.0));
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
  if (scenario.pursuer.is_vehicle()) out.scenario.pursuer.heading = state.pursuer_heading;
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

EvaderSet GameState::captured_set() const {
  EvaderSet set;
  for (std::size_t i = 0; i < evaders.size(); ++i)
    if (evaders[i].status == EvaderStatus::captured) set.insert(i);
  return set;
}

EvaderSet GameState::escaped_set() const {
  EvaderSet set;
  for (std::size_t i = 0; i < evaders.size(); ++i)
    if (evaders[i].status == EvaderStatus::escaped) set.insert(i);
  return set;
}

std::size_t EvaderSet::size() const {
  std::size_t count = 0;
  for (std::uint64_t w : words_) count += static_cast<std::size_t>(std::popcount(w));
  return count;
}

std::vector<int> EvaderSet::indices() const {
  std::vector<int> out;
  for (std::size_t w = 0; w < words_.size(); ++w)
    for (std::uint64_t bits = words_[w]; bits != 0; bits &= bits - 1)
      out.push_back(static_cast<int>(64 * w + static_cast<std::size_t>(std::countr_zero(bits))));
  return out;
}

std::size_t EvaderSet::Hash::operator()(const EvaderSet& set) const {
  std::uint64_t h = 0x9E3779B97F4A7C15ULL;
  for (std::uint64_t w : set.words_) h = (h ^ w) * 0xBF58476D1CE4E5B9ULL, h ^= h >> 31;
  return static_cast<std::size_t>(h);
}

Outcome outcome_of(const GameConstants& game, const GameState& state, int doomed_free) {
  Outcome outcome;
  outcome.escapes = doomed_free;
  for (const EvaderState& ev : state.evaders) {
    if (ev.status == EvaderStatus::escaped) ++outcome.escapes;
    if (ev.status == EvaderStatus::captured)
      outcome.distance = std::min(outcome.distance, game.capture_distance(ev.position));
  }
  return outcome;
}

std::vector<CaptureEvent> captures_of(const GameConstants& game, const GameState& state) {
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

const char* escape_reason_name(EscapeReason reason) {
  return reason == EscapeReason::safe_house ? "safe_house" : "time_limit";
}

std::vector<EscapeEvent> escape_events_of(const GameConstants& game, const GameState& state) {
  std::vector<EscapeEvent> out;
  // The simulator stops an escaping evader on the safe circle (to within its event tolerance);
  // an evader anywhere else was stopped by the time limit.
  const double tolerance = 1e-6 * game.arena.scale();
  for (int i : escapes_of(state)) {
    const EvaderState& ev = state.evaders[i];
    const bool home = (ev.position - game.safe_center).norm() <= game.safe_radius + tolerance;
    out.push_back({i, ev.event_time, ev.position,
                   home ? EscapeReason::safe_house : EscapeReason::time_limit});
  }
  return out;
}

}  // namespace sentinel
