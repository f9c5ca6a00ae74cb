// optimize(): guesses, Ipopt solves with mesh refinement, and the honest re-simulation of
// every solution (docs/optimal_control.md).
#include <IpIpoptApplication.hpp>
#include <IpIpoptCalculatedQuantities.hpp>
#include <IpIpoptData.hpp>
#include <IpOrigIpoptNLP.hpp>
#include <IpTNLP.hpp>
#include <IpTNLPAdapter.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

#include "collocation.hpp"
#include "sentinel/error.hpp"
#include "sentinel/finite.hpp"
#include "sentinel/format.hpp"
#include "sentinel/optimal_control.hpp"
#include "sentinel/value.hpp"

namespace sentinel {

void OptimizeSettings::validate() const {
  const auto check = [](bool ok, const char* field, const std::string& value, const char* rule) {
    if (!ok) throw InputError(std::string("optimize.") + field, value, rule);
  };
  check(std::isfinite(sharpness) && sharpness > 0.0, "sharpness", format_number(sharpness),
        "must be a finite number > 0 (per arena scale)");
  check(intervals >= 2 && intervals <= 1000, "intervals", std::to_string(intervals),
        "must be from 2 to 1000 per phase");
  check(std::isfinite(mesh_tolerance) && mesh_tolerance > 0.0, "mesh_tolerance",
        format_number(mesh_tolerance), "must be a finite number > 0 (per arena scale)");
  check(max_refinements <= 20, "max_refinements", std::to_string(max_refinements),
        "must be at most 20");
  check(max_iterations >= 1 && max_iterations <= 1'000'000, "max_iterations",
        std::to_string(max_iterations), "must be from 1 to 1000000");
  check(std::isfinite(tolerance) && tolerance > 0.0, "tolerance", format_number(tolerance),
        "must be a finite number > 0");
  check(all_orders_up_to >= 1 && all_orders_up_to <= 5, "all_orders_up_to",
        std::to_string(all_orders_up_to), "must be from 1 to 5");
  check(std::isfinite(regularization) && regularization >= 0.0, "regularization",
        format_number(regularization), "must be a finite number >= 0");
  check(std::isfinite(time_budget) && time_budget >= 0.0, "time_budget", format_number(time_budget),
        "must be a number of seconds >= 0 (0: no limit)");
  if (init == InitialGuess::plan) planner.validate();
}

namespace optimal_control {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Ipopt's view of a Collocation: first derivatives exact, the Hessian left to L-BFGS.
class CollocationNlp final : public Ipopt::TNLP {
 public:
  CollocationNlp(const Collocation& c, std::vector<double> start)
      : c_(c), start_(std::move(start)), solution_(start_) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_hess,
                    IndexStyleEnum& style) override {
    n = c_.variable_count();
    m = c_.constraint_count();
    nnz_jac = c_.jacobian_nonzeros();
    nnz_hess = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index,
                       Ipopt::Number* gl, Ipopt::Number* gu) override {
    c_.variable_bounds(xl, xu);
    c_.constraint_bounds(gl, gu);
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) override {
    if (init_x) std::copy(start_.begin(), start_.begin() + n, x);
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = c_.objective(x);
    return std::isfinite(f);
  }
  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* g) override {
    c_.objective_gradient(x, g);
    return true;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index m,
              Ipopt::Number* g) override {
    c_.constraints(x, g);
    return std::all_of(g, g + m, [](double v) { return std::isfinite(v); });
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index nele,
                  Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    if (!values) {
      std::copy(c_.jacobian_rows().begin(), c_.jacobian_rows().end(), rows);
      std::copy(c_.jacobian_columns().begin(), c_.jacobian_columns().end(), cols);
      return true;
    }
    c_.jacobian_values(x, values);
    return std::all_of(values, values + nele, [](double v) { return std::isfinite(v); });
  }
  /// Keeps the best feasible iterate: a solve that ends unconverged (the iteration limit, a
  /// failed restoration) has often passed a good point on its way, and the replay judges any
  /// path honestly. Ipopt 3.11 has no get_curr_iterate; its adapter maps the iterate back.
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iteration,
                             Ipopt::Number objective, Ipopt::Number infeasibility, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData* data,
                             Ipopt::IpoptCalculatedQuantities* quantities) override {
    keep_if_best(mode, objective, infeasibility, data, quantities);
    // The optimisation's deadline and cancel flags, checked once per iteration: returning
    // false ends the solve (USER_REQUESTED_STOP) with its best feasible iterate kept.
    Effort effort;
    effort.iterations = static_cast<std::size_t>(iteration);
    if (stop_ && stop_->reached(effort)) {
      stopped_ = true;
      return false;
    }
    return true;
  }
  void keep_if_best(Ipopt::AlgorithmMode mode, Ipopt::Number objective, Ipopt::Number infeasibility,
                    const Ipopt::IpoptData* data, Ipopt::IpoptCalculatedQuantities* quantities) {
    if (mode != Ipopt::RegularMode || !data || !quantities || !(infeasibility <= kFeasible) ||
        !(objective < best_objective_))
      return;
    auto* original = dynamic_cast<Ipopt::OrigIpoptNLP*>(GetRawPtr(quantities->GetIpoptNLP()));
    auto* adapter =
        original ? dynamic_cast<Ipopt::TNLPAdapter*>(GetRawPtr(original->nlp())) : nullptr;
    if (!adapter || !IsValid(data->curr())) return;
    best_.resize(start_.size());
    adapter->ResortX(*data->curr()->x(), best_.data());
    best_objective_ = objective;
  }
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData* data, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    if (x) solution_.assign(x, x + n);
    iterations_ = data ? static_cast<std::size_t>(data->iter_count()) : 0;
  }

  /// Largest constraint violation (in arena units) of an iterate worth keeping.
  static constexpr double kFeasible = 1e-7;
  const std::vector<double>& solution() const { return solution_; }
  /// The best feasible iterate seen (empty when none was).
  const std::vector<double>& best_feasible() const { return best_; }
  Ipopt::SolverReturn status() const { return status_; }
  std::size_t iterations() const { return iterations_; }
  /// Stop checked at every iteration (a deadline, cancel flags); null: none.
  void set_stop(const StopCondition* stop) { stop_ = stop; }
  bool stopped() const { return stopped_; }

 private:
  const Collocation& c_;
  const StopCondition* stop_ = nullptr;
  bool stopped_ = false;
  std::vector<double> start_, solution_, best_;
  double best_objective_ = std::numeric_limits<double>::infinity();
  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
  std::size_t iterations_ = 0;
};

