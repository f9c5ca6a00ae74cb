// Every outcome Sentinel reports is the outcome of the *continuous* game (docs/model.md §4):
// refining the integration of a reported plan changes no capture or escape and moves no
// capture distance measurably, an independent fixed-step reference simulator agrees with it,
// the regression scenarios hold, knife-edge captures are flagged as docs/model.md
// ("Knife-edge captures") defines them, and halving play()'s step changes nothing (docs/model.md
// §4).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "sentinel/evader_model.hpp"
#include "sentinel/flight.hpp"
#include "sentinel/format.hpp"
#include "sentinel/io.hpp"
#include "sentinel/planner.hpp"
#include "sentinel/result_json.hpp"
#include "sentinel/scenario.hpp"
#include "sentinel/simulation.hpp"
#include "simulation_test_support.hpp"

namespace sentinel {
namespace {

// ----- Reproducible failure messages ------------------------------------------------------

using simulation_test::describe;
using simulation_test::fmt;

std::string describe(const std::vector<Vec2>& waypoints, const std::vector<int>& order) {
  std::string s = "waypoints [";
  for (std::size_t j = 0; j < waypoints.size(); ++j) s += (j ? ", " : "") + fmt(waypoints[j]);
  s += "], order [";
  for (std::size_t j = 0; j < order.size(); ++j) s += (j ? ", " : "") + std::to_string(order[j]);
  return s + "]";
}

/// The thesis arena at the step a scenario file without one gets.
Scenario thesis_scenario_at_file_step(const Vec2& p, std::vector<Vec2> evaders, double k,
                                      double r) {
  Scenario sc = simulation_test::thesis_scenario(p, std::move(evaders), k, r);
  sc.simulation.time_step = automatic_time_step(sc);
  return sc;
}

Scenario with_step(Scenario sc, double time_step) {
  sc.simulation.time_step = time_step;
  return sc;
}

// ----- Outcomes as sets -------------------------------------------------------------------

/// What a game decided: who was captured (and at which distance J), who escaped, and the
/// value it reports for that (docs/model.md §2: escapes, then JP = min J).
struct Decided {
  std::map<int, double> captures;  ///< evader → J
  std::set<int> escapes;
  int knife_edges = 0;
  Outcome value;
};

Decided decided(const Flight& report) {
  Decided d;
  for (const CaptureEvent& c : report.captures) {
    d.captures[c.evader] = c.distance;
    d.knife_edges += c.knife_edge;
  }
  for (int i : report.escaped()) d.escapes.insert(i);
  d.value = report.value;
  return d;
}

/// The value of docs/model.md §2 from the sets alone.
Outcome value_of_sets(const Decided& d) {
  Outcome o;
  o.escapes = static_cast<int>(d.escapes.size());
  for (const auto& [i, j] : d.captures) o.distance = std::min(o.distance, j);
  return o;
}

std::string describe(const Decided& d) {
  std::string s = "captured {";
  for (const auto& [i, j] : d.captures) {
    s += ' ';  // piece by piece: GCC 12 warns falsely on "literal" + std::string (bug 105329)
    s += std::to_string(i);
    s += ": J = ";
    s += fmt(j);
  }
  s += " }, escaped {";
  for (int i : d.escapes) {
    s += ' ';
    s += std::to_string(i);
  }
  return s + " }, value " + std::to_string(d.value.escapes) +
         " escapes, JP = " + fmt(d.value.distance);
}

bool same_sets(const Decided& a, const Decided& b) {
  if (a.escapes != b.escapes || a.captures.size() != b.captures.size()) return false;
  if (a.value.escapes != b.value.escapes) return false;
  if (std::isfinite(a.value.distance) != std::isfinite(b.value.distance)) return false;
  for (const auto& [i, j] : a.captures)
    if (!b.captures.count(i)) return false;
  return true;
}

/// Largest capture-distance (or value) difference (the sets must be equal).
double distance_gap(const Decided& a, const Decided& b) {
  double worst = 0.0;
  for (const auto& [i, j] : a.captures) worst = std::max(worst, std::abs(j - b.captures.at(i)));
  if (std::isfinite(a.value.distance))
    worst = std::max(worst, std::abs(a.value.distance - b.value.distance));
  return worst;
}

/// Checks that `b` decides what `a` does, distances within `tolerance`; returns the gap.
double expect_same(const Decided& a, const Decided& b, double tolerance, const std::string& what) {
  if (!same_sets(a, b)) {
    ADD_FAILURE() << what << ": " << describe(a) << " vs " << describe(b);
    return 0.0;
  }
  const double gap = distance_gap(a, b);
  EXPECT_LE(gap, tolerance) << what << ": " << describe(a) << " vs " << describe(b);
  return gap;
}

// ----- A plan exactly as its JSON gives it ------------------------------------------------

struct Replayable {
  Scenario scenario;
  std::vector<Vec2> waypoints;
  std::vector<int> order;
};

/// What `sentinel simulate --waypoints plan.json` reads back (docs/model.md §6).
Replayable from_json(const Scenario& sc, const Plan& p) {
  const nlohmann::json j = plan_to_json(sc, p);
  Replayable out{parse_scenario(j.at("scenario").dump(), "plan JSON"), {}, {}};
  for (const auto& w : j.at("waypoints")) out.waypoints.emplace_back(w.at(0), w.at(1));
  out.order = j.at("order").get<std::vector<int>>();
  return out;
}

// ----- The random plans of the issue ------------------------------------------------------

struct PlanCase {
  int index;
  Scenario scenario;
  PlannerSettings settings;
};

constexpr int kPlanCases = 300 / SENTINEL_TEST_SCALE;  // see tests/CMakeLists.txt

/// Case `index` of the random suite: thesis arena, 2–5 evaders on the entry boundary (left
/// edge, left halves of top and bottom edges), the pursuer in the right half, k = 1 exactly
/// in 40% of the cases (the ill-conditioned limit of docs/model.md §3) and k ∈ (1, 2]
/// otherwise, r ∈ {0, 0.2, 0.5}. Each case has its own generator, so any subset of the suite
/// can be rebuilt without the others.
PlanCase plan_case(int index) {
  std::mt19937_64 rng(0xc0a71ULL * 1000 + static_cast<std::uint64_t>(index));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int evaders = 2 + index % 4;
  const double k = index % 5 < 2 ? 1.0 : 1.0 + u(rng);
  const double r = std::array<double, 3>{0.0, 0.2, 0.5}[(index / 4) % 3];
  Scenario sc = thesis_scenario_at_file_step({2.5 + 2.5 * u(rng), 5.0 * u(rng)}, {}, k, r);
  while (static_cast<int>(sc.evaders.positions.size()) < evaders) {
    const double s = 10.0 * u(rng);
    const Vec2 e = s < 5.0 ? Vec2(0.0, s) : s < 7.5 ? Vec2(s - 5.0, 5.0) : Vec2(s - 7.5, 0.0);
    if ((e - sc.pursuer.position).norm() > r + 0.1) sc.evaders.positions.push_back(e);
  }
  PlannerSettings settings;
  settings.max_nodes = 30 + 5 * static_cast<std::size_t>(index % 3);
  settings.seed = 1 + static_cast<std::uint64_t>(index);
  return {index, sc, settings};
}

// ----- An independent reference simulator -------------------------------------------------

/// The game of docs/model.md §2–§4 integrated the plain way, sharing nothing with
/// src/simulation but the evader model (oracle-tested on its own, evader_model_test.cpp):
/// classical fourth-order Runge–Kutta at a fixed step h for every free evader, ė = vE·heading
/// towards x* while it is catchable; once the model says it can escape, straight for its
/// escape point (which stays in D, §3). The pursuer flies the waypoints at full speed, then
/// the one-by-one policy (§5): straight for the x* of the next evader of the order that is
/// free and cannot escape, held while the chase lasts (both head for it and it stays put, §3),
/// the chased evader running straight for it too. Captures and escapes are found on the
/// straight relative motion over each step (exact for straight movers, a chord of length
/// vE·h for the others), and a step with an event is re-integrated up to that instant.
class ReferenceSimulator {
 public:
  struct Result {
    Decided decided;
    std::map<int, double> capture_times;
    double end_time = 0.0;
    long steps = 0;
  };

