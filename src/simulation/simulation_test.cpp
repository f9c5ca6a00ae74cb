// Oracle tests of the simulator and of play() (docs/model.md §2–§4): one-on-one minimax pursuit
// against the closed-form SPSE value, captures inside a step, step-size convergence, waypoint
// timing, report consistency and guaranteed escapes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "sentinel/evader_model.hpp"
#include "sentinel/flight.hpp"
#include "sentinel/format.hpp"
#include "sentinel/scenario.hpp"
#include "sentinel/simulation.hpp"
#include "simulation_test_support.hpp"

namespace sentinel {
namespace {

// Shortest round-trip decimals: a failure message reproduces its case exactly.
using simulation_test::describe;
using simulation_test::fmt;

using simulation_test::thesis_scenario;

double path_length(const Vec2& start, const std::vector<Vec2>& waypoints, std::size_t upto) {
  double length = 0.0;
  Vec2 at = start;
  for (std::size_t j = 0; j <= upto; ++j) {
    length += (waypoints[j] - at).norm();
    at = waypoints[j];
  }
  return length;
}

/// Checks that hold for every Flight of a finished game, independently of how it was
/// computed.
void check_report_consistency(const Scenario& sc, const Flight& report) {
  const std::size_t n = sc.evader_count();
  const GameConstants game(sc);
  const Trajectory& tr = report.trajectory;
  ASSERT_FALSE(tr.t.empty());
  ASSERT_EQ(tr.pursuer.size(), tr.t.size());
  ASSERT_EQ(tr.evaders.size(), n);
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(tr.evaders[i].size(), tr.t.size()) << i;
  EXPECT_EQ(tr.t.front(), 0.0);
  EXPECT_EQ(tr.pursuer.front(), sc.pursuer.position);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(tr.evaders[i].front(), sc.evaders.positions[i]);
  for (std::size_t j = 1; j < tr.t.size(); ++j) {
    const double dt = tr.t[j] - tr.t[j - 1];
    ASSERT_GE(dt, 0.0) << "time goes back at sample " << j;
    EXPECT_LE((tr.pursuer[j] - tr.pursuer[j - 1]).norm(), sc.pursuer.speed * dt + 1e-9)
        << "pursuer faster than vP at sample " << j;
    for (std::size_t i = 0; i < n; ++i)
      EXPECT_LE((tr.evaders[i][j] - tr.evaders[i][j - 1]).norm(), sc.evaders.speed * dt + 1e-9)
          << "evader " << i << " faster than vE at sample " << j;
  }
  for (const Vec2& x : tr.pursuer) EXPECT_TRUE(sc.arena.contains(x, 1e-9)) << fmt(x);
  for (std::size_t i = 0; i < n; ++i)
    for (const Vec2& x : tr.evaders[i]) EXPECT_TRUE(sc.arena.contains(x, 1e-9)) << fmt(x);

  // Captures: sorted by time, each evader once, J = |x − d| − rs, within r of the pursuer.
  std::vector<int> seen(n, 0);
  for (std::size_t j = 0; j < report.captures.size(); ++j) {
    const CaptureEvent& c = report.captures[j];
    ASSERT_GE(c.evader, 0);
    ASSERT_LT(static_cast<std::size_t>(c.evader), n);
    ++seen[c.evader];
    if (j > 0) {
      EXPECT_LE(report.captures[j - 1].time, c.time) << "captures not sorted by time";
    }
    EXPECT_NEAR(c.distance, (c.point - sc.safe_house.center).norm() - sc.safe_house.radius, 1e-12);
    EXPECT_EQ(report.final_state.evaders[c.evader].status, EvaderStatus::captured);
    EXPECT_EQ(report.final_state.evaders[c.evader].position, c.point);
    // The trajectory sample at the capture time has the evader at the capture point, within
    // capture radius of the pursuer, and frozen there ever after.
    const auto at = std::lower_bound(tr.t.begin(), tr.t.end(), c.time);
    ASSERT_NE(at, tr.t.end()) << "capture time after the end of the trajectory";
    std::size_t k = at - tr.t.begin();
    EXPECT_EQ(tr.t[k], c.time);
    // The capture sample is the last one at that time.
    while (k + 1 < tr.t.size() && tr.t[k + 1] == c.time) ++k;
    EXPECT_EQ(tr.evaders[c.evader][k], c.point);
    EXPECT_LE((tr.pursuer[k] - c.point).norm(), sc.pursuer.capture_radius + game.epsilon + 1e-12);
    for (std::size_t m = k; m < tr.t.size(); ++m)
      EXPECT_EQ(tr.evaders[c.evader][m], c.point) << "captured evader " << c.evader << " moved";
  }
  for (int i : report.escaped()) {
    ASSERT_GE(i, 0);
    ASSERT_LT(static_cast<std::size_t>(i), n);
    ++seen[i];
    EXPECT_EQ(report.final_state.evaders[i].status, EvaderStatus::escaped);
  }
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_EQ(seen[i], 1) << "evader " << i << " is not exactly once captured or escaped";
  for (std::size_t j = 1; j < report.escaped().size(); ++j)
    EXPECT_LE(report.final_state.evaders[report.escaped()[j - 1]].event_time,
              report.final_state.evaders[report.escaped()[j]].event_time);

  // The value is the docs/model.md §2 outcome of what happened.
  EXPECT_EQ(report.value.escapes, static_cast<int>(report.escaped().size()));
  double jp = std::numeric_limits<double>::infinity();
  for (const CaptureEvent& c : report.captures) jp = std::min(jp, c.distance);
  EXPECT_EQ(report.value.distance, jp);

  // The order lists every evader once.
  std::vector<int> order = report.order;
  std::sort(order.begin(), order.end());
  ASSERT_EQ(order.size(), n);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(order[i], static_cast<int>(i));
}

// ----- One on one ---------------------------------------------------------------------------

struct OneOnOneStats {
  int cases = 0;
  int on_boundary = 0;  ///< x* on the boundary of D (the evader and the pursuer arrive together)
  int inside = 0;       ///< x* inside D, on an arena edge (the evader waits there)
};

/// Plays the single-evader scenario `sc` with the minimax pursuit and checks the capture
/// against the evader model's x* of the initial state. Returns false when the evader escapes
/// at the initial state (nothing checked).
bool check_one_on_one(const Scenario& sc, OneOnOneStats& stats, bool check_grid = false) {
  const GameConstants game(sc);
  const Vec2 p0 = sc.pursuer.position, e0 = sc.evaders.positions[0];
  const EvaderIntent intent = evader_intent(game.one_on_one(0), p0, e0);
  if (intent.escaping) return false;
  const Vec2 x = intent.target;
  const double spse = *spse_value(game.one_on_one(0), p0, e0);
  ++stats.cases;
  const double margin = dominance_margin(game.one_on_one(0), p0, e0, x);
  (margin > 1e-9 ? stats.inside : stats.on_boundary) += 1;

  const Flight report = fly(sc, PursuerPath(std::vector<Vec2>{}, {}));
  SCOPED_TRACE(describe(sc) + ", x* = " + fmt(x));
  check_report_consistency(sc, report);
  EXPECT_TRUE(report.escaped().empty());
  if (report.captures.size() != 1) {
    ADD_FAILURE() << "expected one capture, got " << report.captures.size();
    return true;
  }
  const CaptureEvent& c = report.captures[0];
  EXPECT_LE((c.point - x).norm(), 1e-6) << "capture point " << fmt(c.point);
  EXPECT_NEAR(c.distance, spse, 1e-6);
  EXPECT_NEAR(report.value.distance, spse, 1e-6);
  // Both run straight for x*: the evader gets there after |x* − e0|/vE; where x* is inside D
  // (on an arena edge) it waits there for the pursuer to come within r.
  const double t_evader = (x - e0).norm() / sc.evaders.speed;
  const double t_pursuer = ((x - p0).norm() - sc.pursuer.capture_radius) / sc.pursuer.speed;
  EXPECT_NEAR(c.time, std::max(t_evader, t_pursuer), 1e-6);
  // At the capture the pursuer is r from x*, on its straight line from p0.
  const Vec2 p_end = report.final_state.pursuer;
  EXPECT_NEAR((p_end - x).norm(), sc.pursuer.capture_radius, 1e-6);
  if ((x - p0).norm() > 1e-3) {
    EXPECT_LE(std::abs(cross(p_end - p0, (x - p0).normalized())), 1e-6) << "pursuer left the line";
  }

  if (check_grid) {
    // At every step boundary on the time grid the players are apart; the capture happens
    // off the grid, inside a step (which then ends at the event: the evader's arrival at x*
    // and the capture, at most a few samples).
    const Trajectory& tr = report.trajectory;
    const double dt = sc.simulation.time_step;
    int on_grid = 0, off_grid = 0;
    for (std::size_t j = 0; j < tr.t.size(); ++j) {
      if (std::abs(tr.t[j] - dt * std::round(tr.t[j] / dt)) < 1e-9) {
        ++on_grid;
        EXPECT_GT((tr.pursuer[j] - tr.evaders[0][j]).norm(), 1e-3) << "sample " << j;
      } else {
        ++off_grid;
        EXPECT_GT(tr.t[j], c.time - 1e-6)
            << "sample " << j << " off the step grid before the capture";
      }
    }
    EXPECT_LE(off_grid, 3);
    EXPECT_GE(on_grid, 2);
    const double phase = c.time / dt - std::round(c.time / dt);
    EXPECT_GT(std::abs(phase), 1e-6) << "capture time " << c.time << " is on the step grid";
  }
  return true;
}

Vec2 random_evader_start(std::mt19937_64& rng, const Scenario& sc) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (;;) {
    Vec2 e;
    if (u(rng) < 0.5) {  // on the entry boundary: left edge or left halves of top and bottom
      const double s = u(rng) * (sc.arena.height + sc.arena.width);
      e = s < sc.arena.height ? Vec2(0.0, s)
          : u(rng) < 0.5      ? Vec2(s - sc.arena.height, 0.0)
                              : Vec2(s - sc.arena.height, sc.arena.height);
    } else {
      e = {u(rng) * sc.arena.width, u(rng) * sc.arena.height};
    }
    if ((e - sc.safe_house.center).norm() > sc.safe_house.radius + 0.05) return e;
  }
}

void run_one_on_one(std::uint64_t seed, bool with_radius, int wanted) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  OneOnOneStats stats;
  int attempts = 0;
  while (stats.cases < wanted && attempts < 20 * wanted) {
    ++attempts;
    const double k = u(rng) < 0.1 ? 1.0 : 1.0 + 1.5 * u(rng);
    const double r = with_radius ? 0.05 + 0.45 * u(rng) : 0.0;
    Scenario sc = thesis_scenario({u(rng) * 5.0, u(rng) * 5.0}, {}, k, r);
    if (attempts % 3 == 0) {  // a wide arena, safe house on its right edge
      sc.arena = {8.0, 4.0};
      sc.safe_house = {{8.0, 2.0}, 2.0};
      sc.pursuer.position = {u(rng) * 8.0, u(rng) * 4.0};
    }
    const Vec2 e = random_evader_start(rng, sc);
    if ((e - sc.pursuer.position).norm() <= r + 0.05) continue;
    sc.evaders.positions = {e};
    ASSERT_NO_THROW(validate(sc));
    check_one_on_one(sc, stats);
    if (::testing::Test::HasFatalFailure()) return;
  }
  EXPECT_EQ(stats.cases, wanted);
  std::printf("[ one-on-one ] r %s 0: %d cases (%d with x* on the boundary of D, %d inside D)\n",
              with_radius ? ">" : "=", stats.cases, stats.on_boundary, stats.inside);
}

