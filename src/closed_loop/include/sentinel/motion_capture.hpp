// The motion-capture system of the closed loop (docs/closed-loop.md "Sensing"): every robot's
// pose measured at a set rate with Gaussian position and heading noise, an optional latency and
// dropout. Everything downstream — estimation, guidance, control — sees only these frames,
// never the true state: this is the loop's sensing boundary.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "sentinel/random.hpp"
#include "sentinel/robot.hpp"

namespace sentinel {

/// Defaults are Vicon-class (thesis §6.1: a 10-camera Vicon system): 100 Hz, sub-millimetre
/// position noise, a tenth of a degree in heading, no latency, no dropout.
struct MotionCaptureSettings {
  double rate = 100.0;             ///< frames per second, > 0 and ≤ 10000
  double position_noise = 0.0005;  ///< σ of each coordinate, m, ≥ 0
  double heading_noise = 0.002;    ///< σ of the heading, rad, ≥ 0
  double latency = 0.0;            ///< s from exposure to delivery, ≥ 0 and < 10
  double dropout = 0.0;            ///< probability that a robot is missing from a frame, [0, 1)

  /// Errors name `<prefix>.<field>`.
  void validate(const std::string& prefix) const;
};

/// One frame: when it was exposed, and each robot's measured pose (nothing when it dropped out).
struct MotionCaptureFrame {
  double time = 0.0;
  std::vector<std::optional<Pose>> poses;
};

/// What measures the robots (docs/closed-loop.md "Sensing"): the true poses go in, frames of
/// measurements come out, and nothing downstream of it sees the truth. Robot 0 is the pursuer,
/// robot 1 + i evader i. A vehicle integration replaces it with its own sensors' frames.
class Sensor {
 public:
  virtual ~Sensor() = default;
  /// Takes every measurement due by `now` of the true poses `truth`.
  virtual void observe(double now, std::span<const Pose> truth) = 0;
  /// The frames delivered by `now`, oldest first; each frame is delivered once.
  virtual std::vector<MotionCaptureFrame> deliver(double now) = 0;
};

/// A motion-capture system: frames at a fixed rate, with noise, latency and dropout.
class MotionCapture final : public Sensor {
 public:
  /// Every random choice flows from `seed`.
  MotionCapture(const MotionCaptureSettings& settings, std::uint64_t seed);

  const MotionCaptureSettings& settings() const { return settings_; }
  /// Seconds between frames.
  double period() const { return 1.0 / settings_.rate; }

  /// Exposes every frame due by `now` (one every period from t = 0) of the poses `truth`.
  void observe(double now, std::span<const Pose> truth) override;
  /// Exposes a frame of the true poses at `time` (frames in time order): adds the noise,
  /// drops robots at the dropout rate, and queues it for delivery `latency` later.
  void expose(double time, std::span<const Pose> truth);
  /// The frames delivered by `now` (exposed at or before now − latency), oldest first; each
  /// frame is delivered once.
  std::vector<MotionCaptureFrame> deliver(double now) override;

 private:
  MotionCaptureSettings settings_;
  std::mt19937_64 rng_;
  std::deque<MotionCaptureFrame> pending_;
  std::size_t next_frame_ = 0;  ///< the next frame observe() exposes
};

}  // namespace sentinel
