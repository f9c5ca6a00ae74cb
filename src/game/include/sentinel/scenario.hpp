// The scenario (docs/model.md §1): arena, safe house, pursuer and evaders, and the derived game
// constants that every computation reads.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sentinel/geometry.hpp"

namespace sentinel {

/// The most evaders a scenario may have: capture sets have no limit (EvaderSet), and the order
/// search is anytime beyond 7 free evaders; this bounds a file's work before it is read.
inline constexpr std::size_t kMaxEvaders = 10'000;

struct PursuerSpec {
  Vec2 position{3.5, 2.5};      ///< p0, anywhere in X
  double speed = 1.5;           ///< vP > 0, m/s
  double capture_radius = 0.0;  ///< r ≥ 0, metres
  /// θ0, rad counter-clockwise from +x, in [−2π, 2π] (kept wrapped to (−π, π]): the vehicle's
  /// heading at the start. Required with `turn_radius`, allowed without it (a point pursuer
  /// turns on the spot and never reads it).
  std::optional<double> heading;
  /// ρ > 0, metres: the minimum turn radius of a Dubins vehicle (docs/model.md §7). Without it
  /// the pursuer is a point that turns on the spot, and every result is what it always was.
  std::optional<double> turn_radius;

  /// True for a Dubins vehicle (a turn radius given).
  bool is_vehicle() const { return turn_radius.has_value(); }
};

struct EvaderSpec {
  double speed = 1.0;  ///< vE > 0, m/s: every evader's, unless `speeds` is given
  /// vE_i > 0, m/s, one per evader (empty: every evader at `speed`). The model is already per
  /// evader: evader i plays its one-on-one game with k_i = vP / vE_i (docs/model.md §1).
  std::vector<double> speeds;
  std::vector<Vec2> positions;  ///< e_i0, at least one, each in X and outside Xsafe

  /// vE_i: evader i's speed.
  double speed_of(std::size_t evader) const { return speeds.empty() ? speed : speeds[evader]; }
  /// The fastest evader's speed.
  double max_speed() const;
};

/// Numerical settings of the simulator, part of the scenario so that a replay of a result
/// uses the very same ones.
struct SimulationSpec {
  /// Integration step, seconds. Headings are held over a step (docs/model.md §2), taken at the
  /// predicted mid-step state (second order). A scenario file that leaves it out gets
  /// `automatic_time_step`: the pursuer covers 3% of the arena's larger side per step, which
  /// keeps capture distances within about 1e-4 m of the converged ones (simulation tests
  /// halve it). 0.1 s is that value for the built-in scenario.
  double time_step = 0.1;
  /// A game still running at this time reports its free evaders as escaped (docs/model.md §2),
  /// seconds, with a warning. A scenario file that leaves it out gets `automatic_time_limit`.
  double time_limit = 200.0;
};

/// A complete game description. Build one with `make_scenario` or `load_scenario`
/// (io.hpp) so that it is validated.
struct Scenario {
  Arena arena;
  SafeHouse safe_house;
  PursuerSpec pursuer;
  EvaderSpec evaders;
  SimulationSpec simulation;