TEST(SimulationOneOnOne, MinimaxPursuitCapturesAtTargetWithoutRadius) {
  run_one_on_one(0x0e0e1ULL, false, 150);
}

TEST(SimulationOneOnOne, MinimaxPursuitCapturesAtTargetWithRadius) {
  run_one_on_one(0x0e0e2ULL, true, 150);
}

TEST(SimulationOneOnOne, ThesisLikeStart) {
  // Evader on the left edge, pursuer near the safe house, k = 1.5, r = 0 and r = 0.5.
  OneOnOneStats stats;
  for (double r : {0.0, 0.5})
    for (double y : {0.0, 1.0, 2.5, 4.0, 5.0})
      EXPECT_TRUE(check_one_on_one(thesis_scenario({3.5, 2.5}, {{0.0, y}}, 1.5, r), stats))
          << "evader at (0, " << y << ") escapes, r = " << r;
  EXPECT_EQ(stats.cases, 10);
}

// ----- Capture inside a step -------------------------------------------------------------

TEST(SimulationCaptureInsideStep, CrossingPathsMeetMidStep) {
  // Evader from (1.9, 2) running right at 1 m/s, pursuer from (2, 1.85) running up at 1.5 m/s:
  // they meet at (2, 2) after 0.1 s; at the ends of a 0.3 s step they are 0.15 m and 0.36 m
  // apart. r = 0: only the exact closest approach inside the step finds the capture.
  Scenario sc = thesis_scenario({2.0, 1.85}, {{1.9, 2.0}}, 1.5, 0.0);
  sc.simulation.time_step = 0.3;
  const GameConstants game(sc);
  const Simulator sim(game);
  GameState state = GameState::initial(sc, game);
  state.time = 7.0;
  PursuerCommand command;
  command.velocity = {0.0, 1.5};
  command.max_duration = 10.0;
  command.chased_evader = 0;  // the evader's heading is the given intent for the whole step
  const std::vector<EvaderIntent> intents{{{3.0, 2.0}, false}};
  bool completed = true;
  const double h = sim.step(state, command, intents, 0.3, completed);
  EXPECT_NEAR(h, 0.1, 1e-12);
  EXPECT_FALSE(completed);
  EXPECT_EQ(state.evaders[0].status, EvaderStatus::captured);
  EXPECT_NEAR(state.evaders[0].event_time, 7.1, 1e-12);
  EXPECT_LE((state.evaders[0].position - Vec2(2.0, 2.0)).norm(), 1e-12);
  EXPECT_LE((state.pursuer - Vec2(2.0, 2.0)).norm(), 1e-12);
  EXPECT_NEAR(state.time, 7.1, 1e-12);
}

