// Dubins paths by their geometry (docs/dubins.md): each word is a construction on the turning
// circles of the two poses — a common tangent for CSC, a third circle touching both for CCC —
// rather than the normalised (α, β, d) formulas, so that OMPL's implementation of those
// formulas is an independent check of this one (dubins_test.cpp).
#include "sentinel/dubins.hpp"

#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

namespace sentinel {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// An arc this short (in radians) is none: a turn of 2π − 1e-15 that rounding made of a turn of
// −1e-15 would otherwise send the vehicle round a whole circle.
constexpr double kAngleSnap = 1e-10;

Vec2 unit(double angle) {
  return {std::cos(angle), std::sin(angle)};
}
double angle_of(const Vec2& v) {
  return std::atan2(v.y(), v.x());
}

/// A counter-clockwise (left) or clockwise (right) turn from heading a to heading b, in [0, 2π).
double left_turn(double from, double to) {
  const double a = wrap_angle_positive(to - from);
  return a > kTwoPi - kAngleSnap ? 0.0 : a;
}
double right_turn(double from, double to) {
  return left_turn(to, from);
}

/// The centre of the turning circle on the `turn` side of `pose`.
Vec2 circle_centre(const Pose& pose, Turn turn, double rho) {
  const double side = turn == Turn::left ? 1.0 : -1.0;
  return pose.position + side * rho * Vec2(-std::sin(pose.heading), std::cos(pose.heading));
}

/// The heading of a vehicle at `point` on a circle of centre `centre` turning `turn`.
double heading_on_circle(const Vec2& centre, const Vec2& point, Turn turn) {
  const double radial = angle_of(point - centre);
  return turn == Turn::left ? radial + 0.5 * std::numbers::pi : radial - 0.5 * std::numbers::pi;
}

double turn_between(Turn turn, double from, double to) {
  return turn == Turn::left ? left_turn(from, to) : right_turn(from, to);
}

/// CSC: the tangent from circle 1 (turning t1) to circle 2 (turning t2) along which the vehicle
/// keeps its sense of travel on both. Outer tangents for equal turns, inner ones otherwise.
std::optional<DubinsPath> csc(const Pose& from, const Pose& to, Turn t1, Turn t2, DubinsWord word,
                              double rho) {
  const Vec2 c1 = circle_centre(from, t1, rho), c2 = circle_centre(to, t2, rho);
  const Vec2 between = c2 - c1;
  const double d = between.norm();
  double heading = 0.0, straight = 0.0;
  if (t1 == t2) {
    // Outer tangent: parallel to c1 → c2 (docs/dubins.md, CSC). Concentric circles: one arc.
    straight = d;
    heading = d > 0.0 ? angle_of(between) : to.heading;
  } else {
    // Inner tangent, crossing between the circles: it exists when they do not overlap.
    // c2 − c1 = L·u(φ) ∓ 2ρ·u(φ + π/2), so φ = angle(c2 − c1) ± atan2(2ρ, L).
    if (d < 2.0 * rho) return std::nullopt;
    straight = std::sqrt(std::max(0.0, d * d - 4.0 * rho * rho));
    const double offset = std::atan2(2.0 * rho, straight);
    heading = angle_of(between) + (t1 == Turn::left ? offset : -offset);
  }
  DubinsPath path{word,
                  {rho * turn_between(t1, from.heading, heading), straight,
                   rho * turn_between(t2, heading, to.heading)},
                  rho};
  return path;
}

/// CCC: a third circle, turning the other way, touching both turning circles (centres 2ρ
/// apart); of its two places the one giving the shorter path.
std::optional<DubinsPath> ccc(const Pose& from, const Pose& to, Turn outer, DubinsWord word,
                              double rho) {
  const Turn middle = outer == Turn::left ? Turn::right : Turn::left;
  const Vec2 c1 = circle_centre(from, outer, rho), c2 = circle_centre(to, outer, rho);
  const Vec2 between = c2 - c1;
  const double d = between.norm();
  if (d > 4.0 * rho || d == 0.0) return std::nullopt;  // (d = 0: an arc of one circle, a CSC)
  const double h = std::sqrt(std::max(0.0, 4.0 * rho * rho - 0.25 * d * d));
  const Vec2 mid = 0.5 * (c1 + c2), normal = Vec2(-between.y(), between.x()) / d;
  std::optional<DubinsPath> best;
  for (const double side : {1.0, -1.0}) {
    const Vec2 c3 = mid + side * h * normal;
    const Vec2 m1 = 0.5 * (c1 + c3), m2 = 0.5 * (c3 + c2);
    const double h1 = heading_on_circle(c1, m1, outer), h2 = heading_on_circle(c2, m2, outer);
    DubinsPath path{word,
                    {rho * turn_between(outer, from.heading, h1),
                     rho * turn_between(middle, h1, h2), rho * turn_between(outer, h2, to.heading)},
                    rho};
    if (!best || path.length() < best->length()) best = path;
  }
  return best;
}

/// CS to a point: the tangent from the point to the turning circle, left in the sense of
/// travel: |T − c| = D ≥ ρ, straight √(D² − ρ²), tangent point at angle(T − c) ∓ acos(ρ/D).
std::optional<DubinsPath> cs_to_point(const Pose& from, const Vec2& target, Turn turn, double rho) {
  const Vec2 c = circle_centre(from, turn, rho);
  const Vec2 away = target - c;
  const double d = away.norm();
  if (d < rho) return std::nullopt;
  const double straight = std::sqrt(std::max(0.0, d * d - rho * rho));
  const double tangent_angle = std::acos(std::min(1.0, rho / d));
  const double radial = angle_of(away) + (turn == Turn::left ? -tangent_angle : tangent_angle);
  const double heading =
      turn == Turn::left ? radial + 0.5 * std::numbers::pi : radial - 0.5 * std::numbers::pi;
  return DubinsPath{turn == Turn::left ? DubinsWord::LS : DubinsWord::RS,
                    {rho * turn_between(turn, from.heading, heading), straight, 0.0},
                    rho};
}

/// CC to a point: a second circle, turning the other way, touching the first (centres 2ρ
/// apart) and passing through the point (its centre ρ from it).
std::optional<DubinsPath> cc_to_point(const Pose& from, const Vec2& target, Turn first,
                                      double rho) {
  const Turn second = first == Turn::left ? Turn::right : Turn::left;
  const Vec2 c1 = circle_centre(from, first, rho);
  const Vec2 between = target - c1;
  const double d = between.norm();
  if (d > 3.0 * rho || d < rho || d == 0.0) return std::nullopt;
  // Circles (c1, 2ρ) and (T, ρ): the chord's foot a from c1 along c1 → T, half-chord b.
  const double a = (4.0 * rho * rho - rho * rho + d * d) / (2.0 * d);
  const double b = std::sqrt(std::max(0.0, 4.0 * rho * rho - a * a));
  const Vec2 along = between / d, normal(-along.y(), along.x());
  std::optional<DubinsPath> best;
  for (const double side : {1.0, -1.0}) {
    const Vec2 c2 = c1 + a * along + side * b * normal;
    const Vec2 m = 0.5 * (c1 + c2);
    const double h1 = heading_on_circle(c1, m, first), h2 = heading_on_circle(c2, target, second);
    DubinsPath path{
        first == Turn::left ? DubinsWord::LR : DubinsWord::RL,
        {rho * turn_between(first, from.heading, h1), rho * turn_between(second, h1, h2), 0.0},
        rho};
    if (!best || path.length() < best->length()) best = path;
  }
  return best;
}

}  // namespace

