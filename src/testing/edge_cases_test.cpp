// Numerical edge cases (issue 13, hardening), swept through every public function that returns
// numbers: the evader model (target point, capture or escape), the value V, the continuous-time
// simulation of a simple pursuer path and the tree planner with a few nodes. Cases: the pursuer
// on an evader and a hair either side of the capture radius, k = 1 and k a hair above it,
// evaders colinear with the pursuer and the safe-house centre, players at every corner and on
// every edge, evaders a hair outside the safe disk, the pursuer inside the safe house, a 1 mm and
// a 1,000 km arena, speeds from 1e-3 to 1e3 m/s. Each result must hold no NaN or unexpected
// infinity and agree with an independent reference: the closed forms of docs/model.md §3
// (Apollonius circle, bisector), a brute force over a grid of the dominance region, and the
// invariance of the game under scaling lengths and speeds. Inputs outside the model must be
// refused by validate() with an InputError naming the field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <regex>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "failure_messages.hpp"
#include "sentinel/error.hpp"
#include "sentinel/evader_model.hpp"
#include "sentinel/finite.hpp"
#include "sentinel/flight.hpp"
#include "sentinel/planner.hpp"
#include "sentinel/scenario.hpp"
#include "sentinel/simulation.hpp"
#include "sentinel/value.hpp"
#include "simulation/simulation_test_support.hpp"