TEST(SimulationCaptureInsideStep, GrazingPassDoesNotCapture) {
  // The same crossing with the pursuer 1 mm late: closest approach about 0.55 mm, no capture
  // with r = 0, and the step runs its full length.
  Scenario sc = thesis_scenario({2.0, 1.85 - 1.5e-3}, {{1.9, 2.0}}, 1.5, 0.0);
  const GameConstants game(sc);
  const Simulator sim(game);
  GameState state = GameState::initial(sc, game);
  PursuerCommand command;
  command.velocity = {0.0, 1.5};
  command.chased_evader = 0;
  const std::vector<EvaderIntent> intents{{{3.0, 2.0}, false}};
  bool completed = true;
  const double h = sim.step(state, command, intents, 0.3, completed);
  EXPECT_NEAR(h, 0.3, 1e-12);
  EXPECT_EQ(state.evaders[0].status, EvaderStatus::free);
  // ... but with r = 1 mm it is a capture, at the first time the distance reaches r.
  Scenario sc2 = sc;
  sc2.pursuer.capture_radius = 1e-3;
  const GameConstants game2(sc2);
  GameState state2 = GameState::initial(sc2, game2);
  const double h2 = Simulator(game2).step(state2, command, intents, 0.3, completed);
  EXPECT_EQ(state2.evaders[0].status, EvaderStatus::captured);
  EXPECT_NEAR((state2.evaders[0].position - state2.pursuer).norm(), 1e-3, 1e-12);
  EXPECT_LT(h2, 0.1 + 1e-3);
  EXPECT_GT(h2, 0.1 - 1e-3);
}