  ReferenceSimulator(const Scenario& sc, double h) : sc_(sc), game_(sc), h_(h) {
    // Each evader's one-on-one game from the scenario as written (docs/model.md §1:
    // k_i = vP / vE_i), not from the library's game constants.
    for (std::size_t i = 0; i < sc.evader_count(); ++i)
      games_.push_back({sc.arena, sc.safe_house.center, sc.safe_house.radius, sc.pursuer.speed,
                        speed(i), sc.pursuer.speed / speed(i), sc.pursuer.capture_radius,
                        game_.epsilon});
  }

  Result run(const std::vector<Vec2>& waypoints, const std::vector<int>& order) const {
    const GameConstants& g = game_;
    const std::size_t n = sc_.evader_count();
    const double reach = g.capture_radius + g.epsilon;
    Result result;
    std::vector<Evader> ev(n);
    Vec2 p = sc_.pursuer.position;
    double t = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      ev[i].e = sc_.evaders.positions[i];
      if ((ev[i].e - p).norm() <= reach) capture(result, ev, static_cast<int>(i), 0.0);
    }
    std::size_t next_waypoint = 0, next_in_order = 0;
    bool policy = false;
    int chased = -1;
    Vec2 x_star = p;
    const long max_steps = static_cast<long>(40.0 * g.time_limit / h_) + 100000;
    while (std::any_of(ev.begin(), ev.end(), [](const Evader& e) { return e.free; }) &&
           t < g.time_limit) {
      if (++result.steps > max_steps) {
        ADD_FAILURE() << "reference simulation does not progress at t = " << fmt(t);
        break;
      }
      // The pursuer's command: the next waypoint, else the chase of the next evader.
      if (!policy) {
        while (next_waypoint < waypoints.size() &&
               (waypoints[next_waypoint] - p).norm() <= g.epsilon)
          ++next_waypoint;
        policy = next_waypoint == waypoints.size();
      }
      if (policy) {
        if (chased >= 0 && !ev[chased].free) chased = -1;
        for (; chased < 0 && next_in_order < order.size(); ++next_in_order) {
          const int i = order[next_in_order];
          if (!ev[i].free || ev[i].escaping) continue;
          const EvaderIntent intent = evader_intent(games_[i], p, ev[i].e);
          if (intent.escaping) {
            latch_escape(ev[i], intent);
            continue;
          }
          chased = i;
          x_star = intent.target;
          break;
        }
      }
      const Vec2 goal = !policy ? waypoints[next_waypoint] : chased >= 0 ? x_star : p;
      const double leg = (goal - p).norm();
      const Vec2 vp = leg > g.epsilon ? Vec2(g.pursuer_speed / leg * (goal - p)) : Vec2::Zero();
      double h = std::min(h_, g.time_limit - t);
      const bool leg_ends = leg > g.epsilon && leg / g.pursuer_speed <= h;
      if (leg_ends) h = leg / g.pursuer_speed;

      // Escape onsets at the step's start, and the straight movers' velocities (their
      // arrival at their targets ends the step, so that nobody overshoots).
      for (std::size_t i = 0; i < n; ++i) {
        Evader& e = ev[i];
        e.straight = false;
        if (!e.free) continue;
        if (static_cast<int>(i) == chased) {
          e.straight = true;
          e.goal = x_star;
        } else if (!e.escaping) {
          const EvaderIntent intent = field_intent(i, p, e.e);
          if (intent.escaping) latch_escape(e, intent);
          e.k1 = speed(i) * intent.nearest_heading;
        }
        if (e.escaping) {
          e.straight = true;
          e.goal = e.escape_target;
        }
        e.v = Vec2::Zero();
        if (e.straight) {
          const double to_goal = (e.goal - e.e).norm();
          if (to_goal > g.epsilon) {
            e.v = speed(i) / to_goal * (e.goal - e.e);
            h = std::min(h, to_goal / speed(i));
          }
        }
      }
      const bool pursuer_arrives = leg_ends && h == leg / g.pursuer_speed;

      // The step, then its first event; a step with an event inside is re-integrated up to
      // the event, so that everybody is where the continuous game has them at that instant.
      std::vector<Vec2> end = advance(ev, p, vp, h);
      auto [tau, who] = first_event(ev, end, p, p + h * vp, h);
      bool cut = tau < h * (1.0 - 1e-12);
      if (cut) {
        h = tau;
        end = advance(ev, p, vp, h);
      }
      const Vec2 p_end = pursuer_arrives && !cut ? goal : Vec2(p + h * vp);
      for (std::size_t i = 0; i < n; ++i)
        if (ev[i].free) ev[i].e = end[i];
      p = p_end;
      t += h;
      if (pursuer_arrives && !cut && !policy) ++next_waypoint;
      // Statuses: the event's evader, and anyone else within reach at the step's end. A
      // capture and an escape at the same instant count as a capture (§2).
      for (std::size_t i = 0; i < n; ++i) {
        if (!ev[i].free) continue;
        const bool event = static_cast<int>(i) == who;
        if ((event && !ev[i].event_is_escape) || (ev[i].e - p).norm() <= reach) {
          capture(result, ev, static_cast<int>(i), t);
        } else if (event || (ev[i].e - g.safe_center).norm() <= g.safe_radius + g.epsilon) {
          ev[i].free = false;
          result.decided.escapes.insert(static_cast<int>(i));
        }
      }
    }
    for (std::size_t i = 0; i < n; ++i)
      if (ev[i].free) result.decided.escapes.insert(static_cast<int>(i));  // out of time
    result.decided.value = value_of_sets(result.decided);
    result.end_time = t;
    return result;
  }

