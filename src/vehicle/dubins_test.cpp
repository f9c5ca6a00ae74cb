// Dubins paths (docs/dubins.md) against independent references: OMPL's DubinsStateSpace (the
// normalised (α, β, d) formulas of Shkel and Lumelsky, another derivation than ours) for the
// lengths and the interpolation of the shortest pose-to-pose path; the arc's closed form against
// a dense integration of the unicycle; the path to a point against the shortest pose-to-pose
// paths of OMPL minimised over every arrival heading; and the invariances of the plane (mirror,
// rotation, scale). Fixed seeds.
#include <gtest/gtest.h>

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "sentinel/dubins.hpp"

namespace sentinel {
// Named, not anonymous: unit tests are compiled in unity batches.
namespace dubins_test {

constexpr double kPi = std::numbers::pi;

std::string show(const Pose& p) {
  char text[128];
  std::snprintf(text, sizeof text, "(%.17g, %.17g, %.17g)", p.position.x(), p.position.y(),
                p.heading);
  return text;
}
std::string show(const DubinsPath& path) {
  char text[160];
  std::snprintf(text, sizeof text, "%s [%.17g, %.17g, %.17g] (ρ %.17g)",
                word_name(path.word).c_str(), path.lengths[0], path.lengths[1], path.lengths[2],
                path.turn_radius);
  return text;
}

/// OMPL's shortest Dubins path between two poses, as a length and an interpolation.
class OmplDubins {
 public:
  explicit OmplDubins(double rho)
      : space_(rho), a_(space_.allocState()), b_(space_.allocState()), out_(space_.allocState()) {}
  ~OmplDubins() {
    space_.freeState(a_);
    space_.freeState(b_);
    space_.freeState(out_);
  }
  OmplDubins(const OmplDubins&) = delete;
  OmplDubins& operator=(const OmplDubins&) = delete;

  double length(const Pose& from, const Pose& to) {
    set(a_, from);
    set(b_, to);
    return space_.distance(a_, b_);
  }
  /// The pose at fraction t ∈ [0, 1] of the shortest path's length.
  Pose at(const Pose& from, const Pose& to, double t) {
    set(a_, from);
    set(b_, to);
    space_.interpolate(a_, b_, t, out_);
    const auto* s = out_->as<ompl::base::DubinsStateSpace::StateType>();
    return {{s->getX(), s->getY()}, s->getYaw()};
  }

 private:
  static void set(ompl::base::State* state, const Pose& pose) {
    auto* s = state->as<ompl::base::DubinsStateSpace::StateType>();
    s->setXY(pose.position.x(), pose.position.y());
    s->setYaw(pose.heading);
  }
  ompl::base::DubinsStateSpace space_;
  ompl::base::State *a_, *b_, *out_;
};

/// A random pose in a box of side `size`, any heading.
Pose random_pose(std::mt19937_64& rng, double size) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return {{size * u(rng), size * u(rng)}, 2.0 * kPi * u(rng) - kPi};
}

double heading_gap(double a, double b) {
  return std::abs(wrap_angle(a - b));
}

// ----- Motion on a segment ----------------------------------------------------------------

TEST(DubinsMotion, AnArcIsTheUnicycleIntegratedDensely) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int c = 0; c < 50; ++c) {
    const Pose start = random_pose(rng, 10.0);
    const double rho = 0.1 + 3.0 * u(rng), length = 20.0 * u(rng);
    for (const Turn turn : {Turn::left, Turn::right, Turn::straight}) {
      // ẋ = cos θ, ẏ = sin θ, θ̇ = ±1/ρ, by the midpoint rule at 2e5 steps (error ~ (h/ρ)²·L).
      const int steps = 200000;
      const double h = length / steps, rate = turn == Turn::left    ? 1.0 / rho
                                              : turn == Turn::right ? -1.0 / rho
                                                                    : 0.0;
      double x = start.position.x(), y = start.position.y(), theta = start.heading;
      for (int k = 0; k < steps; ++k) {
        const double mid = theta + 0.5 * h * rate;
        x += h * std::cos(mid);
        y += h * std::sin(mid);
        theta += h * rate;
      }
      const Pose end = advance(start, turn, length, rho);
      EXPECT_NEAR(end.position.x(), x, 1e-7) << show(start) << " ρ " << rho << " s " << length;
      EXPECT_NEAR(end.position.y(), y, 1e-7) << show(start) << " ρ " << rho << " s " << length;
      EXPECT_LT(heading_gap(end.heading, theta), 1e-9);
    }
  }
}