namespace sentinel {
namespace {

using test_support::fmt;

constexpr double kEdgeInf = std::numeric_limits<double>::infinity();

struct EdgeCase {
  std::string name;
  Scenario scenario;
};

std::string edge_describe(const Scenario& sc) {
  std::string s = "arena " + fmt(sc.arena.width) + " x " + fmt(sc.arena.height) +
                  ", d = " + fmt(sc.safe_house.center) + ", rs = " + fmt(sc.safe_house.radius) +
                  ", p = " + fmt(sc.pursuer.position) + ", vP = " + fmt(sc.pursuer.speed) +
                  ", r = " + fmt(sc.pursuer.capture_radius) + ", vE = " + fmt(sc.evaders.speed) +
                  ", dt = " + fmt(sc.simulation.time_step) +
                  ", limit = " + fmt(sc.simulation.time_limit) + ", evaders";
  for (const Vec2& e : sc.evaders.positions) {
    s += ' ';  // piece by piece: GCC 12 warns falsely on "literal" + std::string
    s += fmt(e);
  }
  return s;
}

/// The thesis arena (5 m, half-disk safe house of radius 1.25 m at (5, 2.5)), vE = 1, vP = k.
Scenario edge_thesis(const Vec2& p, std::vector<Vec2> evaders, double k, double r) {
  Scenario sc = simulation_test::thesis_scenario(p, std::move(evaders), k, r);
  sc.simulation.time_step = 0.1;
  return sc;
}

// ----- An independent walk over the numbers of each result ---------------------------------

void edge_note(std::vector<std::string>& bad, const std::string& name, double v) {
  if (!std::isfinite(v)) bad.push_back(name + " = " + fmt(v));
}
void edge_note(std::vector<std::string>& bad, const std::string& name, const Vec2& x) {
  edge_note(bad, name + ".x", x.x());
  edge_note(bad, name + ".y", x.y());
}
/// An outcome's distance is +∞ exactly when nothing is captured; never NaN or −∞.
void edge_note_outcome(std::vector<std::string>& bad, const std::string& name, const Outcome& o,
                       bool captures) {
  if (std::isnan(o.distance) || o.distance == -kEdgeInf || (captures && std::isinf(o.distance)) ||
      (!captures && o.distance != kEdgeInf))
    bad.push_back(name + ".distance = " + fmt(o.distance) + (captures ? " (with" : " (without") +
                  " captures)");
  if (o.escapes < 0) bad.push_back(name + ".escapes = " + std::to_string(o.escapes));
}

std::vector<std::string> edge_bad_numbers(const Flight& report) {
  std::vector<std::string> bad;
  edge_note_outcome(bad, "value", report.value, !report.captures.empty());
  for (const CaptureEvent& c : report.captures) {
    const std::string name = "captures[" + std::to_string(c.evader) + "]";
    edge_note(bad, name + ".time", c.time);
    edge_note(bad, name + ".point", c.point);
    edge_note(bad, name + ".distance", c.distance);
  }
  const Trajectory& tr = report.trajectory;
  for (std::size_t j = 0; j < tr.t.size(); ++j) {
    if (!std::isfinite(tr.t[j]) || !tr.pursuer[j].allFinite()) {
      edge_note(bad, "trajectory.t[" + std::to_string(j) + "]", tr.t[j]);
      edge_note(bad, "trajectory.pursuer[" + std::to_string(j) + "]", tr.pursuer[j]);
    }
    for (std::size_t i = 0; i < tr.evaders.size(); ++i)
      if (!tr.evaders[i][j].allFinite())
        edge_note(bad, "trajectory.evaders[" + std::to_string(i) + "][" + std::to_string(j) + "]",
                  tr.evaders[i][j]);
  }
  edge_note(bad, "final_state.time", report.final_state.time);
  edge_note(bad, "final_state.pursuer", report.final_state.pursuer);
  for (const EvaderState& e : report.final_state.evaders) {
    edge_note(bad, "final_state.evader", e.position);
    edge_note(bad, "final_state.event_time", e.event_time);
  }
  if (bad.size() > 5) bad.resize(5);
  return bad;
}

std::string edge_join(const std::vector<std::string>& bad) {
  std::string s;
  for (const std::string& b : bad) {
    s += b;
    s += "; ";
  }
  return s;
}

// ----- Independent references ----------------------------------------------------------------

/// The one-on-one value |x* − d| − rs in closed form (docs/model.md §3) for r = 0 where x* is
/// the unclipped nearest point of the Apollonius circle (k > 1) or of the bisector's half-plane
/// (k = 1) and lies in the arena: +∞ when d itself is in D (escape), nothing when the closed form
/// does not apply (x* outside the arena, or too near a decision to call).
std::optional<double> edge_closed_form_value(const Scenario& sc, const Vec2& p, const Vec2& e) {
  if (sc.pursuer.capture_radius != 0.0) return std::nullopt;
  const double k = sc.speed_ratio();
  const Vec2 d = sc.safe_house.center;
  const double rs = sc.safe_house.radius, scale = sc.arena.scale();
  Vec2 x;
  if (k == 1.0) {
    const Vec2 n = (e - p).normalized();
    const double s = (d - 0.5 * (p + e)).dot(n);  // > 0: d on the evader's side
    if (s > 1e-9 * scale) return kEdgeInf;
    if (s > -1e-9 * scale) return std::nullopt;
    x = d - s * n;
  } else if (k > 1.0 + 1e-3) {
    const Vec2 c = (k * k * e - p) / (k * k - 1.0);
    const double R = k * (e - p).norm() / (k * k - 1.0);
    const double dc = (d - c).norm();
    if (dc < R - 1e-9 * scale) return kEdgeInf;
    if (dc < R + 1e-9 * scale) return std::nullopt;
    x = c + R * (d - c) / dc;
  } else {
    return std::nullopt;  // k a hair above 1: the closed form divides by k² − 1 (see below)
  }
  if (!sc.arena.contains(x, -1e-9 * scale)) return std::nullopt;
  const double J = (x - d).norm() - rs;  // < 0: x* inside the safe disk, an escape
  if (std::abs(J) < 1e-9 * scale) return std::nullopt;
  return J < 0.0 ? kEdgeInf : J;
}

/// Brute force over a grid of the arena: the smallest |x − d| − rs over grid points of D ∩ X
/// (the one-on-one value from above), and whether a grid point of Xsafe lies well inside D.
struct EdgeGridResult {
  double best = kEdgeInf;  ///< over grid points in D ∩ X
  bool safe_point_inside = false;
  std::size_t points_in_region = 0;
};
EdgeGridResult edge_grid_search(const GameConstants& game, const Vec2& p, const Vec2& e, int cells,
                                double inside_margin) {
  EdgeGridResult out;
  for (int a = 0; a <= cells; ++a)
    for (int b = 0; b <= cells; ++b) {
      const Vec2 x(game.arena.width * a / cells, game.arena.height * b / cells);
      const double margin = dominance_margin(game.one_on_one(0), p, e, x);
      if (margin < 0.0) continue;
      ++out.points_in_region;
      out.best = std::min(out.best, game.capture_distance(x));
      if (margin > inside_margin && game.in_safe_house(x)) out.safe_point_inside = true;
    }
  return out;
}

// ----- The sweep every case goes through -------------------------------------------------------

struct EdgeSweepOptions {
  bool grid = true;     ///< brute force of x* over a grid
  bool planner = true;  ///< plan with a few nodes
};

/// Runs every public number-returning function on `sc` and checks the results.
void edge_sweep(const Scenario& sc, const EdgeSweepOptions& options = {}) {
  SCOPED_TRACE(edge_describe(sc));
  ASSERT_NO_THROW((void)validate(sc));
  const GameConstants game(sc);
  const double scale = sc.arena.scale();
  const GameState state = GameState::initial(sc, game);
  const Vec2 p = sc.pursuer.position;

  // The evader model, evader by evader.
  for (std::size_t i = 0; i < sc.evader_count(); ++i) {
    SCOPED_TRACE("evader " + std::to_string(i));
    const Vec2 e = sc.evaders.positions[i];
    const bool captured_at_start = (e - p).norm() <= game.capture_radius + game.epsilon;
    EXPECT_EQ(state.evaders[i].status == EvaderStatus::captured, captured_at_start);
    if (captured_at_start) continue;
    const EvaderIntent intent = evader_intent(game.one_on_one(0), p, e);
    std::vector<std::string> bad;
    edge_note(bad, "target", intent.target);
    edge_note(bad, "heading", intent.heading);
    edge_note(bad, "nearest", intent.nearest);
    edge_note(bad, "nearest_heading", intent.nearest_heading);
    EXPECT_TRUE(bad.empty()) << "evader_intent: " << edge_join(bad);
    if (!bad.empty()) continue;
    EXPECT_TRUE(game.arena.contains(intent.target, 1e-9 * scale)) << fmt(intent.target);
    const double heading_norm = intent.heading.norm();
    EXPECT_TRUE(heading_norm == 0.0 || std::abs(heading_norm - 1.0) < 1e-12) << heading_norm;
    // The target is in D (up to rounding, relative to the distances involved).
    EXPECT_GE(dominance_margin(game.one_on_one(0), p, e, intent.nearest),
              -1e-9 * (scale + (e - p).norm() + game.capture_radius))
        << "x* = " << fmt(intent.nearest) << " is not in D";
    const std::optional<double> spse = spse_value(game.one_on_one(0), p, e);
    EXPECT_EQ(spse.has_value(), !intent.escaping);
    if (spse) {
      EXPECT_TRUE(std::isfinite(*spse)) << *spse;
      EXPECT_GE(*spse, -1e-9 * scale);
    }
    // The closed forms (r = 0).
    const std::optional<double> closed = edge_closed_form_value(sc, p, e);
    if (closed) {
      if (std::isinf(*closed)) {
        EXPECT_TRUE(intent.escaping) << "closed form: d is in D";
      } else {
        ASSERT_TRUE(spse.has_value()) << "closed form: caught at J = " << fmt(*closed);
        EXPECT_NEAR(*spse, *closed, 1e-9 * scale);
      }
    }
    // Brute force: no grid point of D is nearer the safe house than x*; one at most a grid
    // cell's diagonal farther is there when D holds many grid points; a safe-house grid point
    // well inside D means an escape.
    if (options.grid) {
      const int cells = 120;
      const double h = scale / cells;
      const EdgeGridResult grid =
          edge_grid_search(game, p, e, cells, 4.0 * game.one_on_one(0).k * h);
      if (grid.safe_point_inside) {
        EXPECT_TRUE(intent.escaping) << "grid finds D ∩ Xsafe";
      }
      if (spse) {
        EXPECT_GE(grid.best, *spse - 1e-9 * scale) << "a grid point of D beats x*";
        if (grid.points_in_region > 400 && *spse > 4.0 * h) {
          EXPECT_LE(grid.best, *spse + 4.0 * h) << grid.points_in_region << " points in D";
        }
      }
    }
  }

  // V of the initial state.
  const ValueResult v = state_value(game, state);
  {
    std::vector<std::string> bad;
    if (std::isnan(v.outcome.distance) || v.outcome.distance == -kEdgeInf)
      bad.push_back("V.distance = " + fmt(v.outcome.distance));
    EXPECT_TRUE(bad.empty()) << edge_join(bad);
    std::vector<int> sorted = v.order;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(sorted.size(), state.free_count());
    EXPECT_TRUE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
  }
  // One evader: V is its one-on-one value (docs/model.md §3, §5).
  if (sc.evader_count() == 1 && state.free_count() == 1) {
    const std::optional<double> spse = spse_value(game.one_on_one(0), p, sc.evaders.positions[0]);
    EXPECT_EQ(v.outcome.escapes, spse ? 0 : 1);
    if (spse) {
      EXPECT_NEAR(v.outcome.distance, *spse, 1e-6 * scale);
    }
  }

  // The continuous-time simulation: the one-by-one policy from the start, and a flight to the
  // arena's centre then the policy.
  const Flight policy = fly(sc);
  {
    const std::vector<std::string> bad = edge_bad_numbers(policy);
    EXPECT_TRUE(bad.empty()) << "play(policy): " << edge_join(bad);
    EXPECT_EQ(policy.value.escapes, v.outcome.escapes) << "replay of V's policy";
    if (policy.value.escapes == v.outcome.escapes && std::isfinite(v.outcome.distance)) {
      EXPECT_NEAR(policy.value.distance, v.outcome.distance, 1e-5 * scale);
    }
    EXPECT_EQ(policy.captures.size() + policy.escaped().size(), sc.evader_count());
  }
  const Vec2 centre(0.5 * sc.arena.width, 0.5 * sc.arena.height);
  const Flight flown = fly(sc, PursuerPath(std::vector<Vec2>{centre}));
  {
    const std::vector<std::string> bad = edge_bad_numbers(flown);
    EXPECT_TRUE(bad.empty()) << "play(centre): " << edge_join(bad);
    EXPECT_EQ(flown.captures.size() + flown.escaped().size(), sc.evader_count());
    for (const CaptureEvent& c : flown.captures) {
      EXPECT_NEAR(c.distance, game.capture_distance(c.point), 1e-12 * scale);
      EXPECT_GE(c.distance, -1e-9 * scale) << "captured inside the safe house";
      EXPECT_LE(c.time, sc.simulation.time_limit);
    }
  }

  // The tree planner with a few nodes: never worse than the policy from the start.
  if (options.planner) {
    PlannerSettings settings;
    settings.max_nodes = 12;
    settings.threads = 1;
    PlanOptions keep;
    keep.keep_tree = true;
    const Plan plan_made = plan(sc, settings, keep);
    const std::vector<std::string> bad = edge_bad_numbers(plan_made.result.flight);
    EXPECT_TRUE(bad.empty()) << "plan: " << edge_join(bad);
    // Every node of the tree (each a sampled pursuer position, steered to) lies in the arena:
    // the samples scale with it.
    for (const PlanTree::Node& node : plan_made.tree->nodes)
      EXPECT_TRUE(sc.arena.contains(node.position, 1e-9 * scale))
          << "node pursuer " << fmt(node.position);
    for (const Vec2& w : plan_made.waypoints()) {
      EXPECT_TRUE(w.allFinite()) << fmt(w);
      EXPECT_TRUE(sc.arena.contains(w, 1e-9 * scale)) << fmt(w);
    }
    EXPECT_LE(plan_made.result.flight.value.escapes, policy.value.escapes);
    if (plan_made.result.flight.value.escapes == policy.value.escapes &&
        std::isfinite(policy.value.distance)) {
      EXPECT_GE(plan_made.result.flight.value.distance, policy.value.distance - 1e-6 * scale);
    }
  }
}

// ----- The pursuer on an evader, and a hair either side of the capture radius ----------------

TEST(EdgeCasesCaptureRadius, PursuerOnTheEvaderAndAHairEitherSideOfR) {
  // Along four directions, at distances around r: exactly r(1 ± 1e-9), r ± 1e-12, and far
  // enough out (1e-6, 1e-3 relative) that the evader is free with a speck of a dominance region.
  const std::vector<Vec2> directions = {{-1.0, 0.0}, {0.0, 1.0}, {0.6, -0.8}, {1.0, 0.0}};
  const Vec2 e(1.0, 2.5);
  int free_cases = 0, captured_cases = 0;
  for (const double r : {0.0, 0.3}) {
    std::vector<double> distances = {0.0};
    if (r > 0.0)
      for (double f : {1.0 - 1e-9, 1.0 + 1e-9, 1.0 - 1e-6, 1.0 + 1e-6, 1.0 + 1e-3}) {
        distances.push_back(r * f);
      }
    if (r > 0.0) {
      distances.push_back(r - 1e-12);
      distances.push_back(r + 1e-12);
    } else {
      distances.insert(distances.end(), {1e-12, 1e-9, 1e-6});
    }
    for (const Vec2& u : directions)
      for (const double distance : distances)
        for (const double k : {1.0, 1.5}) {
          const Vec2 p = e + distance * u;
          // A second evader far from both keeps the game going after the first capture.
          const Scenario sc = edge_thesis(p, {e, {0.0, 4.5}}, k, r);
          SCOPED_TRACE("distance " + fmt(distance) + " from the evader");
          const GameConstants game(sc);
          const bool captured = distance <= r + game.epsilon;
          EXPECT_EQ(GameState::initial(sc, game).evaders[0].status == EvaderStatus::captured,
                    captured);
          (captured ? captured_cases : free_cases) += 1;
          edge_sweep(sc, {.grid = true, .planner = (SENTINEL_TEST_SCALE == 1 && k == 1.5)});
          if (captured) {
            // Caught where it stands, at t = 0, at its own distance from the safe house.
            const Flight report = fly(sc);
            ASSERT_FALSE(report.captures.empty());
            EXPECT_EQ(report.captures.front().evader, 0);
            EXPECT_EQ(report.captures.front().time, 0.0);
            EXPECT_EQ(report.captures.front().point, e);
          }
        }
  }
  EXPECT_GT(free_cases, 20);
  EXPECT_GT(captured_cases, 20);
}

TEST(EdgeCasesCaptureRadius, AFreeEvaderAHairOutsideRIsCaughtAtOnceByThePursuit) {
  // |p − e| = r(1 + 1e-6): D is a speck around e, x* is a hair from e, the pursuit is one tiny
  // step: the capture is where the evader stands, J = |e − d| − rs, to the speck's size.
  // D lies within (|w| − r)/(k − 1) of e, so k well above 1 (nearer 1 it is a long sliver
  // along the p–e axis, and the capture comes later: edge_sweep covers those).
  for (const double k : {1.1, 1.5, 3.0})
    for (const Vec2& u : {Vec2(1.0, 0.0), Vec2(0.0, -1.0), Vec2(-0.8, 0.6)}) {
      const double r = 0.3;
      const Vec2 e(1.0, 2.5);
      const Scenario sc = edge_thesis(e + r * (1.0 + 1e-6) * u, {e}, k, r);
      SCOPED_TRACE(edge_describe(sc));
      const GameConstants game(sc);
      const Flight report = fly(sc);
      ASSERT_EQ(report.captures.size(), 1u);
      EXPECT_NEAR(report.captures[0].distance, game.capture_distance(e), 1e-5);
      EXPECT_LT(report.captures[0].time, 1e-5);
      EXPECT_TRUE(edge_bad_numbers(report).empty()) << edge_join(edge_bad_numbers(report));
    }
}

// ----- k = 1 and a hair above it -------------------------------------------------------------

TEST(EdgeCasesSpeedRatio, KOneAndAHairAboveAgreeWithTheBisectorAndEachOther) {
  // The closed form of k = 1 (the bisector, docs/model.md §3) and continuity as k → 1⁺: the
  // model's x* must not jump between k = 1, 1 + 1e-12, 1 + 1e-9 (where (k² − 1) is all
  // rounding).
  const std::vector<Vec2> pursuers = {{3.5, 2.5}, {2.0, 1.0}, {4.9, 4.9}, {1.0, 0.1}};
  const std::vector<Vec2> evaders = {{0.0, 4.0}, {0.0, 1.0}, {1.2, 5.0}, {0.0, 0.0}, {2.5, 0.0}};
  int compared = 0;
  for (const double r : {0.0, 0.2})
    for (const Vec2& p : pursuers)
      for (const Vec2& e : evaders) {
        if ((e - p).norm() <= r + 0.05) continue;
        std::optional<double> at_one;
        bool escapes_at_one = false;
        for (const double k : {1.0, 1.0 + 1e-12, 1.0 + 1e-9, 1.0 + 1e-6}) {
          const Scenario sc = edge_thesis(p, {e}, k, r);
          SCOPED_TRACE(edge_describe(sc));
          edge_sweep(sc, {.grid = (k == 1.0), .planner = false});
          const GameConstants game(sc);
          const std::optional<double> spse = spse_value(game.one_on_one(0), p, e);
          if (k == 1.0) {
            at_one = spse;
            escapes_at_one = !spse.has_value();
            continue;
          }
          // x* moves by O(k − 1) (times the arena): no jump, no NaN.
          if (!escapes_at_one && at_one && spse) {
            EXPECT_NEAR(*spse, *at_one, 10.0 * (k - 1.0) * 25.0 + 1e-9);
            ++compared;
          }
        }
      }
  EXPECT_GT(compared, 50);
}

TEST(EdgeCasesSpeedRatio, PlannerAndSimulationAtKOneExactly) {
  if (SENTINEL_TEST_SCALE > 1) GTEST_SKIP() << "run by the Release pass";
  for (const double r : {0.0, 0.25})
    for (const double k : {1.0, 1.0 + 1e-12}) {
      const Scenario sc = edge_thesis({3.5, 2.5}, {{0.0, 4.0}, {0.0, 1.0}, {1.0, 0.0}}, k, r);
      edge_sweep(sc, {.grid = false, .planner = true});
    }
}

// ----- The planner with a free evader within its knife-edge tie at the start -----------------

TEST(EdgeCasesPlanner, PlannerWithThePursuerWithinTheKnifeEdgeTie) {
  // A free evader within r + 2·robust_depth of the pursuer makes the root a knife-edge the tree
  // cannot rank (its placeholder value: more escapes than evaders, distance −∞). Found by the
  // sweep above: the placeholder was reported as progress, the plan came out worse than the
  // one-by-one policy from the start (0.53 m against 2.75 m), and with an evader captured at
  // t = 0 the root policy's order was a partial permutation that play() refused
  // ("order = [0]: must list every evader index 0..2 exactly once").
  const Vec2 e(1.0, 2.5);
  const std::vector<Scenario> cases = {
      edge_thesis(e + Vec2(-1e-6, 0.0), {e, {0.0, 4.5}}, 1.5, 0.0),
      edge_thesis(e + Vec2(0.0, 0.3 + 3e-7), {e, {0.0, 4.5}}, 1.5, 0.3),
      edge_thesis(e, {e, e + Vec2(0.0, 1e-6), {0.0, 4.5}}, 1.5, 0.0),
  };
  for (const Scenario& sc : cases) {
    SCOPED_TRACE(edge_describe(sc));
    const Flight policy = fly(sc);
    for (const double budget : {0.0, 0.3})
      for (const std::size_t nodes : {std::size_t{1}, std::size_t{12}}) {
        SCOPED_TRACE("budget " + fmt(budget) + " s, " + std::to_string(nodes) + " nodes");
        PlannerSettings settings;
        settings.max_nodes = nodes;
        settings.time_budget = budget;
        settings.threads = 1;
        std::vector<PlannerProgress> seen;
        Plan made;
        PlanOptions options;
        options.progress = [&](const PlannerProgress& p) { seen.push_back(p); };
        ASSERT_NO_THROW(made = plan(sc, settings, options));
        EXPECT_FALSE(made.result.flight.value.better_than(made.result.flight.value));
        EXPECT_FALSE(policy.value.better_than(made.result.flight.value))
            << "plan {" << made.result.flight.value.escapes << ", "
            << fmt(made.result.flight.value.distance) << "} worse than the policy {"
            << policy.value.escapes << ", " << fmt(policy.value.distance) << "}";
        seen.insert(seen.end(), made.progress.begin(), made.progress.end());
        for (const PlannerProgress& p : seen) {
          EXPECT_LE(p.best.escapes, static_cast<int>(sc.evader_count()));
          EXPECT_GT(p.best.distance, -kEdgeInf);
        }
      }
  }
}

// ----- Colinear with the pursuer and the safe-house centre -----------------------------------

TEST(EdgeCasesColinear, EvadersOnTheLineThroughThePursuerAndTheSafeHouse) {
  // A safe house in the middle of the arena, so that the line through it has both sides: the
  // pursuer between the evader and d (caught at the closed form's x*), the evader between the
  // pursuer and d (escapes), d between them (escapes), the evader behind the pursuer; and the
  // thesis arena's horizontal and a diagonal line.
  struct Line {
    Vec2 d;
    double rs;
    Vec2 p, e;
  };
  const std::vector<Line> lines = {
      {{2.5, 2.5}, 0.5, {1.5, 2.5}, {0.0, 2.5}},    // p between e and d
      {{2.5, 2.5}, 0.5, {0.0, 2.5}, {1.5, 2.5}},    // e between p and d
      {{2.5, 2.5}, 0.5, {4.0, 2.5}, {0.0, 2.5}},    // d between
      {{2.5, 2.5}, 0.5, {3.5, 2.5}, {5.0, 2.5}},    // the other side: p between d and e
      {{2.5, 2.5}, 0.5, {5.0, 2.5}, {3.5, 2.5}},    // the other side: e between d and p
      {{2.5, 2.5}, 0.5, {2.5, 1.5}, {2.5, 0.0}},    // vertical
      {{2.5, 2.5}, 0.5, {1.5, 1.5}, {0.0, 0.0}},    // diagonal, p between
      {{2.5, 2.5}, 0.5, {4.0, 4.0}, {5.0, 5.0}},    // diagonal, other side
      {{5.0, 2.5}, 1.25, {3.5, 2.5}, {0.0, 2.5}},   // the thesis arena's axis
      {{5.0, 2.5}, 1.25, {0.0, 2.5}, {2.0, 2.5}},   // e between p and d
      {{5.0, 2.5}, 1.25, {2.5, 1.25}, {0.0, 0.0}},  // the diagonal through d
  };
  int caught = 0, escaped = 0;
  for (const Line& line : lines)
    for (const double k : {1.0, 1.0 + 1e-12, 1.5, 4.0})
      for (const double r : {0.0, 0.2}) {
        Scenario sc = edge_thesis(line.p, {line.e}, k, r);
        sc.safe_house = {line.d, line.rs};
        edge_sweep(sc, {.grid = true, .planner = false});
        const GameConstants game(sc);
        const std::optional<double> spse = spse_value(game.one_on_one(0), line.p, line.e);
        (spse ? caught : escaped) += 1;
        // On the line, x* is on the line too (the region is symmetric about the p–e axis and
        // d is on it): the closed form along the axis for r = 0, k > 1.
        if (r == 0.0 && k > 1.1 && spse) {
          const Vec2 c = (k * k * line.e - line.p) / (k * k - 1.0);
          const double R = k * (line.e - line.p).norm() / (k * k - 1.0);
          const Vec2 x = c + R * (line.d - c).normalized();
          if (sc.arena.contains(x)) {
            EXPECT_NEAR(*spse, (x - line.d).norm() - line.rs, 1e-9) << edge_describe(sc);
          }
        }
      }
  EXPECT_GT(caught, 20);
  EXPECT_GT(escaped, 10);
}

// ----- Corners and edges -----------------------------------------------------------------------

TEST(EdgeCasesArenaBoundary, PursuerAndEvadersAtEveryCornerAndOnEveryEdge) {
  const double W = 5.0, H = 4.0;
  const std::vector<Vec2> spots = {{0.0, 0.0},     {W, 0.0},      {W, H},       {0.0, H},
                                   {0.5 * W, 0.0}, {W, 0.5 * H},  {0.5 * W, H}, {0.0, 0.5 * H},
                                   {0.2 * W, 0.0}, {0.0, 0.9 * H}};
  int cases = 0;
  for (const Vec2& p : spots)
    for (const double r : {0.0, 0.25}) {
      // Every evader spot outside the safe disk and the capture radius, two at a time (the
      // value then chooses an order), and each alone.
      std::vector<Vec2> evaders;
      Scenario base = edge_thesis(p, {}, 1.5, r);
      base.arena = {W, H};
      base.safe_house = {{W, 0.5 * H}, 1.0};
      for (const Vec2& e : spots)
        if ((e - base.safe_house.center).norm() > base.safe_house.radius &&
            (e - p).norm() > r + 0.01)
          evaders.push_back(e);
      for (std::size_t i = 0; i < evaders.size(); ++i) {
        Scenario sc = base;
        sc.evaders.positions = {evaders[i]};
        edge_sweep(sc, {.grid = true, .planner = false});
        ++cases;
      }
      for (std::size_t i = 0; i + 1 < evaders.size(); i += 2) {
        Scenario sc = base;
        sc.evaders.positions = {evaders[i], evaders[i + 1]};
        edge_sweep(sc, {.grid = false, .planner = SENTINEL_TEST_SCALE == 1 && i == 0});
        ++cases;
      }
    }
  EXPECT_GT(cases, 150);
}

// ----- The safe-house boundary -----------------------------------------------------------------

TEST(EdgeCasesSafeHouse, AnEvaderOnTheRimIsRefusedAndAHairOutsideItEscapes) {
  const Scenario base = edge_thesis({3.5, 2.5}, {{0.0, 4.0}}, 1.5, 0.0);
  const Vec2 d = base.safe_house.center;
  const double rs = base.safe_house.radius;
  // Points of the rim exactly representable (rs = 1.25: (5 − 1.25, 2.5), (5, 2.5 ± 1.25)).
  for (const Vec2& rim : {Vec2(3.75, 2.5), Vec2(5.0, 1.25), Vec2(5.0, 3.75)}) {
    Scenario sc = base;
    sc.evaders.positions = {rim};
    try {
      (void)validate(sc);
      ADD_FAILURE() << "an evader on the rim " << fmt(rim) << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "evaders.positions[0]");
      EXPECT_NE(std::string(e.what()).find("safe house"), std::string::npos) << e.what();
    }
  }
  // A hair outside: D is a disk around e that reaches into the safe house: an escape, at once
  // (its time is the hair over vE), with every number finite.
  for (const double angle : {0.5, 1.0, 1.5707963267948966, 2.0, 2.8, 3.141592653589793})
    for (const double hair : {1e-12, 1e-9, 1e-6})
      for (const double r : {0.0, 0.2}) {
        const Vec2 u(-std::sin(angle), std::cos(angle));  // the left half-disk, top to bottom
        const Vec2 e = d + (rs + hair) * u;
        if (!base.arena.contains(e)) continue;
        Scenario sc = base;
        sc.pursuer.capture_radius = r;
        sc.evaders.positions = {e};
        if ((e - d).norm() <= rs) continue;  // rounding put it on the rim
        SCOPED_TRACE(edge_describe(sc));
        edge_sweep(sc, {.grid = false, .planner = false});
        const GameConstants game(sc);
        EXPECT_TRUE(evader_intent(game.one_on_one(0), sc.pursuer.position, e).escaping);
        const Flight report = fly(sc);
        ASSERT_EQ(report.escaped().size(), 1u);
        EXPECT_LT(report.final_state.evaders[0].event_time, 1e-5);
      }
}

TEST(EdgeCasesSafeHouse, APursuerInsideTheSafeHouseIsAValidStart) {
  // docs/model.md §1: the pursuer may start anywhere in X, the safe house included.
  const Scenario base = edge_thesis({3.5, 2.5}, {{0.0, 4.0}, {0.0, 1.0}}, 1.5, 0.0);
  for (const Vec2& p : {Vec2(5.0, 2.5), Vec2(4.5, 2.5), Vec2(3.75, 2.5), Vec2(5.0, 3.75)})
    for (const double r : {0.0, 0.3}) {
      Scenario sc = base;
      sc.pursuer.position = p;
      sc.pursuer.capture_radius = r;
      edge_sweep(sc, {.grid = true, .planner = SENTINEL_TEST_SCALE == 1 && r > 0.0});
      // Nearer the safe house than any evader, and faster: every evader is caught.
      EXPECT_EQ(fly(sc).value.escapes, 0) << edge_describe(sc);
    }
}

// ----- Scale: a 1 mm and a 1,000 km arena, speeds from 1e-3 to 1e3 m/s -------------------------

TEST(EdgeCasesScale, TheGameIsTheSameInEveryUnitOfLengthAndSpeed) {
  // The same games in a 1 mm and a 1,000 km arena (lengths × 2e-4 and × 2e5) with speeds × 1e-3
  // and × 1e3 (time step and limit scaled by length / speed): captures, escapes and orders
  // must be the same, and every distance and time scale exactly (to the accuracy the reports
  // promise, 1e-7 of the arena).
  struct Base {
    Scenario scenario;
    std::vector<Vec2> waypoints;
  };
  const std::vector<Base> bases = {
      // (Off the axis: the built-in scenario's mirror symmetry ties both orders exactly, and
      // rounding in other units may break the tie either way.)
      {edge_thesis({3.5, 2.3}, {{0.0, 4.0}, {0.0, 1.0}}, 1.5, 0.0), {{2.5, 2.5}}},
      {edge_thesis({4.0, 2.3}, {{0.0, 4.5}, {0.0, 2.5}, {0.0, 0.5}}, 1.7, 0.2), {}},
      {edge_thesis({5.0, 5.0}, {{0.0, 0.0}, {0.0, 5.0}}, 1.0, 0.25), {{4.0, 4.0}}},
      {edge_thesis({2.0, 2.5}, {{0.0, 2.5}}, 1.0 + 1e-12, 0.0), {}},
      {edge_thesis({0.5, 0.5}, {{0.5, 0.5 + 0.3 * (1.0 + 1e-6)}}, 2.0, 0.3), {}},
  };
  const std::vector<double> lengths = SENTINEL_TEST_SCALE == 1 ? std::vector<double>{2e-4, 1.0, 2e5}
                                                               : std::vector<double>{2e-4, 2e5};
  const std::vector<double> speeds = {1e-3, 1.0, 1e3};
  for (const Base& base : bases) {
    const Flight reference = fly(base.scenario, PursuerPath(base.waypoints));
    const ValueResult reference_value =
        state_value(GameConstants(base.scenario),
                    GameState::initial(base.scenario, GameConstants(base.scenario)));
    for (const double length : lengths)
      for (const double speed : speeds) {
        if (length == 1.0 && speed == 1.0) continue;
        const Scenario sc = simulation_test::in_other_units(base.scenario, length, speed);
        SCOPED_TRACE(edge_describe(sc));
        std::vector<Vec2> waypoints = base.waypoints;
        for (Vec2& w : waypoints) w *= length;
        edge_sweep(sc, {.grid = false, .planner = false});
        const Flight report = fly(sc, PursuerPath(waypoints));
        EXPECT_TRUE(edge_bad_numbers(report).empty()) << edge_join(edge_bad_numbers(report));
        EXPECT_EQ(report.order, reference.order);
        EXPECT_EQ(report.escaped(), reference.escaped());
        ASSERT_EQ(report.captures.size(), reference.captures.size());
        const double tolerance = 1e-7 * base.scenario.arena.scale();
        const double time_unit = length / speed;
        for (std::size_t j = 0; j < report.captures.size(); ++j) {
          EXPECT_EQ(report.captures[j].evader, reference.captures[j].evader);
          EXPECT_NEAR(report.captures[j].distance / length, reference.captures[j].distance,
                      tolerance);
          EXPECT_NEAR(report.captures[j].time / time_unit, reference.captures[j].time,
                      tolerance / base.scenario.evaders.speed);
          EXPECT_NEAR((report.captures[j].point / length - reference.captures[j].point).norm(), 0.0,
                      tolerance);
        }
        const GameConstants game(sc);
        const ValueResult v = state_value(game, GameState::initial(sc, game));
        EXPECT_EQ(v.order, reference_value.order);
        EXPECT_EQ(v.outcome.escapes, reference_value.outcome.escapes);
        if (std::isfinite(reference_value.outcome.distance)) {
          EXPECT_NEAR(v.outcome.distance / length, reference_value.outcome.distance, tolerance);
        } else {
          EXPECT_EQ(v.outcome.distance, kEdgeInf);
        }
      }
  }
}

TEST(EdgeCasesScale, PlannerInATinyAndAHugeArena) {
  if (SENTINEL_TEST_SCALE > 1) GTEST_SKIP() << "run by the Release pass";
  // The planner's numbers (spacing, near radius, bounds) all scale with the arena: a few nodes
  // in a 1 mm and a 1,000 km arena at the slowest and fastest speeds give finite plans no worse
  // than the policy (edge_sweep checks both).
  const Scenario base = edge_thesis({4.0, 2.5}, {{0.0, 4.5}, {0.0, 2.5}, {0.0, 0.5}}, 1.7, 0.2);
  for (const double length : {2e-4, 2e5})
    for (const double speed : {1e-3, 1e3})
      edge_sweep(simulation_test::in_other_units(base, length, speed),
                 {.grid = false, .planner = true});
}

// ----- Inputs outside the model ----------------------------------------------------------------

TEST(EdgeCasesInput, OutsideTheModelIsAnInputErrorNamingTheField) {
  const Scenario base = edge_thesis({3.5, 2.5}, {{0.0, 4.0}}, 1.5, 0.0);
  struct Bad {
    std::string field;
    Scenario scenario;
  };
  std::vector<Bad> bad;
  {
    Scenario sc = base;  // k a hair below 1: the pursuer slower than the evaders
    sc.pursuer.speed = 1.0;
    sc.evaders.speed = 1.0 + 1e-12;
    bad.push_back({"pursuer.speed / evaders.speed", sc});
  }
  {
    Scenario sc = base;
    sc.pursuer.speed = 1.0 - 1e-15;
    sc.evaders.speed = 1.0;
    bad.push_back({"pursuer.speed / evaders.speed", sc});
  }
  {
    Scenario sc = base;  // a hair outside the arena
    sc.pursuer.position = {5.0 + 1e-12, 2.5};
    bad.push_back({"pursuer.position", sc});
  }
  {
    Scenario sc = base;
    sc.evaders.positions = {{-1e-300, 4.0}};
    bad.push_back({"evaders.positions[0]", sc});
  }
  {
    Scenario sc = base;  // a negative capture radius a hair below 0
    sc.pursuer.capture_radius = -1e-300;
    bad.push_back({"pursuer.capture_radius", sc});
  }
  for (const Bad& b : bad) {
    SCOPED_TRACE(edge_describe(b.scenario));
    try {
      (void)validate(b.scenario);
      ADD_FAILURE() << "accepted; expected an InputError naming " << b.field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), b.field) << e.what();
    }
  }
  // And just inside the rules: k = 1 exactly, a player exactly on the arena's boundary.
  Scenario ok = base;
  ok.pursuer.speed = ok.evaders.speed = 0.7;
  ok.pursuer.position = {5.0, 0.0};
  ok.evaders.positions = {{0.0, 5.0}};
  EXPECT_NO_THROW((void)validate(ok));
}