 private:
  struct Evader {
    Vec2 e{0.0, 0.0};
    bool free = true;
    bool escaping = false;  ///< latched: the model found D ∩ Xsafe non-empty (§3)
    Vec2 escape_target{0.0, 0.0};
    bool straight = false;  ///< this step: runs straight for `goal` at `v`
    Vec2 goal{0.0, 0.0}, v{0.0, 0.0}, k1{0.0, 0.0};
    bool event_is_escape = false;
  };

  void capture(Result& result, std::vector<Evader>& ev, int i, double t) const {
    ev[i].free = false;
    result.decided.captures[i] = game_.capture_distance(ev[i].e);
    result.capture_times[i] = t;
  }

  static void latch_escape(Evader& e, const EvaderIntent& intent) {
    e.escaping = true;
    e.escape_target = intent.target;
  }

  /// The evader model at a stage. The model needs |e − p| > r; a stage that lands inside r
  /// (only in a step that the capture will cut) sees the pursuer moved out to just beyond r
  /// along the same line, the continuous extension of the field.
  EvaderIntent field_intent(std::size_t i, const Vec2& p, const Vec2& e_raw) const {
    const GameConstants& g = game_;
    const Vec2 e(std::clamp(e_raw.x(), 0.0, g.arena.width),
                 std::clamp(e_raw.y(), 0.0, g.arena.height));
    const Vec2 away = e - p;
    const double distance = away.norm(), guard = g.capture_radius + 2.0 * g.epsilon;
    if (distance > guard) return evader_intent(games_[i], p, e);
    const Vec2 moved =
        distance > 0.0 ? Vec2(e - guard / distance * away) : Vec2(e - Vec2(guard, 0));
    return evader_intent(games_[i], moved, e);
  }

  /// Evader i's speed, read from the scenario as written (docs/model.md §1: a speed each, or
  /// one for all), not from the library's game constants.
  double speed(std::size_t i) const {
    return sc_.evaders.speeds.empty() ? sc_.evaders.speed : sc_.evaders.speeds[i];
  }

  /// Every free evader's position after h: straight movers exactly, the others by one
  /// classical RK4 step of the catchable field (pursuer at p + s·vp at stage time s).
  std::vector<Vec2> advance(const std::vector<Evader>& ev, const Vec2& p, const Vec2& vp,
                            double h) const {
    std::vector<Vec2> end(ev.size());
    const auto f = [&](std::size_t i, double s, const Vec2& e) {
      return Vec2(speed(i) * field_intent(i, p + s * vp, e).nearest_heading);
    };
    for (std::size_t i = 0; i < ev.size(); ++i) {
      const Evader& e = ev[i];
      if (!e.free) {
        end[i] = e.e;
      } else if (e.straight) {
        end[i] = e.e + h * e.v;
      } else {
        const Vec2 k2 = f(i, 0.5 * h, e.e + 0.5 * h * e.k1);
        const Vec2 k3 = f(i, 0.5 * h, e.e + 0.5 * h * k2);
        const Vec2 k4 = f(i, h, e.e + h * k3);
        end[i] = e.e + h / 6.0 * (e.k1 + 2.0 * k2 + 2.0 * k3 + k4);
      }
    }
    return end;
  }

  /// First s ∈ [0, 1] with |a + s·(b − a)| ≤ radius (a outside), or nothing.
  static std::optional<double> first_entry(const Vec2& a, const Vec2& b, double radius) {
    const Vec2 d = b - a;
    const double qa = d.squaredNorm(), qb = a.dot(d), qc = a.squaredNorm() - radius * radius;
    if (qc <= 0.0) return 0.0;
    if (qa == 0.0 || qb >= 0.0) return std::nullopt;
    const double disc = qb * qb - qa * qc;
    if (disc < 0.0) return std::nullopt;
    const double s = qc / (-qb + std::sqrt(disc));
    if (s > 1.0) return std::nullopt;
    return s;
  }