// ----- Pose to pose -------------------------------------------------------------------------

TEST(DubinsPoseToPose, EveryWordThatConnectsEndsAtTheTargetPose) {
  std::mt19937_64 rng(2);
  int connected[6] = {0, 0, 0, 0, 0, 0};
  const DubinsWord words[6] = {DubinsWord::LSL, DubinsWord::RSR, DubinsWord::LSR,
                               DubinsWord::RSL, DubinsWord::RLR, DubinsWord::LRL};
  for (int c = 0; c < 3000; ++c) {
    const double rho = c % 3 == 0 ? 0.5 : c % 3 == 1 ? 1.0 : 2.5;
    const Pose from = random_pose(rng, 6.0), to = random_pose(rng, 6.0);
    for (int w = 0; w < 6; ++w) {
      const std::optional<DubinsPath> path = dubins_word_path(from, to, words[w], rho);
      if (!path) continue;
      ++connected[w];
      for (const double piece : path->lengths) ASSERT_GE(piece, 0.0) << show(*path);
      const Pose end = pose_along(from, *path, path->length());
      ASSERT_LT((end.position - to.position).norm(), 1e-9)
          << show(from) << " → " << show(to) << ": " << show(*path) << " ends at " << show(end);
      ASSERT_LT(heading_gap(end.heading, to.heading), 1e-9) << show(*path);
      // No arc of a shortest word turns a whole circle or more.
      for (int k = 0; k < 3; ++k)
        if (turns_of(words[w])[k] != Turn::straight) {
          ASSERT_LT(path->lengths[k], 2.0 * kPi * rho + 1e-12) << show(*path);
        }
    }
  }
  for (int w = 0; w < 6; ++w) EXPECT_GT(connected[w], 300) << word_name(words[w]);
}

TEST(DubinsPoseToPose, TheShortestIsOmplsInLengthAndAlongTheWay) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int seen[6] = {0, 0, 0, 0, 0, 0};
  double worst = 0.0, worst_pose = 0.0;
  for (int c = 0; c < 4000; ++c) {
    const double rho = 0.05 + 3.0 * u(rng);
    // Near poses (CCC and short CSC) as well as far ones.
    const Pose from = random_pose(rng, c % 2 ? 2.0 : 20.0),
               to = random_pose(rng, c % 2 ? 2.0 : 20.0);
    OmplDubins ompl(rho);
    const DubinsPath path = shortest_dubins_path(from, to, rho);
    const double reference = ompl.length(from, to);
    ++seen[static_cast<int>(path.word)];
    const double gap = std::abs(path.length() - reference);
    worst = std::max(worst, gap);
    ASSERT_LT(gap, 1e-8 * (1.0 + reference)) << show(from) << " → " << show(to) << " ρ " << rho
                                             << ": " << show(path) << ", OMPL " << reference;
    // Where two words tie the paths may differ; compare the way only when one word is clearly
    // the shortest.
    bool unique = true;
    for (const DubinsWord w : {DubinsWord::LSL, DubinsWord::RSR, DubinsWord::LSR, DubinsWord::RSL,
                               DubinsWord::RLR, DubinsWord::LRL})
      if (w != path.word)
        if (const auto other = dubins_word_path(from, to, w, rho))
          unique = unique && other->length() > path.length() + 1e-6;
    if (!unique) continue;
    for (const double t : {0.1, 0.37, 0.5, 0.81}) {
      const Pose ours = pose_along(from, path, t * path.length()), theirs = ompl.at(from, to, t);
      worst_pose = std::max(worst_pose, (ours.position - theirs.position).norm());
      ASSERT_LT((ours.position - theirs.position).norm(), 1e-7 * (1.0 + reference))
          << show(path) << " at " << t << ": " << show(ours) << " vs OMPL " << show(theirs);
      ASSERT_LT(heading_gap(ours.heading, theirs.heading), 1e-7) << show(path) << " at " << t;
    }
  }
  for (int w = 0; w < 6; ++w) EXPECT_GT(seen[w], 20) << "word " << w << " never the shortest";
  std::printf("[ dubins   ] 4000 pose pairs: lengths within %.3g m of OMPL, poses within %.3g m\n",
              worst, worst_pose);
}

