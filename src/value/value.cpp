#include "sentinel/value.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <limits>
#include <numeric>
#include <optional>

#include "sentinel/finite.hpp"
#include "sentinel/simulation.hpp"

namespace sentinel {
namespace {

/// Drives the one-on-one pursuit of a single evader until it is no longer catchable.
class ChaseDriver final : public PursuerDriver {
 public:
  explicit ChaseDriver(int evader) : evader_(evader), chase_(evader) {}
  bool command(const GameConstants& game, const GameState& state,
               std::span<const EvaderIntent> intents, PursuerCommand& out) override {
    if (state.evaders[evader_].status != EvaderStatus::free || intents[evader_].escaping)
      return false;
    out = chase_.command(game, state, intents);
    return true;
  }
  void advanced(const GameState&, bool completed) override { chase_.advanced(completed); }

 private:
  int evader_;
  OneOnOneChase chase_;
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

/// Keeps the best (outcome, order) under docs/model.md §2's ranking, ties to the smaller order.
struct Best {
  bool found = false;
  ValueResult result;

  bool offer(const Outcome& outcome, std::vector<int> order) {
    ++result.orders_evaluated;
    if (!found || outcome.better_than(result.outcome) ||
        (outcome == result.outcome && order < result.order)) {
      found = true;
      result.outcome = outcome;
      result.order = std::move(order);
      return true;
    }
    return false;
  }
};

/// V by branch and bound over capture orders (docs/model.md §5; docs/model.md, "The value of a
/// state"). Branches are tried nearest target first (the best one-pass rule measured). Up to
/// `exhaustive_free_limit` free evaders every order is searched, pruning only branches whose
/// admissible bound cannot win; beyond it the search is limited-discrepancy (orders that
/// depart from the nearest-first rule in at most D places, for D = 0, 1, 2, ...), so that the
/// best orders come first, and it is exhaustive again once a round cuts nothing. A deadline
/// stops it after its first complete order; the result says whether it is proven optimal.
class OrderSearch {
 public:
  OrderSearch(const GameConstants& game, const GameState& start, const Outcome* threshold,
              const ValueOptions& options)
      : game_(game),
        simulator_(game),
        start_(start),
        threshold_(threshold),
        options_(options),
        // Slack so that integration error and rounding can never prune a tie.
        slack_(10.0 * game.integration_tolerance + 1e-9 * game.arena.scale()) {}

  std::optional<ValueResult> run() {
    const std::size_t free = start_.free_count();
    deadline_ = options_.deadline;
    if (free > options_.exhaustive_free_limit) {
      // The nearest-first order, then insertion repairs of it (local search), then orders
      // that depart from nearest-first in D = 1, 2, ... places, while the budget lasts.
      work_budget_ = options_.anytime_work;
      discrepancies_ = 0;
      cut_ = false;
      visit(start_);
      bool complete = !cut_ && !timed_out_;
      if (!complete) repair();
      for (int limit = 1; !complete && !timed_out_; ++limit) {
        cut_ = false;
        discrepancies_ = limit;
        visit(start_);
        complete = !cut_ && !timed_out_;
      }
      best_.result.exact = complete;
    } else {
      discrepancies_ = std::numeric_limits<int>::max();
      visit(start_);
      best_.result.exact = !timed_out_;
    }
    if (!best_.found || (threshold_ && !best_.result.outcome.better_than(*threshold_)))
      return std::nullopt;
    return best_.result;
  }

 private:
  using Clock = std::chrono::steady_clock;

  /// A branch is searched unless its bound is strictly worse than the best order so far, or
  /// does not beat the caller's threshold: ties are always searched, so the result is that of
  /// the exhaustive search.
  bool worth_searching(const Outcome& bound) const {
    if (best_.found && best_.result.outcome.better_than(bound)) return false;
    return !threshold_ || bound.better_than(*threshold_);
  }

  /// True once the work budget is spent or the deadline has passed, but never before a first
  /// complete order (when asked only for an order that beats a threshold, either may also end
  /// a fruitless search).
  bool out_of_time() {
    if (timed_out_ || !(best_.found || threshold_)) return timed_out_;
    timed_out_ = work_ >= work_budget_ || (deadline_ && Clock::now() >= *deadline_);
    return timed_out_;
  }

