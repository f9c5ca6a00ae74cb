// The game integrator of docs/model.md §2 (docs/model.md, "Simulation in continuous time").
//
// Within one pursuer command the pursuer moves on a straight line at constant velocity, and
// each free evader, ignoring the others, follows ė = vE·(target − e)/|target − e| with its target
// recomputed from the current positions (docs/model.md §3). So the evaders are independent given
// the pursuer's line, and the simulator integrates them with an error-controlled Dormand–Prince
// 5(4) pair (Hairer, Nørsett & Wanner, Solving ODEs I, §II.4–5; local error per step below
// GameConstants::integration_tolerance), locating captures inside a step on its continuous
// extension. Evaders whose target does not move during the step run straight and their events have
// closed forms: the evader chased one-on-one (its x* stays put while both head for it,
// docs/model.md §3) and an escaping evader in its last step before the safe house.
#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <optional>

#include "sentinel/finite.hpp"
#include "sentinel/segment_contact.hpp"
#include "sentinel/simulation.hpp"

namespace sentinel {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Dormand–Prince 5(4) (DOPRI5): nodes, stages, the fifth-order weights (equal to the last
// stage row, so the last stage is f at the new point), the error weights (fifth minus fourth
// order) and the coefficients of the fourth-order continuous extension.
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                 a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784,
                 a76 = 11.0 / 84;
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                 e6 = 22.0 / 525, e7 = -1.0 / 40;
constexpr double d1 = -12715105075.0 / 11282082432, d3 = 87487479700.0 / 32700410799,
                 d4 = -10690763975.0 / 1880347072, d5 = 701980252875.0 / 199316789632,
                 d6 = -1453857185.0 / 822651844, d7 = 69997945.0 / 29380423;

/// The velocity of a free evader with the given intent (docs/model.md §2: always at full speed).
[[maybe_unused]] Vec2 velocity_of(const OneOnOne& game, const EvaderIntent& intent) {
  return game.evader_speed * intent.heading;
}

/// The velocity of an evader integrated as catchable: towards x*, which it follows until the
/// escape onset is located (past the onset this is the smooth continuation of its path).
Vec2 catchable_velocity(const OneOnOne& game, const EvaderIntent& intent) {
  return game.evader_speed * intent.nearest_heading;
}

/// The evader's intent at e against a pursuer at p (docs/model.md §3). Inside the capture disk,
/// where the model is undefined, the pursuer is moved out to just beyond r along the same line, so
/// that the field stays continuous through a capture that happens inside a step.
/// With `escape_point` false, an evader that can escape keeps x* as its target
/// (catchable_intent): all that integration up to the escape onset needs.
EvaderIntent guarded_intent(const OneOnOne& game, const Vec2& p, const Vec2& e,
                            bool escape_point = true, IntentWarmStart* warm = nullptr) {
  const Vec2 away = e - p;
  const double distance = away.norm(), guard = game.capture_radius + game.epsilon;
  const Vec2 pursuer = distance > guard ? p
                       : distance > 0.0 ? Vec2(e - (guard / distance) * away)
                                        : Vec2(e - Vec2(guard, 0.0));
  return escape_point ? evader_intent(game, pursuer, e) : catchable_intent(game, pursuer, e, warm);
}

/// One evader integrated over a step: the stages, the fifth-order end point and its error.
struct OdeEvader {
  OdeEvader(int i, const Vec2& e) : index(i), start(e) {
    k.fill(Vec2::Zero());
    end = r2 = r3 = r4 = r5 = Vec2::Zero();
  }
  int index;
  Vec2 start;
  std::array<Vec2, 7> k;
  Vec2 end;
  EvaderIntent end_intent{};  ///< at `end`, from the last stage (first-same-as-last)
  IntentWarmStart warm;       ///< x* search carried from stage to stage
  bool onset_inside = false;  ///< some stage found it able to escape: the onset is in the step
  /// Coefficients of the continuous extension y(θ) = r1 + θ(r2 + (1−θ)(r3 + θ(r4 + (1−θ)r5))).
  Vec2 r2, r3, r4, r5;

  Vec2 at(double theta) const {
    const double rest = 1.0 - theta;
    return start + theta * (r2 + rest * (r3 + theta * (r4 + rest * r5)));
  }
};

/// The pursuer's motion over a step: a line, p0 + t·v, or an arc of turn rate ω leaving p0
/// along v (docs/dubins.md "Motion": (|v|/ω)(sin θ(t) − sin θ0, cos θ0 − cos θ(t))).
struct PursuerMotion {
  Vec2 p0{0.0, 0.0};
  Vec2 v{0.0, 0.0};
  double turn_rate = 0.0;
  double speed = 0.0, heading0 = 0.0;  ///< of an arc

  PursuerMotion(const Vec2& start, const Vec2& velocity, double omega)
      : p0(start), v(velocity), turn_rate(omega) {
    if (turn_rate != 0.0) {
      speed = v.norm();
      heading0 = std::atan2(v.y(), v.x());
    }
  }
  Vec2 at(double t) const {
    if (turn_rate == 0.0) return p0 + t * v;
    const double theta = heading0 + turn_rate * t, radius = speed / turn_rate;
    return p0 + radius * Vec2(std::sin(theta) - std::sin(heading0),
                              std::cos(heading0) - std::cos(theta));
  }
  /// The velocity at t (the arc's tangent).
  Vec2 velocity_at(double t) const {
    if (turn_rate == 0.0) return v;
    const double theta = heading0 + turn_rate * t;
    return speed * Vec2(std::cos(theta), std::sin(theta));
  }
};

/// The first t ∈ [0, horizon] at which a pursuer on the arc `m` is within r + ε of an evader
/// leaving `e` at constant `velocity`, or +∞: no closed form on an arc, so the branch and bound
/// of segment_contact.hpp, to 1e-3 ε of the path.
double first_contact_on_arc(const PursuerMotion& m, const Vec2& e, const Vec2& velocity,
                            const GameConstants& g, double horizon) {
  const Turn turn = m.turn_rate > 0.0 ? Turn::left : Turn::right;
  const double rho = m.speed / std::abs(m.turn_rate);
  const std::optional<double> s =
      first_contact({m.p0, m.heading0}, turn, m.speed * horizon, rho, {e, velocity / m.speed},
                    g.capture_radius + g.epsilon, 1e-3 * g.epsilon);
  return s ? *s / m.speed : kInf;
}

/// Takes one Dormand–Prince step of length h for `ev` (pursuer moving by `m`), its first stage
/// k[0] given; returns the norm of the local error estimate.
double dopri_step(const OneOnOne& game, const PursuerMotion& m, double h, OdeEvader& ev) {
  const auto f = [&](double t, const Vec2& e) {
    const EvaderIntent intent = guarded_intent(game, m.at(t), e, false, &ev.warm);
    ev.onset_inside |= intent.escaping;
    return catchable_velocity(game, intent);
  };
  auto& k = ev.k;
  const Vec2& y = ev.start;
  ev.onset_inside = false;
  k[1] = f(c2 * h, y + h * (a21 * k[0]));
  k[2] = f(c3 * h, y + h * (a31 * k[0] + a32 * k[1]));
  k[3] = f(c4 * h, y + h * (a41 * k[0] + a42 * k[1] + a43 * k[2]));
  k[4] = f(c5 * h, y + h * (a51 * k[0] + a52 * k[1] + a53 * k[2] + a54 * k[3]));
  k[5] = f(h, y + h * (a61 * k[0] + a62 * k[1] + a63 * k[2] + a64 * k[3] + a65 * k[4]));
  ev.end = y + h * (a71 * k[0] + a73 * k[2] + a74 * k[3] + a75 * k[4] + a76 * k[5]);
  ev.end_intent = guarded_intent(game, m.at(h), ev.end, false, &ev.warm);
  ev.onset_inside |= ev.end_intent.escaping;
  // (The next step starts from this intent: one that can escape runs for its escape point.)
  if (ev.end_intent.escaping) ev.end_intent = guarded_intent(game, m.at(h), ev.end);
  k[6] = catchable_velocity(game, ev.end_intent);
  const Vec2 error = h * (e1 * k[0] + e3 * k[2] + e4 * k[3] + e5 * k[4] + e6 * k[5] + e7 * k[6]);
  return error.norm();
}

void prepare_dense_output(double h, OdeEvader& ev) {
  const auto& k = ev.k;
  ev.r2 = ev.end - ev.start;
  ev.r3 = h * k[0] - ev.r2;
  ev.r4 = ev.r2 - h * k[6] - ev.r3;
  ev.r5 = h * (d1 * k[0] + d3 * k[2] + d4 * k[3] + d5 * k[4] + d6 * k[5] + d7 * k[6]);
}

/// The first θ ∈ (0, 1] at which the evader comes within `radius` of the pursuer on the step's
/// continuous extension, or +∞. The relative motion over one step is close to straight, so the
/// closest approach between samples is found on the chord and then polished.
double first_capture_on_extension(const OdeEvader& ev, const PursuerMotion& m, double h,
                                  double radius) {
  const auto gap = [&](double theta) { return Vec2(m.at(theta * h) - ev.at(theta)); };
  const auto inside = [&](double theta) { return gap(theta).squaredNorm() <= radius * radius; };
  const auto first_crossing = [&](double lo, double hi) {  // !inside(lo), inside(hi)
    for (int i = 0; i < 60 && hi - lo > 1e-16; ++i) {
      const double mid = 0.5 * (lo + hi);
      (inside(mid) ? hi : lo) = mid;
    }
    return hi;
  };
  constexpr int kSamples = 16;
  double previous = 0.0;
  Vec2 previous_gap = gap(0.0);
  for (int j = 1; j <= kSamples; ++j) {
    const double theta = static_cast<double>(j) / kSamples;
    const Vec2 g = gap(theta);
    if (g.squaredNorm() <= radius * radius) return first_crossing(previous, theta);
    // A grazing approach between two samples (the path between them is all but straight):
    // minimise the distance on that interval by golden-section search.
    const Vec2 chord = g - previous_gap;
    const double c2n = chord.squaredNorm();
    const double s = c2n > 0.0 ? std::clamp(-previous_gap.dot(chord) / c2n, 0.0, 1.0) : 0.0;
    if ((previous_gap + s * chord).norm() <= radius + 0.1 * std::sqrt(c2n)) {
      constexpr double kGolden = 0.381966011250105;  // (3 − √5)/2
      double lo = previous, hi = theta;
      for (int i = 0; i < 80 && hi - lo > 1e-16; ++i) {
        const double a = lo + kGolden * (hi - lo), b = hi - kGolden * (hi - lo);
        if (gap(a).squaredNorm() < gap(b).squaredNorm())
          hi = b;
        else
          lo = a;
      }
      const double closest = 0.5 * (lo + hi);
      if (inside(closest)) return first_crossing(previous, closest);
    }
    previous = theta;
    previous_gap = g;
  }
  return kInf;
}

/// For a re-step that ended short of a capture estimated on a longer step: the crossing a
/// sliver past the end, on the continuous extension (θ ∈ (1, 1 + 1e-3]), or +∞ when it is not
/// that close (the next step then finds it).
double crossing_just_past_end(const OdeEvader& ev, const PursuerMotion& m, double h,
                              double radius) {
  const auto inside = [&](double theta) {
    return Vec2(m.at(theta * h) - ev.at(theta)).squaredNorm() <= radius * radius;
  };
  double lo = 1.0, hi = 1.0 + 1e-3;
  if (!inside(hi)) return kInf;
  for (int i = 0; i < 60 && hi - lo > 1e-16; ++i) {
    const double mid = 0.5 * (lo + hi);
    (inside(mid) ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace

double first_contact_time(const Vec2& rel, const Vec2& velocity, double radius, double tolerance,
                          double horizon) {
  // Why: a contact at the start (an evader placed within the tolerance of the safe disk) is one
  // now, even standing still; it used to wait for the step's end and report its escape a whole
  // time step late (edge_cases_test, AnEvaderOnTheRimIsRefusedAndAHairOutsideItEscapes). The
  // test is the step's own status test, |rel| <= radius + tolerance to the last bit, so that
  // the zero-length step it ends always changes a status (else the run would not progress).
  if (rel.norm() <= radius + tolerance) return 0.0;
  // |rel + t v|² = radius²: a t² + 2 b t + c = 0, first root in the cancellation-free form.
  const double a = velocity.squaredNorm();
  if (a == 0.0) return kInf;
  const double b = rel.dot(velocity);
  if (b >= 0.0) return kInf;  // the distance only grows
  // Out of reach within the horizon: |rel| − radius − tolerance > |v|·horizon.
  const double reach = radius + tolerance + std::sqrt(a) * horizon;
  const double rel2 = rel.squaredNorm();
  if (rel2 > reach * reach) return kInf;
  const double c = rel2 - radius * radius;
  const double disc = b * b - a * c;
  if (disc >= 0.0 && c > 0.0) {
    const double t = c / (-b + std::sqrt(disc));
    return t <= horizon ? t : kInf;
  }
  // No crossing of the radius itself: a grazing approach within the tolerance still counts
  // (r = 0 capture is coincidence up to ε, docs/model.md §2).
  const double t_closest = std::min(-b / a, horizon);
  const double closest = (rel + t_closest * velocity).norm();
  return closest <= radius + tolerance ? t_closest : kInf;
}

double robust_capture_depth(const GameConstants& game) {
  return game.robust_depth;
}

void Simulator::intents(const GameState& state, std::vector<EvaderIntent>& out, int keep) const {
  out.resize(state.evaders.size());
  for (std::size_t i = 0; i < state.evaders.size(); ++i) {
    const EvaderState& ev = state.evaders[i];
    if (static_cast<int>(i) == keep && ev.status == EvaderStatus::free) continue;
    if (ev.status == EvaderStatus::free)
      out[i] = evader_intent(game_.one_on_one(i), state.pursuer, ev.position);
    else
      out[i] = {ev.position, false};
  }
}

double Simulator::step(GameState& state, const PursuerCommand& command,
                       std::span<const EvaderIntent> intents, double max_duration,
                       bool& command_completed, StepMemory* memory) const {
  const GameConstants& g = game_;
  const std::size_t n = state.evaders.size();
  const double h_max =
      std::max(std::min({max_duration, command.max_duration, g.time_limit - state.time}), 0.0);
  double h = std::min(h_max, memory && memory->hint > 0.0 ? memory->hint : h_max);
  if (memory && memory->intents.size() != n) {
    memory->intents.assign(n, EvaderIntent{});
    memory->fresh.assign(n, false);
    memory->warm.assign(n, IntentWarmStart{});
  }
  const Vec2 p0 = state.pursuer, v = command.velocity;
  const PursuerMotion motion(p0, v, command.turn_rate);

  // Straight movers: the chased evader (held x*) and every evader that can escape. The
  // latter can be neither caught nor stopped (docs/model.md §3): running straight for a point of
  // D ∩ Xsafe keeps that point in D and the whole segment out of the pursuer's reach, so its
  // own path changes no outcome, and it is re-aimed at its current escape point each step. A
  // straight mover's arrival at its target ends the step.
  const double reach = (g.pursuer_speed + g.max_evader_speed) * h + g.capture_radius + g.epsilon;
  boost::container::small_vector<Vec2, 6> straight(n, Vec2::Zero());
  boost::container::small_vector<bool, 6> is_straight(n, false);
  boost::container::small_vector<OdeEvader, 6> ode;
  for (std::size_t i = 0; i < n; ++i) {
    EvaderState& ev = state.evaders[i];
    if (ev.status != EvaderStatus::free) continue;
    const OneOnOne& duel = g.one_on_one(i);
    if (EvaderPolicy* policy = policy_of(i)) {
      // A deviating evader runs straight for its policy's goal over the step (asked once per
      // step: a stateful policy sees each step once); reaching the goal ends the step.
      const Vec2 to_goal = policy->goal(duel, state.time, p0, ev.position) - ev.position;
      is_straight[i] = true;
      if (to_goal.norm() > g.epsilon) {
        straight[i] = (duel.evader_speed / to_goal.norm()) * to_goal;
        h = std::min(h, to_goal.norm() / duel.evader_speed);
      }
      continue;
    }
    const bool chased = static_cast<int>(i) == command.chased_evader;
    // The chased evader's intent is the held one; the others' is computed here (or known from
    // the last stage of the previous step, which ended at this very state).
    const EvaderIntent intent = chased                       ? intents[i]
                                : memory && memory->fresh[i] ? memory->intents[i]
                                                             : evader_intent(duel, p0, ev.position);
    if (intent.escaping && memory && memory->settle_escapes && !chased) {
      // It escapes whatever happens next (docs/model.md §3): settled now, when only the outcome
      // matters.
      ev.status = EvaderStatus::escaped;
      ev.event_time = state.time;
      continue;
    }
    const Vec2 to_target = intent.target - ev.position;
    const double distance = to_target.norm();
    if (chased || intent.escaping) {
      is_straight[i] = true;
      if (distance > g.epsilon) {
        straight[i] = (duel.evader_speed / distance) * to_target;
        h = std::min(h, distance / duel.evader_speed);
      }
    } else {
      ode.emplace_back(static_cast<int>(i), ev.position);
      if (memory) ode.back().warm = memory->warm[i];
      ode.back().k[0] = catchable_velocity(duel, intent);
    }
  }

  // Error-controlled step for the others (the step only shrinks from h). The next step's
  // size comes from a PI controller (Gustafsson; Hairer & Wanner's DOPRI5 settings): the last
  // accepted error tempers growth while the problem is getting harder (a pursuer closing in).
  const double tolerance = g.integration_tolerance;
  double growth = 5.0;
  double accepted_ratio = 1e-4;
  if (!ode.empty()) {
    for (int attempt = 0;; ++attempt) {
      double error = 0.0;
      for (OdeEvader& e : ode)
        error = std::max(error,
                         dopri_step(g.one_on_one(static_cast<std::size_t>(e.index)), motion, h, e));
      const double ratio = std::max(error / tolerance, 1e-10);
      if (ratio <= 1.0 || h <= 1e-12 * (1.0 + state.time) || attempt == 60) {
        const double previous = memory && memory->last_ratio > 0.0 ? memory->last_ratio : 1e-4;
        growth = std::clamp(0.9 * std::pow(ratio, -0.17) * std::pow(previous, 0.04), 0.2,
                            attempt > 0 ? 1.0 : 5.0);  // no growth right after a rejection
        accepted_ratio = ratio;
        break;
      }
      h *= std::clamp(0.9 * std::pow(ratio, -0.2), 0.1, 0.9);
    }
  }

  // The earliest capture or escape inside the step, exactly for straight movers and on the
  // continuous extension for the others.
  double tau = h;
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_straight[i] || state.evaders[i].status != EvaderStatus::free) continue;
    const Vec2& e = state.evaders[i].position;
    tau = std::min(
        tau, motion.turn_rate == 0.0
                 ? first_contact_time(e - p0, straight[i] - v, g.capture_radius, g.epsilon, tau)
                 : first_contact_on_arc(motion, e, straight[i], g, tau));
    tau = std::min(
        tau, first_contact_time(e - g.safe_center, straight[i], g.safe_radius, g.epsilon, tau));
  }
  // A capture found inside the step is re-stepped to: the continuous extension is accurate
  // only where its stages are, and those past the capture follow the guarded field. Each
  // re-step ends at the last estimate, so the stages close in on the event (two or three
  // rounds bring it to the step's end).
  const double straight_tau = tau;
  int captured_on_extension = -1;  // the evader whose capture ends the step, if any
  const auto ode_capture = [&](double length) {
    double first = length;
    captured_on_extension = -1;
    for (OdeEvader& e : ode) {
      if ((e.start - p0).squaredNorm() > reach * reach) continue;
      prepare_dense_output(length, e);
      const double at =
          length * first_capture_on_extension(e, motion, length, g.capture_radius + g.epsilon);
      if (at < first || (at <= first && captured_on_extension < 0 && std::isfinite(at))) {
        first = at;
        captured_on_extension = e.index;
      }
    }
    return first;
  };
  double ode_tau = ode_capture(h);
  for (int round = 0; round < 4 && ode_tau < std::min(h, straight_tau); ++round) {
    const int estimated = captured_on_extension;
    h = ode_tau;
    for (OdeEvader& e : ode)
      dopri_step(g.one_on_one(static_cast<std::size_t>(e.index)), motion, h, e);
    ode_tau = ode_capture(h);
    if (captured_on_extension < 0) {
      // The re-step ends short of the crossing: a sliver further on (possibly only rounding
      // away), or else left to the next step.
      for (const OdeEvader& e : ode)
        if (e.index == estimated) {
          const double theta = crossing_just_past_end(e, motion, h, g.capture_radius + g.epsilon);
          if (std::isfinite(theta)) {
            ode_tau = h * theta;
            captured_on_extension = estimated;
          }
        }
      break;
    }
  }
  tau = std::min(straight_tau, ode_tau);
  if (ode_tau > straight_tau) captured_on_extension = -1;
  // The escape onset of an evader integrated as catchable, found on its continuous extension
  // (where the evader model first says it can escape), ends the step there: from then on it
  // runs straight for safety.
  for (OdeEvader& e : ode) {
    if (!e.onset_inside) continue;
    prepare_dense_output(h, e);
    // J(θ) = |x* − d| − rs along the step: continuous, and < 0 exactly where the evader can
    // escape (the model's own decision). Its root by the Illinois variant of regula falsi on a
    // bracket [not escaping, escaping], bisecting whenever a step would barely move it.
    const auto J = [&](double theta) {
      return g.capture_distance(guarded_intent(g.one_on_one(static_cast<std::size_t>(e.index)),
                                               motion.at(theta * h), e.at(theta), false, &e.warm)
                                    .nearest);
    };
    double hi = std::min(tau / h, 1.0), j_hi = J(hi);
    if (!(j_hi < 0.0)) continue;  // not before the step's other events
    double lo = 0.0, j_lo = std::max(J(0.0), 0.0);
    const double j_tolerance = 1e-13 * g.arena.scale();
    int side = 0;
    double j_at_hi = j_hi;
    for (int i = 0; i < 100 && hi - lo > 1e-15 && j_at_hi < -j_tolerance; ++i) {
      double theta = hi - j_hi * (hi - lo) / (j_hi - j_lo);
      const double width = hi - lo;
      if (i % 8 == 7 || !(theta > lo + 1e-3 * width && theta < hi - 1e-3 * width))
        theta = 0.5 * (lo + hi);
      const double j = J(theta);
      if (j < 0.0) {
        hi = theta;
        j_hi = j_at_hi = j;
        if (side == 1) j_lo *= 0.5;
        side = 1;
      } else {
        lo = theta;
        j_lo = j;
        if (side == -1) j_hi *= 0.5;
        side = -1;
      }
    }
    if (hi * h < tau) {
      tau = hi * h;
      captured_on_extension = -1;
    }
  }
  // A turn of the Dubins chase ends at an event of x* seen from the pursuer (docs/model.md §7,
  // "The chase"): the first θ at which it is dead ahead, or too deep in the turning circle to
  // be faced, or clear of the circle on the other side; on the evader's continuous extension.
  bool faced = false;
  if (command.turn_target >= 0 && command.turn_rate != 0.0)
    for (OdeEvader& e : ode) {
      if (e.index != command.turn_target) continue;
      prepare_dense_output(h, e);
      const double side = command.turn_rate > 0.0 ? 1.0 : -1.0;
      const OneOnOne& duel = g.one_on_one(static_cast<std::size_t>(e.index));
      const double rho = motion.speed / std::abs(command.turn_rate);
      const auto beside = [&](double theta) {  // true while the turn must go on
        const double t = theta * h;
        const Vec2 p = motion.at(t);
        const Vec2 to_target = guarded_intent(duel, p, e.at(theta), false, &e.warm).target - p;
        const Vec2 ahead = motion.velocity_at(t);
        const Vec2 left = Vec2(-ahead.y(), ahead.x()) / motion.speed;
        if (command.turn_end == PursuerCommand::TurnEnd::clear)
          // x* still within μ outside the circle the turn leaves behind (ρ to the other side).
          return (to_target + side * rho * left).norm() < rho + command.clearance;
        const bool sunk = (to_target - side * rho * left).norm() < rho - command.clearance;
        return !sunk && (cross(ahead, to_target) * side > 0.0 || ahead.dot(to_target) <= 0.0);
      };
      // The end already holds (the driver's own test disagreed by a rounding): the command is
      // complete at once, and the chase takes its next phase (OneOnOneChase::advanced).
      if (!beside(0.0)) {
        tau = 0.0;
        captured_on_extension = -1;
        faced = true;
        break;
      }
      const double hi = std::min(tau / h, 1.0);
      constexpr int kSamples = 4;
      double lo = 0.0;
      for (int j = 1; j <= kSamples; ++j) {
        const double theta = hi * j / kSamples;
        if (beside(theta)) {
          lo = theta;
          continue;
        }
        double a = lo, b = theta;
        for (int k = 0; k < 60 && b - a > 1e-14; ++k)
          (beside(0.5 * (a + b)) ? a : b) = 0.5 * (a + b);
        if (b * h <= tau) {
          if (b * h < tau) captured_on_extension = -1;
          tau = b * h;
          faced = true;
        }
        break;
      }
    }
  if (tau != h)  // (a capture a sliver past the end is reached by extrapolation)
    for (OdeEvader& e : ode) prepare_dense_output(h, e);
  command_completed = tau >= command.max_duration || faced;

  // Advance everyone to τ; every player stays in X (targets are in X, so only rounding could
  // leave it).
  if (command_completed && command.has_arrival)
    state.pursuer = command.arrival;
  else
    // (A vehicle may leave the arena while it turns — it cannot turn on the spot at a border,
    // docs/model.md §7 — and fly back in on a line: only a point pursuer's rounding is clamped.)
    state.pursuer = g.turn_radius > 0.0 ? motion.at(tau) : clamp_to_arena(g.arena, motion.at(tau));
  // (Only an arc turns a vehicle: on a line it flies along its heading, and a point pursuer's
  // heading is never read — no atan2 in every step of the point pursuer's games.)
  if (command_completed && command.has_arrival && !std::isnan(command.arrival_heading))
    state.pursuer_heading = command.arrival_heading;
  else if (command.turn_rate != 0.0)
    state.pursuer_heading = wrap_angle(motion.heading0 + command.turn_rate * tau);
  else if (g.turn_radius > 0.0 && tau > 0.0 && v.squaredNorm() > 0.0)
    // A vehicle's line of the chase heads for x*, which it faces to OneOnOneChase::kFacing.
    state.pursuer_heading = std::atan2(v.y(), v.x());
  for (std::size_t i = 0; i < n; ++i)
    if (is_straight[i] && state.evaders[i].status == EvaderStatus::free)
      state.evaders[i].position =
          clamp_to_arena(g.arena, state.evaders[i].position + tau * straight[i]);
  for (const OdeEvader& e : ode)
    state.evaders[e.index].position = clamp_to_arena(g.arena, tau == h ? e.end : e.at(tau / h));
  state.time += tau;
  if (memory) {
    memory->hint = h * growth;
    if (!ode.empty()) memory->last_ratio = accepted_ratio;
    std::fill(memory->fresh.begin(), memory->fresh.end(), false);
    if (tau >= h)
      for (const OdeEvader& e : ode) {
        memory->intents[e.index] = e.end_intent;
        memory->fresh[e.index] = true;
      }
    for (const OdeEvader& e : ode) memory->warm[e.index] = e.warm;
  }

  // Statuses at the step's end. A capture and an escape at the same instant count as a
  // capture (docs/model.md §2). A capture on an open-loop leg (anything but the one-on-one pursuit
  // of that very evader) is robust only if the pursuer's remaining leg goes well inside r of the
  // capture point; otherwise the continuous game may decide it either way (docs/model.md).
  const bool out_of_time = state.time >= g.time_limit;
  const double remaining =
      std::isfinite(command.max_duration) ? std::max(command.max_duration - tau, 0.0) : 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    EvaderState& ev = state.evaders[i];
    if (ev.status != EvaderStatus::free) continue;
    // The evader found inside r on the continuous extension is captured whatever the last
    // bit of its distance says: the step was cut at that very instant.
    if (static_cast<int>(i) == captured_on_extension ||
        (ev.position - state.pursuer).norm() <= g.capture_radius + g.epsilon) {
      ev.status = EvaderStatus::captured;
      ev.event_time = state.time;
      if (static_cast<int>(i) != command.chased_evader) {
        // Robust when the rest of the leg goes well inside r: either the pursuer's own motion
        // (an evader that stops, as one caught at its x* does) or the relative motion with
        // both velocities held (an evader that runs into the disk is caught as surely as one
        // the pursuer runs over). Only a crossing that neither makes deep is a knife-edge,
        // one that a small perturbation can undo (docs/model.md, "Knife-edge captures").
        const auto closest = [&](const Vec2& w) {
          return closest_approach(state.pursuer, w, remaining, ev.position).second;
        };
        const Vec2 evader_velocity =
            is_straight[i]
                ? straight[i]
                : catchable_velocity(g.one_on_one(i),
                                     guarded_intent(g.one_on_one(i), state.pursuer, ev.position));
        // (On an arc, the leg's rest is judged along the tangent at the capture: the test is of
        // depth, within a hair of the capture point, where the arc and its tangent agree.)
        const Vec2 pursuer_velocity = motion.velocity_at(tau);
        const double nearest =
            std::min(closest(pursuer_velocity), closest(pursuer_velocity - evader_velocity));
        ev.knife_edge = g.capture_radius - nearest < robust_capture_depth(g);
      }
    } else if ((ev.position - g.safe_center).norm() <= g.safe_radius + g.epsilon || out_of_time) {
      ev.status = EvaderStatus::escaped;
      ev.event_time = state.time;
    }
  }
  return tau;
}

bool Simulator::has_evader_policies() const {
  return std::any_of(policies_.begin(), policies_.end(), [](EvaderPolicy* p) { return p; });
}

void Simulator::run(GameState& state, PursuerDriver& driver, const RunOptions& options) const {
  // With an evader that deviates from the model, no x* stays put and no step may run past the
  // time step: the pursuer's driver sees fresh intents and re-aims every step.
  const bool deviating = has_evader_policies();
  std::vector<EvaderIntent> current;
  if (options.trajectory && options.trajectory->t.empty())
    options.trajectory->record(state, game_.turn_radius > 0.0);
  bool driving = true;
  // The evader pursued one-on-one keeps its x* (docs/model.md §3): its intent is computed when the
  // pursuit starts and held while it lasts, as pursuer and evader both head for that point.
  int held = -1;
  // Drivers decide on the evaders' intents only when something happens (a capture, an escape,
  // a new pursuit), so the intents are refreshed then; within a leg the step computes what it
  // needs. The step memory restarts with every leg, so that a path flown leg by leg and in
  // one run take the very same steps.
  bool refresh = true;
  StepMemory memory;
  std::uint64_t previous_leg = 0;
  // Every step either reaches an event, a waypoint, a target, or is accepted by the error
  // control, so the loop ends. Steps that do not move the clock are events at one instant
  // (captures, a repeated waypoint); a million in a row is a broken invariant — a command of
  // no length, taken again and again — reported as a numerical failure rather than left to
  // fill the memory with samples of one instant.
  double last_time = state.time;
  std::size_t stalled = 0;
  for (std::size_t guard = 0; !state.over() && state.time < game_.time_limit; ++guard) {
    if (state.time > last_time) {
      last_time = state.time;
      stalled = 0;
    } else if (++stalled > 1'000'000) {
      assert(false && "simulation does not progress");
      throw NumericalError("the simulation (no step moves the clock)", "time", state.time);
    }
    if (refresh) intents(state, current, held);
    PursuerCommand command;
    if (driving) driving = driver.command(game_, state, current, command);
    if (!driving) {
      if (!options.until_game_over) return;
      command = PursuerCommand{};  // hold: only evaders that can no longer be caught remain
      command.leg = ~std::uint64_t{0};
    }
    // A new leg keeps the step size the last one ended with (the field changes smoothly
    // across it); the first leg of a run starts from the state's own hint, left there by the
    // run that reached it, so that a planner steering many moves from one node does not
    // rediscover it every time. (Half of all steps were rejected before.)
    if (guard == 0) {
      const double start = state.step_hint > 0.0 ? state.step_hint : game_.time_step;
      memory = StepMemory{};
      memory.hint = std::min(start, game_.time_step);
      memory.settle_escapes = options.settle_escapes;
    } else if (command.leg != previous_leg) {
      std::fill(memory.fresh.begin(), memory.fresh.end(), false);
    }
    previous_leg = command.leg;
    const double max_duration = options.fast_forward && !deviating ? kInf : game_.time_step;
    const std::size_t free_before = state.free_count();
    bool completed = false;
    step(state, command, current, max_duration, completed, &memory);
    if (driving) driver.advanced(state, completed);
    const int now_held = driving ? command.chased_evader : -1;
    refresh = state.free_count() != free_before || now_held != held || now_held < 0 || deviating;
    held = deviating ? -1 : now_held;
    state.step_hint = memory.hint;
    if (options.trajectory) options.trajectory->record(state, game_.turn_radius > 0.0);
    if (options.monitor && !options.monitor(state, memory)) return;
  }
}

void Trajectory::record(const GameState& state, bool with_heading) {
  t.push_back(state.time);
  pursuer.push_back(state.pursuer);
  if (with_heading) heading.push_back(state.pursuer_heading);
  evaders.resize(state.evaders.size());
  for (std::size_t i = 0; i < state.evaders.size(); ++i)
    evaders[i].push_back(state.evaders[i].position);
}

}  // namespace sentinel