TEST(SimulationCaptureInsideStep, LargeStepStillGivesSpseValue) {
  std::mt19937_64 rng(0x57e9ULL);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  OneOnOneStats stats;
  for (int attempts = 0; stats.cases < 25 && attempts < 500; ++attempts) {
    Scenario sc = thesis_scenario({u(rng) * 5.0, u(rng) * 5.0}, {}, 1.0 + u(rng), 0.0);
    sc.simulation.time_step = 0.3;
    const Vec2 e = random_evader_start(rng, sc);
    if ((e - sc.pursuer.position).norm() < 1.0) continue;  // several steps before the capture
    sc.evaders.positions = {e};
    check_one_on_one(sc, stats, /*check_grid=*/true);
  }
  EXPECT_EQ(stats.cases, 25);
}

// ----- Convergence in the time step ----------------------------------------------------------

void check_convergence(double r) {
  Scenario sc = thesis_scenario({3.5, 2.5}, {{0.0, 4.5}, {0.0, 2.5}, {0.0, 0.5}}, 1.5, r);
  const double dt = Scenario{}.simulation.time_step;
  sc.simulation.time_step = dt;
  const Flight coarse = fly(sc, PursuerPath(std::vector<Vec2>{}, {}));
  check_report_consistency(sc, coarse);
  Scenario fine_sc = sc;
  fine_sc.simulation.time_step = dt / 2;
  const Flight fine = fly(fine_sc, PursuerPath(std::vector<Vec2>{}, coarse.order));
  check_report_consistency(fine_sc, fine);
  ASSERT_EQ(coarse.captures.size(), 3u) << "setup: every evader should be caught";
  ASSERT_EQ(fine.captures.size(), coarse.captures.size());
  for (std::size_t j = 0; j < coarse.captures.size(); ++j) {
    EXPECT_EQ(fine.captures[j].evader, coarse.captures[j].evader) << "capture order differs";
    EXPECT_LT(std::abs(fine.captures[j].distance - coarse.captures[j].distance), 1e-3)
        << "evader " << coarse.captures[j].evader << ": J = " << coarse.captures[j].distance
        << " at dt = " << dt << ", " << fine.captures[j].distance << " at dt/2";
    EXPECT_LT((fine.captures[j].point - coarse.captures[j].point).norm(), 1e-2);
    std::printf(
        "[ convergence ] r = %g, evader %d: J = %.9f at dt = %g, %.9f at dt/2 (diff %.2e)\n", r,
        coarse.captures[j].evader, coarse.captures[j].distance, dt, fine.captures[j].distance,
        std::abs(fine.captures[j].distance - coarse.captures[j].distance));
  }
  // The optimiser's own order at dt/2 gives the same value to the same accuracy.
  const Flight fine_best = fly(fine_sc, PursuerPath(std::vector<Vec2>{}, {}));
  EXPECT_EQ(fine_best.value.escapes, coarse.value.escapes);
  EXPECT_LT(std::abs(fine_best.value.distance - coarse.value.distance), 1e-3);
}