std::array<Turn, 3> turns_of(DubinsWord word) {
  constexpr Turn L = Turn::left, S = Turn::straight, R = Turn::right;
  switch (word) {
    case DubinsWord::LSL:
      return {L, S, L};
    case DubinsWord::RSR:
      return {R, S, R};
    case DubinsWord::LSR:
      return {L, S, R};
    case DubinsWord::RSL:
      return {R, S, L};
    case DubinsWord::RLR:
      return {R, L, R};
    case DubinsWord::LRL:
      return {L, R, L};
    case DubinsWord::LS:
      return {L, S, S};
    case DubinsWord::RS:
      return {R, S, S};
    case DubinsWord::LR:
      return {L, R, S};
    case DubinsWord::RL:
      return {R, L, S};
  }
  assert(false && "a word of the enum");
  return {S, S, S};
}

std::string word_name(DubinsWord word) {
  switch (word) {
    case DubinsWord::LSL:
      return "LSL";
    case DubinsWord::RSR:
      return "RSR";
    case DubinsWord::LSR:
      return "LSR";
    case DubinsWord::RSL:
      return "RSL";
    case DubinsWord::RLR:
      return "RLR";
    case DubinsWord::LRL:
      return "LRL";
    case DubinsWord::LS:
      return "LS";
    case DubinsWord::RS:
      return "RS";
    case DubinsWord::LR:
      return "LR";
    case DubinsWord::RL:
      return "RL";
  }
  assert(false && "a word of the enum");
  return "";
}