  /// The earliest capture or escape over a step of length h (straight relative motion from
  /// the start positions to `end`), as (time, evader); (h, −1) when none.
  std::pair<double, int> first_event(std::vector<Evader>& ev, const std::vector<Vec2>& end,
                                     const Vec2& p0, const Vec2& p1, double h) const {
    const GameConstants& g = game_;
    double first = 1.0;  // in units of the step
    int who = -1;
    for (std::size_t i = 0; i < ev.size(); ++i) {
      if (!ev[i].free) continue;
      const auto c = first_entry(ev[i].e - p0, end[i] - p1, g.capture_radius + g.epsilon);
      const auto s =
          first_entry(ev[i].e - g.safe_center, end[i] - g.safe_center, g.safe_radius + g.epsilon);
      if (c && *c <= first && (!s || *c <= *s)) {
        first = *c;
        who = static_cast<int>(i);
        ev[i].event_is_escape = false;
      } else if (s && *s < first) {
        first = *s;
        who = static_cast<int>(i);
        ev[i].event_is_escape = true;
      }
    }
    return {first * h, who};
  }

  Scenario sc_;
  GameConstants game_;
  double h_;
  std::vector<OneOnOne> games_;  ///< evader i's one-on-one game
};

// ----- 1. Step refinement of reported plans ----------------------------------------------

/// How far a capture distance may move under refinement: docs/model.md's 1e-5 m. (The issue asks
/// for 1e-4 m; the stricter bound still holds with a margin, the worst case being a k = 1
/// evader whose x* is steered by a pursuer 5 cm away, where position errors are amplified
/// ~30-fold, and it is what catches an error control that accepts every step: 4e-5 m.)
constexpr double kDistanceTolerance = 1e-5;

/// What the suite covered, printed so that a reader sees it exercises what it claims to.
struct SuiteCounts {
  int plans = 0, with_waypoints = 0, k_one = 0, captures = 0, escapes = 0;
  std::array<int, 6> by_evaders{};
  std::array<int, 3> by_radius{};