std::string status_name(Ipopt::SolverReturn status) {
  switch (status) {
    case Ipopt::SUCCESS:
      return "solved";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT:
      return "acceptable";
    case Ipopt::MAXITER_EXCEEDED:
      return "iteration limit";
    case Ipopt::LOCAL_INFEASIBILITY:
      return "infeasible";
    case Ipopt::RESTORATION_FAILURE:
      return "restoration failed";
    case Ipopt::ERROR_IN_STEP_COMPUTATION:
      return "step failed";
    case Ipopt::USER_REQUESTED_STOP:
      return "stopped (time budget or cancelled)";
    default:
      return "failed (Ipopt status " + std::to_string(static_cast<int>(status)) + ")";
  }
}

bool converged(Ipopt::SolverReturn status) {
  return status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
}

struct SolveOutcome {
  std::vector<double> z;
  Ipopt::SolverReturn status;
  std::size_t iterations;
  bool from_best_iterate = false;  ///< z is the best feasible iterate of an unconverged solve
  bool stopped = false;            ///< the stop condition ended it
};

SolveOutcome solve(const Collocation& c, std::vector<double> start, const OptimizeSettings& s,
                   const StopCondition& stop) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");  // no banner on stdout
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetNumericValue("tol", s.tolerance);
  app->Options()->SetIntegerValue("max_iter", static_cast<int>(s.max_iterations));
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  if (c.problem().chase_captures && c.problem().model.k == 1.0) {
    // Equal speeds (docs/optimal_control.md "Measured"): with the BFGS update the thesis'
    // SP2E (docs/scenarios/thesis-fig5.3a.yaml) from the plan slid to the pure chase's
    // worse local optimum (0.335 m against the plan's 0.579 m); with SR1 it converges to
    // a point that beats the plan.
    app->Options()->SetStringValue("limited_memory_update_type", "sr1");
  }
  SolveOutcome out{start, Ipopt::INTERNAL_ERROR, 0, false, false};
  if (app->Initialize() != Ipopt::Solve_Succeeded) return out;
  Ipopt::SmartPtr<CollocationNlp> nlp = new CollocationNlp(c, std::move(start));
  nlp->set_stop(&stop);
  app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  out.z = nlp->solution();
  out.status = nlp->status();
  out.from_best_iterate = !converged(out.status) && !nlp->best_feasible().empty();
  if (out.from_best_iterate) out.z = nlp->best_feasible();
  out.iterations = nlp->iterations();
  out.stopped = nlp->stopped();
  return out;
}

/// The samples of a played trajectory around time t, and the weight of the later one: the
/// trajectory is linear between samples and held beyond its ends.
struct Bracket {
  std::size_t lo, hi;
  double a;
};
Bracket bracket(const Trajectory& traj, double t) {
  const auto it = std::upper_bound(traj.t.begin(), traj.t.end(), t);
  const std::size_t hi = std::min<std::size_t>(it - traj.t.begin(), traj.t.size() - 1);
  const std::size_t lo = hi == 0 ? 0 : hi - 1;
  const double span = traj.t[hi] - traj.t[lo];
  return {lo, hi, span > 0.0 ? std::clamp((t - traj.t[lo]) / span, 0.0, 1.0) : 0.0};
}

