// optimize(): guesses, Ipopt solves with mesh refinement, and the honest re-simulation of
// every solution (docs/optimal_control.md).
#include <IpIpoptApplication.hpp>
#include <IpIpoptData.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "optimal_control/collocation.hpp"
#include "sentinel/error.hpp"
#include "sentinel/format.hpp"
#include "sentinel/optimal_control.hpp"
#include "sentinel/value.hpp"

namespace sentinel {

void OptimizeSettings::validate() const {
  const auto check = [](bool ok, const char* field, const std::string& value, const char* rule) {
    if (!ok) throw InputError(std::string("optimize.") + field, value, rule);
  };
  check(std::isfinite(sharpness) && sharpness > 0.0, "sharpness", format_number(sharpness),
        "must be a finite number > 0 (1/m)");
  check(intervals >= 2 && intervals <= 1000, "intervals", std::to_string(intervals),
        "must be from 2 to 1000 per phase");
  check(std::isfinite(mesh_tolerance) && mesh_tolerance > 0.0, "mesh_tolerance",
        format_number(mesh_tolerance), "must be a finite number > 0 (m)");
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
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData* data, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    if (x) solution_.assign(x, x + n);
    iterations_ = data ? static_cast<std::size_t>(data->iter_count()) : 0;
  }

  const std::vector<double>& solution() const { return solution_; }
  Ipopt::SolverReturn status() const { return status_; }
  std::size_t iterations() const { return iterations_; }

 private:
  const Collocation& c_;
  std::vector<double> start_, solution_;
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
};

SolveOutcome solve(const Collocation& c, std::vector<double> start, const OptimizeSettings& s) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");  // no banner on stdout
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetNumericValue("tol", s.tolerance);
  app->Options()->SetIntegerValue("max_iter", static_cast<int>(s.max_iterations));
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  SolveOutcome out{start, Ipopt::INTERNAL_ERROR, 0};
  if (app->Initialize() != Ipopt::Solve_Succeeded) return out;
  Ipopt::SmartPtr<CollocationNlp> nlp = new CollocationNlp(c, std::move(start));
  app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  out.z = nlp->solution();
  out.status = nlp->status();
  out.iterations = nlp->iterations();
  return out;
}