// Found by this sweep, not fixed here: validate() (src/game/scenario.cpp, owned by the fuzzing
// work of issue 13) accepts finite speeds whose ratio is not finite or whose square overflows
// (k > 1.3e154), and the evader model then lets every evader escape (k² − 1 = ∞ in the
// Apollonius frame): an infinitely fast pursuer loses the game. Enable once validate() refuses
// a speed ratio that is not finite (and the model handles, or validate() bounds, k² overflow).
TEST(EdgeCasesInput, ASpeedRatioTheModelCannotSquareIsRefused) {
  Scenario sc = edge_thesis({3.5, 2.5}, {{0.0, 4.0}}, 1.0, 0.0);
  for (const auto& [vp, ve] :
       {std::pair{1e300, 1e-300}, std::pair{1e200, 1.0}, std::pair{1e12 * (1 + 1e-15), 1.0}}) {
    sc.pursuer.speed = vp;
    sc.evaders.speed = ve;
    try {
      (void)validate(sc);
      ADD_FAILURE() << "k = " << fmt(vp / ve) << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "pursuer.speed / evaders.speed") << e.what();
    }
  }
  // The largest ratio allowed still catches an evader that any faster pursuer catches.
  sc.pursuer.speed = 1e12;
  sc.evaders.speed = 1.0;
  EXPECT_NO_THROW((void)validate(sc));
  const GameConstants game(sc);
  EXPECT_FALSE(
      evader_intent(game.one_on_one(0), sc.pursuer.position, sc.evaders.positions[0]).escaping);
}