/// The sampler of a played game's trajectory, cut into phases at the capture times of
/// `order` (an evader that escaped instead ends its phase at its escape).
std::function<Sample(int, double)> trajectory_sampler(const Flight& report,
                                                      const std::vector<int>& order,
                                                      std::vector<double>& durations) {
  const Trajectory& traj = report.trajectory;
  std::vector<double> ends;
  double previous = 0.0;
  for (int i : order) {
    double end = report.final_state.evaders[static_cast<std::size_t>(i)].event_time;
    if (report.final_state.evaders[static_cast<std::size_t>(i)].status == EvaderStatus::free)
      end = traj.t.back();
    end = std::max(end, previous + 1e-3);
    durations.push_back(end - previous);
    ends.push_back(end);
    previous = end;
  }
  const auto at_time = [&traj](double t, std::vector<Vec2>* evaders) {
    const auto [lo, hi, a] = bracket(traj, t);
    if (evaders) {
      evaders->clear();
      for (const auto& e : traj.evaders) evaders->push_back((1 - a) * e[lo] + a * e[hi]);
    }
    return Vec2((1 - a) * traj.pursuer[lo] + a * traj.pursuer[hi]);
  };
  return [=](int phase, double fraction) {
    const double start = phase == 0 ? 0.0 : ends[static_cast<std::size_t>(phase) - 1];
    const double t = start + fraction * durations[static_cast<std::size_t>(phase)];
    Sample s;
    s.pursuer = at_time(t, &s.evaders);
    // The heading of the pursuer's motion around t (held when it stands still).
    const double dt = 1e-3 * std::max(durations[static_cast<std::size_t>(phase)], 1e-3);
    const Vec2 ahead =
        at_time(std::min(t + dt, traj.t.back()), nullptr) - at_time(std::max(t - dt, 0.0), nullptr);
    s.heading = ahead.norm() > 1e-12 ? std::atan2(ahead(1), ahead(0)) : 0.0;
    return s;
  };
}

std::vector<PhaseMesh> uniform_meshes(std::size_t phases, std::size_t intervals) {
  PhaseMesh mesh;
  for (std::size_t k = 0; k <= intervals; ++k)
    mesh.push_back(static_cast<double>(k) / static_cast<double>(intervals));
  return std::vector<PhaseMesh>(phases, mesh);
}

/// How the NLP captures (docs/optimal_control.md "Captures"). A radius of a good fraction of
/// the arena: at |p − e| = rc < r, so that the replayed path comes robustly within r, with the
/// evader model at rm < rc, so that the captured evader's dominance region has not shrunk to
/// a point when the phase ends. A small radius (r = 0 among them): the pursuer meets the
/// evader, p = e, with the evader model of r = 0 (the direction of p − e at a tiny |p − e|
/// would swing with its last digits: a one-equation capture on a tiny circle does not
/// converge); then the replay hands the captures over to the one-by-one policy, and with
/// r = 0 only that, since an open-loop capture is a coincidence.
struct Radii {
  double model, capture;
  bool point_capture, open_loop_captures;
};
Radii radii_for(const GameConstants& game) {
  const double depth = game.robust_depth, r = game.capture_radius;
  if (r >= 0.02 * game.arena.scale()) return {r - 8.0 * depth, r - 4.0 * depth, false, true};
  return {0.0, 0.0, true, r > 8.0 * depth};
}

/// Whether the NLP captures in the chase form (docs/optimal_control.md "Captures"): for a
/// point capture with equal speeds, where p = e at a phase's end is degenerate (the pursuer
/// catches an evader only by mirroring it), each capture is an approach and then the exact
/// game's own last stage, the straight chase to x*.
bool chase_form(const GameConstants& game, const Radii& radii) {
  return radii.point_capture && radii.model == 0.0 && game.one_on_one(0).k == 1.0;
}

/// Where, as a fraction of capture q's phase of a guess, its final chase starts: the earliest
/// time from which x*(p, e) of the evader stays (within L/1000) at the capture point, the
/// pursuer then flying straight to it. At most 0.9, so that the chase phase is not empty and
/// the approach does not end at the capture, where x* is undefined.
double chase_start(const SmoothModel& model, const std::function<Sample(int, double)>& sample,
                   int capture, int evader) {
  constexpr int kSteps = 200;
  const Vec2 capture_point = sample(capture, 1.0).pursuer;
  double start = 0.9;
  for (int q = kSteps * 9 / 10; q >= 0; --q) {
    const double f = static_cast<double>(q) / kSteps;
    const Sample s = sample(capture, f);
    const Vec2 e = s.evaders[static_cast<std::size_t>(evader)];
    if ((e - s.pursuer).norm() < 1e-9) break;
    V2<double> x;
    double margin = 0.0;
    target_and_margin<double>(model, s.pursuer, e, x, margin);
    if (!x.allFinite() || (x - capture_point).norm() > 1e-3) break;
    start = f;
  }
  return start;
}