TEST(DubinsPoseToPose, MirrorRotationAndScaleChangeNoLength) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int c = 0; c < 1000; ++c) {
    const double rho = 0.2 + u(rng);
    const Pose from = random_pose(rng, 5.0), to = random_pose(rng, 5.0);
    const DubinsPath path = shortest_dubins_path(from, to, rho);
    // y → −y, θ → −θ: left and right swap.
    const auto mirror = [](const Pose& p) {
      return Pose{{p.position.x(), -p.position.y()}, -p.heading};
    };
    const DubinsPath mirrored = shortest_dubins_path(mirror(from), mirror(to), rho);
    EXPECT_NEAR(mirrored.length(), path.length(), 1e-9);
    // A rotation by φ about the origin and a translation.
    const double phi = 2.0 * kPi * u(rng);
    const Vec2 shift{10.0 * u(rng), -7.0 * u(rng)};  // (braces: drawn left to right)
    const auto turn = [&](const Pose& p) {
      const Vec2 q(std::cos(phi) * p.position.x() - std::sin(phi) * p.position.y(),
                   std::sin(phi) * p.position.x() + std::cos(phi) * p.position.y());
      return Pose{q + shift, p.heading + phi};
    };
    EXPECT_NEAR(shortest_dubins_path(turn(from), turn(to), rho).length(), path.length(), 1e-9);
    // Every length, ρ included, times 3.
    const auto grow = [](const Pose& p) { return Pose{3.0 * p.position, p.heading}; };
    EXPECT_NEAR(shortest_dubins_path(grow(from), grow(to), 3.0 * rho).length(), 3.0 * path.length(),
                3e-9);
    // Never shorter than the straight line between the points.
    EXPECT_GE(path.length(), (to.position - from.position).norm() - 1e-12);
  }
}

// ----- Pose to point, heading free -----------------------------------------------------------

/// The shortest pose-to-pose length to `target` over arrival headings, by OMPL: a grid of 720
/// headings, then golden-section refinement around the best three.
double brute_force_to_point(OmplDubins& ompl, const Pose& from, const Vec2& target) {
  const auto length = [&](double heading) { return ompl.length(from, {target, heading}); };
  constexpr int kGrid = 720;
  double best = std::numeric_limits<double>::infinity();
  for (int g = 0; g < kGrid; ++g) {
    const double centre = 2.0 * kPi * g / kGrid;
    double a = centre - 2.0 * kPi / kGrid, b = centre + 2.0 * kPi / kGrid;
    const double r = 0.5 * (std::sqrt(5.0) - 1.0);
    double c = b - r * (b - a), d = a + r * (b - a), fc = length(c), fd = length(d);
    for (int k = 0; k < 40; ++k) {
      if (fc < fd) {
        b = d, d = c, fd = fc, c = b - r * (b - a), fc = length(c);
      } else {
        a = c, c = d, fc = fd, d = a + r * (b - a), fd = length(d);
      }
    }
    best = std::min({best, fc, fd, length(centre)});
  }
  return best;
}

