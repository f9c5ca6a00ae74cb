// Oracle tests of the optimal-control benchmark (docs/optimal_control.md): the transcription's
// Jacobian against finite differences, the smoothed evader model against the exact one, the
// one-evader solution against the closed-form SPSE value, and the honesty rules (the report is
// the exact replay of its path; a polished plan is never worse than the plan).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "collocation.hpp"
#include "sentinel/error.hpp"
#include "sentinel/evader_model.hpp"
#include "sentinel/io.hpp"
#include "sentinel/optimal_control.hpp"
#include "simulation/simulation_test_support.hpp"
#include "smooth_model.hpp"

namespace sentinel {
namespace {

using namespace optimal_control;

SmoothModel model_of(const GameConstants& game, double model_radius) {
  SmoothModel m;
  m.k = game.one_on_one(0).k;
  m.evader_speed = game.one_on_one(0).evader_speed;
  m.pursuer_speed = game.pursuer_speed;
  m.safe_radius = game.safe_radius;
  m.safe_center = game.safe_center;
  m.model_radius = model_radius;
  m.zeta = 100.0;
  return m;
}

TEST(Collocation, JacobianMatchesCentralDifferencesAtRandomPoints) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> inside(0.3, 4.7);
  for (std::size_t evaders : {2u, 3u}) {
    for (double r : {0.0, 0.3}) {
      for (double k : {1.5, 1.0}) {  // the Apollonius circle, the bisector
        // The capture forms: |p − e| = rc, p = e, and (r = 0 only) approach and chase.
        for (int form : {0, 1, 2}) {
          if (form == 2 && r > 0.0) continue;
          Problem problem;
          problem.point_capture = form == 1;
          problem.chase_captures = form == 2;
          problem.model.k = k;
          problem.model.pursuer_speed = 1.5;
          problem.model.safe_radius = 1.25;
          problem.model.safe_center = {5.0, 2.5};
          problem.model.model_radius = r;
          problem.model.zeta = 10.0;
          problem.pursuer_start = {4.0, 2.5};
          for (std::size_t i = 0; i < evaders; ++i) {
            problem.evader_starts.push_back({0.0, 0.5 + static_cast<double>(i)});
            problem.order.push_back(static_cast<int>(evaders - 1 - i));
          }
          problem.capture_radius = r + 0.05;
          // The chase form: an approach and a chase per capture but the last, which has none.
          const std::size_t phases = form == 2 ? 2 * evaders - 2 : evaders;
          const Collocation c(problem, std::vector<PhaseMesh>(phases, PhaseMesh{0, 0.3, 0.6, 1}));
          for (int trial = 0; trial < 3; ++trial) {
            std::vector<double> z(static_cast<std::size_t>(c.variable_count()));
            for (double& v : z) v = inside(rng);
            std::vector<double> jac(static_cast<std::size_t>(c.jacobian_nonzeros()));
            c.jacobian_values(z.data(), jac.data());
            std::vector<std::vector<double>> dense(
                static_cast<std::size_t>(c.constraint_count()),
                std::vector<double>(static_cast<std::size_t>(c.variable_count()), 0.0));
            for (std::size_t k = 0; k < jac.size(); ++k)
              dense[c.jacobian_rows()[k]][c.jacobian_columns()[k]] += jac[k];
            // Every column by central differences: values where the structure has entries, and
            // nothing where it has none.
            std::vector<double> plus(dense.size()), minus(dense.size());
            for (int col = 0; col < c.variable_count(); ++col) {
              const double h = 1e-6;
              std::vector<double> zp = z, zm = z;
              zp[col] += h;
              zm[col] -= h;
              c.constraints(zp.data(), plus.data());
              c.constraints(zm.data(), minus.data());
              for (std::size_t row = 0; row < dense.size(); ++row) {
                const double fd = (plus[row] - minus[row]) / (2 * h);
                EXPECT_NEAR(dense[row][col], fd, 1e-6 * (1.0 + std::abs(fd)))
                    << evaders << " evaders, r = " << r << ", k = " << k << ", form " << form
                    << ", trial " << trial << ", row " << row << ", column " << col;
              }
            }
            // The objective's gradient too.
            std::vector<double> grad(z.size());
            c.objective_gradient(z.data(), grad.data());
            for (std::size_t v = 0; v < z.size(); ++v) {
              std::vector<double> zp = z, zm = z;
              zp[v] += 1e-6;
              zm[v] -= 1e-6;
              EXPECT_NEAR(grad[v], (c.objective(zp.data()) - c.objective(zm.data())) / 2e-6, 1e-7);
            }
          }
        }
      }
    }
  }
}

// The NLP sees a heading only through cos θ and sin θ: headings stored 2π apart describe the
// same path, and the mesh error (which interpolates them) must say so.
TEST(Collocation, HeadingsTwoPiApartAreTheSamePath) {
  Problem problem;
  problem.model.k = 1.5;
  problem.model.pursuer_speed = 1.5;
  problem.model.safe_radius = 1.25;
  problem.model.safe_center = {5.0, 2.5};
  problem.model.zeta = 10.0;
  problem.pursuer_start = {4.0, 2.5};
  problem.evader_starts = {{0.0, 2.4}};
  problem.order = {0};
  problem.point_capture = true;
  const Collocation c(problem, {PhaseMesh{0, 0.25, 0.5, 0.75, 1}});
  // The pursuer flies left (heading π, where ±π meet), the evader runs right to meet it.
  const auto sample = [&](int, double f) {
    Sample s;
    s.pursuer = {4.0 - 1.5 * f, 2.5 - 0.05 * f};
    s.evaders = {{0.0 + 1.0 * f, 2.4}};
    s.heading = std::numbers::pi + 0.03 * std::sin(6.0 * f);
    return s;
  };
  std::vector<double> z = c.point_from(sample, {1.6}, 0.0);
  std::vector<double> turned = z;
  const std::vector<int> headings = c.heading_variables();
  ASSERT_EQ(headings.size(), 9u);  // 5 nodes, 4 midpoints
  for (std::size_t k = 0; k < headings.size(); k += 2)
    turned[headings[k]] -= 2.0 * std::numbers::pi;
  std::vector<double> g(static_cast<std::size_t>(c.constraint_count())), h(g.size());
  c.constraints(z.data(), g.data());
  c.constraints(turned.data(), h.data());
  for (std::size_t row = 0; row < g.size(); ++row) EXPECT_NEAR(g[row], h[row], 1e-12) << row;
  const auto a = c.interval_errors(z.data()), b = c.interval_errors(turned.data());
  for (std::size_t k = 0; k < a[0].size(); ++k) EXPECT_NEAR(a[0][k], b[0][k], 1e-12) << k;
}

TEST(SmoothModel, HeadsWhereTheExactModelHeadsAwayFromTheSwitch) {
  // Where the evader is clearly catchable (F > 0.2 m, so the sigmoid is 1 to 1e-8) and its x*
  // is inside the arena (the smoothed model does not clip), both models agree.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(0.0, 5.0);
  int compared = 0;
  for (double r : {0.0, 0.2}) {
    for (double k : {1.0, 1.5}) {
      Scenario sc = default_scenario();
      sc.pursuer.speed = k;
      sc.pursuer.capture_radius = r;
      const GameConstants game(sc);
      const SmoothModel m = model_of(game, r);
      for (int trial = 0; trial < 400; ++trial) {
        const Vec2 p{x(rng), x(rng)}, e{x(rng) * 0.6, x(rng)};
        if ((e - p).norm() < r + 0.2 || game.in_safe_house(e)) continue;
        const EvaderIntent exact = evader_intent(game.one_on_one(0), p, e);
        const std::optional<double> spse = spse_value(game.one_on_one(0), p, e);
        if (exact.escaping || !spse || *spse < 0.2) continue;
        if (!game.arena.contains(exact.nearest, -1e-6)) continue;
        const Vec2 v = evader_velocity<double>(m, p, e) / game.one_on_one(0).evader_speed;
        EXPECT_NEAR((v - exact.heading).norm(), 0.0, 1e-7)
            << "r " << r << " k " << k << " p " << p.transpose() << " e " << e.transpose();
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 300);
}

TEST(SmoothModel, TheSigmoidNeverOverflows) {
  EXPECT_EQ(sigmoid(1e6), 1.0);
  EXPECT_EQ(sigmoid(-1e6), 0.0);
  EXPECT_DOUBLE_EQ(sigmoid(0.0), 0.5);
  EXPECT_NEAR(sigmoid(2.0) + sigmoid(-2.0), 1.0, 1e-15);
}

OptimizeSettings quick_settings() {
  OptimizeSettings s;
  s.intervals = 8;
  s.max_refinements = 1;
  s.max_iterations = 400;
  s.planner.max_nodes = 100;
  return s;
}

TEST(Optimize, OneEvaderReachesTheClosedFormSpseValue) {
  // k = 1.5 with r = 0 and r = 0.3, and k = 1 with r = 0 (the chase form: one approach, J =
  // F at its end).
  for (const auto& [r, k] : {std::pair{0.0, 1.5}, std::pair{0.3, 1.5}, std::pair{0.0, 1.0}}) {
    Scenario sc = default_scenario();
    sc.evaders.positions.resize(1);
    sc.pursuer.capture_radius = r;
    sc.pursuer.speed = k * sc.evaders.speed;
    const GameConstants game(sc);
    const double spse =
        *spse_value(game.one_on_one(0), sc.pursuer.position, sc.evaders.positions[0]);
    OptimizeSettings s = quick_settings();
    s.init = InitialGuess::straight;
    const OptimizeResult result = optimize(sc, s);
    ASSERT_EQ(result.solves.size(), 1u);
    const CollocationSolve& solve = result.solves[0];
    EXPECT_EQ(solve.status, "solved");
    EXPECT_NEAR(solve.objective, spse, 1e-3);
    ASSERT_TRUE(solve.replayed);
    EXPECT_EQ(solve.replayed->escapes, 0);
    EXPECT_NEAR(solve.replayed->distance, spse, 1e-3);
    EXPECT_LT(solve.collocation_error, 1e-5);
  }
}

TEST(Optimize, TheReportIsTheExactReplayOfItsPath) {
  // Heavy and numerical: the Release pass checks it; the sanitizer pass (looking for memory
  // errors, which the lighter tests of the same code find as well) leaves it out.
  if (SENTINEL_TEST_SCALE > 1) GTEST_SKIP() << "run by the Release pass";

  Scenario sc = default_scenario();
  sc.pursuer.capture_radius = 0.4;
  OptimizeSettings s = quick_settings();
  s.init = InitialGuess::straight;
  const OptimizeResult result = optimize(sc, s);
  const Flight again = fly(sc, result.result.path());
  EXPECT_EQ(again.value, result.result.flight.value);
  ASSERT_EQ(result.solves.size(), 2u);  // both orders of two evaders
  for (const CollocationSolve& solve : result.solves) {
    ASSERT_TRUE(solve.replayed);
    EXPECT_EQ(fly(sc, PursuerPath(solve.legs, solve.order)).value, *solve.replayed);
  }
  ASSERT_GE(result.best_solve, 0);
  EXPECT_EQ(*result.solves[static_cast<std::size_t>(result.best_solve)].replayed,
            result.result.flight.value);
}

TEST(Optimize, TheSolveReportedIsTheBestByItsReplayNotByItsObjective) {
  // The NLP's objective is the smoothed model's; only the exact replay counts (docs/
  // optimal_control.md, "Honest value"). In this game the two disagree: the order whose
  // objective is largest lets every evader escape when flown, so a choice by objective fails.
  if (SENTINEL_TEST_SCALE > 1) GTEST_SKIP() << "run by the Release pass";
  const Scenario sc = load_scenario(std::string(SENTINEL_SOURCE_DIR) +
                                    "/bench/scenarios/e03_k2.0_r0.5_thesis.yaml");
  OptimizeSettings s = quick_settings();
  s.init = InitialGuess::straight;
  const OptimizeResult result = optimize(sc, s);
  ASSERT_EQ(result.solves.size(), 6u);
  std::size_t by_objective = 0;
  for (std::size_t i = 0; i < result.solves.size(); ++i) {
    const CollocationSolve& solve = result.solves[i];
    ASSERT_TRUE(solve.replayed) << i;
    EXPECT_FALSE(solve.replayed->better_than(result.result.flight.value)) << "solve " << i;
    if (solve.objective > result.solves[by_objective].objective) by_objective = i;
  }
  ASSERT_GE(result.best_solve, 0);
  // The guard that keeps this test meaningful: picking by objective gives a worse game here.
  ASSERT_TRUE(result.result.flight.value.better_than(*result.solves[by_objective].replayed))
      << "the largest objective is also the best replay: find a game where they disagree";
  EXPECT_EQ(*result.solves[static_cast<std::size_t>(result.best_solve)].replayed,
            result.result.flight.value);
}

TEST(Optimize, APolishedPlanIsNeverWorseThanThePlan) {
  // Heavy and numerical: the Release pass checks it; the sanitizer pass (looking for memory
  // errors, which the lighter tests of the same code find as well) leaves it out.
  if (SENTINEL_TEST_SCALE > 1) GTEST_SKIP() << "run by the Release pass";

  Scenario sc = default_scenario();
  sc.pursuer.capture_radius = 0.4;
  const OptimizeResult result = optimize(sc, quick_settings());
  ASSERT_TRUE(result.plan_value);
  EXPECT_FALSE(result.plan_value->better_than(result.result.flight.value));
  EXPECT_EQ(result.kept_plan, result.best_solve < 0);
  EXPECT_EQ(fly(sc, result.result.path()).value, result.result.flight.value);
}

TEST(Optimize, WithRZeroTheCapturesAreLeftToChasesAndThePlanIsNeverBeaten) {
  // The built-in scenario, r = 0: an open-loop capture is a coincidence, so every reported
  // path ends its legs before a capture and leaves it to a chase or the policy.
  const Scenario sc = default_scenario();
  const OptimizeResult result = optimize(sc, quick_settings());
  ASSERT_TRUE(result.plan_value);
  EXPECT_FALSE(result.plan_value->better_than(result.result.flight.value));
  EXPECT_EQ(fly(sc, result.result.path()).value, result.result.flight.value);
  for (const CaptureEvent& capture : result.result.flight.captures)
    EXPECT_FALSE(capture.knife_edge);
  for (const CollocationSolve& solve : result.solves) {
    EXPECT_EQ(solve.status, "solved");
    ASSERT_TRUE(solve.replayed);
    EXPECT_EQ(solve.replayed->escapes, 0);
    // The replay comes within a centimetre of the NLP's own value.
    EXPECT_NEAR(solve.replayed->distance, solve.objective, 0.01);
  }
}

// Thesis Fig. 5.3a (SP2E, k = 1, r = 0; docs/scenarios/thesis-fig5.3a.yaml): with equal
// speeds the point capture p = e never converged (iteration limit from both guesses). In the
// chase form (docs/optimal_control.md "Captures") the solve from the plan converges, and its
// replay beats the plan.
TEST(Optimize, EqualSpeedsWithPointCaptureConvergeInTheChaseForm) {
  // Heavy and numerical: the Release pass checks it; the sanitizer pass (looking for memory
  // errors, which the lighter tests of the same code find as well) leaves it out.
  if (SENTINEL_TEST_SCALE > 1) GTEST_SKIP() << "run by the Release pass";

  const Scenario sc = parse_scenario(R"(
arena: {width: 5.0, height: 5.0}
safe_house: {center: [5.0, 2.5], radius: 1.25}
pursuer: {position: [3.75, 2.5], speed: 1.0, capture_radius: 0.0}
evaders:
  speed: 1.0
  positions: [[0.0, 0.25], [0.0, 1.25]]
)");
  OptimizeSettings s;
  s.planner.max_nodes = 200;
  const OptimizeResult result = optimize(sc, s);
  ASSERT_TRUE(result.plan_value);
  ASSERT_EQ(result.plan_value->escapes, 0);
  int converged_beyond_the_plan = 0;
  for (const CollocationSolve& solve : result.solves) {
    ASSERT_TRUE(solve.replayed);
    EXPECT_EQ(fly(sc, PursuerPath(solve.legs, solve.order)).value, *solve.replayed);
    if ((solve.status == "solved" || solve.status == "acceptable") &&
        !result.plan_value->better_than(*solve.replayed) && solve.replayed->escapes == 0)
      ++converged_beyond_the_plan;
  }
  EXPECT_GE(converged_beyond_the_plan, 1);
  EXPECT_FALSE(result.kept_plan);
  EXPECT_EQ(fly(sc, result.result.path()).value, result.result.flight.value);
}

// One result type for every method: the tree's plan and the solver's polish are both a
// Result, and replaying either gives its report.
TEST(Optimize, EveryMethodsSolutionReplaysToItsReport) {
  // Heavy and numerical: the Release pass checks it, as its siblings above.
  if (SENTINEL_TEST_SCALE > 1) GTEST_SKIP() << "run by the Release pass";
  Scenario sc = default_scenario();
  sc.pursuer.capture_radius = 0.4;
  const OptimizeResult polished = optimize(sc, quick_settings());
  const Plan plan_made = plan(sc, quick_settings().planner);
  for (const Result& solution : {polished.result, plan_made.result}) {
    EXPECT_EQ(fly(sc, solution.path()).value, solution.flight.value) << solution.method;
    EXPECT_FALSE(solution.legs.empty()) << solution.method;
  }
  EXPECT_EQ(plan_made.result.method, "tree");
  EXPECT_EQ(polished.result.method, polished.kept_plan ? "tree" : "collocation");
}

// An evader that escapes in the plan is left out of the NLP, which polishes the others'
// captures; every path is still replayed with it in the game, and named in its indices.
TEST(Optimize, AnEvaderThatEscapesInThePlanIsLeftOutOfTheNlpButNotOfTheReplay) {
  Scenario sc = default_scenario();  // bench/scenarios/e02_k1.0_r0.2_thesis
  sc.pursuer.position = {4.0, 2.5};
  sc.pursuer.speed = 1.0;
  sc.pursuer.capture_radius = 0.2;
  sc.evaders.positions = {{0.0, 0.28}, {0.0, 4.78}};
  const OptimizeResult result = optimize(sc, quick_settings());
  ASSERT_TRUE(result.plan_value);
  ASSERT_EQ(result.plan_value->escapes, 1);
  ASSERT_FALSE(result.solves.empty());
  for (const CollocationSolve& solve : result.solves) {
    EXPECT_EQ(solve.mesh.size(), 1u);   // one phase: the escaper has none
    EXPECT_EQ(solve.order.size(), 2u);  // both evaders, in the scenario's indices
    ASSERT_TRUE(solve.replayed);
    EXPECT_EQ(fly(sc, PursuerPath(solve.legs, solve.order)).value, *solve.replayed);
    EXPECT_EQ(solve.replayed->escapes, 1);
  }
  EXPECT_FALSE(result.plan_value->better_than(result.result.flight.value));
  EXPECT_EQ(fly(sc, result.result.path()).value, result.result.flight.value);
}

// Arena units: the same game drawn 400 times larger (lengths and speeds scaled, times
// unchanged) has the same solution, scaled. Two evaders, a slow pursuer with a large radius,
// from the straight chase: both orders converge.
TEST(Optimize, TheSolutionScalesWithTheArena) {
  // Heavy and numerical: the Release pass checks it; the sanitizer pass (looking for memory
  // errors, which the lighter tests of the same code find as well) leaves it out.
  if (SENTINEL_TEST_SCALE > 1) GTEST_SKIP() << "run by the Release pass";

  Scenario small = default_scenario();
  small.pursuer.position = {4.0, 2.5};
  small.pursuer.speed = 1.2;
  small.pursuer.capture_radius = 0.5;
  small.evaders.speed = 1.0;
  small.evaders.positions = {{0.0, 1.0}, {0.0, 3.0}};
  const double f = 400.0;
  // Lengths and speeds both times f: the same game, its times unchanged.
  const Scenario large = simulation_test::in_other_units(small, f, f);
  OptimizeSettings s = quick_settings();
  s.init = InitialGuess::straight;
  const OptimizeResult a = optimize(small, s), b = optimize(large, s);
  ASSERT_EQ(a.solves.size(), b.solves.size());
  int solved = 0;
  for (std::size_t k = 0; k < a.solves.size(); ++k) {
    EXPECT_EQ(a.solves[k].status, b.solves[k].status);
    if (a.solves[k].status != "solved") continue;
    ++solved;
    EXPECT_NEAR(b.solves[k].objective / f, a.solves[k].objective, 1e-6);
  }
  EXPECT_GE(solved, 1);
  EXPECT_EQ(a.result.flight.value.escapes, b.result.flight.value.escapes);
  EXPECT_NEAR(b.result.flight.value.distance / f, a.result.flight.value.distance, 1e-6);
}

TEST(OptimizeSettings, BadSettingsNameTheField) {
  const auto field_of = [](const OptimizeSettings& s) {
    try {
      s.validate();
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("none");
  };
  OptimizeSettings s;
  EXPECT_EQ(field_of(s), "none");
  s.sharpness = 0.0;
  EXPECT_EQ(field_of(s), "optimize.sharpness");
  s = {};
  s.sharpness = std::nan("");
  EXPECT_EQ(field_of(s), "optimize.sharpness");
  s = {};
  s.intervals = 0;
  EXPECT_EQ(field_of(s), "optimize.intervals");
  s = {};
  s.mesh_tolerance = -1.0;
  EXPECT_EQ(field_of(s), "optimize.mesh_tolerance");
  s = {};
  s.max_iterations = 0;
  EXPECT_EQ(field_of(s), "optimize.max_iterations");
  s = {};
  s.all_orders_up_to = 6;
  EXPECT_EQ(field_of(s), "optimize.all_orders_up_to");
  s = {};
  s.planner.max_nodes = 0;
  EXPECT_EQ(field_of(s), "planner.max_nodes");
}

}  // namespace
}  // namespace sentinel