  /// Insertion local search on the best order: an evader that escapes, or the one caught
  /// nearest the safe house, is tried at every earlier place of the order, each trial
  /// simulated only from the state before that place (kept from the best order's own run)
  /// and abandoned as soon as its bound cannot win; the first improvement is kept and the
  /// search starts over, until no move improves or the budget is spent.
  void repair() {
    for (bool improved = true; improved && !out_of_time();) {
      improved = false;
      const std::vector<int> base_chased = best_chased_;
      const std::vector<int> base_order = best_.result.order;
      const std::vector<GameState> base_path = best_path_;
      const Outcome before = best_.result.outcome;
      // Movers: evaders never chased (they escaped), then the chased ones latest first.
      std::vector<int> movers;
      for (int i : best_.result.order)
        if (std::find(base_chased.begin(), base_chased.end(), i) == base_chased.end())
          movers.push_back(i);
      for (auto it = base_chased.rbegin(); it != base_chased.rend(); ++it) movers.push_back(*it);
      for (int x : movers) {
        const auto at = std::find(base_chased.begin(), base_chased.end(), x);
        const std::size_t limit = static_cast<std::size_t>(at - base_chased.begin());
        for (std::size_t j = 0; j < limit && !improved && !out_of_time(); ++j) {
          forced_.assign(base_chased.begin(), base_chased.begin() + static_cast<long>(j));
          forced_.push_back(x);
          for (std::size_t m = j; m < base_chased.size(); ++m)
            if (base_chased[m] != x) forced_.push_back(base_chased[m]);
          // Then every other evader, as the reported order lists them: once moved, one that
          // escaped in the base order may be catchable, and the policy chases it.
          for (int i : base_order)
            if (std::find(forced_.begin(), forced_.end(), i) == forced_.end()) forced_.push_back(i);
          chased_.assign(base_chased.begin(), base_chased.begin() + static_cast<long>(j));
          path_.assign(base_path.begin(), base_path.begin() + static_cast<long>(j));
          follow(base_path[j], j);
          improved = best_.result.outcome.better_than(before);
        }
        if (improved) break;
      }
      forced_.clear();
      chased_.clear();
      path_.clear();
    }
  }

  /// Follows forced_ from position `pos` (the next evader listed there that is still free
  /// and catchable), with the same bounds as visit().
  void follow(const GameState& state, std::size_t pos) {
    simulator_.intents(state, intents_);
    Outcome base = outcome_of(game_, state);
    double catchable = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < state.evaders.size(); ++i) {
      if (state.evaders[i].status != EvaderStatus::free) continue;
      if (intents_[i].escaping)
        ++base.escapes;
      else
        catchable = std::min(catchable, game_.capture_distance(intents_[i].target));
    }
    while (pos < forced_.size() && (state.evaders[forced_[pos]].status != EvaderStatus::free ||
                                    intents_[forced_[pos]].escaping))
      ++pos;
    if (pos == forced_.size() || !std::isfinite(catchable)) {
      // forced_ lists every evader: once each has had its turn, those still free can escape.
      assert(!std::isfinite(catchable));
      offer(state, base);
      return;
    }
    const int next_evader = forced_[pos];
    const double own = game_.capture_distance(intents_[next_evader].target);
    if (!worth_searching({base.escapes, std::min(base.distance, catchable) + slack_})) return;
    GameState next = state;
    if (!chase_while_worthwhile(next, next_evader, own)) return;
    chased_.push_back(next_evader);
    path_.push_back(state);
    follow(next, pos + 1);
    path_.pop_back();
    chased_.pop_back();
  }

  /// Offers the order chased so far, which ended in `leaf`; keeps its path of states when it
  /// is the new best.
  void offer(const GameState& leaf, const Outcome& outcome) {
    const bool grazed =
        options_.robust_only &&
        std::any_of(leaf.evaders.begin(), leaf.evaders.end(), [](const EvaderState& e) {
          return e.status == EvaderStatus::captured && e.knife_edge;
        });
    // Below every order without one (more escapes than there are evaders), and among such
    // orders by what they achieve, for a state where every order grazes.
    const Outcome ranked =
        grazed
            ? Outcome{outcome.escapes + static_cast<int>(leaf.evaders.size()) + 1, outcome.distance}
            : outcome;
    if (best_.offer(ranked, canonical_order(chased_, start_))) {
      best_chased_ = chased_;
      best_path_ = path_;
    }
  }