TEST(DubinsToPoint, TheShortestIsTheBestArrivalHeadingsPath) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int inside = 0, cc = 0;
  for (int c = 0; c < 300; ++c) {
    const double rho = 0.2 + u(rng);
    const Pose from = random_pose(rng, 3.0);
    // A third of the targets within 2ρ: inside or near a turning circle.
    const double reach = c % 3 == 0 ? 2.0 * rho : 3.0;
    const double angle = 2.0 * kPi * u(rng), distance = reach * u(rng);
    const Vec2 target = from.position + distance * Vec2(std::cos(angle), std::sin(angle));
    const DubinsPath path = shortest_path_to_point(from, target, rho);
    const Pose end = pose_along(from, path, path.length());
    ASSERT_LT((end.position - target).norm(), 1e-9)
        << show(from) << " → " << target.transpose() << ": " << show(path);
    OmplDubins ompl(rho);
    const double reference = brute_force_to_point(ompl, from, target);
    // Ours must be no longer than any arrival heading's path, and the best heading's path no
    // longer than ours (up to the search's resolution). OMPL accepts an inner tangent where the
    // circles overlap by up to 1e-7 (its DUBINS_ZERO): at the one heading where LSR's straight
    // vanishes it reports a length ~1e-7 below any path that reaches the pose, hence 1e-6 here.
    EXPECT_LE(path.length(), reference + 1e-6) << show(from) << " → " << target.transpose() << ": "
                                               << show(path) << ", brute force " << reference;
    EXPECT_GE(path.length(), reference - 1e-7) << show(path) << ", brute force " << reference;
    const Vec2 cl = from.position + rho * Vec2(-std::sin(from.heading), std::cos(from.heading));
    const Vec2 cr = from.position - rho * Vec2(-std::sin(from.heading), std::cos(from.heading));
    inside += (target - cl).norm() < rho || (target - cr).norm() < rho;
    cc += path.word == DubinsWord::LR || path.word == DubinsWord::RL;
  }
  EXPECT_GT(inside, 20);
  EXPECT_GT(cc, 20);
}

TEST(DubinsToPoint, AheadIsAStraightLineAndTheStartIsNoPath) {
  const Pose from{{1.0, 2.0}, 0.3};
  const Vec2 ahead = from.position + 4.0 * Vec2(std::cos(0.3), std::sin(0.3));
  const DubinsPath path = shortest_path_to_point(from, ahead, 0.7);
  EXPECT_NEAR(path.length(), 4.0, 1e-12);
  EXPECT_NEAR(path.lengths[0], 0.0, 1e-9) << show(path);
  EXPECT_EQ(shortest_path_to_point(from, from.position, 0.7).length(), 0.0);
  // 2ρ to the left: the far side of the left turning circle, half a circle away (πρ).
  const Vec2 beside = from.position + 2.0 * 0.7 * Vec2(-std::sin(0.3), std::cos(0.3));
  EXPECT_NEAR(shortest_path_to_point(from, beside, 0.7).length(), kPi * 0.7, 1e-9);
}

// A pose or a point straight ahead is a straight line for every heading: the turn to it is
// zero up to rounding, and a rounding of −1e-16 rad must not become a whole circle.
TEST(DubinsStraightAhead, IsAStraightLineForEveryHeading) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int c = 0; c < 2000; ++c) {
    const Pose from = random_pose(rng, 10.0);
    const double length = 0.5 + 5.0 * u(rng), rho = 0.1 + u(rng);
    const Vec2 ahead =
        from.position + length * Vec2(std::cos(from.heading), std::sin(from.heading));
    EXPECT_NEAR(shortest_path_to_point(from, ahead, rho).length(), length, 1e-9)
        << show(from) << " → " << ahead.transpose();
    EXPECT_NEAR(shortest_dubins_path(from, {ahead, from.heading}, rho).length(), length, 1e-9)
        << show(from) << " → " << ahead.transpose();
  }
}

TEST(DubinsWords, NamesRoundTrip) {
  for (const DubinsWord w :
       {DubinsWord::LSL, DubinsWord::RSR, DubinsWord::LSR, DubinsWord::RSL, DubinsWord::RLR,
        DubinsWord::LRL, DubinsWord::LS, DubinsWord::RS, DubinsWord::LR, DubinsWord::RL})
    EXPECT_EQ(parse_word(word_name(w)), w);
  EXPECT_FALSE(parse_word("LLL").has_value());
}

}  // namespace dubins_test
}  // namespace sentinel