// ----- Part B: the checked boundary (docs/numerics.md) -----------------------------------------

/// Calls `f` expecting a NumericalError whose message contains `text`: thrown in Release, an
/// assertion (death) without NDEBUG.
template <class F>
void edge_expect_numerical_error(F f, const std::string& text) {
#ifdef NDEBUG
  try {
    f();
    ADD_FAILURE() << "no NumericalError; expected one naming " << text;
  } catch (const NumericalError& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex(text))) << e.what();
  } catch (const InputError& e) {
    ADD_FAILURE() << "an InputError, not a NumericalError: " << e.what();
  }
#else
  GTEST_FLAG_SET(death_test_style, "threadsafe");  // the planner's threads may be running
  EXPECT_DEATH(f(), text);
#endif
}

TEST(EdgeCasesFiniteBoundary, NumericalErrorIsNotAnInputError) {
  static_assert(std::is_base_of_v<std::runtime_error, NumericalError>);
  static_assert(!std::is_base_of_v<InputError, NumericalError>);
  const NumericalError e("state_value()", "outcome.distance", std::nan(""));
  EXPECT_STREQ(e.what(), "state_value(): outcome.distance = nan");
  EXPECT_EQ(e.computation(), "state_value()");
  EXPECT_EQ(e.field(), "outcome.distance");
}

