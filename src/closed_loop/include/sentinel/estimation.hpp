// State estimation for the closed loop (docs/closed-loop.md "Estimation"): thesis appendix C's
// Kalman filter — a constant-velocity model of each robot's position and velocity, driven by
// white acceleration noise, measured in position — with its steady-state gain. The thesis runs
// it in continuous time (MATLAB's `kalman`); Sentinel runs it at the motion-capture rate, so
// the gain comes from the discrete algebraic Riccati equation of the sampled model.
#pragma once

#include <Eigen/Core>
#include <string>

#include "sentinel/geometry.hpp"
#include "sentinel/motion_capture.hpp"
#include "sentinel/robot.hpp"

namespace sentinel {

/// Thesis appendix C: Q = 0.1·I (acceleration noise, m²/s³ per axis), R = 0.01·I (position
/// measurement noise, m² per axis).
struct KalmanSettings {
  double process_noise = 0.1;       ///< q, > 0
  double measurement_noise = 0.01;  ///< r, > 0

  /// Errors name `<prefix>.<field>`.
  void validate(const std::string& prefix) const;
};

using Matrix4d = Eigen::Matrix4d;

/// The sampled model x_{k+1} = F x_k + w_k, y_k = H x_k + v_k with x = [x, y, vx, vy], and its
/// steady-state filter.
struct SteadyStateKalman {
  double period = 0.01;  ///< s between measurements
  Matrix4d F;            ///< [[I, T·I], [0, I]]
  Matrix4d Qd;  ///< q·[[T³/3·I, T²/2·I], [T²/2·I, T·I]]: white acceleration, sampled
  Eigen::Matrix<double, 2, 4> H;
  Eigen::Matrix2d R;
  Matrix4d prior;      ///< P⁻, the DARE's solution: P = F (P − P Hᵀ S⁻¹ H P) Fᵀ + Qd
  Matrix4d posterior;  ///< P⁺ = P⁻ − K H P⁻: the error covariance after each update
  Eigen::Matrix<double, 4, 2> gain;  ///< K = P⁻ Hᵀ (H P⁻ Hᵀ + R)⁻¹
  double residual = 0.0;             ///< the DARE's residual at `prior`, max-abs entry
  int iterations = 0;                ///< Riccati iterations to converge
};

/// Solves the DARE by iterating the Riccati recursion to its fixed point (Eigen). `period` > 0.
SteadyStateKalman steady_state_kalman(double period, const KalmanSettings& settings);

/// One robot's estimated position and velocity: the steady-state filter, predicting across
/// missing measurements (a dropped frame is a prediction without an update).
class VelocityEstimator {
 public:
  explicit VelocityEstimator(const SteadyStateKalman& model) : model_(model) {}

  /// Starts at a first measurement: at rest there.
  void start(double time, const Vec2& measured);
  bool started() const { return started_; }
  /// Predicts to `time` in whole periods (at least one) and corrects with the measurement.
  void update(double time, const Vec2& measured);

  /// The estimate at `time` ≥ the last update, predicted at constant velocity.
  Vec2 position(double time) const;
  Vec2 velocity() const { return state_.tail<2>(); }
  double speed() const { return velocity().norm(); }
  double last_time() const { return time_; }

 private:
  SteadyStateKalman model_;
  Eigen::Vector4d state_ = Eigen::Vector4d::Zero();
  double time_ = 0.0;
  bool started_ = false;
};

/// What the loop knows of one robot: whether it has been seen, its last measured pose, and its
/// Kalman estimate (started at its first measurement).
struct Track {
  explicit Track(const SteadyStateKalman& model) : filter(model) {}
  bool seen = false;
  Pose measured;
  VelocityEstimator filter;
};

/// Every robot's track, from the sensor's frames (robot 0 the pursuer, 1 + i evader i): the
/// loop's estimation (docs/closed-loop.md "Estimation"). It never sees the truth.
class Estimator {
 public:
  Estimator(const SteadyStateKalman& model, std::size_t robots) : tracks_(robots, Track(model)) {}
  /// Takes in the frames delivered (oldest first): each measured pose, and its filter update.
  void update(const std::vector<MotionCaptureFrame>& frames);
  const std::vector<Track>& tracks() const { return tracks_; }

 private:
  std::vector<Track> tracks_;
};

}  // namespace sentinel
