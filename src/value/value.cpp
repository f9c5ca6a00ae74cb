#include "sentinel/value.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <optional>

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
  OrderSearch(const Game& game, const GameState& start, const Outcome* threshold)
      : game_(game),
        simulator_(game),
        start_(start),
        threshold_(threshold),
        // Slack so that integration error and rounding can never prune a tie.
        slack_(10.0 * game.integration_tolerance + 1e-9 * game.arena.scale()) {}

  std::optional<ValueResult> run() {
    visit(start_);
    if (!best_.found || (threshold_ && !best_.result.outcome.better_than(*threshold_)))
      return std::nullopt;
    return best_.result;
  }

 private:
  /// A branch is searched unless its bound is strictly worse than the best order so far, or
  /// does not beat the caller's threshold: ties are always searched, so the result is that of
  /// the exhaustive search.
  bool worth_searching(const Outcome& bound) const {
    if (best_.found && best_.result.outcome.better_than(bound)) return false;
    return !threshold_ || bound.better_than(*threshold_);
  }

  void visit(const GameState& state) {
    simulator_.intents(state, intents_);
    Outcome base = outcome_of(game_, state);
    struct Branch {
      int evader;
      Outcome bound;
    };
    boost::container::small_vector<Branch, 6> branches;
    // The two smallest current distances to the safe house among catchable evaders: an
    // evader never gets farther from it, so its capture distance is at most its current one.
    double nearest = std::numeric_limits<double>::infinity(), second = nearest;
    for (std::size_t i = 0; i < state.evaders.size(); ++i) {
      const EvaderState& ev = state.evaders[i];
      if (ev.status != EvaderStatus::free) continue;
      if (intents_[i].escaping) {
        ++base.escapes;  // it can escape now, so it always will
        continue;
      }
      const double current = game_.capture_distance(ev.position);
      if (current < nearest) {
        second = nearest;
        nearest = current;
      } else {
        second = std::min(second, current);
      }
      // Chased next, it is caught exactly at its x*: its one-on-one value (SPEC §3).
      branches.push_back({static_cast<int>(i), {0, game_.capture_distance(intents_[i].target)}});
    }
    if (branches.empty()) {
      best_.offer(base, canonical_order(chased_, start_));
      return;
    }
    const double slack = slack_;
    for (Branch& b : branches) {
      const double others =
          game_.capture_distance(state.evaders[b.evader].position) == nearest ? second : nearest;
      b.bound.escapes = base.escapes;
      b.bound.distance = std::min({base.distance, b.bound.distance, others}) + slack;
    }
    // Most promising first, so that good orders prune the rest early.
    std::stable_sort(branches.begin(), branches.end(),
                     [](const Branch& a, const Branch& b) { return a.bound.better_than(b.bound); });
    for (const Branch& b : branches) {
      if (!worth_searching(b.bound)) continue;
      GameState next = state;
      if (!chase_while_worthwhile(next, b.evader, b.bound.distance)) continue;
      chased_.push_back(b.evader);
      visit(next);
      chased_.pop_back();
    }
  }

  /// Chases `evader` from `state` (as chase()), abandoning the branch as soon as its bound can
  /// no longer win: while the chase goes on, every other evader's one-on-one value can only
  /// fall, and each step knows it (the step's last stage is the evader model at the new
  /// state), so the bound tightens as the chase proceeds. Returns false when abandoned.
  bool chase_while_worthwhile(GameState& state, int evader, double chased_bound) {
    ChaseDriver driver(evader);
    RunOptions options;
    options.fast_forward = true;
    options.settle_escapes = true;
    bool abandoned = false;
    options.monitor = [&](const GameState& now, const StepMemory& memory) {
      Outcome bound = outcome_of(game_, now);
      bound.distance = std::min(bound.distance, chased_bound);
      for (std::size_t i = 0; i < now.evaders.size(); ++i) {
        if (static_cast<int>(i) == evader || now.evaders[i].status != EvaderStatus::free ||
            i >= memory.fresh.size() || !memory.fresh[i])
          continue;
        if (memory.intents[i].escaping)
          ++bound.escapes;
        else
          bound.distance =
              std::min(bound.distance, game_.capture_distance(memory.intents[i].target) + slack_);
      }
      abandoned = !worth_searching(bound);
      return !abandoned;
    };
    simulator_.run(state, driver, options);
    return !abandoned;
  }

  const Game& game_;
  Simulator simulator_;
  const GameState& start_;
  const Outcome* threshold_;
  double slack_;
  std::vector<EvaderIntent> intents_;
  std::vector<int> chased_;
  Best best_;
};

}  // namespace

void chase(const Game& game, GameState& state, int evader) {
  ChaseDriver driver(evader);
  RunOptions options;
  options.fast_forward = true;
  options.settle_escapes = true;
  Simulator(game).run(state, driver, options);
}

ValueResult state_value(const Game& game, const GameState& state) {
  return *OrderSearch(game, state, nullptr).run();
}

std::optional<ValueResult> state_value_above(const Game& game, const GameState& state,
                                             const Outcome& threshold) {
  return OrderSearch(game, state, &threshold).run();
}

ValueResult state_value_exhaustive(const Game& game, const GameState& state) {
  std::vector<int> free;
  for (std::size_t i = 0; i < state.evaders.size(); ++i)
    if (state.evaders[i].status == EvaderStatus::free) free.push_back(static_cast<int>(i));
  Best best;
  const Simulator simulator(game);
  RunOptions options;
  options.fast_forward = true;
  options.settle_escapes = true;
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
