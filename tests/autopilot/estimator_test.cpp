// The state estimate from the sensors: speed from the rpm by the hand-solved
// thrust/drag balance, the DVL preferred while it has a fresh bottom lock,
// bad samples refused, and the depth rate from successive depth samples.
#include "lauv/autopilot/estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace lauv::autopilot {
namespace {

constexpr std::int64_t kMs = 1'000'000;

TEST(PlantModel, SpeedOfRpmSolvesTheDragBalance) {
  // 1.5 m/s needs 2.4·1.5 + 2.4·1.5² = 9 N, i.e. 2500·√(9/14.4) rpm.
  const PlantModel p;
  const double rpm = 2500.0 * std::sqrt(9.0 / 14.4);
  EXPECT_NEAR(p.speed_of_rpm(rpm), 1.5, 1e-12);
  EXPECT_NEAR(p.speed_of_rpm(-rpm), -1.5, 1e-12);
  EXPECT_DOUBLE_EQ(p.speed_of_rpm(0.0), 0.0);
  EXPECT_NEAR(p.thrust_for_speed(1.5), 9.0, 1e-12);
}

TEST(Estimator, NeedsImuAndDepthToBeReady) {
  Estimator est{PlantModel{}};
  EXPECT_FALSE(est.ready());
  est.add(DepthSample{0, 1.0});
  EXPECT_FALSE(est.ready());
  est.add(ImuSample{});
  EXPECT_TRUE(est.ready());
}

TEST(Estimator, SpeedFromDvlWhileLockedElseFromRpm) {
  Estimator est{PlantModel{}};
  est.add(ImuSample{});
  est.add(DepthSample{0, 1.0});
  EXPECT_EQ(est.estimate().speed_source, SpeedSource::kNone);
  est.add(ThrusterSample{100 * kMs, 2500.0 * std::sqrt(9.0 / 14.4)});
  EXPECT_EQ(est.estimate().speed_source, SpeedSource::kRpm);
  EXPECT_NEAR(est.estimate().speed, 1.5, 1e-12);
  est.add(DvlSample{200 * kMs, true, {1.3, 0.0, 0.0}});
  EXPECT_EQ(est.estimate().speed_source, SpeedSource::kDvl);
  EXPECT_DOUBLE_EQ(est.estimate().speed, 1.3);
  est.add(DvlSample{300 * kMs, false, {0.0, 0.0, 0.0}});  // lock lost
  EXPECT_EQ(est.estimate().speed_source, SpeedSource::kRpm);
  est.add(DvlSample{400 * kMs, true, {1.3, 0.0, 0.0}});
  est.add(DepthSample{1500 * kMs, 1.0});  // 1.1 s later: the DVL sample is stale
  EXPECT_EQ(est.estimate().speed_source, SpeedSource::kRpm);
}

TEST(Estimator, NonFiniteSamplesAreRefused) {
  Estimator est{PlantModel{}};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  est.add(DepthSample{0, nan});
  ImuSample imu;
  imu.attitude[1] = nan;
  est.add(imu);
  est.add(ThrusterSample{0, nan});
  EXPECT_EQ(est.rejected(), 3u);
  EXPECT_FALSE(est.ready());
}

TEST(Estimator, HeadingIsWrappedAndAttitudeCopied) {
  Estimator est{PlantModel{}};
  ImuSample imu{10 * kMs, {0.1, 0.2, 0.3}, {0.01, -0.02, 0.5}, -0.1};
  est.add(imu);
  const Estimate e = est.estimate();
  EXPECT_NEAR(e.heading, 2 * M_PI - 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(e.q, 0.2);
  EXPECT_DOUBLE_EQ(e.pitch, -0.02);
  EXPECT_EQ(e.sim_time_ns, 10 * kMs);
}

TEST(Estimator, DepthRateIsTheFilteredDifference) {
  Estimator est(PlantModel{}, 0.3);
  est.add(DepthSample{0, 5.0});
  est.add(DepthSample{100 * kMs, 5.1});  // raw 1 m/s; low-pass gain 0.1/(0.3+0.1)
  EXPECT_NEAR(est.estimate().depth_rate, 0.25, 1e-12);
  est.add(DepthSample{50 * kMs, 9.0});  // older than the last: ignored
  EXPECT_DOUBLE_EQ(est.estimate().depth, 5.1);
}

TEST(WrapPi, IntoMinusPiPi) {
  EXPECT_NEAR(wrap_pi(1.5 * M_PI), -0.5 * M_PI, 1e-12);
  EXPECT_NEAR(wrap_pi(-1.5 * M_PI), 0.5 * M_PI, 1e-12);
  EXPECT_DOUBLE_EQ(wrap_pi(-M_PI), M_PI);
  EXPECT_NEAR(wrap_pi(0.2 + 4 * M_PI), 0.2, 1e-12);
}

}  // namespace
}  // namespace lauv::autopilot
