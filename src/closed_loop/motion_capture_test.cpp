// The motion-capture system: the noise it adds has the set statistics, latency delays frames,
// dropouts happen at their rate, one seed gives one sequence, and bad settings are named.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sentinel/error.hpp"
#include "sentinel/motion_capture.hpp"

namespace sentinel {
namespace {

TEST(StandardNormal, HasZeroMeanAndUnitVariance) {
  std::mt19937_64 rng(3);
  const int n = 200'000;
  double sum = 0.0, squares = 0.0, fourth = 0.0;
  for (int k = 0; k < n; ++k) {
    const double x = standard_normal(rng);
    sum += x, squares += x * x, fourth += x * x * x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 4.0 / std::sqrt(n));
  EXPECT_NEAR(squares / n, 1.0, 4.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(fourth / n, 3.0, 0.1);  // Gaussian kurtosis, not a uniform's 1.8
}

TEST(MotionCapture, MeasurementsScatterAroundTheTruthWithTheSetDeviations) {
  MotionCaptureSettings s;
  s.position_noise = 0.002;
  s.heading_noise = 0.01;
  MotionCapture capture(s, 11);
  const std::vector<Pose> truth{{{1.0, 2.0}, 3.1}, {{4.0, 0.5}, -1.0}};
  const int n = 20'000;
  double sx = 0.0, sxx = 0.0, sh = 0.0, shh = 0.0;
  for (int k = 0; k < n; ++k) {
    capture.expose(k * capture.period(), truth);
    for (const MotionCaptureFrame& f : capture.deliver(k * capture.period())) {
      ASSERT_EQ(f.poses.size(), 2u);
      const double dx = f.poses[0]->position.x() - 1.0;
      // Heading 3.1 + noise wraps past π: the error is measured on the circle.
      const double dh = wrap_angle(f.poses[0]->heading - 3.1);
      sx += dx, sxx += dx * dx, sh += dh, shh += dh * dh;
    }
  }
  EXPECT_NEAR(sx / n, 0.0, 4.0 * s.position_noise / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sxx / n), s.position_noise, 0.03 * s.position_noise);
  EXPECT_NEAR(sh / n, 0.0, 4.0 * s.heading_noise / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(shh / n), s.heading_noise, 0.03 * s.heading_noise);
}

TEST(MotionCapture, LatencyDelaysEveryFrame) {
  MotionCaptureSettings s;
  s.latency = 0.035;
  MotionCapture capture(s, 1);
  const std::vector<Pose> truth{{{1.0, 1.0}, 0.0}};
  capture.expose(0.0, truth);
  capture.expose(0.01, truth);
  EXPECT_TRUE(capture.deliver(0.034).empty());
  const auto first = capture.deliver(0.035);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].time, 0.0);
  EXPECT_TRUE(capture.deliver(0.044).empty());
  const auto second = capture.deliver(0.045);
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0].time, 0.01);
  EXPECT_TRUE(capture.deliver(1.0).empty());  // each frame once
}

TEST(MotionCapture, RobotsDropOutAtTheSetRateAndTheRestIsUnchanged) {
  MotionCaptureSettings s;
  s.dropout = 0.2;
  MotionCaptureSettings none = s;
  none.dropout = 0.0;
  MotionCapture lossy(s, 5), full(none, 5);
  const std::vector<Pose> truth{{{1.0, 1.0}, 0.0}, {{2.0, 2.0}, 1.0}, {{3.0, 3.0}, 2.0}};
  const int n = 10'000;
  int missing = 0;
  for (int k = 0; k < n; ++k) {
    lossy.expose(k * 0.01, truth);
    full.expose(k * 0.01, truth);
    const auto a = lossy.deliver(k * 0.01), b = full.deliver(k * 0.01);
    ASSERT_EQ(a.size(), 1u);
    for (std::size_t i = 0; i < truth.size(); ++i) {
      if (!a[0].poses[i]) {
        ++missing;
        continue;
      }
      // Same seed: a frame that got through is the very frame of the lossless system.
      EXPECT_EQ(a[0].poses[i]->position, b[0].poses[i]->position);
    }
  }
  const double trials = 3.0 * n, p = s.dropout;
  EXPECT_NEAR(missing / trials, p, 4.0 * std::sqrt(p * (1 - p) / trials));
}

TEST(MotionCapture, OneSeedOneSequence) {
  const std::vector<Pose> truth{{{1.0, 1.0}, 0.0}};
  MotionCapture a({}, 42), b({}, 42), c({}, 43);
  for (int k = 0; k < 10; ++k) {
    a.expose(k * 0.01, truth);
    b.expose(k * 0.01, truth);
    c.expose(k * 0.01, truth);
  }
  const auto fa = a.deliver(1.0), fb = b.deliver(1.0), fc = c.deliver(1.0);
  ASSERT_EQ(fa.size(), 10u);
  for (std::size_t k = 0; k < fa.size(); ++k) {
    EXPECT_EQ(fa[k].poses[0]->position, fb[k].poses[0]->position);
    EXPECT_NE(fa[k].poses[0]->position, fc[k].poses[0]->position);
  }
}

TEST(MotionCapture, BadSettingsNameTheField) {
  const auto field_of = [](const MotionCaptureSettings& s) {
    try {
      s.validate("motion_capture");
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("none");
  };
  MotionCaptureSettings s;
  EXPECT_EQ(field_of(s), "none");
  s.rate = 0.0;
  EXPECT_EQ(field_of(s), "motion_capture.rate");
  s = {};
  s.position_noise = -0.001;
  EXPECT_EQ(field_of(s), "motion_capture.position_noise");
  s = {};
  s.heading_noise = std::nan("");
  EXPECT_EQ(field_of(s), "motion_capture.heading_noise");
  s = {};
  s.latency = -1.0;
  EXPECT_EQ(field_of(s), "motion_capture.latency");
  s = {};
  s.dropout = 1.0;
  EXPECT_EQ(field_of(s), "motion_capture.dropout");
  EXPECT_THROW(MotionCapture(s, 1), InputError);
}

}  // namespace
}  // namespace sentinel
