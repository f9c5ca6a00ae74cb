// The closed loop's referee (sentinel/referee.hpp).
#include "sentinel/referee.hpp"

#include <algorithm>

namespace sentinel {

std::size_t Referee::free_count() const {
  return static_cast<std::size_t>(
      std::count_if(announced_.begin(), announced_.end(),
                    [](const Announcement& a) { return a.status == EvaderStatus::free; }));
}

void Referee::judge(double t, double h, std::span<const RobotState> before,
                    std::span<const RobotState> after) {
  for (std::size_t i = 0; i < announced_.size(); ++i) {
    Announcement& a = announced_[i];
    if (a.status != EvaderStatus::free) continue;
    const auto [s, gap] = closest_approach(before[0].pose.position, after[0].pose.position,
                                           before[1 + i].pose.position, after[1 + i].pose.position);
    if (gap <= game_.capture_radius + game_.epsilon) {
      const Vec2 at = before[1 + i].pose.position +
                      s * (after[1 + i].pose.position - before[1 + i].pose.position);
      a = {EvaderStatus::captured, t + s * h, at};
      captures_.push_back({static_cast<int>(i), a.time, at, game_.capture_distance(at), false});
    } else if (game_.in_safe_house(after[1 + i].pose.position, game_.epsilon)) {
      a = {EvaderStatus::escaped, t + h,
           after[1 + i].pose.position};  // (found at the period's end)
      escapes_.push_back({static_cast<int>(i), a.time, a.point, EscapeReason::safe_house});
    }
  }
}

void Referee::end(double t, std::span<const RobotState> robots) {
  // Evaders still free at the time limit count as escapes (docs/model.md §2); the reason is
  // where they are, as every escape event's (escape_events_of).
  const double tolerance = 1e-6 * game_.arena.scale();
  for (std::size_t i = 0; i < announced_.size(); ++i) {
    Announcement& a = announced_[i];
    if (a.status != EvaderStatus::free) continue;
    const Vec2& at = robots[1 + i].pose.position;
    a = {EvaderStatus::escaped, t, at};
    const bool home = (at - game_.safe_center).norm() <= game_.safe_radius + tolerance;
    escapes_.push_back(
        {static_cast<int>(i), t, at, home ? EscapeReason::safe_house : EscapeReason::time_limit});
  }
}

}  // namespace sentinel