TEST(SimulationConvergence, HalvingTheStepChangesCaptureDistancesLittle) {
  check_convergence(0.0);
}

TEST(SimulationConvergence, HalvingTheStepWithCaptureRadius) {
  check_convergence(0.3);
}

// ----- Waypoints ---------------------------------------------------------------------------

TEST(SimulationWaypoints, ArrivalTimesArePathLengthOverSpeed) {
  // Evaders far away on the left edge, the pursuer guarding the safe house: no capture or
  // escape before the pursuer is done (a repeated waypoint is a zero-length leg).
  const Vec2 p0(4.0, 2.5);
  Scenario sc = thesis_scenario(p0, {{0.0, 4.5}, {0.0, 0.5}}, 2.0, 0.0);
  const std::vector<Vec2> waypoints{{4.0, 3.8}, {3.4, 2.5}, {3.4, 2.5}, {4.0, 1.2}, {3.6, 2.6}};
  const Flight report = fly(sc, PursuerPath(waypoints, {0, 1}));
  check_report_consistency(sc, report);
  const double flight = path_length(p0, waypoints, waypoints.size() - 1) / sc.pursuer.speed;
  for (const EvaderState& ev : report.final_state.evaders)
    ASSERT_GT(ev.event_time, flight) << "setup: an evader left the game during the flight";
  const Trajectory& tr = report.trajectory;
  double previous = 0.0;
  for (std::size_t w = 0; w < waypoints.size(); ++w) {
    const double expected = path_length(p0, waypoints, w) / sc.pursuer.speed;
    bool found = false;
    for (std::size_t j = 0; j < tr.t.size() && !found; ++j)
      found = tr.pursuer[j] == waypoints[w] && std::abs(tr.t[j] - expected) < 1e-9;
    EXPECT_TRUE(found) << "waypoint " << w << " " << fmt(waypoints[w])
                       << " not reached at t = " << expected;
    EXPECT_GE(expected, previous);
    previous = expected;
  }
  // Along the way the pursuer flies at full speed.
  for (std::size_t j = 1; j < tr.t.size() && tr.t[j] <= previous + 1e-12; ++j)
    EXPECT_NEAR((tr.pursuer[j] - tr.pursuer[j - 1]).norm(),
                sc.pursuer.speed * (tr.t[j] - tr.t[j - 1]), 1e-9)
        << "sample " << j;
  EXPECT_NEAR(previous, flight, 1e-12);
}

