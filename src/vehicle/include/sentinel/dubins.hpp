// Shortest paths of bounded curvature (Dubins 1957): a vehicle that moves forwards at constant
// speed and turns with radius at least ρ. Between two poses the shortest path is one of six
// words of at most three segments, each a left arc (L), a right arc (R) or a straight line
// (S): LSL, RSR, LSR, RSL, RLR, LRL (classified by Shkel and Lumelsky 2001). To a point with the
// arrival heading free it is a turn then a straight line (CS), or two turns (CC) when the point
// lies too close beside the vehicle (Bui, Souères, Boissonnat and Laumond 1994). docs/dubins.md
// has the equations and their cases.
//
// Small pure functions of closed form; no state. Lengths are metres along the path, headings
// radians counter-clockwise from +x.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "sentinel/geometry.hpp"

namespace sentinel {

/// A segment's curvature: a left arc (counter-clockwise), a line, a right arc (clockwise).
enum class Turn { left, straight, right };

/// The six words of pose-to-pose paths, and the two shapes of point paths (a turn then a line,
/// two turns) by their turns.
enum class DubinsWord { LSL, RSR, LSR, RSL, RLR, LRL, LS, RS, LR, RL };

/// The turns of a word, in order (two for the point words; the third is then unused).
std::array<Turn, 3> turns_of(DubinsWord word);
/// "LSL", …: the name the JSON and the docs use.
std::string word_name(DubinsWord word);
/// The word named `name`, or nothing.
std::optional<DubinsWord> parse_word(const std::string& name);

/// A path of a word with its segments' lengths (metres; 0 for an unused third segment).
struct DubinsPath {
  DubinsWord word = DubinsWord::LSL;
  std::array<double, 3> lengths{0.0, 0.0, 0.0};
  double turn_radius = 1.0;  ///< ρ the path was built for

  double length() const { return lengths[0] + lengths[1] + lengths[2]; }
};

/// The pose after moving `length` metres from `from` on a segment of `turn` with radius ρ:
/// an arc's closed form (x + ρ(sin(θ + s/ρ) − sin θ), …) or a line.
Pose advance(const Pose& from, Turn turn, double length, double turn_radius);

/// The pose `s` metres along `path` from `from` (s is clamped to [0, length]).
Pose pose_along(const Pose& from, const DubinsPath& path, double s);

/// The path of one word from `from` to `to`, when that word connects them.
std::optional<DubinsPath> dubins_word_path(const Pose& from, const Pose& to, DubinsWord word,
                                           double turn_radius);

/// The shortest of the six words from `from` to `to` (ρ > 0). Ties go to the first word of
/// the order LSL, RSR, LSR, RSL, RLR, LRL.
DubinsPath shortest_dubins_path(const Pose& from, const Pose& to, double turn_radius);

/// The shortest bounded-curvature path from `from` to the point `target` with the arrival
/// heading free: LS or RS (turn towards the point, then straight), or LR or RL (the point lies
/// inside a turning circle, reached by two turns). A target at the start gives a path of
/// length 0.
DubinsPath shortest_path_to_point(const Pose& from, const Vec2& target, double turn_radius);

}  // namespace sentinel
