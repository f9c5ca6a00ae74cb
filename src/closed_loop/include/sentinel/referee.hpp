// The referee of the closed loop (docs/closed-loop.md "Events"): the one part that sees the
// true state. It decides captures (the robots' closest approach over a control period within
// the capture radius) and escapes (an evader's true position in the safe house), and announces
// them; the guidance hears the announcements and nothing else of the truth.
#pragma once

#include <span>
#include <vector>

#include "sentinel/game_state.hpp"
#include "sentinel/guidance.hpp"
#include "sentinel/robot.hpp"

namespace sentinel {

class Referee {
 public:
  Referee(const GameConstants& game, std::size_t evaders) : game_(game), announced_(evaders) {}

  /// Judges one control period of `h` seconds from `t`: the robots (0 the pursuer, 1 + i evader
  /// i) moved evenly from `before` to `after`. A free evader whose closest approach to the
  /// pursuer comes within r is captured there; else one whose end position is in the safe house
  /// has escaped (found at the period's end).
  void judge(double t, double h, std::span<const RobotState> before,
             std::span<const RobotState> after);
  /// At the time limit: every evader still free counts as escaped (docs/model.md §2), where it is.
  void end(double t, std::span<const RobotState> robots);

  const std::vector<Announcement>& announced() const { return announced_; }
  std::size_t free_count() const;
  /// Captures and escapes as they were found (the escapes of the time limit last).
  const std::vector<CaptureEvent>& captures() const { return captures_; }
  const std::vector<EscapeEvent>& escapes() const { return escapes_; }

 private:
  const GameConstants& game_;
  std::vector<Announcement> announced_;
  std::vector<CaptureEvent> captures_;
  std::vector<EscapeEvent> escapes_;
};

}  // namespace sentinel