TEST(EdgeCasesFiniteBoundary, APlantedNaNOrInfinityIsNamedByComputationAndField) {
  const Scenario sc = default_scenario();
  const Flight good = fly(sc, PursuerPath(std::vector<Vec2>{{2.5, 2.5}}));
  // Ordinary results pass.
  EXPECT_NO_THROW(check_finite(FiniteCheck("play()", "report."), good));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  {
    Flight bad = good;
    bad.value.distance = nan;
    edge_expect_numerical_error([&] { check_finite(FiniteCheck("play()", "report."), bad); },
                                "play\\(\\): report.value.distance = nan");
  }
  {
    Flight bad = good;
    bad.trajectory.evaders[1][3].y() = kEdgeInf;
    edge_expect_numerical_error([&] { check_finite(FiniteCheck("play()", "report."), bad); },
                                "report.trajectory.evaders\\[1\\]\\[3\\].y = inf");
  }
  {
    Flight bad = good;
    ASSERT_FALSE(bad.captures.empty());
    bad.captures[0].time = -kEdgeInf;
    edge_expect_numerical_error([&] { check_finite(FiniteCheck("play()", "report."), bad); },
                                "report.captures\\[0\\].time = -inf");
  }
  {
    Flight bad = good;
    bad.final_state.pursuer.x() = nan;
    edge_expect_numerical_error([&] { check_finite(FiniteCheck("play()", "report."), bad); },
                                "report.final_state.pursuer.x = nan");
  }
  // An outcome with nothing captured has distance +∞ (the JSON's null): allowed; −∞ is not.
  ValueResult escaped;
  escaped.outcome = {2, kEdgeInf};
  EXPECT_NO_THROW(check_finite(FiniteCheck("state_value()"), escaped));
  escaped.outcome.distance = -kEdgeInf;
  edge_expect_numerical_error([&] { check_finite(FiniteCheck("state_value()"), escaped); },
                              "state_value\\(\\): outcome.distance = -inf");
}