std::optional<DubinsWord> parse_word(const std::string& name) {
  for (const DubinsWord w :
       {DubinsWord::LSL, DubinsWord::RSR, DubinsWord::LSR, DubinsWord::RSL, DubinsWord::RLR,
        DubinsWord::LRL, DubinsWord::LS, DubinsWord::RS, DubinsWord::LR, DubinsWord::RL})
    if (word_name(w) == name) return w;
  return std::nullopt;
}

Pose advance(const Pose& from, Turn turn, double length, double turn_radius) {
  const double theta = from.heading;
  if (turn == Turn::straight) return {from.position + length * unit(theta), theta};
  // An arc of angle s/ρ about the turning circle's centre (docs/dubins.md, "Motion").
  const double side = turn == Turn::left ? 1.0 : -1.0;
  const double end = theta + side * length / turn_radius;
  const Vec2 delta(std::sin(end) - std::sin(theta), std::cos(theta) - std::cos(end));
  return {from.position + side * turn_radius * delta, end};
}

Pose pose_along(const Pose& from, const DubinsPath& path, double s) {
  const std::array<Turn, 3> turns = turns_of(path.word);
  Pose pose = from;
  double left = std::clamp(s, 0.0, path.length());
  for (int k = 0; k < 3 && left > 0.0; ++k) {
    const double piece = std::min(left, path.lengths[k]);
    pose = advance(pose, turns[k], piece, path.turn_radius);
    left -= piece;
  }
  return pose;
}

std::optional<DubinsPath> dubins_word_path(const Pose& from, const Pose& to, DubinsWord word,
                                           double turn_radius) {
  assert(turn_radius > 0.0);
  constexpr Turn L = Turn::left, R = Turn::right;
  switch (word) {
    case DubinsWord::LSL:
      return csc(from, to, L, L, word, turn_radius);
    case DubinsWord::RSR:
      return csc(from, to, R, R, word, turn_radius);
    case DubinsWord::LSR:
      return csc(from, to, L, R, word, turn_radius);
    case DubinsWord::RSL:
      return csc(from, to, R, L, word, turn_radius);
    case DubinsWord::RLR:
      return ccc(from, to, R, word, turn_radius);
    case DubinsWord::LRL:
      return ccc(from, to, L, word, turn_radius);
    default:
      return std::nullopt;  // (the point words end at no given heading)
  }
}

DubinsPath shortest_dubins_path(const Pose& from, const Pose& to, double turn_radius) {
  std::optional<DubinsPath> best;
  for (const DubinsWord w : {DubinsWord::LSL, DubinsWord::RSR, DubinsWord::LSR, DubinsWord::RSL,
                             DubinsWord::RLR, DubinsWord::LRL})
    if (const std::optional<DubinsPath> p = dubins_word_path(from, to, w, turn_radius))
      if (!best || p->length() < best->length()) best = p;
  assert(best && "LSL and RSR always connect two poses");
  return *best;
}

DubinsPath shortest_path_to_point(const Pose& from, const Vec2& target, double turn_radius) {
  assert(turn_radius > 0.0);
  if (target == from.position) return {DubinsWord::LS, {0.0, 0.0, 0.0}, turn_radius};
  std::optional<DubinsPath> best;
  for (const Turn turn : {Turn::left, Turn::right}) {
    for (const std::optional<DubinsPath>& p : {cs_to_point(from, target, turn, turn_radius),
                                               cc_to_point(from, target, turn, turn_radius)})
      if (p && (!best || p->length() < best->length())) best = p;
  }
  assert(best && "a point outside both circles has CS; inside one, CC");
  return *best;
}

}  // namespace sentinel
