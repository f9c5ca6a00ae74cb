#include "sentinel/motion_capture.hpp"

#include <cmath>
#include <numbers>

#include "sentinel/error.hpp"
#include "sentinel/format.hpp"

namespace sentinel {

void MotionCaptureSettings::validate(const std::string& prefix) const {
  const auto check = [&](bool ok, const char* field, double value, const char* rule) {
    if (!ok) throw InputError(prefix + "." + field, format_number(value), rule);
  };
  check(std::isfinite(rate) && rate > 0.0 && rate <= 10000.0, "rate", rate,
        "must be a number of frames per second > 0 and <= 10000");
  check(std::isfinite(position_noise) && position_noise >= 0.0, "position_noise", position_noise,
        "must be a standard deviation >= 0 (m)");
  check(std::isfinite(heading_noise) && heading_noise >= 0.0, "heading_noise", heading_noise,
        "must be a standard deviation >= 0 (rad)");
  check(std::isfinite(latency) && latency >= 0.0 && latency < 10.0, "latency", latency,
        "must be >= 0 and < 10 (s)");
  check(std::isfinite(dropout) && dropout >= 0.0 && dropout < 1.0, "dropout", dropout,
        "must be a probability >= 0 and < 1");
}

MotionCapture::MotionCapture(const MotionCaptureSettings& settings, std::uint64_t seed)
    : settings_(settings), rng_(seed) {
  settings_.validate("motion_capture");
}

void MotionCapture::expose(double time, std::span<const Pose> truth) {
  MotionCaptureFrame frame;
  frame.time = time;
  for (const Pose& pose : truth) {
    // Every robot draws the same numbers whether it drops out or not, so that a dropout rate
    // changes which frames are missing and nothing else.
    const double dx = standard_normal(rng_), dy = standard_normal(rng_), dh = standard_normal(rng_);
    const double lost = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
    if (lost < settings_.dropout) {
      frame.poses.emplace_back();
      continue;
    }
    Pose measured;
    measured.position = pose.position + settings_.position_noise * Vec2(dx, dy);
    measured.heading = wrap_angle(pose.heading + settings_.heading_noise * dh);
    frame.poses.emplace_back(measured);
  }
  pending_.push_back(std::move(frame));
}

void MotionCapture::observe(double now, std::span<const Pose> truth) {
  // Every frame exposed by now (the true poses are those of the control instant: the loop
  // runs faster than the frames, or as fast).
  while (static_cast<double>(next_frame_) * period() <= now + 1e-12 * (1.0 + now)) {
    expose(static_cast<double>(next_frame_) * period(), truth);
    ++next_frame_;
  }
}

std::vector<MotionCaptureFrame> MotionCapture::deliver(double now) {
  std::vector<MotionCaptureFrame> out;
  // A hair of tolerance: a frame exposed at t and due at t + latency is delivered at that
  // instant, whatever the rounding of the two sums.
  const double due = now - settings_.latency + 1e-12 * (1.0 + std::abs(now));
  while (!pending_.empty() && pending_.front().time <= due) {
    out.push_back(std::move(pending_.front()));
    pending_.pop_front();
  }
  return out;
}

}  // namespace sentinel