/// The NLP is solved in the arena's own units: lengths in arena scales L (the longer side) and
/// times in L / vP, so that every variable and every defect is of order one whether the arena
/// is a 5 m lab or a 2 km border (Ipopt's tolerances and step rules are not scale-free).
struct Units {
  double length = 1.0;  ///< metres per unit
  double time = 1.0;    ///< seconds per unit
};

}  // namespace
// (Outside the anonymous namespace: CollocationOptimizer::State holds it.)
struct Candidate {
  std::vector<PursuerLeg> legs;
  Flight flight;
};
namespace {

/// The exact model's verdict on a solution: its path flown, then the one-by-one policy in its
/// order. Of the ways to hand over to the policy the best counts: after the whole path, or
/// before its last phase (whose optimum is the one-on-one pursuit the policy flies exactly) —
/// both when open-loop captures are sound (r > 0) — and, for a point capture, the path of
/// each phase up to just before its capture followed by the chase that makes the capture
/// certain, phase after phase.
std::optional<Candidate> replay(const Scenario& scenario, const Collocation& c,
                                const std::vector<double>& z, const Units& units,
                                bool open_loop_captures) {
  std::vector<double> times;
  std::vector<Vec2> points;
  c.pursuer_path(z.data(), times, points);
  for (double& t : times) t *= units.time;
  for (Vec2& x : points) x *= units.length;
  std::vector<double> durations = c.durations(z.data());
  for (double& d : durations) d *= units.time;
  std::vector<double> ends;
  std::partial_sum(durations.begin(), durations.end(), std::back_inserter(ends));
  const std::vector<int>& order = c.problem().order;
  const double vp = scenario.pursuer.speed;
  constexpr double timed_spacing = 1e-5;
  // The path's points in (from, to), without repeats; `timed`: with their times after `from`
  // (or 0), each interval stretched where the chord would be flown faster than vP (the
  // collocation meets its dynamics to its tolerance, not exactly), and without points closer
  // than 1e-5 L (the samples crowd towards each capture), whose times' rounding would exceed
  // the speed check's tolerance.
  const double closest = timed_spacing * scenario.arena.scale();
  const auto stretch = [&](double from, double to, Vec2 at, bool timed) {
    PursuerLeg leg;
    double clock = 0.0, last = std::max(from, 0.0);
    for (std::size_t k = 0; k < points.size(); ++k) {
      if (times[k] <= from || times[k] >= to) continue;
      const Vec2& previous = leg.waypoints.empty() ? at : leg.waypoints.back();
      const double chord = (points[k] - previous).norm();
      if (chord <= (timed ? closest : 1e-12)) continue;
      leg.waypoints.push_back(points[k]);
      if (timed) {
        clock += std::max(times[k] - last, chord / vp * (1.0 + 1e-12));
        leg.times.push_back(clock);
        last = times[k];
      }
    }
    return leg;
  };
  constexpr double kBefore = 1.0 - 1e-9;  // strictly before an instant
  std::vector<std::vector<PursuerLeg>> candidates;
  const Vec2 start = scenario.pursuer.position;
  for (bool timed : {false, true}) {
    if (open_loop_captures) {
      candidates.push_back({stretch(-1.0, std::numeric_limits<double>::infinity(), start, timed)});
      if (ends.size() >= 2)
        candidates.push_back({stretch(-1.0, ends[ends.size() - 2] * (1.0 + 1e-12), start, timed)});
    }
    candidates.push_back({stretch(-1.0, ends.front() * kBefore, start, timed)});
    if (c.problem().chase_captures) {
      // The chase form's own legs: each approach up to its end node, then the exact
      // one-on-one chase of its evader (which the NLP's chase phase models: straight to x*),
      // then the next approach from the chase phase's end.
      std::vector<PursuerLeg> legs;
      double from = -1.0;
      Vec2 at = start;
      for (int j = 0; j < c.phases(); ++j) {
        const std::size_t phase = static_cast<std::size_t>(j);
        if (c.chase_phase(j)) {
          from = ends[phase] * (1.0 + 1e-12);  // after the chase's end node
          continue;
        }
        PursuerLeg leg = stretch(from, ends[phase] * (1.0 + 1e-12) + 1e-300, at, timed);
        leg.chase = order[static_cast<std::size_t>(c.phase_capture(j))];
        if (!leg.waypoints.empty()) at = leg.waypoints.back();
        legs.push_back(std::move(leg));
      }
      candidates.push_back(std::move(legs));
    } else if (c.problem().point_capture && ends.size() >= 2) {
      std::vector<PursuerLeg> legs;
      double from = -1.0;
      Vec2 at = start;
      for (std::size_t j = 0; j + 1 < ends.size(); ++j) {
        PursuerLeg leg = stretch(from, ends[j] * kBefore, at, timed);
        leg.chase = order[j];
        if (!leg.waypoints.empty()) at = leg.waypoints.back();
        legs.push_back(std::move(leg));
        from = ends[j] * (1.0 + 1e-12);  // the next phase, after its shared capture node
      }
      candidates.push_back(std::move(legs));
    }
  }
  std::optional<Candidate> best;
  for (std::vector<PursuerLeg>& legs : candidates) {
    Candidate candidate{std::move(legs), {}};
    try {
      candidate.flight = fly(scenario, PursuerPath(candidate.legs, order));
    } catch (const InputError&) {
      // A timed leg after a chase starts where the chase ended, not where the NLP's capture
      // was; when its first waypoint is then out of reach on time, it is no candidate.
      continue;
    }
    if (!best || candidate.flight.value.better_than(best->flight.value))
      best = std::move(candidate);
  }
  return best;
}

Trajectory collocated_trajectory(const Collocation& c, const std::vector<double>& z,
                                 const Units& units) {
  Trajectory t;
  double start = 0.0;
  std::vector<double> durations = c.durations(z.data());
  for (double& d : durations) d *= units.time;
  for (int j = 0; j < c.phases(); ++j) {
    constexpr int kPerPhase = 60;
    for (int q = (j == 0 ? 0 : 1); q <= kPerPhase; ++q) {
      const double f = static_cast<double>(q) / kPerPhase;
      const Sample s = c.sample(z.data(), j, f);
      t.t.push_back(start + f * durations[static_cast<std::size_t>(j)]);
      t.pursuer.push_back(units.length * s.pursuer);
      if (t.evaders.empty()) t.evaders.resize(s.evaders.size());
      for (std::size_t i = 0; i < s.evaders.size(); ++i)
        t.evaders[i].push_back(units.length * s.evaders[i]);
    }
    start += durations[static_cast<std::size_t>(j)];
  }
  if (c.problem().chase_captures) {
    // The last capture's chase, which the NLP does not collocate: both players straight to X.
    double chase = 0.0;
    const Vec2 x = units.length * c.last_chase_target(z.data(), chase);
    chase *= units.time;
    const std::size_t last = static_cast<std::size_t>(c.problem().order.back());
    const Vec2 p = t.pursuer.back(), e = t.evaders[last].back();
    constexpr int kChase = 20;
    for (int q = 1; q <= kChase; ++q) {
      const double f = static_cast<double>(q) / kChase;
      t.t.push_back(start + f * chase);
      t.pursuer.push_back((1.0 - f) * p + f * x);
      for (std::size_t i = 0; i < t.evaders.size(); ++i)
        t.evaders[i].push_back(i == last ? Vec2((1.0 - f) * e + f * x) : t.evaders[i].back());
    }
  }
  return t;
}

}  // namespace
// (Outside the anonymous namespace: CollocationOptimizer::State holds it.)
struct OrderSolve {
  CollocationSolve summary;
  bool stopped = false;  ///< the stop condition ended its last Ipopt solve
  std::optional<Candidate> replayed;
  Trajectory collocation;
};
namespace {

/// Solves one order from one guess: a first mesh, then refinement until every interval's
/// error is within tolerance (or the passes run out), then the replay.
OrderSolve solve_order(const Scenario& scenario, const GameConstants& game,
                       const OptimizeSettings& settings, const std::vector<int>& order,
                       const Flight& guess, InitialGuess guess_kind, const StopCondition& stop) {
  const auto start = Clock::now();
  const Radii radii = radii_for(game);
  const Units units{game.arena.scale(), game.arena.scale() / game.pursuer_speed};
  const double per_length = 1.0 / units.length, per_time = 1.0 / units.time;
  Problem problem;
  // (One common evader speed: CollocationOptimizer::setup refuses a speed per evader.)
  problem.model.k = game.one_on_one(0).k;
  problem.model.evader_speed = game.one_on_one(0).evader_speed * units.time * per_length;
  problem.model.pursuer_speed = 1.0;
  problem.model.safe_radius = game.safe_radius * per_length;
  problem.model.safe_center = game.safe_center * per_length;
  problem.model.model_radius = radii.model * per_length;
  problem.model.zeta = settings.sharpness;  // per arena scale, as the setting is defined
  problem.width = game.arena.width * per_length;
  problem.height = game.arena.height * per_length;
  problem.pursuer_start = scenario.pursuer.position * per_length;
  for (const Vec2& e : scenario.evaders.positions) problem.evader_starts.push_back(e * per_length);
  problem.order = order;
  problem.capture_radius = radii.capture * per_length;
  problem.point_capture = radii.point_capture;
  problem.chase_captures = chase_form(game, radii);
  problem.time_limit = game.time_limit * per_time;
  problem.regularization = settings.regularization;

  std::vector<double> capture_durations;
  const auto in_metres = trajectory_sampler(guess, order, capture_durations);
  for (double& d : capture_durations) d *= per_time;
  const auto capture_sampler = [&](int capture, double fraction) {
    Sample s = in_metres(capture, fraction);
    s.pursuer *= per_length;
    for (Vec2& e : s.evaders) e *= per_length;
    return s;
  };
  // The guess's phase of each capture, or in the chase form its approach and its chase: the
  // phase split where the guess's final straight chase starts (from there on, x* stays at
  // the capture point).
  std::vector<double> split(order.size(), 1.0);
  if (problem.chase_captures)
    for (std::size_t q = 0; q + 1 < order.size() || q == 0; ++q)
      split[q] = chase_start(problem.model, capture_sampler, static_cast<int>(q), order[q]);
  std::vector<int> phase_capture;
  std::vector<double> durations, phase_from, phase_to;
  for (std::size_t q = 0; q < order.size(); ++q) {
    if (problem.chase_captures && q + 1 == order.size() && q > 0) break;  // no phase of its own
    phase_capture.push_back(static_cast<int>(q));
    phase_from.push_back(0.0);
    phase_to.push_back(split[q]);
    if (problem.chase_captures && q + 1 < order.size()) {
      phase_capture.push_back(static_cast<int>(q));
      phase_from.push_back(split[q]);
      phase_to.push_back(1.0);
    }
  }
  for (std::size_t j = 0; j < phase_capture.size(); ++j)
    durations.push_back((phase_to[j] - phase_from[j]) *
                        capture_durations[static_cast<std::size_t>(phase_capture[j])]);
  const auto sampler = [&](int phase, double fraction) {
    const std::size_t j = static_cast<std::size_t>(phase);
    return capture_sampler(phase_capture[j],
                           phase_from[j] + fraction * (phase_to[j] - phase_from[j]));
  };
  auto c = std::make_unique<Collocation>(problem,
                                         uniform_meshes(phase_capture.size(), settings.intervals));
  std::vector<double> z = c->point_from(sampler, durations, 0.0);
  // s starts at the guess's smallest capture distance.
  const std::vector<double> j0 = c->capture_distances(z.data());
  z[0] = *std::min_element(j0.begin(), j0.end());

  OrderSolve out;
  out.summary.order = order;
  out.summary.guess = guess_kind;
  const double tolerance = settings.mesh_tolerance;  // per arena scale, as the setting is defined
  SolveOutcome solved{};
  for (std::size_t pass = 0;; ++pass) {
    solved = solve(*c, z, settings, stop);
    out.summary.iterations += solved.iterations;
    z = solved.z;
    const auto errors = c->interval_errors(z.data());
    double worst = 0.0;
    for (const auto& phase : errors)
      for (double e : phase) worst = std::max(worst, e);
    out.summary.collocation_error = worst * units.length;
    // A mesh is refined only around a converged solution: refining an unconverged one only
    // makes the next solve larger.
    if (worst <= tolerance || pass >= settings.max_refinements || !converged(solved.status) ||
        stop.reached({}))
      break;
    // Bisect every interval over the tolerance, and move the solution onto the new mesh.
    std::vector<PhaseMesh> meshes;
    bool capped = false;
    for (std::size_t j = 0; j < c->meshes().size(); ++j) {
      const PhaseMesh& old = c->meshes()[j];
      PhaseMesh mesh{0.0};
      for (std::size_t k = 0; k + 1 < old.size(); ++k) {
        if (errors[j][k] > tolerance) mesh.push_back(0.5 * (old[k] + old[k + 1]));
        mesh.push_back(old[k + 1]);
      }
      capped = capped || mesh.size() > 2001;
      meshes.push_back(std::move(mesh));
    }
    if (capped) break;
    const std::vector<double> current = z;
    const Collocation& old = *c;
    auto refined = std::make_unique<Collocation>(problem, meshes);
    z = refined->point_from(
        [&](int phase, double fraction) { return old.sample(current.data(), phase, fraction); },
        old.durations(current.data()), current[0]);
    c = std::move(refined);
  }
  out.stopped = solved.stopped;
  out.summary.status = status_name(solved.status);
  if (solved.from_best_iterate) out.summary.status += " (best feasible iterate kept)";
  out.summary.objective = z[0] * units.length;
  for (const PhaseMesh& mesh : c->meshes()) out.summary.mesh.push_back(mesh.size() - 1);
  out.replayed = replay(scenario, *c, z, units, radii.open_loop_captures);
  if (out.replayed) {
    out.summary.replayed = out.replayed->flight.value;
    out.summary.legs = out.replayed->legs;
  }
  out.collocation = collocated_trajectory(*c, z, units);
  out.summary.seconds = since(start);
  return out;
}

/// The orders tried: every permutation up to `all_orders_up_to` evaders, else the given ones.
std::vector<std::vector<int>> orders_to_try(std::size_t n, const OptimizeSettings& settings,
                                            const std::vector<std::vector<int>>& preferred) {
  std::vector<std::vector<int>> orders;
  if (n <= settings.all_orders_up_to) {
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    do orders.push_back(order);
    while (std::next_permutation(order.begin(), order.end()));
    // The preferred orders first, so that ties go to them.
    std::stable_partition(orders.begin(), orders.end(), [&](const std::vector<int>& o) {
      return std::find(preferred.begin(), preferred.end(), o) != preferred.end();
    });
    return orders;
  }
  for (const auto& o : preferred)
    if (std::find(orders.begin(), orders.end(), o) == orders.end()) orders.push_back(o);
  return orders;
}

}  // namespace
// (Outside the anonymous namespace: CollocationOptimizer::State holds it.)
/// The evaders the NLP models. Those that escape in the game the solver starts from (the
/// plan's, or the one-by-one policy's with `init = straight`) are left out: the NLP asks for
/// every modelled evader's capture, and one that escaped there is most often one that escapes
/// whatever the pursuer does (the tree and the order search already looked). The NLP then
/// polishes the captures of the others, and every path is replayed in the full game, where
/// the left-out evaders play too: the replay says what the path is worth.
struct Catchable {
  std::vector<int> index;     ///< the NLP's evader k is the scenario's index[k]
  std::vector<int> escapers;  ///< the scenario's indices of the others
  Scenario scenario;          ///< the scenario without the escapers

