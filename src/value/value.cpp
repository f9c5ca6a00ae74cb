#include "sentinel/value.hpp"

#include <algorithm>
#include <numeric>

#include "sentinel/simulation.hpp"

namespace sentinel {
namespace {

/// Drives the one-on-one pursuit of a single evader until it is no longer catchable.
class ChaseDriver final : public PursuerDriver {
 public:
  explicit ChaseDriver(int evader) : evader_(evader) {}
  bool command(const Game& game, const GameState& state, std::span<const EvaderIntent> intents,
               PursuerCommand& out) override {
    if (state.evaders[evader_].status != EvaderStatus::free || intents[evader_].escaping)
      return false;
    out = chase_command(game, state, intents, evader_);
    return true;
  }

 private:
  int evader_;
};

/// Completes an order: the chased evaders, then every other evader free at the start.
std::vector<int> canonical_order(const std::vector<int>& chased, const GameState& start) {
  std::vector<int> order = chased;
  for (std::size_t i = 0; i < start.evaders.size(); ++i)
    if (start.evaders[i].status == EvaderStatus::free &&
        std::find(chased.begin(), chased.end(), static_cast<int>(i)) == chased.end())
      order.push_back(static_cast<int>(i));
  return order;
}

/// Keeps the best (outcome, order) under SPEC §2's ranking, ties to the smaller order.
struct Best {
  bool found = false;
  ValueResult result;

  void offer(const Outcome& outcome, std::vector<int> order) {
    ++result.orders_evaluated;
    if (!found || outcome.better_than(result.outcome) ||
        (outcome == result.outcome && order < result.order)) {
      found = true;
      result.outcome = outcome;
      result.order = std::move(order);
    }
  }
};

class OrderSearch {
 public:
  OrderSearch(const Game& game, const GameState& start)
      : game_(game), simulator_(game), start_(start) {}

  ValueResult run() {
    visit(start_);
    return best_.result;
  }

 private:
  void visit(const GameState& state) {
    simulator_.intents(state, intents_);
    // Optimistic bound over every completion of this prefix.
    Outcome bound = outcome_of(game_, state);
    boost::container::small_vector<int, 6> catchable;
    for (std::size_t i = 0; i < state.evaders.size(); ++i) {
      const EvaderState& ev = state.evaders[i];
      if (ev.status != EvaderStatus::free) continue;
      if (intents_[i].escaping) {
        ++bound.escapes;
      } else {
        catchable.push_back(static_cast<int>(i));
        bound.distance = std::min(bound.distance, game_.capture_distance(ev.position));
      }
    }
    if (catchable.empty()) {
      best_.offer(bound, canonical_order(chased_, start_));
      return;
    }
    // Slack so that rounding in the monotone-distance argument can never prune a tie.
    bound.distance += 1e-9 * game_.arena.scale();
    if (best_.found && best_.result.outcome.better_than(bound)) return;
    for (int i : catchable) {
      GameState next = state;
      chase(game_, next, i);
      chased_.push_back(i);
      visit(next);
      chased_.pop_back();
    }
  }

  const Game& game_;
  Simulator simulator_;
  const GameState& start_;
  std::vector<EvaderIntent> intents_;
  std::vector<int> chased_;
  Best best_;
};

}  // namespace

void chase(const Game& game, GameState& state, int evader) {
  ChaseDriver driver(evader);
  RunOptions options;
  options.fast_forward = true;
  Simulator(game).run(state, driver, options);
}

ValueResult state_value(const Game& game, const GameState& state) {
  return OrderSearch(game, state).run();
}

ValueResult state_value_exhaustive(const Game& game, const GameState& state) {
  std::vector<int> free;
  for (std::size_t i = 0; i < state.evaders.size(); ++i)
    if (state.evaders[i].status == EvaderStatus::free) free.push_back(static_cast<int>(i));
  Best best;
  const Simulator simulator(game);
  RunOptions options;
  options.fast_forward = true;
  do {
    GameState run = state;
    PolicyDriver driver(free);
    simulator.run(run, driver, options);
    best.offer(outcome_of(game, run, static_cast<int>(run.free_count())),
               canonical_order(driver.chased(), state));
  } while (std::next_permutation(free.begin(), free.end()));
  return best.result;
}

}  // namespace sentinel
