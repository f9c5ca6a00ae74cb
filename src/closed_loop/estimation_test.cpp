// The steady-state Kalman filter of thesis appendix C: its covariance solves the discrete
// Riccati equation, its speed estimate converges on a constant-speed run, and the error
// covariance it claims is the one a long seeded run of its own model measures.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <random>

#include "sentinel/error.hpp"
#include "sentinel/estimation.hpp"
#include "sentinel/motion_capture.hpp"

namespace sentinel {
namespace {

TEST(SteadyStateKalman, SolvesTheDiscreteRiccatiEquation) {
  for (double period : {0.001, 0.01, 0.1, 1.0}) {
    const SteadyStateKalman m = steady_state_kalman(period, {});
    // The residual the solver reports, and one computed here from the definition.
    EXPECT_LT(m.residual, 1e-9) << period;
    const Eigen::Matrix2d s = m.H * m.prior * m.H.transpose() + m.R;
    const Matrix4d again = m.F *
                               (m.prior - m.prior * m.H.transpose() * s.inverse() * m.H * m.prior) *
                               m.F.transpose() +
                           m.Qd;
    EXPECT_LT((again - m.prior).cwiseAbs().maxCoeff(), 1e-9) << period;
    // Symmetric positive definite, and an update never raises the uncertainty.
    EXPECT_LT((m.prior - m.prior.transpose()).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_EQ(Eigen::LLT<Matrix4d>(m.prior).info(), Eigen::Success);
    for (int i = 0; i < 4; ++i) EXPECT_LE(m.posterior(i, i), m.prior(i, i));
    // The axes are independent: x never informs y.
    EXPECT_EQ(m.gain(0, 1), 0.0);
    EXPECT_EQ(m.gain(2, 1), 0.0);
  }
}

TEST(SteadyStateKalman, ItsProcessNoiseIsTheSampledWhiteAcceleration) {
  // Qd = ∫₀ᵀ e^{As} G q Gᵀ e^{Aᵀs} ds for ẋ = A x + G w, A = [[0, I], [0, 0]], G = [0; I],
  // E[w wᵀ] = q I δ: integrated here by the midpoint rule from the transition matrix
  // e^{As} = [[I, s I], [0, I]] itself, independently of the closed form in estimation.cpp.
  for (double period : {0.01, 0.1, 1.0, 2.5}) {
    KalmanSettings settings;
    settings.process_noise = 0.37;
    const SteadyStateKalman m = steady_state_kalman(period, settings);
    Matrix4d integral = Matrix4d::Zero();
    const int pieces = 20000;
    for (int k = 0; k < pieces; ++k) {
      const double s = (k + 0.5) * period / pieces;
      Matrix4d transition = Matrix4d::Identity();
      transition.topRightCorner<2, 2>() = s * Eigen::Matrix2d::Identity();
      Eigen::Matrix<double, 4, 2> g = Eigen::Matrix<double, 4, 2>::Zero();
      g.bottomRows<2>() = Eigen::Matrix2d::Identity();
      const Eigen::Matrix<double, 4, 2> tg = transition * g;
      integral += settings.process_noise * tg * tg.transpose() * (period / pieces);
    }
    EXPECT_LT((m.Qd - integral).cwiseAbs().maxCoeff(), 1e-8 * integral.cwiseAbs().maxCoeff())
        << period << "\nQd:\n"
        << m.Qd << "\nintegral:\n"
        << integral;
    // And the transition matrix is that of the same model.
    Matrix4d f = Matrix4d::Identity();
    f.topRightCorner<2, 2>() = period * Eigen::Matrix2d::Identity();
    EXPECT_EQ(m.F, f);
  }
}

TEST(VelocityEstimator, TheSpeedEstimateConvergesOnAConstantSpeedRun) {
  // A robot at the thesis' pursuer speed, 0.15 m/s, on a diagonal, measured at 100 Hz.
  const SteadyStateKalman model = steady_state_kalman(0.01, {});
  const Vec2 start{0.5, 0.5}, velocity = 0.15 * Vec2(0.6, 0.8);
  for (double noise : {0.0, 0.0005}) {
    MotionCaptureSettings s;
    s.position_noise = noise;
    MotionCapture capture(s, 9);
    VelocityEstimator filter(model);
    double worst_late = 0.0;
    for (int k = 0; k <= 3000; ++k) {
      const double t = 0.01 * k;
      capture.expose(t, std::vector<Pose>{{start + t * velocity, 0.9}});
      for (const MotionCaptureFrame& f : capture.deliver(t)) {
        if (!filter.started())
          filter.start(f.time, f.poses[0]->position);
        else
          filter.update(f.time, f.poses[0]->position);
      }
      if (t >= 20.0) worst_late = std::max(worst_late, std::abs(filter.speed() - 0.15));
    }
    // Noise-free it converges to the speed itself; with Vicon-class noise to within 2 mm/s.
    EXPECT_LT(worst_late, noise == 0.0 ? 1e-9 : 2e-3) << noise;
  }
}

TEST(VelocityEstimator, ItsCovarianceIsTheErrorALongRunOfItsOwnModelMeasures) {
  // The truth follows the sampled model itself (white acceleration, Qd per period) and is
  // measured with noise R: the filter's posterior covariance must be the empirical one.
  const SteadyStateKalman model = steady_state_kalman(0.05, {});
  std::mt19937_64 rng(2026);
  const Eigen::Matrix4d process = Eigen::LLT<Matrix4d>(model.Qd).matrixL();
  const double measurement = std::sqrt(model.R(0, 0));
  Eigen::Vector4d truth = Eigen::Vector4d::Zero();
  VelocityEstimator filter(model);
  filter.start(0.0, Vec2::Zero());
  Matrix4d sum = Matrix4d::Zero();
  const int burn_in = 2000, n = 200'000;
  for (int k = 1; k <= burn_in + n; ++k) {
    Eigen::Vector4d w;
    for (int i = 0; i < 4; ++i) w(i) = standard_normal(rng);
    truth = model.F * truth + process * w;
    const Vec2 y = truth.head<2>() + measurement * Vec2(standard_normal(rng), standard_normal(rng));
    filter.update(k * model.period, y);
    if (k <= burn_in) continue;
    Eigen::Vector4d error;
    error << filter.position(k * model.period) - truth.head<2>(),
        filter.velocity() - truth.tail<2>();
    sum += error * error.transpose();
  }
  const Matrix4d empirical = sum / n;
  // 200,000 steps with a correlation time of about a dozen: some 16,000 independent samples,
  // a variance known to about 1 % (3 % is three deviations). The prior, P⁻, is 23 % (position)
  // and 12 % (velocity) larger: the test tells the two apart.
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(empirical(i, i), model.posterior(i, i), 0.03 * model.posterior(i, i)) << i;
    EXPECT_GT(std::abs(empirical(i, i) - model.prior(i, i)), 0.08 * model.posterior(i, i)) << i;
  }
  // The position–velocity correlation of each axis too.
  EXPECT_NEAR(empirical(0, 2), model.posterior(0, 2), 0.08 * std::abs(model.posterior(0, 2)));
}

TEST(VelocityEstimator, ADroppedFrameIsAPredictionWithoutUpdate) {
  const SteadyStateKalman model = steady_state_kalman(0.01, {});
  VelocityEstimator every(model), gaps(model);
  const Vec2 v{0.1, -0.05};
  every.start(0.0, Vec2::Zero());
  gaps.start(0.0, Vec2::Zero());
  for (int k = 1; k <= 2000; ++k) {
    const double t = 0.01 * k;
    every.update(t, t * v);
    if (k % 3 != 0) gaps.update(t, t * v);  // every third frame lost
  }
  // Both track a constant velocity exactly in the end; the gaps only slow the convergence.
  EXPECT_LT((every.velocity() - v).norm(), 1e-9);
  EXPECT_LT((gaps.velocity() - v).norm(), 1e-6);
  EXPECT_LT((gaps.position(20.0) - 20.0 * v).norm(), 1e-6);
}

TEST(KalmanSettings, BadSettingsNameTheField) {
  const auto field_of = [](const KalmanSettings& s, double period = 0.01) {
    try {
      (void)steady_state_kalman(period, s);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("none");
  };
  KalmanSettings s;
  EXPECT_EQ(field_of(s), "none");
  s.process_noise = 0.0;
  EXPECT_EQ(field_of(s), "kalman.process_noise");
  s = {};
  s.measurement_noise = -0.01;
  EXPECT_EQ(field_of(s), "kalman.measurement_noise");
  EXPECT_EQ(field_of({}, 0.0), "kalman.period");
}

}  // namespace
}  // namespace sentinel