  Catchable(const Scenario& full, const std::vector<int>& left_out) : scenario(full) {
    scenario.evaders.positions.clear();
    for (std::size_t i = 0; i < full.evader_count(); ++i) {
      const int e = static_cast<int>(i);
      if (std::find(left_out.begin(), left_out.end(), e) != left_out.end()) {
        escapers.push_back(e);
      } else {
        index.push_back(e);
        scenario.evaders.positions.push_back(full.evaders.positions[i]);
      }
    }
  }
  /// A full order without the escapers, in the NLP's indices.
  std::vector<int> reduced(const std::vector<int>& order) const {
    std::vector<int> out;
    for (int i : order) {
      const auto at = std::find(index.begin(), index.end(), i);
      if (at != index.end()) out.push_back(static_cast<int>(at - index.begin()));
    }
    return out;
  }
  /// An NLP order in the scenario's indices, the escapers last (the policy abandons them).
  std::vector<int> full(const std::vector<int>& order) const {
    std::vector<int> out;
    for (int k : order) out.push_back(index[static_cast<std::size_t>(k)]);
    out.insert(out.end(), escapers.begin(), escapers.end());
    return out;
  }
};
namespace {

/// Where evader i of a played trajectory is at time t (linear between samples).
Vec2 evader_at(const Trajectory& trajectory, std::size_t i, double t) {
  const auto [lo, hi, a] = bracket(trajectory, t);
  return (1 - a) * trajectory.evaders[i][lo] + a * trajectory.evaders[i][hi];
}

/// A solve of the catchable evaders' game, told in the full game's terms: its order and chases
/// in the scenario's indices, its path replayed with every evader, and the collocated
/// trajectory completed with the escapers' own paths (which no pursuer changes).
void lift(OrderSolve& solve, const Catchable& catchable, const Scenario& full) {
  if (catchable.escapers.empty()) return;
  solve.summary.order = catchable.full(solve.summary.order);
  const auto lift_legs = [&](std::vector<PursuerLeg>& legs) {
    for (PursuerLeg& leg : legs)
      if (leg.chase >= 0) leg.chase = catchable.index[static_cast<std::size_t>(leg.chase)];
  };
  lift_legs(solve.summary.legs);
  if (!solve.replayed) return;
  lift_legs(solve.replayed->legs);
  solve.replayed->flight = fly(full, PursuerPath(solve.replayed->legs, solve.summary.order));
  solve.summary.replayed = solve.replayed->flight.value;
  Trajectory& c = solve.collocation;
  std::vector<std::vector<Vec2>> evaders(full.evader_count());
  for (std::size_t k = 0; k < catchable.index.size(); ++k)
    evaders[static_cast<std::size_t>(catchable.index[k])] = std::move(c.evaders[k]);
  for (int e : catchable.escapers)
    for (double t : c.t)
      evaders[static_cast<std::size_t>(e)].push_back(
          evader_at(solve.replayed->flight.trajectory, static_cast<std::size_t>(e), t));
  c.evaders = std::move(evaders);
}

}  // namespace
}  // namespace optimal_control