  std::size_t evader_count() const { return evaders.positions.size(); }
  /// k = vP / vE (docs/model.md §1), at least 1: the common ratio, or with a speed per evader
  /// the smallest (the fastest evader's).
  double speed_ratio() const { return pursuer.speed / evaders.max_speed(); }
  /// k_i = vP / vE_i of evader i.
  double speed_ratio(std::size_t evader) const { return pursuer.speed / evaders.speed_of(evader); }
};

/// Checks every rule of docs/model.md §1 (and the simulation settings); throws InputError naming
/// the first field that breaks one. Returns the warnings (e.g. an evader off the entry boundary).
std::vector<std::string> validate(const Scenario& scenario);

/// Throws InputError naming pursuer.turn_radius when the scenario's pursuer is a vehicle and
/// `what` (a method, "the closed loop") does not yet steer one (docs/model.md §7 lists what
/// does: V, the one-by-one policy's flight and the tree planner).
void require_point_pursuer(const Scenario& scenario, const std::string& what);

/// The built-in scenario: a thesis-like SP2E case (5 m arena, half-disk safe house on the
/// right edge, k = 1.5, r = 0, two evaders on the left edge).
Scenario default_scenario();

/// 0.03·max(W, H)/vP: the step a scenario file gets when it names none.
double automatic_time_step(const Scenario& scenario);

/// max(200 s, 2·(n·diagonal/vP + diagonal/vE_min) rounded up to two significant digits): the
/// limit a scenario file gets when it names none, long enough for the slowest capture or escape
/// of the one-by-one policy in the arena (docs/model.md §2).
double automatic_time_limit(const Scenario& scenario);

/// True when x is on the entry boundary Xenter: boundary points with x ≤ W/2 (docs/model.md §1).
bool on_entry_boundary(const Arena& arena, const Vec2& x, double tolerance);

/// The one-on-one game of the pursuer against one evader (thesis §3, SPSE): the constants
/// Isaacs' model of that evader reads (docs/model.md §3) — its speed and k = vP / vE_i — with
/// the arena, the safe house, the capture radius and the tolerance every pair shares.
struct OneOnOne {
  Arena arena;
  Vec2 safe_center;       ///< d
  double safe_radius;     ///< rs
  double pursuer_speed;   ///< vP
  double evader_speed;    ///< vE_i
  double k;               ///< vP / vE_i ≥ 1
  double capture_radius;  ///< r
  double epsilon;         ///< 1e-9·max(W, H): capture tolerance of docs/model.md §2

  /// J = |x − d| − rs: the capture distance of an evader caught at x (docs/model.md §2).
  double capture_distance(const Vec2& x) const { return (x - safe_center).norm() - safe_radius; }
  /// True when x is in Xsafe = disk(d, rs) ∩ X, with `tolerance` metres of slack.
  bool in_safe_house(const Vec2& x, double tolerance = 0.0) const {
    return (x - safe_center).norm() <= safe_radius + tolerance && arena.contains(x, tolerance);
  }
};

/// The game constants every inner loop reads, derived once from a validated scenario.
struct GameConstants {
  Arena arena;
  Vec2 safe_center;      ///< d
  double safe_radius;    ///< rs
  double pursuer_speed;  ///< vP
  /// ρ of a Dubins pursuer (docs/model.md §7), or 0 for the point pursuer that turns on the spot.
  double turn_radius;
  double max_evader_speed;  ///< the fastest vE_i (bounds how far anyone moves in a step)
  double capture_radius;    ///< r
  double epsilon;           ///< 1e-9·max(W, H): capture tolerance of docs/model.md §2
  double time_step;
  double time_limit;
  /// Local error allowed per integration step, metres (docs/model.md, "Simulation in
  /// continuous time"): 1e-9·min(max(W, H), 100) for everything Sentinel reports; the
  /// planner's own copy uses a looser one (PlannerSettings::integration_tolerance).
  double integration_tolerance;
  /// A capture on an open-loop leg whose remaining closest approach stays within this of r is
  /// a knife-edge (EvaderState::knife_edge): 1e-5·max(W, H) for what Sentinel reports. The
  /// planner's copy doubles it, so that a capture its looser simulation finds robust is still
  /// robust when the plan is replayed at the reporting accuracy.
  double robust_depth;

  explicit GameConstants(const Scenario& scenario);

  /// Evader i's one-on-one game.
  const OneOnOne& one_on_one(std::size_t evader) const { return one_on_one_[evader]; }

  /// J = |x − d| − rs: the capture distance of an evader caught at x (docs/model.md §2).
  double capture_distance(const Vec2& x) const { return (x - safe_center).norm() - safe_radius; }
  /// True when x is in Xsafe = disk(d, rs) ∩ X, with `tolerance` metres of slack.
  bool in_safe_house(const Vec2& x, double tolerance = 0.0) const {
    return (x - safe_center).norm() <= safe_radius + tolerance && arena.contains(x, tolerance);
  }

 private:
  std::vector<OneOnOne> one_on_one_;
};

}  // namespace sentinel