TEST(SimulationWaypoints, CapturedOnTheWayAreFrozenAndFlightGoesOn) {
  // The pursuer dives at an evader near its start with a 0.5 m capture radius, then goes on.
  const Vec2 p0(1.2, 2.5);
  Scenario sc = thesis_scenario(p0, {{0.0, 2.5}, {0.0, 4.8}}, 1.5, 0.5);
  const std::vector<Vec2> waypoints{{0.1, 2.5}, {0.1, 0.5}, {2.0, 0.5}, {2.0, 4.0}};
  const Flight report = fly(sc, PursuerPath(waypoints, {0, 1}));
  check_report_consistency(sc, report);
  const double flight = path_length(p0, waypoints, waypoints.size() - 1) / sc.pursuer.speed;
  ASSERT_FALSE(report.captures.empty());
  const CaptureEvent first = report.captures.front();
  ASSERT_LT(first.time, flight) << "setup: a capture should happen during the waypoint flight";
  // Arrival times are not disturbed by the capture.
  const Trajectory& tr = report.trajectory;
  for (std::size_t w = 0; w < waypoints.size(); ++w) {
    const double expected = path_length(p0, waypoints, w) / sc.pursuer.speed;
    if (report.final_state.free_count() == 0 && report.final_state.time < expected) break;
    bool found = false;
    for (std::size_t j = 0; j < tr.t.size() && !found; ++j)
      found = tr.pursuer[j] == waypoints[w] && std::abs(tr.t[j] - expected) < 1e-9;
    EXPECT_TRUE(found) << "waypoint " << w << " not reached at t = " << expected;
  }
  // Frozen: every later sample of the captured evader is the capture point.
  for (std::size_t j = 0; j < tr.t.size(); ++j)
    if (tr.t[j] > first.time) {
      EXPECT_EQ(tr.evaders[first.evader][j], first.point) << j;
    }
}

TEST(SimulationWaypoints, RandomWaypointGamesGiveConsistentReports) {
  std::mt19937_64 rng(0x3a7ULL);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int with_capture_in_flight = 0;
  for (int n = 0; n < 30; ++n) {
    const int evaders = 1 + n % 3;
    Scenario sc =
        thesis_scenario({u(rng) * 5.0, u(rng) * 5.0}, {}, 1.0 + u(rng), n % 2 ? 0.0 : 0.6 * u(rng));
    while (static_cast<int>(sc.evaders.positions.size()) < evaders) {
      const Vec2 e = random_evader_start(rng, sc);
      if ((e - sc.pursuer.position).norm() > sc.pursuer.capture_radius + 0.01)
        sc.evaders.positions.push_back(e);
    }
    std::vector<Vec2> waypoints;
    for (int w = 0; w < 1 + n % 4; ++w) waypoints.push_back({u(rng) * 5.0, u(rng) * 5.0});
    std::vector<int> order;
    if (n % 3 == 1)
      for (int i = evaders - 1; i >= 0; --i) order.push_back(i);
    SCOPED_TRACE(describe(sc));
    const Flight report = fly(sc, PursuerPath(waypoints, order));
    check_report_consistency(sc, report);
    if (!order.empty()) {
      EXPECT_EQ(report.order, order);
    }
    const double flight =
        path_length(sc.pursuer.position, waypoints, waypoints.size() - 1) / sc.pursuer.speed;
    with_capture_in_flight += !report.captures.empty() && report.captures.front().time < flight;
  }
  EXPECT_GT(with_capture_in_flight, 0);
}

TEST(SimulationWaypoints, RejectsAnOrderThatIsNotAPermutation) {
  const Scenario sc = default_scenario();
  EXPECT_ANY_THROW(fly(sc, PursuerPath(std::vector<Vec2>{}, {0, 0})));
  EXPECT_ANY_THROW(fly(sc, PursuerPath(std::vector<Vec2>{}, {0})));
  EXPECT_ANY_THROW(fly(sc, PursuerPath(std::vector<Vec2>{}, {0, 2})));
}