void check_finite(const FiniteCheck& check, const OptimizeResult& result) {
  check_finite(check.member("result.flight"), result.result.flight);
  check_finite(check.member("result"), result.result.legs);
  for (std::size_t j = 0; j < result.solves.size(); ++j) {
    const CollocationSolve& solve = result.solves[j];
    const FiniteCheck one = check.member("solves", j);
    one.number("seconds", solve.seconds);
    one.number("objective", solve.objective);
    one.number("collocation_error", solve.collocation_error);
    if (solve.replayed) one.outcome("replayed", *solve.replayed);
    check_finite(one, solve.legs);
  }
  if (result.plan_value) check.outcome("plan_value", *result.plan_value);
  check.number("plan_seconds", result.plan_seconds);
  for (std::size_t j = 0; j < result.plan_waypoints.size(); ++j)
    check.point("plan_waypoints", j, result.plan_waypoints[j]);
  check_finite(check.member("collocation"), result.collocation);
  check.number("result.stats.seconds", result.result.stats.seconds);
}

/// Everything a run of the optimiser keeps between solve() calls.
struct CollocationOptimizer::State {
  Scenario scenario;
  OptimizeSettings settings;
  bool prepared = false;
  std::optional<Plan> plan_made;
  std::optional<Flight> policy;  ///< V's order, the one-by-one chase
  std::optional<optimal_control::Catchable> catchable;
  std::vector<std::vector<int>> preferred, orders;
  std::size_t next_order = 0;
  std::optional<optimal_control::OrderSolve> best;
  OptimizeResult record;
  Stats stats;
  OptimizeProgressCallback progress;
};

