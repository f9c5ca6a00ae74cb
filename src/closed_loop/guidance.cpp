// The closed loop's guidance (sentinel/guidance.hpp), one control cycle at a time.
#include "sentinel/guidance.hpp"

#include <chrono>
#include <cmath>
#include <thread>

#include "sentinel/error.hpp"
#include "sentinel/format.hpp"
#include "sentinel/random.hpp"

namespace sentinel {

void ReplanSettings::validate(const std::string& prefix, double control_rate) const {
  if (!(std::isfinite(rate) && rate >= 0.0 && rate <= control_rate))
    throw InputError(prefix + ".rate", format_number(rate),
                     "must be a number of replans per second >= 0 (0: open loop) and <= the "
                     "control rate " +
                         format_number(control_rate));
  if (rate == 0.0) return;
  if (!(std::isfinite(budget) && budget > 0.0 && budget <= 1.0 / rate))
    throw InputError(prefix + ".budget", format_number(budget),
                     "must be a number of seconds > 0 and <= the replan period 1/rate = " +
                         format_number(1.0 / rate) + " s");
  if (nodes < 2 || nodes > 10000000)
    throw InputError(prefix + ".nodes", std::to_string(nodes),
                     "must be a node count >= 2 and <= 10000000");
}

/// A replan's plan, made (or being made, in the background) for `applied`, not yet flown.
struct PursuerGuidance::Pending {
  std::size_t record = 0;  ///< its entry in replans_
  double applied = 0.0;
  std::optional<PursuitProgram> program;  ///< ready (made in step, or the thread is done)
  // Background planning: the thread's result, and the flag that cancels it.
  std::shared_ptr<std::atomic<bool>> cancel;
  std::future<std::pair<Plan, double>> future;
  std::vector<int> evaders;  ///< the replan's evaders, in the scenario's indices
};

namespace {

/// The replan's plan as the program to fly, its evaders named as in the whole game.
PursuitProgram program_of(const Plan& plan, const std::vector<int>& evaders) {
  std::vector<int> order;
  for (int j : plan.result.order()) order.push_back(evaders[static_cast<std::size_t>(j)]);
  return PursuitProgram(plan.result.legs, order);
}

void fill_record(ReplanRecord& entry, const Plan& fresh, double seconds,
                 const std::vector<int>& evaders) {
  entry.nodes = fresh.summary.nodes;
  entry.seconds = seconds;
  entry.cut_short = fresh.summary.termination == Termination::time_budget;
  entry.value = fresh.result.value();
  entry.waypoints = fresh.waypoints();
  entry.order.clear();
  for (int j : fresh.result.order()) entry.order.push_back(evaders[static_cast<std::size_t>(j)]);
}

}  // namespace

PursuerGuidance::PursuerGuidance(const Scenario& scenario, const Result& plan,
                                 const PolarGains& gains, const ReplanSettings& replan,
                                 std::uint64_t seed)
    : scenario_(scenario),
      game_(scenario_),
      settings_(replan),
      seed_(seed),
      control_(gains),
      program_(plan.legs, plan.order()),
      next_replan_(replan.rate > 0.0 ? 1.0 / replan.rate : 0.0) {}

PursuerGuidance::~PursuerGuidance() {
  if (pending_ && pending_->future.valid()) {
    pending_->cancel->store(true);
    pending_->future.wait();
  }
}

Vec2 PursuerGuidance::first_goal(const Vec2& pursuer, std::span<const Vec2> evaders) const {
  if (program_.size() == 0) return pursuer;
  const PursuitProgram::Step& first = program_[0];
  if (first.kind == PursuitProgram::Step::Kind::waypoint) return first.point;
  const auto e = static_cast<std::size_t>(first.evader);
  return measured_intent(game_.one_on_one(e), pursuer, evaders[e]).pursuer_goal;
}

std::optional<std::pair<ReplanRecord, PursuitProgram>> PursuerGuidance::replan_from(
    const Observations& o) {
  const std::size_t n = o.announced.size();
  const double t = o.time;
  for (std::size_t r = 0; r <= n; ++r)
    if (!o.tracks[r].filter.started() && (r == 0 || o.free(r - 1))) return std::nullopt;
  // The plan takes over `budget` from now: it is made for the state predicted for then.
  // Each evader goes on at its estimated velocity; the pursuer flies on along its current
  // goals at full speed (the last of them a chase's x*, as the guidance would).
  const double then = t + settings_.budget;
  GameState now;
  now.time = then;
  Vec2 pursuer = o.pursuer().filter.position(t);
  double travel = scenario_.pursuer.speed * settings_.budget;
  std::size_t ahead = step_;  // the first of the plan's steps not reached by then
  for (; ahead < program_.size() && travel > 0.0; ++ahead) {
    const PursuitProgram::Step& s = program_[ahead];
    Vec2 goal = s.point;
    const bool chase = s.kind == PursuitProgram::Step::Kind::chase;
    if (chase) {
      const auto e = static_cast<std::size_t>(s.evader);
      if (!o.free(e)) continue;
      goal = measured_intent(game_.one_on_one(e), pursuer, o.evader(e).filter.position(t))
                 .pursuer_goal;
    }
    const Vec2 to = goal - pursuer;
    const double leg = to.norm();
    if (chase || travel < leg) {
      if (leg > 0.0) pursuer += std::min(travel, leg) / leg * to;
      break;
    }
    pursuer = goal;  // a waypoint passed by then: the warm start begins after it
    travel -= leg;
  }
  now.pursuer = clamp_to_arena(game_.arena, pursuer);
  for (std::size_t i = 0; i < n; ++i) {
    EvaderState ev;
    ev.status = o.announced[i].status;
    ev.position = o.announced[i].point;
    if (ev.status == EvaderStatus::free) {
      ev.position = clamp_to_arena(game_.arena, o.evader(i).filter.position(then));
      // An estimate inside the safe house: that evader is as good as home.
      if (game_.in_safe_house(ev.position, game_.epsilon)) ev.status = EvaderStatus::escaped;
    }
    now.evaders.push_back(ev);
  }
  if (now.free_count() == 0 || then >= game_.time_limit) return std::nullopt;
  const Continuation rest = continuation(scenario_, now);
  PlannerSettings planner;
  planner.max_nodes = settings_.nodes;
  planner.time_budget = settings_.budget;
  planner.seed = stream_seed(seed_, 1000 + replans_.size());
  planner.threads = 1;  // trials run side by side (run_trials), one per core
  try {
    (void)validate(rest.scenario);
  } catch (const InputError&) {
    ++replans_skipped_;  // an estimate no scenario allows: fly on with the plan in hand
    return std::nullopt;
  }
  ReplanRecord entry;
  entry.time = t;
  entry.applied = t + settings_.budget;
  entry.evaders = rest.evaders;
  // What the planner is given, as it is given it (the continuation's scenario).
  entry.pursuer_start = rest.scenario.pursuer.position;
  entry.evader_starts = rest.scenario.evaders.positions;
  const std::vector<Vec2> warm = program_.waypoints_ahead(ahead);
  if (settings_.background) {
    // The plan is made beside the loop; take_over_if_due collects it.
    auto pending = std::make_unique<Pending>();
    pending->cancel = std::make_shared<std::atomic<bool>>(false);
    pending->evaders = rest.evaders;
    const std::shared_ptr<std::atomic<bool>> cancel = pending->cancel;
    pending->future =
        std::async(std::launch::async, [scenario = rest.scenario, planner, warm, cancel] {
          const auto started = std::chrono::steady_clock::now();
          Plan fresh = replan(scenario, planner, warm, StopCondition::cancelled(*cancel));
          return std::pair{std::move(fresh), seconds_since(started)};
        });
    pending_ = std::move(pending);
    return std::pair{std::move(entry), PursuitProgram{}};
  }
  const auto started = std::chrono::steady_clock::now();
  const Plan fresh = replan(rest.scenario, planner, warm);
  fill_record(entry, fresh, seconds_since(started), rest.evaders);
  return std::pair{std::move(entry), program_of(fresh, rest.evaders)};
}

void PursuerGuidance::take_over_if_due(double t) {
  if (!pending_ || !(t + 1e-12 >= pending_->applied)) return;
  if (!pending_->program) {
    // A background replan: taken over once its thread is done (the vehicle flies the plan in
    // hand until then).
    if (pending_->future.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
    auto [fresh, seconds] = pending_->future.get();
    ReplanRecord& entry = replans_[pending_->record];
    fill_record(entry, fresh, seconds, pending_->evaders);
    pending_->program = program_of(fresh, pending_->evaders);
  }
  program_ = std::move(*pending_->program);
  step_ = 0;
  step_started_ = false;
  replans_[pending_->record].taken_over = true;
  replans_[pending_->record].taken_over_at = t;
  pending_.reset();
}

GuidanceCommand PursuerGuidance::update(const Observations& o) {
  const double t = o.time;
  // Replanning (thesis §7.2), from the estimated state: its plan takes over `budget` later (a
  // plan due now takes over before the next replan starts, which warm-starts from it).
  take_over_if_due(t);
  if (settings_.rate > 0.0 && t + 1e-12 >= next_replan_) {
    // The next one a whole period after this one started (not on a fixed schedule, which
    // the control periods may lag by up to one): the budget is at most the period, so this
    // plan always takes over before the next replan starts (in the background, one still
    // running then is cancelled).
    next_replan_ = t + 1.0 / settings_.rate;
    if (pending_ && pending_->future.valid()) {
      pending_->cancel->store(true);
      auto [fresh, seconds] = pending_->future.get();
      ReplanRecord& entry = replans_[pending_->record];
      fill_record(entry, fresh, seconds, pending_->evaders);
      entry.cancelled = true;
      pending_.reset();
    }
    if (auto made = replan_from(o)) {
      replans_.push_back(std::move(made->first));
      if (!settings_.background) {  // (in the background, replan_from made the pending one)
        pending_ = std::make_unique<Pending>();
        pending_->program = std::move(made->second);
      }
      pending_->record = replans_.size() - 1;
      pending_->applied = replans_.back().applied;
    }
  }

  // The program, on the measured poses only.
  GuidanceCommand command;
  if (!o.pursuer().seen) return command;
  const Pose& me = o.pursuer().measured;
  while (step_ < program_.size()) {
    const PursuitProgram::Step& s = program_[step_];
    if (s.kind == PursuitProgram::Step::Kind::waypoint) {
      if (!step_started_) {
        control_.set_goal(s.point, me);
        step_started_ = true;
      }
      if (control_.arrived(me)) {
        ++step_;
        step_started_ = false;
        continue;
      }
      return control_.command(me);
    }
    const auto e = static_cast<std::size_t>(s.evader);
    if (PursuitProgram::passed_over(s, o.free(e), false)) {
      ++step_;
      step_started_ = false;
      continue;
    }
    if (!o.evader(e).seen) return command;  // not seen yet: wait
    const MeasuredIntent intent =
        measured_intent(game_.one_on_one(e), me.position, o.evader(e).measured.position);
    if (PursuitProgram::passed_over(s, true, intent.escaping)) {
      // Abandoned, as the one-by-one policy abandons an evader that can escape.
      ++step_;
      step_started_ = false;
      continue;
    }
    control_.set_goal(intent.pursuer_goal, me);
    return control_.command(me);
  }
  return command;
}

EvaderGuidance::EvaderGuidance(const Scenario& scenario, std::size_t evader,
                               std::unique_ptr<EvaderPolicy> policy, const PolarGains& gains)
    : game_(scenario), evader_(evader), policy_(std::move(policy)), control_(gains) {}

Vec2 EvaderGuidance::first_goal(const Vec2& pursuer, const Vec2& evader) {
  return policy_->goal(game_.one_on_one(evader_), 0.0, pursuer, evader);
}

GuidanceCommand EvaderGuidance::update(const Observations& o) {
  if (!o.free(evader_) || !o.pursuer().seen || !o.evader(evader_).seen) return {};
  const Pose& me = o.evader(evader_).measured;
  control_.set_goal(
      policy_->goal(game_.one_on_one(evader_), o.time, o.pursuer().measured.position, me.position),
      me);
  return control_.command(me);
}

}  // namespace sentinel