  void add(const PlanCase& c, const Plan& p) {
    ++plans;
    with_waypoints += !p.waypoints().empty();
    k_one += c.scenario.speed_ratio() == 1.0;
    ++by_evaders[c.scenario.evader_count()];
    const double r = c.scenario.pursuer.capture_radius;
    ++by_radius[r == 0.0 ? 0 : r < 0.3 ? 1 : 2];
    const Decided d = decided(p.result.flight);
    captures += static_cast<int>(d.captures.size());
    escapes += static_cast<int>(d.escapes.size());
  }
  std::string text() const {
    char buffer[400];
    std::snprintf(buffer, sizeof buffer,
                  "%d plans (%d, %d, %d, %d with 2, 3, 4, 5 evaders; %d, %d, %d with r = 0, 0.2, "
                  "0.5; %d with k = 1; %d with waypoints), %d captures, %d escapes",
                  plans, by_evaders[2], by_evaders[3], by_evaders[4], by_evaders[5], by_radius[0],
                  by_radius[1], by_radius[2], k_one, with_waypoints, captures, escapes);
    return buffer;
  }
};

std::string trace(const PlanCase& c, const Replayable& replay) {
  return "case " + std::to_string(c.index) + ": " + describe(replay.scenario) + ", " +
         describe(replay.waypoints, replay.order) + " (planned with " +
         std::to_string(c.settings.max_nodes) + " nodes, seed " + std::to_string(c.settings.seed) +
         ")";
}

/// When the pursuer, flying `waypoints` at full speed, reaches the last one.
double flight_time(const Scenario& sc, const std::vector<Vec2>& waypoints) {
  double length = 0.0;
  Vec2 at = sc.pursuer.position;
  for (const Vec2& w : waypoints) {
    length += (w - at).norm();
    at = w;
  }
  return length / sc.pursuer.speed;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// docs/model.md §4: the scenario's time_step only bounds the step and samples the
// trajectory; the error control sets the accuracy. So replaying a reported plan exactly as
// its JSON gives it (§6) at 1/4 and 1/16 of the step must decide the same captures and
// escapes, at the same distances, as the plan claims. And since the planner never ranks a
// plan by a knife-edge capture (docs/planner.md), no reported plan has one.
TEST(ContinuousTimePlans, RandomPlansReplayTheSameAtEveryStep) {
  SuiteCounts counts;
  double worst_refinement = 0.0, worst_claim = 0.0;
  int worst_index = -1, knife_edges_on_legs = 0, knife_edges_in_policy = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int index = 0; index < kPlanCases; ++index) {
    const PlanCase c = plan_case(index);
    const Plan p = plan(c.scenario, c.settings);
    counts.add(c, p);
    const Replayable replay = from_json(c.scenario, p);
    SCOPED_TRACE(trace(c, replay));
    // A knife-edge capture on the waypoint legs would be one that the tree itself ranked
    // (docs/planner.md makes such states unusable); one after them, during the one-by-one
    // policy, one that its value V counted.
    const double flight = flight_time(c.scenario, p.waypoints());
    for (const CaptureEvent& capture : p.result.flight.captures) {
      if (!capture.knife_edge) continue;
      const bool on_legs = capture.time <= flight + 1e-9;
      ++(on_legs ? knife_edges_on_legs : knife_edges_in_policy);
      ADD_FAILURE() << "the plan rests on a knife-edge capture of evader " << capture.evader
                    << " at t = " << fmt(capture.time) << ", J = " << fmt(capture.distance)
                    << (on_legs ? ", on the waypoint legs"
                                : ", during the policy, after the legs (")
                    << (on_legs ? "" : fmt(flight) + " s)");
    }
    const Decided claimed = decided(p.result.flight);
    std::optional<Decided> at_default_step;
    for (const int refinement : {1, 4, 16}) {
      const double dt = replay.scenario.simulation.time_step / refinement;
      const Decided d =
          decided(fly(with_step(replay.scenario, dt), PursuerPath(replay.waypoints, replay.order)));
      worst_claim =
          std::max(worst_claim, expect_same(claimed, d, kDistanceTolerance,
                                            "the plan's claim vs replay at dt = " + fmt(dt)));
      if (!at_default_step) {
        at_default_step = d;
        continue;
      }
      const double gap = expect_same(*at_default_step, d, kDistanceTolerance,
                                     "replay at the default step vs at dt = " + fmt(dt));
      if (gap > worst_refinement) {
        worst_refinement = gap;
        worst_index = index;
      }
    }
  }
  EXPECT_EQ(knife_edges_on_legs, 0) << "knife-edge captures on the plans' waypoint legs";
  EXPECT_EQ(knife_edges_in_policy, 0) << "knife-edge captures in the plans' policy phase";
  // The suite must exercise what it claims to: waypoints in most plans, k = 1 often.
  EXPECT_GT(2 * counts.with_waypoints, kPlanCases);
  EXPECT_GE(10 * counts.k_one, 3 * kPlanCases);
  std::printf(
      "[ refinement ] %s; knife-edge captures: %d on the waypoint legs, %d in the policy; replays "
      "at dt/4, dt/16 "
      "move a distance by at most %.3g m (case %d), and differ from the plan's claim by at most "
      "%.3g m; %.1f s\n",
      counts.text().c_str(), knife_edges_on_legs, knife_edges_in_policy, worst_refinement,
      worst_index, worst_claim, seconds_since(start));
}

// ----- 2. An independent reference ------------------------------------------------------

/// A fine fixed step for the reference: its capture distances move by well under 1e-6 m
/// when it is halved (measured below), and 40 plans replay in a few seconds.
constexpr double kReferenceStep = 1e-3;

std::string describe_knife_edges(const Flight& report) {
  std::string s;
  for (const CaptureEvent& c : report.captures)
    s += " evader " + std::to_string(c.evader) + (c.knife_edge ? " knife-edge" : " robust") +
         " at t = " + fmt(c.time) + ";";
  return s;
}

// docs/model.md §6: a result replays "with any simulator of this page at a fine enough step".
// The reference shares no integration code with the library, so agreement means the
// library's error control and event location give the continuous game's outcome, not just a
// self-consistent one.
TEST(ContinuousTimeReference, IndependentSimulatorAgreesOnPlans) {
  constexpr int kCases = 40;
  double worst = 0.0, worst_convergence = 0.0;
  int worst_index = -1, with_waypoints = 0, convergence_cases = 0, captures = 0, escapes = 0;
  int knife_edges = 0;  // flagged by the library, and yet reproduced by the reference
  long steps = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int j = 0; j < kCases; ++j) {
    const int index = 7 * j + 1;  // every n, r and k of the suite (7 is prime to 4, 3 and 5)
    const PlanCase c = plan_case(index);
    const Plan p = plan(c.scenario, c.settings);
    const Replayable replay = from_json(c.scenario, p);
    SCOPED_TRACE("case " + std::to_string(index) + ": " + describe(replay.scenario) + ", " +
                 describe(replay.waypoints, replay.order));
    with_waypoints += !replay.waypoints.empty();
    const Decided library = decided(p.result.flight);
    captures += static_cast<int>(library.captures.size());
    escapes += static_cast<int>(library.escapes.size());
    const ReferenceSimulator::Result reference =
        ReferenceSimulator(replay.scenario, kReferenceStep).run(replay.waypoints, replay.order);
    steps += reference.steps;
    if (!same_sets(library, reference.decided) ||
        distance_gap(library, reference.decided) > kDistanceTolerance) {
      // Which is wrong? A knife-edge may go either way (docs/model.md); otherwise a finer
      // reference tells whether it was too coarse.
      const ReferenceSimulator::Result finer =
          ReferenceSimulator(replay.scenario, kReferenceStep / 8)
              .run(replay.waypoints, replay.order);
      ADD_FAILURE() << "library " << describe(library) << " ("
                    << describe_knife_edges(p.result.flight)
                    << ") vs reference at h = " << fmt(kReferenceStep) << " "
                    << describe(reference.decided) << ", at h/8 " << describe(finer.decided);
      continue;
    }
    knife_edges += library.knife_edges;
    const double gap = distance_gap(library, reference.decided);
    if (gap > worst) {
      worst = gap;
      worst_index = index;
    }
    if (j % 5 == 0) {  // the reference's own convergence: halve its step
      ++convergence_cases;
      const ReferenceSimulator::Result half =
          ReferenceSimulator(replay.scenario, kReferenceStep / 2)
              .run(replay.waypoints, replay.order);
      worst_convergence = std::max(worst_convergence, expect_same(reference.decided, half.decided,
                                                                  1e-5, "reference at h/2"));
    }
  }
  const double seconds = seconds_since(start);
  EXPECT_GE(with_waypoints, kCases / 2);
  std::printf(
      "[ reference ] %d plans (%d with waypoints; %d captures, %d of them flagged knife-edge, "
      "%d escapes), RK4 at h = %g s (%ld steps): worst distance difference %.3g m (case %d); "
      "the reference moves by %.3g m at h/2 (%d cases); %.1f s\n",
      kCases, with_waypoints, captures, knife_edges, escapes, kReferenceStep, steps, worst,
      worst_index, worst_convergence, convergence_cases, seconds);
}