TEST(EdgeCasesFiniteBoundary, PlanResultsAreCheckedAndOrdinaryOnesPass) {
  const Scenario sc = edge_thesis({4.0, 2.5}, {{0.0, 4.5}, {0.0, 2.5}, {0.0, 0.5}}, 1.7, 0.2);
  PlannerSettings settings;
  settings.max_nodes = 20;
  settings.threads = 1;
  PlanOptions snapshot;
  snapshot.snapshot_nodes = {10};
  const Plan good = plan(sc, settings, snapshot);
  EXPECT_NO_THROW(check_finite(FiniteCheck("plan()", "plan."), good));
  ASSERT_FALSE(good.progress.empty());
  ASSERT_FALSE(good.snapshots.empty());
  {
    Plan bad = good;
    bad.progress.back().best.distance = std::nan("");
    edge_expect_numerical_error([&] { check_finite(FiniteCheck("plan()", "plan."), bad); },
                                "plan.progress\\[[0-9]+\\].best.distance = nan");
  }
  {
    Plan bad = good;
    bad.snapshots[0].result.flight.trajectory.t[1] = std::nan("");
    edge_expect_numerical_error([&] { check_finite(FiniteCheck("plan()", "plan."), bad); },
                                "plan.snapshots\\[0\\].result.flight.trajectory.t\\[1\\] = nan");
  }
  {
    Plan bad = good;
    PlanTree tree = *good.tree;
    tree.nodes.back().position.x() = std::nan("");
    bad.tree = std::make_shared<const PlanTree>(tree);
    edge_expect_numerical_error([&] { check_finite(FiniteCheck("plan()", "plan."), bad); },
                                "plan.tree.nodes\\[[0-9]+\\].position.x = nan");
  }
  {
    Plan bad = good;
    bad.result.legs.front().waypoints.push_back({kEdgeInf, 0.0});
    edge_expect_numerical_error([&] { check_finite(FiniteCheck("plan()", "plan."), bad); },
                                "plan.result.legs\\[0\\].waypoints\\[[0-9]+\\].x = inf");
  }
}

}  // namespace
}  // namespace sentinel