// ----- Escapes -------------------------------------------------------------------------------

TEST(SimulationEscape, EvaderWhoseRegionMeetsTheSafeHouseEscapesWhateverThePursuerDoes) {
  // e = (3.6, 2.5) is 0.15 m from the safe house; the pursuer starts far away.
  for (double r : {0.0, 0.3}) {
    const Scenario sc = thesis_scenario({0.5, 0.5}, {{3.6, 2.5}}, 1.5, r);
    const GameConstants game(sc);
    const EvaderIntent intent =
        evader_intent(game.one_on_one(0), sc.pursuer.position, sc.evaders.positions[0]);
    ASSERT_TRUE(intent.escaping) << "setup: the evader should be able to escape";
    std::mt19937_64 rng(41);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<std::vector<Vec2>> plans{
        {},
        {{3.6, 2.5}},     // straight at the evader
        {intent.target},  // straight at its escape point
        {{4.9, 2.5}},     // into the safe house
        {{3.75, 2.5}, {4.0, 3.0}},
    };
    for (int j = 0; j < 10; ++j)
      plans.push_back({{u(rng) * 5, u(rng) * 5}, {u(rng) * 5, u(rng) * 5}});
    for (const auto& plan : plans) {
      for (const std::vector<int>& order : std::vector<std::vector<int>>{{}, {0}}) {
        const Flight report = fly(sc, PursuerPath(plan, order));
        SCOPED_TRACE("r = " + fmt(r) + ", " + std::to_string(plan.size()) + " waypoints");
        check_report_consistency(sc, report);
        EXPECT_EQ(report.final_state.evaders[0].status, EvaderStatus::escaped);
        EXPECT_EQ(report.value.escapes, 1);
        EXPECT_EQ(report.escaped(), std::vector<int>{0});
        EXPECT_TRUE(report.captures.empty());
        EXPECT_TRUE(game.in_safe_house(report.final_state.evaders[0].position, 1e-9))
            << fmt(report.final_state.evaders[0].position);
        EXPECT_LT(report.final_state.evaders[0].event_time, sc.simulation.time_limit);
      }
    }
  }
}

TEST(SimulationEscape, EscapeCountsEvenWhenAnotherEvaderIsCaught) {
  // Evader 0 escapes (close to the safe house), evader 1 on the left edge is caught.
  const Scenario sc = thesis_scenario({1.0, 1.0}, {{3.6, 2.6}, {0.0, 4.0}}, 1.5, 0.0);
  const GameConstants game(sc);
  ASSERT_TRUE(
      evader_intent(game.one_on_one(0), sc.pursuer.position, sc.evaders.positions[0]).escaping);
  ASSERT_FALSE(
      evader_intent(game.one_on_one(0), sc.pursuer.position, sc.evaders.positions[1]).escaping);
  for (const std::vector<int>& order : std::vector<std::vector<int>>{{}, {0, 1}, {1, 0}}) {
    const Flight report = fly(sc, PursuerPath(std::vector<Vec2>{{2.0, 2.0}}, order));
    check_report_consistency(sc, report);
    EXPECT_EQ(report.value.escapes, 1);
    EXPECT_EQ(report.escaped(), std::vector<int>{0});
    ASSERT_EQ(report.captures.size(), 1u);
    EXPECT_EQ(report.captures[0].evader, 1);
  }
}

TEST(SimulationEscape, TimeLimitReportsFreeEvadersAsEscaped) {
  // With a 0.5 s limit nobody is caught: both evaders are reported escaped.
  Scenario sc = thesis_scenario({3.5, 2.5}, {{0.0, 4.0}, {0.0, 1.0}}, 1.5, 0.0);
  sc.simulation.time_limit = 0.5;
  const Flight report = fly(sc, PursuerPath(std::vector<Vec2>{}, {}));
  EXPECT_EQ(report.value.escapes, 2);
  EXPECT_TRUE(report.captures.empty());
  EXPECT_LE(report.final_state.time, 0.5 + 1e-12);
  check_report_consistency(sc, report);
}

}  // namespace
}  // namespace sentinel