CollocationOptimizer::CollocationOptimizer(const Scenario& scenario,
                                           const OptimizeSettings& settings)
    : state_(std::make_unique<State>()) {
  require_point_pursuer(scenario, "the optimal-control solver");
  state_->scenario = scenario;
  state_->settings = settings;
}

CollocationOptimizer::~CollocationOptimizer() = default;

void CollocationOptimizer::setup() {
  (void)validate(state_->scenario);
  state_->settings.validate();
  // The smoothed model (smooth_model.hpp) plays every evader at one speed.
  const EvaderSpec& evaders = state_->scenario.evaders;
  for (double s : evaders.speeds)
    if (s != evaders.speeds.front())
      throw InputError("evaders.speeds", format_number(s),
                       "the optimal-control benchmark models one common evader speed; a "
                       "speed per evader is planned by the tree planner (plan), not polished");
  clear();
}

void CollocationOptimizer::clear() {
  State fresh;
  fresh.scenario = std::move(state_->scenario);
  fresh.settings = std::move(state_->settings);
  *state_ = std::move(fresh);
  state_->record.settings = state_->settings;
}

Stats CollocationOptimizer::solve(const StopCondition& stop) {
  using namespace optimal_control;
  State& s = *state_;
  const auto start = Clock::now();
  // What the inner work honours: the deadline of any time budget (from this call's start) and
  // every cancel flag; the plan, each Ipopt iteration and each order check it.
  const StopCondition inner = stop.external(start);
  bool stopped = false;
  if (!s.prepared) {
    if (s.settings.init == InitialGuess::plan) {
      const auto plan_start = Clock::now();
      PlanOptions options;
      options.stop = inner;
      if (s.progress)
        options.progress = [&](const PlannerProgress& p) {
          s.progress(
              {OptimizeProgress::Phase::plan, p.nodes, s.settings.planner.max_nodes, p.best});
        };
      s.plan_made = plan(s.scenario, s.settings.planner, options);
      s.record.plan_seconds = since(plan_start);
      s.record.plan_value = s.plan_made->result.value();
      s.record.plan_waypoints = s.plan_made->waypoints();
      s.preferred.push_back(s.plan_made->result.order());
    }
    s.policy = fly(s.scenario);
    s.preferred.push_back(s.policy->order);
    s.catchable.emplace(s.scenario,
                        s.plan_made ? s.plan_made->result.flight.escaped() : s.policy->escaped());
    for (std::vector<int>& order : s.preferred) order = s.catchable->reduced(order);
    if (!s.catchable->index.empty())
      s.orders = orders_to_try(s.catchable->index.size(), s.settings, s.preferred);
    s.prepared = true;
  }
  const Scenario& modelled = s.catchable->scenario;
  const GameConstants modelled_game(modelled);
  for (; s.next_order < s.orders.size(); ++s.next_order) {
    if (inner.reached({})) {
      stopped = true;
      break;
    }
    const std::vector<int>& order = s.orders[s.next_order];
    const bool from_plan = s.plan_made && order == s.preferred.front();
    // The plan's path flown in the modelled game is the plan's (the escapers steer nothing).
    const Flight guess = !from_plan ? fly(modelled, PursuerPath(std::vector<Vec2>{}, order))
                         : s.catchable->escapers.empty()
                             ? s.plan_made->result.flight
                             : fly(modelled, PursuerPath(s.plan_made->waypoints(), order));
    OrderSolve solved = solve_order(modelled, modelled_game, s.settings, order, guess,
                                    from_plan ? InitialGuess::plan : InitialGuess::straight, inner);
    lift(solved, *s.catchable, s.scenario);
    s.record.solves.push_back(solved.summary);
    const bool ended_early = solved.stopped;
    if (solved.replayed &&
        (!s.best || solved.replayed->flight.value.better_than(s.best->replayed->flight.value))) {
      s.best = std::move(solved);
      s.record.best_solve = static_cast<int>(s.record.solves.size()) - 1;
    }
    if (s.progress) {
      OptimizeProgress p{OptimizeProgress::Phase::orders, s.next_order + 1, s.orders.size(), {}};
      // As result() reports it: never worse than the starting plan.
      if (s.best) p.best = s.best->replayed->flight.value;
      if (s.plan_made && (!p.best || s.plan_made->result.value().better_than(*p.best)))
        p.best = s.plan_made->result.value();
      s.progress(p);
    }
    if (ended_early) {  // the stop came during this order's solve
      ++s.next_order;
      stopped = true;
      break;
    }
  }
  s.stats.seconds += since(start);
  s.stats.iterations = 0;
  for (const CollocationSolve& solve : s.record.solves) s.stats.iterations += solve.iterations;
  if (stopped) {
    s.stats.termination = inner.termination({});
    s.stats.message = inner.describe({});
  } else {
    s.stats.termination = Termination::completed;
    s.stats.message = "every order solved";
  }
  return s.stats;
}