  void visit(const GameState& state) {
    simulator_.intents(state, intents_);
    Outcome base = outcome_of(game_, state);
    struct Branch {
      int evader;
      Outcome bound;
      double own;    ///< its one-on-one value: where it is caught if chased next
      double reach;  ///< distance from the pursuer to the evader's target
    };
    boost::container::small_vector<Branch, 6> branches;
    // Chased next, an evader is caught exactly at its x* (its one-on-one value, docs/model.md §3);
    // the others can never be caught farther out than their own one-on-one values; one that can
    // escape now always will.
    double catchable = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < state.evaders.size(); ++i) {
      const EvaderState& ev = state.evaders[i];
      if (ev.status != EvaderStatus::free) continue;
      if (intents_[i].escaping) {
        ++base.escapes;
        continue;
      }
      const double value = game_.capture_distance(intents_[i].target);
      catchable = std::min(catchable, value);
      branches.push_back(
          {static_cast<int>(i), {0, value}, value, (intents_[i].target - state.pursuer).norm()});
    }
    if (branches.empty()) {
      offer(state, base);
      return;
    }
    for (Branch& b : branches) {
      b.bound.escapes = base.escapes;
      b.bound.distance = std::min(base.distance, catchable) + slack_;
    }
    std::stable_sort(branches.begin(), branches.end(),
                     [](const Branch& a, const Branch& b) { return a.reach < b.reach; });
    for (std::size_t j = 0; j < branches.size(); ++j) {
      const Branch& b = branches[j];
      if (out_of_time()) return;
      if (!worth_searching(b.bound)) continue;
      const bool departs = j > 0;  // from the nearest-first rule
      if (departs && discrepancies_ == 0) {
        cut_ = true;
        continue;
      }
      GameState next = state;
      if (!chase_while_worthwhile(next, b.evader, b.own)) continue;
      chased_.push_back(b.evader);
      path_.push_back(state);
      discrepancies_ -= departs;
      visit(next);
      discrepancies_ += departs;
      path_.pop_back();
      chased_.pop_back();
    }
  }

  /// Chases `evader` from `state` (as chase()), abandoning the branch as soon as its bound can
  /// no longer win: while the chase goes on, every other evader's one-on-one value can only
  /// fall, and each step knows it (the step's last stage is the evader model at the new
  /// state), so the bound tightens as the chase proceeds. Returns false when abandoned.
  bool chase_while_worthwhile(GameState& state, int evader, double chased_bound) {
    work_ += state.free_count();
    ChaseDriver driver(evader);
    RunOptions options;
    options.fast_forward = true;
    options.settle_escapes = true;
    bool abandoned = false;
    options.monitor = [&](const GameState& now, const StepMemory& memory) {
      Outcome bound = outcome_of(game_, now);
      bound.distance = std::min(bound.distance, chased_bound + slack_);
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

  const GameConstants& game_;
  Simulator simulator_;
  const GameState& start_;
  const Outcome* threshold_;
  ValueOptions options_;
  double slack_;
  std::optional<Clock::time_point> deadline_;
  bool timed_out_ = false;
  std::size_t work_ = 0;  ///< evaders simulated through a chase, summed over chases
  std::size_t work_budget_ = std::numeric_limits<std::size_t>::max();
  bool cut_ = false;
  int discrepancies_ = 0;
  std::vector<EvaderIntent> intents_;
  std::vector<int> chased_;
  std::vector<GameState> path_;  ///< the state before each chase of chased_
  std::vector<int> forced_;      ///< the order follow() takes
  std::vector<int> best_chased_;
  std::vector<GameState> best_path_;
  Best best_;
};

}  // namespace

void chase(const GameConstants& game, GameState& state, int evader) {
  ChaseDriver driver(evader);
  RunOptions options;
  options.fast_forward = true;
  options.settle_escapes = true;
  Simulator(game).run(state, driver, options);
}

void check_finite(const FiniteCheck& check, const ValueResult& value) {
  check.outcome("outcome", value.outcome);
}

ValueResult state_value(const GameConstants& game, const GameState& state,
                        const ValueOptions& options) {
  ValueResult value = *OrderSearch(game, state, nullptr, options).run();
  check_finite(FiniteCheck("state_value()"), value);  // docs/numerics.md
  return value;
}

std::optional<ValueResult> state_value_above(const GameConstants& game, const GameState& state,
                                             const Outcome& threshold,
                                             const ValueOptions& options) {
  std::optional<ValueResult> value = OrderSearch(game, state, &threshold, options).run();
  if (value) check_finite(FiniteCheck("state_value_above()"), *value);  // docs/numerics.md
  return value;
}

ValueResult state_value_exhaustive(const GameConstants& game, const GameState& state) {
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
  check_finite(FiniteCheck("state_value_exhaustive()"), best.result);  // docs/numerics.md
  return best.result;
}

}  // namespace sentinel