/// The sampler of a played game's trajectory, cut into phases at the capture times of
/// `order` (an evader that escaped instead ends its phase at its escape).
std::function<Sample(int, double)> trajectory_sampler(const GameReport& report,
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
    const auto it = std::upper_bound(traj.t.begin(), traj.t.end(), t);
    const std::size_t hi = std::min<std::size_t>(it - traj.t.begin(), traj.t.size() - 1);
    const std::size_t lo = hi == 0 ? 0 : hi - 1;
    const double span = traj.t[hi] - traj.t[lo];
    const double a = span > 0.0 ? std::clamp((t - traj.t[lo]) / span, 0.0, 1.0) : 0.0;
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
Radii radii_for(const Game& game) {
  const double depth = game.robust_depth, r = game.capture_radius;
  if (r >= 0.02 * game.arena.scale()) return {r - 8.0 * depth, r - 4.0 * depth, false, true};
  return {0.0, 0.0, true, r > 8.0 * depth};
}

struct Candidate {
  std::vector<PursuerLeg> legs;
  GameReport report;
};

/// The exact model's verdict on a solution: its path flown, then the one-by-one policy in its
/// order. Of the ways to hand over to the policy the best counts: after the whole path, or
/// before its last phase (whose optimum is the one-on-one pursuit the policy flies exactly) —
/// both when open-loop captures are sound (r > 0) — and, for a point capture, the path of
/// each phase up to just before its capture followed by the chase that makes the capture
/// certain, phase after phase.
std::optional<Candidate> replay(const Scenario& scenario, const Collocation& c,
                                const std::vector<double>& z, bool open_loop_captures) {
  std::vector<double> times;
  std::vector<Vec2> points;
  c.pursuer_path(z.data(), times, points);
  const std::vector<double> durations = c.durations(z.data());
  std::vector<double> ends;
  std::partial_sum(durations.begin(), durations.end(), std::back_inserter(ends));
  const std::vector<int>& order = c.problem().order;
  // The path's points in (from, to), without repeats.
  const auto stretch = [&](double from, double to, Vec2 at) {
    std::vector<Vec2> out;
    for (std::size_t k = 0; k < points.size(); ++k) {
      if (times[k] <= from || times[k] >= to) continue;
      if ((points[k] - (out.empty() ? at : out.back())).norm() > 1e-12) out.push_back(points[k]);
    }
    return out;
  };
  constexpr double kBefore = 1.0 - 1e-9;  // strictly before an instant
  std::vector<std::vector<PursuerLeg>> candidates;
  const Vec2 start = scenario.pursuer.position;
  if (open_loop_captures) {
    candidates.push_back({{stretch(-1.0, std::numeric_limits<double>::infinity(), start), -1}});
    if (ends.size() >= 2)
      candidates.push_back({{stretch(-1.0, ends[ends.size() - 2] * (1.0 + 1e-12), start), -1}});
  }
  candidates.push_back({{stretch(-1.0, ends.front() * kBefore, start), -1}});
  if (c.problem().point_capture && ends.size() >= 2) {
    std::vector<PursuerLeg> legs;
    double from = -1.0;
    Vec2 at = start;
    for (std::size_t j = 0; j + 1 < ends.size(); ++j) {
      PursuerLeg leg{stretch(from, ends[j] * kBefore, at), order[j]};
      if (!leg.waypoints.empty()) at = leg.waypoints.back();
      legs.push_back(std::move(leg));
      from = ends[j] * (1.0 + 1e-12);  // the next phase, after its shared capture node
    }
    candidates.push_back(std::move(legs));
  }
  std::optional<Candidate> best;
  for (std::vector<PursuerLeg>& legs : candidates) {
    Candidate candidate{std::move(legs), {}};
    candidate.report = play_legs(scenario, candidate.legs, order);
    if (!best || candidate.report.value.better_than(best->report.value))
      best = std::move(candidate);
  }
  return best;
}

/// Every leg's waypoints, one after the other (what a figure marks as waypoints).
std::vector<Vec2> all_waypoints(const std::vector<PursuerLeg>& legs) {
  std::vector<Vec2> out;
  for (const PursuerLeg& leg : legs)
    out.insert(out.end(), leg.waypoints.begin(), leg.waypoints.end());
  return out;
}

Trajectory collocated_trajectory(const Collocation& c, const std::vector<double>& z) {
  Trajectory t;
  double start = 0.0;
  const std::vector<double> durations = c.durations(z.data());
  for (int j = 0; j < c.phases(); ++j) {
    constexpr int kPerPhase = 60;
    for (int q = (j == 0 ? 0 : 1); q <= kPerPhase; ++q) {
      const double f = static_cast<double>(q) / kPerPhase;
      const Sample s = c.sample(z.data(), j, f);
      t.t.push_back(start + f * durations[static_cast<std::size_t>(j)]);
      t.pursuer.push_back(s.pursuer);
      if (t.evaders.empty()) t.evaders.resize(s.evaders.size());
      for (std::size_t i = 0; i < s.evaders.size(); ++i) t.evaders[i].push_back(s.evaders[i]);
    }
    start += durations[static_cast<std::size_t>(j)];
  }
  return t;
}

struct OrderSolve {
  CollocationSolve summary;
  std::optional<Candidate> replayed;
  Trajectory collocation;
};

/// Solves one order from one guess: a first mesh, then refinement until every interval's
/// error is within tolerance (or the passes run out), then the replay.
OrderSolve solve_order(const Scenario& scenario, const Game& game, const OptimizeSettings& settings,
                       const std::vector<int>& order, const GameReport& guess,
                       InitialGuess guess_kind) {
  const auto start = Clock::now();
  Problem problem;
  const Radii radii = radii_for(game);
  problem.model.k = game.k;
  problem.model.evader_speed = game.evader_speed;
  problem.model.pursuer_speed = game.pursuer_speed;
  problem.model.safe_radius = game.safe_radius;
  problem.model.safe_center = game.safe_center;
  problem.model.model_radius = radii.model;
  problem.model.zeta = settings.sharpness;
  problem.width = game.arena.width;
  problem.height = game.arena.height;
  problem.pursuer_start = scenario.pursuer.position;
  problem.evader_starts = scenario.evaders.positions;
  problem.order = order;
  problem.capture_radius = radii.capture;
  problem.point_capture = radii.point_capture;
  problem.time_limit = game.time_limit;
  problem.regularization = settings.regularization;

  std::vector<double> durations;
  const auto sampler = trajectory_sampler(guess, order, durations);
  auto c = std::make_unique<Collocation>(problem, uniform_meshes(order.size(), settings.intervals));
  std::vector<double> z = c->point_from(sampler, durations, 0.0);
  // s starts at the guess's smallest capture distance.
  const std::vector<double> j0 = c->capture_distances(z.data());
  z[0] = *std::min_element(j0.begin(), j0.end());

  OrderSolve out;
  out.summary.order = order;
  out.summary.guess = guess_kind;
  SolveOutcome solved{};
  for (std::size_t pass = 0;; ++pass) {
    solved = solve(*c, z, settings);
    out.summary.iterations += solved.iterations;
    z = solved.z;
    const auto errors = c->interval_errors(z.data());
    double worst = 0.0;
    for (const auto& phase : errors)
      for (double e : phase) worst = std::max(worst, e);
    out.summary.collocation_error = worst;
    // A mesh is refined only around a converged solution: refining an unconverged one only
    // makes the next solve larger.
    if (worst <= settings.mesh_tolerance || pass >= settings.max_refinements ||
        !converged(solved.status))
      break;
    // Bisect every interval over the tolerance, and move the solution onto the new mesh.
    std::vector<PhaseMesh> meshes;
    bool capped = false;
    for (std::size_t j = 0; j < c->meshes().size(); ++j) {
      const PhaseMesh& old = c->meshes()[j];
      PhaseMesh mesh{0.0};
      for (std::size_t k = 0; k + 1 < old.size(); ++k) {
        if (errors[j][k] > settings.mesh_tolerance) mesh.push_back(0.5 * (old[k] + old[k + 1]));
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
  out.summary.status = status_name(solved.status);
  out.summary.objective = z[0];
  for (const PhaseMesh& mesh : c->meshes()) out.summary.mesh.push_back(mesh.size() - 1);
  out.replayed = replay(scenario, *c, z, radii.open_loop_captures);
  if (out.replayed) {
    out.summary.replayed = out.replayed->report.value;
    out.summary.legs = out.replayed->legs;
    out.summary.waypoints = all_waypoints(out.replayed->legs);
  }
  out.collocation = collocated_trajectory(*c, z);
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
}  // namespace optimal_control

OptimizeResult optimize(const Scenario& scenario, const OptimizeSettings& settings) {
  using namespace optimal_control;
  (void)validate(scenario);
  settings.validate();
  const auto start = Clock::now();
  const Game game(scenario);
  OptimizeResult result;
  result.settings = settings;

  std::optional<Plan> plan_made;
  std::vector<std::vector<int>> preferred;
  if (settings.init == InitialGuess::plan) {
    const auto plan_start = Clock::now();
    plan_made = plan(scenario, settings.planner);
    result.plan_seconds = since(plan_start);
    result.plan_value = plan_made->report.value;
    result.plan_waypoints = plan_made->waypoints;
    preferred.push_back(plan_made->report.order);
  }
  const GameReport policy = play(scenario, {});  // V's order, the one-by-one chase
  preferred.push_back(policy.order);

  std::optional<OrderSolve> best;
  for (const std::vector<int>& order :
       orders_to_try(scenario.evaders.positions.size(), settings, preferred)) {
    const bool from_plan = plan_made && order == plan_made->report.order;
    const GameReport guess = from_plan ? plan_made->report : play(scenario, {}, order);
    OrderSolve solved = solve_order(scenario, game, settings, order, guess,
                                    from_plan ? InitialGuess::plan : InitialGuess::straight);
    result.solves.push_back(solved.summary);
    if (solved.replayed &&
        (!best || solved.replayed->report.value.better_than(best->replayed->report.value))) {
      best = std::move(solved);
      result.best_solve = static_cast<int>(result.solves.size()) - 1;
    }
  }
  const bool plan_better =
      plan_made && (!best || !best->replayed->report.value.better_than(plan_made->report.value));
  if (plan_better) {
    // Polishing never hurts: the plan's own path when no solution beats it.
    result.kept_plan = true;
    result.best_solve = -1;
    result.report = plan_made->report;
    result.waypoints = plan_made->waypoints;
    result.legs = {{plan_made->waypoints, -1}};
  } else if (best) {
    result.report = best->replayed->report;
    result.legs = best->replayed->legs;
    result.waypoints = all_waypoints(result.legs);
  } else {
    result.report = policy;  // no solve gave a path: the one-by-one policy
  }
  if (best) result.collocation = best->collocation;
  result.seconds = since(start);
  return result;
}

}  // namespace sentinel
