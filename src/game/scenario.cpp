// Scenario rules (docs/model.md §1) and the derived game constants.
#include "sentinel/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "sentinel/error.hpp"
#include "sentinel/format.hpp"

namespace sentinel {
namespace {

void require_finite(const std::string& field, double value) {
  if (!std::isfinite(value))
    throw InputError(field, format_number(value), "must be a finite number");
}

void require_positive(const std::string& field, double value) {
  require_finite(field, value);
  if (value <= 0.0) throw InputError(field, format_number(value), "must be > 0");
}

void require_point(const std::string& field, const Vec2& x) {
  require_finite(field, x.x());
  require_finite(field, x.y());
}

void require_in_arena(const std::string& field, const Vec2& x, const Arena& arena) {
  require_point(field, x);
  if (!arena.contains(x))
    throw InputError(field, format_point(x),
                     "must lie in the arena [0, " + format_number(arena.width) + "] x [0, " +
                         format_number(arena.height) + "]");
}

}  // namespace

bool on_entry_boundary(const Arena& arena, const Vec2& x, double tolerance) {
  const bool on_boundary = std::abs(x.x()) <= tolerance || std::abs(x.y()) <= tolerance ||
                           std::abs(x.y() - arena.height) <= tolerance ||
                           std::abs(x.x() - arena.width) <= tolerance;
  return on_boundary && x.x() <= 0.5 * arena.width + tolerance;
}

std::vector<std::string> validate(const Scenario& sc) {
  std::vector<std::string> warnings;
  require_positive("arena.width", sc.arena.width);
  require_positive("arena.height", sc.arena.height);

  require_in_arena("safe_house.center", sc.safe_house.center, sc.arena);
  require_positive("safe_house.radius", sc.safe_house.radius);

  require_in_arena("pursuer.position", sc.pursuer.position, sc.arena);
  require_positive("pursuer.speed", sc.pursuer.speed);
  require_finite("pursuer.capture_radius", sc.pursuer.capture_radius);
  if (sc.pursuer.capture_radius < 0.0)
    throw InputError("pursuer.capture_radius", format_number(sc.pursuer.capture_radius),
                     "must be >= 0");
  // docs/model.md §7: the vehicle's pose at the start and its turn radius.
  if (sc.pursuer.heading) {
    require_finite("pursuer.heading", *sc.pursuer.heading);
    if (std::abs(*sc.pursuer.heading) > 2.0 * std::numbers::pi)
      throw InputError("pursuer.heading", format_number(*sc.pursuer.heading),
                       "must be in [-2*pi, 2*pi] rad (counter-clockwise from +x)");
  }
  if (sc.pursuer.turn_radius) {
    require_finite("pursuer.turn_radius", *sc.pursuer.turn_radius);
    // Below a millionth of the arena a turn is numerically a turn on the spot: the point
    // pursuer is that vehicle.
    const double smallest = 1e-6 * sc.arena.scale();
    if (!(*sc.pursuer.turn_radius >= smallest))
      throw InputError("pursuer.turn_radius", format_number(*sc.pursuer.turn_radius),
                       "must be at least 1e-6 of the arena's larger side (" +
                           format_significant(smallest) +
                           " m); leave it out for a pursuer that turns on the spot");
    if (!sc.pursuer.heading)
      throw InputError("pursuer.heading", "missing",
                       "is required with pursuer.turn_radius (rad, counter-clockwise from +x)");
  }

  if (sc.evaders.positions.empty())
    throw InputError("evaders.positions", "[]", "must list at least one evader");
  if (sc.evaders.positions.size() > kMaxEvaders)
    throw InputError("evaders.positions", std::to_string(sc.evaders.positions.size()) + " evaders",
                     "at most " + std::to_string(kMaxEvaders) + " evaders are supported");
  const bool per_evader = !sc.evaders.speeds.empty();
  if (per_evader && sc.evaders.speeds.size() != sc.evaders.positions.size())
    throw InputError("evaders.speeds", std::to_string(sc.evaders.speeds.size()) + " speeds",
                     "must give one speed per evader (" +
                         std::to_string(sc.evaders.positions.size()) + " positions)");
  for (std::size_t i = 0; i < sc.evader_count(); ++i) {
    const std::string speed_field =
        per_evader ? "evaders.speeds[" + std::to_string(i) + "]" : std::string("evaders.speed");
    require_positive(speed_field, sc.evaders.speed_of(i));
    const double k = sc.speed_ratio(i);
    const std::string ratio_field = "pursuer.speed / " + speed_field;
    if (!(k >= 1.0))
      throw InputError(ratio_field, format_number(k),
                       "the speed ratio k must be >= 1 (the pursuer may not be slower than the "
                       "evaders)");
    // The evader model squares k (the Apollonius circle); beyond 1e12 that loses every digit
    // of the evader's own speed, and past 1.3e154 it overflows and lets every evader escape
    // (found by the edge sweeps: src/testing/edge_cases_test.cpp).
    if (!(k <= 1e12))
      throw InputError(ratio_field, format_number(k),
                       "the speed ratio k must be <= 1e12 (a finite ratio the model can square)");
    if (!per_evader) break;  // (one common speed: checked once)
  }

  const double tolerance = 1e-9 * sc.arena.scale();
  for (std::size_t i = 0; i < sc.evaders.positions.size(); ++i) {
    const std::string field = "evaders.positions[" + std::to_string(i) + "]";
    const Vec2& e = sc.evaders.positions[i];
    require_in_arena(field, e, sc.arena);
    if ((e - sc.safe_house.center).norm() <= sc.safe_house.radius)
      throw InputError(field, format_point(e),
                       "an evader may not start inside the safe house (disk of radius " +
                           format_number(sc.safe_house.radius) + " around " +
                           format_point(sc.safe_house.center) + ")");
    if (!on_entry_boundary(sc.arena, e, tolerance))
      warnings.push_back(field + " = " + format_point(e) +
                         " is not on the entry boundary (boundary points with x <= W/2)");
    if ((e - sc.pursuer.position).norm() <= sc.pursuer.capture_radius)
      warnings.push_back(field + " = " + format_point(e) +
                         " starts within the capture radius: it is captured at t = 0");
  }

  require_positive("simulation.time_step", sc.simulation.time_step);
  require_positive("simulation.time_limit", sc.simulation.time_limit);
  if (sc.simulation.time_step > sc.simulation.time_limit)
    throw InputError(
        "simulation.time_step", format_number(sc.simulation.time_step),
        "must not exceed simulation.time_limit = " + format_number(sc.simulation.time_limit));
  // A bound on the work of one replay, checked before any is done (docs/hardening.md): the
  // simulator re-aims the pursuer every step, so a game can take time_limit / time_step steps.
  constexpr double kMaxSteps = 1e9;
  const double steps = sc.simulation.time_limit / sc.simulation.time_step;
  if (!(steps <= kMaxSteps))
    throw InputError("simulation.time_step", format_number(sc.simulation.time_step),
                     "with simulation.time_limit = " + format_number(sc.simulation.time_limit) +
                         " a game may take " + format_number(steps) +
                         " steps; at most 1e9 are allowed (raise the step or lower the time "
                         "limit: a game ends when every evader is caught or home)");
  return warnings;
}

double automatic_time_step(const Scenario& sc) {
  // 3·side / (100·vP) rather than 0.03·side / vP: the product 0.03·5 rounds, and the
  // built-in scenario's step would print as 0.09999999999999999 instead of the 0.1 stated.
  return 3.0 * sc.arena.scale() / (100.0 * sc.pursuer.speed);
}

double automatic_time_limit(const Scenario& sc) {
  // docs/model.md §2, "The time limit". The slowest game of the one-by-one policy: each chase
  // runs straight to a point of X, so it lasts at most diagonal / vP, the n chases n times that;
  // an evader the pursuer cannot stop reaches the safe house within diagonal / vE_i of the
  // slowest evader. Twice their sum leaves room for a plan's detours (the tree's sample edges,
  // a vehicle's turns) and is rounded up to two significant digits so that it prints as set.
  // Never below the 200 s every scenario had before: a limit only caps a game, and the
  // optimiser bounds its phase durations by it (a tighter bound changes its solves).
  constexpr double kAtLeast = 200.0;
  const double diagonal = std::hypot(sc.arena.width, sc.arena.height);
  double slowest_evader = sc.evaders.speed;
  for (double s : sc.evaders.speeds) slowest_evader = std::min(slowest_evader, s);
  const double n = static_cast<double>(std::max<std::size_t>(1, sc.evader_count()));
  const double bound = 2.0 * (n * diagonal / sc.pursuer.speed + diagonal / slowest_evader);
  if (!(bound > kAtLeast) || !std::isfinite(bound)) return kAtLeast;
  const double unit = std::pow(10.0, std::floor(std::log10(bound)) - 1.0);  // 2 digits
  return std::ceil(bound / unit) * unit;
}

void require_point_pursuer(const Scenario& scenario, const std::string& what) {
  if (!scenario.pursuer.is_vehicle()) return;
  throw InputError("pursuer.turn_radius", format_number(*scenario.pursuer.turn_radius),
                   what +
                       " does not yet steer a pursuer with a turn radius (V, the one-by-one "
                       "policy and the tree planner do: docs/model.md §7); leave turn_radius "
                       "out for a pursuer that turns on the spot");
}

Scenario default_scenario() {
  Scenario sc;
  sc.arena = {5.0, 5.0};
  sc.safe_house = {{5.0, 2.5}, 1.25};
  sc.pursuer = {{3.5, 2.5}, 1.5, 0.0, std::nullopt, std::nullopt};
  sc.evaders.speed = 1.0;
  sc.evaders.positions = {{0.0, 4.0}, {0.0, 1.0}};
  sc.simulation.time_step = automatic_time_step(sc);
  sc.simulation.time_limit = automatic_time_limit(sc);
  return sc;
}

double EvaderSpec::max_speed() const {
  double fastest = speed;
  if (!speeds.empty()) {
    fastest = speeds.front();
    for (double s : speeds) fastest = std::max(fastest, s);
  }
  return fastest;
}

GameConstants::GameConstants(const Scenario& sc)
    : arena(sc.arena),
      safe_center(sc.safe_house.center),
      safe_radius(sc.safe_house.radius),
      pursuer_speed(sc.pursuer.speed),
      turn_radius(sc.pursuer.turn_radius.value_or(0.0)),
      max_evader_speed(sc.evaders.max_speed()),
      capture_radius(sc.pursuer.capture_radius),
      epsilon(1e-9 * sc.arena.scale()),
      time_step(sc.simulation.time_step),
      time_limit(sc.simulation.time_limit),
      // 1e-9 of the arena, but no more than 1e-7 m: reported distances hold to 1e-5 m even
      // in a 2 km arena (docs/model.md).
      integration_tolerance(1e-9 * std::min(sc.arena.scale(), 100.0)),
      robust_depth(1e-5 * sc.arena.scale()) {
  one_on_one_.reserve(sc.evader_count());
  for (std::size_t i = 0; i < sc.evader_count(); ++i) {
    const double vE = sc.evaders.speed_of(i);
    one_on_one_.push_back({arena, safe_center, safe_radius, pursuer_speed, vE,
                           sc.pursuer.speed / vE, capture_radius, epsilon});
  }
}

}  // namespace sentinel