void CollocationOptimizer::set_progress(OptimizeProgressCallback progress) {
  state_->progress = std::move(progress);
}

Result CollocationOptimizer::result() const {
  const State& s = *state_;
  Result result;
  result.stats = s.stats;
  const bool plan_better =
      s.plan_made &&
      (!s.best || !s.best->replayed->flight.value.better_than(s.plan_made->result.value()));
  if (plan_better) {
    // Polishing never hurts: the plan's own path when no solution beats it.
    result.method = "tree";
    result.flight = s.plan_made->result.flight;
    result.legs = {PursuerLeg(s.plan_made->waypoints())};
  } else if (s.best) {
    result.method = "collocation";
    result.flight = s.best->replayed->flight;
    result.legs = s.best->replayed->legs;
  } else if (s.policy) {
    result.method = "policy";
    result.flight = *s.policy;  // no solve gave a path: the one-by-one policy
  }
  return result;
}

OptimizeResult CollocationOptimizer::report() const {
  const State& s = *state_;
  OptimizeResult out = s.record;
  out.result = result();
  out.kept_plan = out.result.method == "tree";
  if (out.kept_plan) out.best_solve = -1;
  if (s.best) out.collocation = s.best->collocation;
  return out;
}

OptimizeResult optimize(const Scenario& scenario, const OptimizeSettings& settings,
                        const StopCondition& stop, const OptimizeProgressCallback& progress) {
  CollocationOptimizer optimizer(scenario, settings);
  optimizer.setup();
  optimizer.set_progress(progress);
  (void)optimizer.solve(StopCondition::seconds(settings.time_budget) || stop);
  OptimizeResult result = optimizer.report();
  check_finite(FiniteCheck("optimize()", "result."), result);  // docs/numerics.md
  return result;
}

}  // namespace sentinel
