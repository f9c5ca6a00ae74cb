#include "sentinel/estimation.hpp"
#include "sentinel/motion_capture.hpp"

#include <Eigen/Dense>
#include <cassert>
#include <cmath>

#include "sentinel/error.hpp"
#include "sentinel/format.hpp"

namespace sentinel {

void KalmanSettings::validate(const std::string& prefix) const {
  if (!(std::isfinite(process_noise) && process_noise > 0.0))
    throw InputError(prefix + ".process_noise", format_number(process_noise),
                     "must be a finite number > 0 (m²/s³)");
  if (!(std::isfinite(measurement_noise) && measurement_noise > 0.0))
    throw InputError(prefix + ".measurement_noise", format_number(measurement_noise),
                     "must be a finite number > 0 (m²)");
}

namespace {
Matrix4d riccati_step(const SteadyStateKalman& m, const Matrix4d& p) {
  const Eigen::Matrix2d s = m.H * p * m.H.transpose() + m.R;
  const Eigen::Matrix<double, 4, 2> k = p * m.H.transpose() * s.inverse();
  const Matrix4d updated = p - k * m.H * p;
  return m.F * updated * m.F.transpose() + m.Qd;
}
}  // namespace

SteadyStateKalman steady_state_kalman(double period, const KalmanSettings& settings) {
  settings.validate("kalman");
  if (!(std::isfinite(period) && period > 0.0))
    throw InputError("kalman.period", format_number(period), "must be a finite number > 0 (s)");
  SteadyStateKalman m;
  m.period = period;
  const double t = period, q = settings.process_noise;
  const Eigen::Matrix2d i2 = Eigen::Matrix2d::Identity();
  m.F.setIdentity();
  m.F.topRightCorner<2, 2>() = t * i2;
  m.Qd.topLeftCorner<2, 2>() = q * t * t * t / 3.0 * i2;
  m.Qd.topRightCorner<2, 2>() = q * t * t / 2.0 * i2;
  m.Qd.bottomLeftCorner<2, 2>() = q * t * t / 2.0 * i2;
  m.Qd.bottomRightCorner<2, 2>() = q * t * i2;
  m.H.setZero();
  m.H.leftCols<2>() = i2;
  m.R = settings.measurement_noise * i2;

  // The recursion converges from any positive semi-definite start for a detectable and
  // stabilisable model (this one is both: thesis eq. C's observability matrix has full rank,
  // and the noise drives every state); start from Qd.
  Matrix4d p = m.Qd;
  for (m.iterations = 1; m.iterations <= 10'000'000; ++m.iterations) {
    const Matrix4d next = riccati_step(m, p);
    const double change = (next - p).cwiseAbs().maxCoeff();
    p = next;
    if (change <= 1e-15 * p.cwiseAbs().maxCoeff()) break;
  }
  m.prior = 0.5 * (p + p.transpose());
  m.residual = (riccati_step(m, m.prior) - m.prior).cwiseAbs().maxCoeff();
  const Eigen::Matrix2d s = m.H * m.prior * m.H.transpose() + m.R;
  m.gain = m.prior * m.H.transpose() * s.inverse();
  m.posterior = m.prior - m.gain * m.H * m.prior;
  return m;
}

void VelocityEstimator::start(double time, const Vec2& measured) {
  state_ << measured, 0.0, 0.0;
  time_ = time;
  started_ = true;
}

void VelocityEstimator::update(double time, const Vec2& measured) {
  assert(started_);
  // Whole periods since the last update (a dropped frame leaves a gap of two or more).
  const int steps = std::max(1, static_cast<int>(std::lround((time - time_) / model_.period)));
  for (int k = 0; k < steps; ++k) state_ = model_.F * state_;
  state_ += model_.gain * (measured - model_.H * state_);
  time_ = time;
}

Vec2 VelocityEstimator::position(double time) const {
  return state_.head<2>() + (time - time_) * state_.tail<2>();
}

void Estimator::update(const std::vector<MotionCaptureFrame>& frames) {
  for (const MotionCaptureFrame& f : frames)
    for (std::size_t r = 0; r < tracks_.size(); ++r) {
      if (!f.poses[r]) continue;  // dropped out of this frame: a prediction, no update
      Track& track = tracks_[r];
      track.measured = *f.poses[r];
      track.seen = true;
      if (!track.filter.started())
        track.filter.start(f.time, track.measured.position);
      else
        track.filter.update(f.time, track.measured.position);
    }
}

}  // namespace sentinel