// A speed per evader (docs/model.md §1, k_i = vP / vE_i): the reference reads each evader's
// speed from the scenario and plays its own one-on-one game, so an evader run at another's
// speed anywhere in the library shows as a different capture or escape here.
TEST(ContinuousTimeReference, IndependentSimulatorAgreesOnPlansWithASpeedPerEvader) {
  constexpr int kCases = 16;
  double worst = 0.0;
  int distinct = 0, escapes = 0, captures = 0;
  for (int j = 0; j < kCases; ++j) {
    PlanCase c = plan_case(11 * j + 3);
    Scenario& sc = c.scenario;
    std::mt19937_64 rng(0x5eedULL + static_cast<std::uint64_t>(j));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    sc.evaders.speeds.clear();
    for (std::size_t i = 0; i < sc.evader_count(); ++i)  // k_i ∈ [1, 3], exactly 1 in a fifth
      sc.evaders.speeds.push_back(sc.pursuer.speed / (u(rng) < 0.2 ? 1.0 : 1.0 + 2.0 * u(rng)));
    sc.evaders.speed = sc.evaders.max_speed();
    distinct += sc.evaders.speeds[0] != sc.evaders.speeds[1];
    const Plan p = plan(sc, c.settings);
    const Replayable replay = from_json(sc, p);
    ASSERT_EQ(replay.scenario.evaders.speeds, sc.evaders.speeds);
    SCOPED_TRACE("case " + std::to_string(c.index) + ": " + describe(replay.scenario) +
                 ", speeds " + testing::PrintToString(sc.evaders.speeds) + ", " +
                 describe(replay.waypoints, replay.order));
    const Decided library = decided(p.result.flight);
    captures += static_cast<int>(library.captures.size());
    escapes += static_cast<int>(library.escapes.size());
    const ReferenceSimulator::Result reference =
        ReferenceSimulator(replay.scenario, kReferenceStep).run(replay.waypoints, replay.order);
    worst = std::max(worst, expect_same(library, reference.decided, kDistanceTolerance,
                                        "reference at h = " + fmt(kReferenceStep)));
  }
  EXPECT_GT(distinct, kCases / 2);
  EXPECT_GT(escapes, 0) << "no plan with an escape: the speeds never decided one";
  std::printf(
      "[ reference ] %d plans with a speed per evader (%d captures, %d escapes): worst "
      "distance difference %.3g m\n",
      kCases, captures, escapes, worst);
}

// ----- 3. The regression scenarios ------------------------------------------------

/// Plans `sc` with the settings (--nodes 200 --seed 1) and checks that what the plan
/// reports is what replays at each of `steps` and, when `with_reference`, what the
/// independent reference gives: the same captures and escapes, distances within 1e-5 m.
void check_plan_against_fine_replays(const Scenario& sc, const std::vector<double>& steps) {
  PlannerSettings settings;
  settings.max_nodes = 200;
  settings.seed = 1;
  const Plan p = plan(sc, settings);
  const Replayable replay = from_json(sc, p);
  SCOPED_TRACE(describe(replay.scenario) + ", " + describe(replay.waypoints, replay.order));
  const Decided claimed = decided(p.result.flight);
  EXPECT_EQ(claimed.knife_edges, 0);
  std::string line = "claimed " + describe(claimed);
  double worst = 0.0;
  for (const double dt : steps) {
    const Decided d =
        decided(fly(with_step(replay.scenario, dt), PursuerPath(replay.waypoints, replay.order)));
    worst = std::max(worst, expect_same(claimed, d, 1e-5, "replay at dt = " + fmt(dt)));
  }
  const ReferenceSimulator::Result reference =
      ReferenceSimulator(replay.scenario, kReferenceStep).run(replay.waypoints, replay.order);
  const double reference_gap = expect_same(claimed, reference.decided, 1e-5, "reference");
  std::printf("[ regression ] %s; %zu waypoints; replays within %.3g m, reference within %.3g m\n",
              line.c_str(), replay.waypoints.size(), worst, reference_gap);
}

// Before the fix this plan reported no escape, but a fine-step replay of it had one: the
// planner's coarse simulation had a capture that the continuous game (docs/model.md §4) does
// not. With k = 1 and r = 0 the evaders' fields are at their least well conditioned (§3).
TEST(ContinuousTimeRegression, ThreeEvadersKOneNoRadius) {
  const Scenario sc = thesis_scenario_at_file_step(
      {2.7816, 4.5006}, {{0.0, 0.5572}, {0.0, 1.8224}, {2.0962, 5.0}}, 1.0, 0.0);
  check_plan_against_fine_replays(sc, {0.05, 0.01, 0.002});
}

// Before the fix this plan claimed J = 1.6883 m, while replays at 0.05, 0.01, 0.002 and
// 0.0005 s gave 1.6642, 1.6611, 1.6610 and 1.6610 m: a midpoint rule at a fixed step near
// k = 1 with a capture radius (the Departure of docs/model.md §4).
TEST(ContinuousTimeRegression, ThreeEvadersNearKOneWithRadius) {
  const Scenario sc = thesis_scenario_at_file_step(
      {2.6093, 3.6313}, {{0.0, 4.6941}, {1.1932, 0.0}, {1.5948, 5.0}}, 1.05, 0.2);
  check_plan_against_fine_replays(sc, {0.05, 0.01, 0.002, 0.0005});
}

// ----- 4. Knife-edge semantics ----------------------------------------------------------------

/// A random state for the knife-edge tests: pursuer anywhere, 1–3 evaders on the entry
/// boundary or anywhere outside the safe house, k = 1 in a third of the cases.
Scenario random_state(std::mt19937_64& rng, double r, int max_evaders = 3) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double k = u(rng) < 1.0 / 3.0 ? 1.0 : 1.0 + u(rng);
  Scenario sc = thesis_scenario_at_file_step({5.0 * u(rng), 5.0 * u(rng)}, {}, k, r);
  const int evaders = 1 + static_cast<int>(u(rng) * max_evaders);
  while (static_cast<int>(sc.evaders.positions.size()) < evaders) {
    Vec2 e;
    if (u(rng) < 0.5) {
      const double s = 10.0 * u(rng);
      e = s < 5.0 ? Vec2(0.0, s) : s < 7.5 ? Vec2(s - 5.0, 5.0) : Vec2(s - 7.5, 0.0);
    } else {
      e = {5.0 * u(rng), 5.0 * u(rng)};
    }
    if ((e - sc.safe_house.center).norm() > sc.safe_house.radius + 0.05 &&
        (e - sc.pursuer.position).norm() > r + 0.05)
      sc.evaders.positions.push_back(e);
  }
  return sc;
}

std::vector<int> identity_order(std::size_t n) {
  std::vector<int> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<int>(i);
  return order;
}

