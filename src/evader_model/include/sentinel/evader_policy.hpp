// How an evader behaves (docs/closed-loop.md "Evaders that deviate"): the Isaacs model the
// planner assumes, or one of the deviations the thesis' robots never tried — straight for the
// safe house, Isaacs with heading noise, or a scripted path. One interface for the closed loop
// (where a policy sees measured positions, never the true state) and the simulator
// (Simulator::set_evader_policies, `sentinel simulate --evader-policy`).
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "sentinel/scenario.hpp"

namespace sentinel {

/// What both sides' guidance makes of a measured pursuer–evader pair under the Isaacs model:
/// the evader runs for x* (or its escape point), and the pursuer's one-on-one minimax guidance
/// makes for the same point. The model needs |e − p| > r; noise or latency can put the measured
/// pair within r while the true one is not (yet) a capture, and then there is no dominance
/// region: the evader flees straight away from where it sees the pursuer, and the pursuer makes
/// for where it sees the evader.
struct MeasuredIntent {
  Vec2 evader_goal{0.0, 0.0}, pursuer_goal{0.0, 0.0};
  bool escaping = false;
};
MeasuredIntent measured_intent(const OneOnOne& game, const Vec2& pursuer, const Vec2& evader);

/// The nearest point of the safe house's circle to `x` (its centre when x is the centre).
Vec2 nearest_safe_point(const OneOnOne& game, const Vec2& x);

/// One evader's behaviour: the point it makes for at each control instant.
class EvaderPolicy {
 public:
  virtual ~EvaderPolicy() = default;
  /// Where the evader heads now (game time `time`), seeing the pursuer at `pursuer` and itself
  /// at `evader`.
  virtual Vec2 goal(const OneOnOne& game, double time, const Vec2& pursuer, const Vec2& evader) = 0;
};

/// The kinds of evader policy, and the parameters of each (validate() names the field).
struct EvaderPolicySpec {
  enum class Kind {
    isaacs,    ///< the model the planner assumes (docs/model.md §3), the default
    straight,  ///< straight for the nearest point of the safe house, whatever the pursuer does
    noisy,     ///< Isaacs, its heading turned by a Gaussian angle redrawn every `hold` seconds
    scripted,  ///< through `path` in turn (within the arrival radius), then straight for the
               ///< safe house
  };
  Kind kind = Kind::isaacs;
  double heading_noise = 0.3;  ///< noisy: σ of the heading's turn, radians, >= 0 and <= π
  double hold = 0.5;           ///< noisy: seconds each turn is held, >= 0.001
  std::vector<Vec2> path;      ///< scripted: the waypoints, at least one, each in the arena

  /// Throws InputError naming `field` (e.g. "--evader-policy" or
  /// "closed_loop.evader_policies[0]") for a parameter out of range.
  void validate(const Scenario& scenario, const std::string& field) const;
  /// The policy, its randomness (if any) drawn from `seed`. `arrival` is the radius at which a
  /// scripted path's waypoint counts as reached.
  std::unique_ptr<EvaderPolicy> make(std::uint64_t seed, double arrival) const;
  /// "isaacs", "straight", "noisy:0.3", "noisy:0.3:0.5", "scripted:x,y;x,y": what parse reads.
  std::string text() const;
};

/// Evader `evader` behaves as `policy`; `field` names the setting in errors.
struct EvaderPolicyAssignment {
  int evader = 0;
  EvaderPolicySpec policy;
  std::string field = "closed_loop.evader_policies";
};

/// Checks each assignment against `scenario`: an evader index of the scenario, each evader at
/// most once, the policy's own rules. InputError naming the assignment's field otherwise.
void validate_evader_policies(const Scenario& scenario,
                              const std::vector<EvaderPolicyAssignment>& assignments);

/// One evader's policy as the CLI and the scenario file spell it: "I=KIND[:PARAMETERS]" with I
/// the evader's index and KIND isaacs | straight | noisy[:σ[:hold]] | scripted:x,y;x,y;...
/// Throws InputError naming `field`, the text and the syntax.
std::pair<int, EvaderPolicySpec> parse_evader_policy(const std::string& text,
                                                     const std::string& field);

/// The kind's name as parse_evader_policy spells it.
std::string evader_policy_kind_name(EvaderPolicySpec::Kind kind);

}  // namespace sentinel