/// The state after the pursuer flies `waypoints` and nothing more: what was captured on those
/// open-loop legs (play() continues from here with the policy).
GameState fly(const Scenario& sc, const std::vector<Vec2>& waypoints) {
  const GameConstants game(sc);
  GameState state = GameState::initial(sc, game);
  WaypointDriver driver(waypoints);
  Simulator(game).run(state, driver);
  return state;
}

const CaptureEvent* capture_of(const Flight& report, int evader) {
  for (const CaptureEvent& c : report.captures)
    if (c.evader == evader) return &c;
  return nullptr;
}
// (Not of a temporary report: the pointer would outlive it.)
const CaptureEvent* capture_of(Flight&& report, int evader) = delete;

// docs/model.md, "Knife-edge captures": with r = 0 a capture on an open-loop leg needs the
// pursuer at the evader's position at the same instant. Flying straight to the evader's x*
// is the one-on-one minimax line, so in the continuous game the evader (which heads for x*,
// which stays put, §3) arrives there with the pursuer: a coincidence, which the simulation
// finds only when its integration error stays within ε = 1e-9·max(W, H) all the way (for
// k = 1 it does not: x* is then the foot of d on the bisector of p and e, which turns
// faster and faster as they close in, so any error grows), and must flag when it does.
TEST(ContinuousTimeKnifeEdge, OpenLoopFlightToXStarWithoutRadiusIsKnifeEdge) {
  std::mt19937_64 rng(0x4e1feULL);
  constexpr int kCases = 120;
  int cases = 0, captured_on_leg = 0, caught_later = 0;
  for (int attempt = 0; cases < kCases && attempt < 1000; ++attempt) {
    const Scenario sc = random_state(rng, 0.0);
    const GameConstants game(sc);
    const EvaderIntent intent =
        evader_intent(game.one_on_one(0), sc.pursuer.position, sc.evaders.positions[0]);
    if (intent.escaping || (intent.target - sc.pursuer.position).norm() < 0.1) continue;
    ++cases;
    const std::vector<Vec2> waypoints{intent.target};
    const std::vector<int> order = identity_order(sc.evader_count());
    SCOPED_TRACE(describe(sc) + ", " + describe(waypoints, order));
    const GameState after_leg = fly(sc, waypoints);
    const Flight report = fly(sc, PursuerPath(waypoints, order));
    for (std::size_t i = 0; i < sc.evader_count(); ++i) {
      const CaptureEvent* c = capture_of(report, static_cast<int>(i));
      if (after_leg.evaders[i].status != EvaderStatus::captured) {
        caught_later += i == 0 && c;
        continue;
      }
      captured_on_leg += i == 0;
      EXPECT_TRUE(after_leg.evaders[i].knife_edge)
          << "evader " << i
          << " caught on the open-loop leg at t = " << fmt(after_leg.evaders[i].event_time)
          << " is not flagged knife-edge";
      ASSERT_NE(c, nullptr);
      EXPECT_TRUE(c->knife_edge) << "evader " << i << ": play() does not report the flag";
    }
  }
  EXPECT_EQ(cases, kCases);
  // The flag is checked only where the simulation finds the coincidence.
  EXPECT_GE(captured_on_leg, 3);
  std::printf(
      "[ knife-edge ] r = 0: %d flights to x*: evader caught on the leg (flagged) %d times, "
      "by the policy after it %d times\n",
      cases, captured_on_leg, caught_later);
}

// With r > 0, chase_waypoint flies the minimax line on past the capture until the pursuer is
// 2·robust_capture_depth inside r: the capture is robust and must not be flagged. Flying
// instead to where the one-on-one chase has the pursuer at the capture instant (exactly r
// from the evader) leaves no depth at all: either the simulation misses the capture or it
// must flag it.
TEST(ContinuousTimeKnifeEdge, RobustChaseWaypointVersusTheCapturePoint) {
  std::mt19937_64 rng(0x4e1ffULL);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  constexpr int kCases = 40;
  int cases = 0, robust_flagged = 0, caught = 0, flagged = 0, missed = 0;
  for (int attempt = 0; cases < kCases && attempt < 400; ++attempt) {
    const Scenario sc = random_state(rng, 0.05 + 0.45 * u(rng));
    const GameConstants game(sc);
    const GameState start = GameState::initial(sc, game);
    const auto waypoint = chase_waypoint(game, start, 0);
    if (!waypoint) continue;
    ++cases;
    const std::vector<int> order = identity_order(sc.evader_count());
    SCOPED_TRACE(describe(sc) + ", chase_waypoint of evader 0 " + fmt(*waypoint));

    const GameState robust = fly(sc, {*waypoint});
    EXPECT_EQ(robust.evaders[0].status, EvaderStatus::captured) << "not caught on the leg";
    robust_flagged += robust.evaders[0].knife_edge;
    EXPECT_FALSE(robust.evaders[0].knife_edge) << "flagged knife-edge";
    const Flight robust_report =
        fly(sc, PursuerPath(std::vector<Vec2>{*waypoint}, order));  // (outlives c)
    const CaptureEvent* c = capture_of(robust_report, 0);
    ASSERT_NE(c, nullptr);
    EXPECT_FALSE(c->knife_edge) << "play() reports it knife-edge";

    // The pursuer's position at the capture instant of the one-on-one chase.
    GameState chased = start;
    PolicyDriver one_on_one({0});
    Simulator(game).run(chased, one_on_one);
    ASSERT_EQ(chased.evaders[0].status, EvaderStatus::captured);
    const Vec2 at_capture = chased.pursuer;
    EXPECT_NEAR((at_capture - chased.evaders[0].position).norm(), sc.pursuer.capture_radius, 1e-8);
    if ((at_capture - sc.pursuer.position).norm() <= game.epsilon) continue;
    SCOPED_TRACE("flight to the capture point " + fmt(at_capture));
    const GameState grazing = fly(sc, {at_capture});
    if (grazing.evaders[0].status == EvaderStatus::captured) {
      ++caught;
      flagged += grazing.evaders[0].knife_edge;
      EXPECT_TRUE(grazing.evaders[0].knife_edge)
          << "caught at t = " << fmt(grazing.evaders[0].event_time) << " without the flag";
      const Flight grazing_report =
          fly(sc, PursuerPath(std::vector<Vec2>{at_capture}, order));  // (outlives g)
      const CaptureEvent* g = capture_of(grazing_report, 0);
      ASSERT_NE(g, nullptr);
      EXPECT_TRUE(g->knife_edge) << "play() does not report the flag";
    } else {
      ++missed;
    }
  }
  EXPECT_EQ(cases, kCases);
  std::printf(
      "[ knife-edge ] r > 0: %d robust chase waypoints, %d flagged; flights to the capture "
      "point: %d captures, %d of them flagged, %d not caught on the leg\n",
      cases, robust_flagged, caught, flagged, missed);
}

// ----- 5. Halving play()'s step -------------------------------------------------------------

// docs/model.md §4's wording: halving the step changes no capture or escape and no distance by
// more than 1e-5 m, here for the one-by-one policy in its best order from random states.
TEST(ContinuousTimeStep, HalvingPlaysStepChangesNothing) {
  std::mt19937_64 rng(0x4a1fULL);
  double worst = 0.0, worst_best_order = 0.0;
  int captures = 0, escapes = 0, k_one = 0, with_radius = 0;
  constexpr int kCases = 60;
  for (int n = 0; n < kCases; ++n) {
    Scenario sc = random_state(rng, std::array<double, 3>{0.0, 0.2, 0.5}[n % 3], 5);
    k_one += sc.speed_ratio() == 1.0;
    with_radius += sc.pursuer.capture_radius > 0.0;
    SCOPED_TRACE(describe(sc));
    const Flight coarse = fly(sc, PursuerPath(std::vector<Vec2>{}, {}));
    const Scenario half = with_step(sc, sc.simulation.time_step / 2);
    const Flight fine = fly(half, PursuerPath(std::vector<Vec2>{}, coarse.order));
    SCOPED_TRACE(describe({}, coarse.order));
    const Decided d = decided(coarse);
    captures += static_cast<int>(d.captures.size());
    escapes += static_cast<int>(d.escapes.size());
    worst = std::max(worst, expect_same(d, decided(fine), 1e-5, "the same order at dt/2"));
    // The search at dt/2 finds an order as good, to the same accuracy.
    const Flight fine_best = fly(half, PursuerPath(std::vector<Vec2>{}, {}));
    EXPECT_EQ(fine_best.value.escapes, coarse.value.escapes);
    if (std::isfinite(coarse.value.distance)) {
      const double gap = std::abs(fine_best.value.distance - coarse.value.distance);
      EXPECT_LE(gap, 1e-5) << "best order at dt/2 gives J = " << fmt(fine_best.value.distance);
      worst_best_order = std::max(worst_best_order, gap);
    }
  }
  EXPECT_GT(k_one, 0);
  EXPECT_GT(with_radius, 0);
  std::printf(
      "[ halving ] %d states (%d with k = 1, %d with r > 0), %d captures, %d escapes: worst "
      "distance change %.3g m in the same order, %.3g m for the best order\n",
      kCases, k_one, with_radius, captures, escapes, worst, worst_best_order);
}

}  // namespace
}  // namespace sentinel

namespace sentinel {
namespace {

// An evader that runs into the capture disk while the policy chases another is caught as
// surely as one the pursuer runs over: not a knife-edge (docs/model.md). Ten evaders at
// k = 1 on the left edge (the suite's e10_k1.0_r0.5_thesis), in the order V picks: several
// are caught in passing, none may be flagged, and moving every evader by 1e-4 m (far more
// than the knife-edge depth, 5e-5 m) must keep every capture.
TEST(ContinuousTimeKnifeEdge, EvadersRunningIntoTheDiskAreCaughtRobustly) {
  Scenario sc = thesis_scenario_at_file_step({4.0, 2.5},
                                             {{0, 1.03},
                                              {0, 1.47},
                                              {0, 1.72},
                                              {0, 2.01},
                                              {0, 2.53},
                                              {0, 3.04},
                                              {0, 3.21},
                                              {0, 3.39},
                                              {0, 3.64},
                                              {0, 3.90}},
                                             1.0, 0.5);
  const Flight report = fly(sc, PursuerPath(std::vector<Vec2>{}, {}));
  const Decided base = decided(report);
  ASSERT_EQ(base.escapes.size(), 0u);
  int in_passing = 0;
  for (const CaptureEvent& c : report.captures) {
    EXPECT_FALSE(c.knife_edge) << "evader " << c.evader << " at t = " << fmt(c.time);
    // Caught before its turn in the order: in passing.
    const auto turn = std::find(report.order.begin(), report.order.end(), c.evader);
    in_passing += std::any_of(report.order.begin(), turn, [&](int other) {
      const CaptureEvent* o = nullptr;
      for (const CaptureEvent& e : report.captures)
        if (e.evader == other) o = &e;
      return o && o->time > c.time;
    });
  }
  EXPECT_GE(in_passing, 1);
  std::mt19937_64 rng(0x9a55ULL);
  std::uniform_real_distribution<double> u(-1e-4, 1e-4);
  for (int trial = 0; trial < 8; ++trial) {
    Scenario moved = sc;
    for (Vec2& e : moved.evaders.positions) e.y() += u(rng);
    const Decided d = decided(fly(moved, PursuerPath(std::vector<Vec2>{}, report.order)));
    EXPECT_EQ(d.captures.size(), base.captures.size()) << "trial " << trial;
    EXPECT_EQ(d.escapes.size(), 0u) << "trial " << trial;
  }
  std::printf("[ knife-edge ] 10 evaders at k = 1: %d caught in passing, none flagged\n",
              in_passing);
}

}  // namespace
}  // namespace sentinel
