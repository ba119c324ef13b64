// Each sensor driver against the physics it models, with noise off so that
// the expected values are exact and computed here by hand: gravity and
// centripetal acceleration for the IMU, hydrostatics for the depth sensor,
// surfacing and geodesy for the GPS, acoustic travel time for the LBL, range
// windows for the DVL and the altimeter.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lauv/drivers/device_catalogue.hpp"
#include "lauv/model/seawater.hpp"
#include "sensor_test_support.hpp"

namespace lauv::drivers {
namespace {

using testing::kDeg;
using testing::kG;
using testing::kRho;
using testing::kTickNs;
using testing::Truth;
using testing::VectorSink;

// The setup the catalogue gives device D's driver, on vehicle "v".
template <class D>
SensorSetup setup(const GeodeticOrigin& origin = {}) {
  return sensor_setup<D>("v", 1, kTickNs, origin);
}
constexpr double kPi = std::numbers::pi;

TimingProfile rate(double hz, double latency_s = 0.0) {
  TimingProfile t;
  t.rate_hz = hz;
  t.latency_s = latency_s;
  return t;
}

// Runs `driver` over ticks [from, to) of `truth` and returns what it queued.
std::vector<OutgoingSample> run(SensorDriver& driver, const Truth& truth, std::int64_t from,
                                std::int64_t to) {
  VectorSink sink;
  for (std::int64_t t = from; t < to; ++t)
    EXPECT_EQ(driver.sample(truth.at(t), sink), 0);
  return sink.samples;
}

OutgoingSample one(SensorDriver& driver, const Truth& truth, std::int64_t tick = 0) {
  VectorSink sink;
  driver.sample(truth.at(tick), sink);
  EXPECT_EQ(sink.samples.size(), 1u);
  return sink.samples.empty() ? OutgoingSample{} : sink.samples[0];
}

// --- IMU ---------------------------------------------------------------------

TEST(ImuDriver, AtRestLevelReadsMinusG) {
  ImuProfile p;
  p.timing = rate(50.0);
  ImuDriver imu(p, setup<devices::Imu>());
  Truth truth;
  const lauv_msg_Imu m = one(imu, truth).as<lauv_msg_Imu>();
  EXPECT_NEAR(m.specific_force[0], 0.0, 1e-12);
  EXPECT_NEAR(m.specific_force[1], 0.0, 1e-12);
  EXPECT_NEAR(m.specific_force[2], -kG, 1e-12);
  for (double w : m.angular_velocity)
    EXPECT_EQ(w, 0.0);
  for (double a : m.attitude)
    EXPECT_NEAR(a, 0.0, 1e-12);
  EXPECT_NEAR(m.heading, 0.0, 1e-12);
  EXPECT_STREQ(m.header.vehicle, "v");
}

// Before the first step the context may carry no ν̇: the IMU takes it as zero.
TEST(ImuDriver, WithoutAccelerationReadsGravityOnly) {
  ImuProfile p;
  p.timing = rate(50.0);
  ImuDriver imu(p, setup<devices::Imu>());
  Truth truth;
  SensorContext ctx = truth.at(0);
  ctx.acceleration = nullptr;
  VectorSink sink;
  ASSERT_EQ(imu.sample(ctx, sink), 0);
  ASSERT_EQ(sink.samples.size(), 1u);
  EXPECT_NEAR(sink.samples[0].as<lauv_msg_Imu>().specific_force[2], -kG, 1e-12);
}

// Gravity in body axes for ZYX angles (Fossen eq. 2.18, third column of Rᵀ):
// g_b = g (−sin θ, cos θ sin φ, cos θ cos φ); the accelerometer reads −g_b.
TEST(ImuDriver, RotatedGravityAndAttitude) {
  ImuProfile p;
  p.timing = rate(50.0);
  ImuDriver imu(p, setup<devices::Imu>());
  Truth truth;
  const double roll = 30 * kDeg, pitch = 20 * kDeg, yaw = 200 * kDeg;
  truth.set_euler(roll, pitch, yaw);
  const lauv_msg_Imu m = one(imu, truth).as<lauv_msg_Imu>();
  EXPECT_NEAR(m.specific_force[0], kG * std::sin(pitch), 1e-12);
  EXPECT_NEAR(m.specific_force[1], -kG * std::cos(pitch) * std::sin(roll), 1e-12);
  EXPECT_NEAR(m.specific_force[2], -kG * std::cos(pitch) * std::cos(roll), 1e-12);
  EXPECT_NEAR(m.attitude[0], roll, 1e-12);
  EXPECT_NEAR(m.attitude[1], pitch, 1e-12);
  EXPECT_NEAR(m.attitude[2], yaw - 2 * kPi, 1e-12);  // AHRS yaw in [−π, π)
  EXPECT_NEAR(m.heading, yaw, 1e-12);                // compass heading in [0, 2π)
}

// The heading is the AHRS's yaw (DUNE's GX3 driver: psi_magnetic = psi): with
// yaw noise and no heading error of its own the two agree on every sample.
TEST(ImuDriver, HeadingIsTheMeasuredYaw) {
  ImuProfile p;
  p.timing = rate(50.0);
  p.yaw.white_sigma = 0.01;
  p.yaw.bias_sigma = 0.02;
  ImuDriver imu(p, setup<devices::Imu>());
  Truth truth;
  truth.set_euler(0.0, 0.0, 100 * kDeg);
  double spread = 0.0;
  for (const OutgoingSample& s : run(imu, truth, 0, 200)) {
    const lauv_msg_Imu& m = s.as<lauv_msg_Imu>();
    EXPECT_NEAR(m.heading, m.attitude[2], 1e-12);  // yaw in (0, π) here: no wrap
    spread = std::max(spread, std::abs(m.attitude[2] - 100 * kDeg));
  }
  EXPECT_GT(spread, 0.005);  // the yaw is noisy: the equality is not trivial
}

// A steady turn at u = 1.5 m/s, r = 0.2 rad/s: centripetal acceleration
// u r = 0.3 m/s² towards starboard (+y), although ν̇ = 0.
TEST(ImuDriver, SteadyTurnFeelsTheCentripetalAcceleration) {
  ImuProfile p;
  p.timing = rate(50.0);
  ImuDriver imu(p, setup<devices::Imu>());
  Truth truth;
  truth.state.nu << 1.5, 0, 0, 0, 0, 0.2;
  truth.acceleration << 0.01, 0.02, 0.03, 0, 0, 0;
  const lauv_msg_Imu m = one(imu, truth).as<lauv_msg_Imu>();
  EXPECT_NEAR(m.specific_force[0], 0.01, 1e-12);
  EXPECT_NEAR(m.specific_force[1], 0.02 + 0.3, 1e-12);
  EXPECT_NEAR(m.specific_force[2], 0.03 - kG, 1e-12);
  EXPECT_EQ(m.angular_velocity[2], 0.2);
}

TEST(ImuDriver, SamplesOnItsScheduleWithItsLatency) {
  ImuProfile p;
  p.timing = rate(50.0, 0.002);
  ImuDriver imu(p, setup<devices::Imu>());
  EXPECT_EQ(imu.topic(), "imu");
  EXPECT_EQ(imu.stream(), stream_id<lauv_msg_Imu>);
  EXPECT_DOUBLE_EQ(imu.rate_hz(), 50.0);
  const auto s = run(imu, Truth{}, 0, 100);
  ASSERT_EQ(s.size(), 50u);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const std::int64_t t = static_cast<std::int64_t>(2 * i) * kTickNs;
    EXPECT_EQ(s[i].as<lauv_msg_Imu>().header.sim_time_ns, t);
    EXPECT_EQ(s[i].release_ns, t + 2'000'000);
    EXPECT_EQ(s[i].stream, stream_id<lauv_msg_Imu>);
  }
}

// --- depth -------------------------------------------------------------------

TEST(DepthDriver, HydrostaticPressureAndDepth) {
  DepthProfile p;
  p.timing = rate(10.0);
  DepthDriver depth(p, setup<devices::Depth>());
  Truth truth;
  truth.state.position.z() = 10.0;
  const lauv_msg_DepthSensor m = one(depth, truth).as<lauv_msg_DepthSensor>();
  EXPECT_NEAR(m.pressure, 101325.0 + 1000.0 * 9.81 * 10.0, 1e-9);  // 199425 Pa
  EXPECT_NEAR(m.depth, 10.0, 1e-12);

  truth.state.position.z() = -0.2;  // out of the water: the atmosphere
  const lauv_msg_DepthSensor air = one(depth, truth, 10).as<lauv_msg_DepthSensor>();
  EXPECT_NEAR(air.pressure, 101325.0, 1e-9);
  EXPECT_NEAR(air.depth, 0.0, 1e-12);
}

// The depth is derived from the (noisy) pressure as the real driver does: a
// 981 Pa bias is 0.1 m of water; a driver assuming 1025 kg/m³ reads shallower.
TEST(DepthDriver, DepthIsDerivedFromThePressure) {
  DepthProfile p;
  p.timing = rate(10.0);
  p.pressure.bias = 981.0;
  Truth truth;
  truth.state.position.z() = 10.0;
  DepthDriver biased(p, setup<devices::Depth>());
  EXPECT_NEAR(one(biased, truth).as<lauv_msg_DepthSensor>().depth, 10.1, 1e-12);

  DepthProfile salt;
  salt.timing = rate(10.0);
  salt.driver_water_density = 1025.0;
  DepthDriver sea(salt, setup<devices::Depth>());
  const lauv_msg_DepthSensor m = one(sea, truth).as<lauv_msg_DepthSensor>();
  EXPECT_NEAR(m.pressure, 101325.0 + kRho * kG * 10.0, 1e-9);
  EXPECT_NEAR(m.depth, 10.0 * 1000.0 / 1025.0, 1e-12);
}

// The driver zeroes at its first reading near the surface, as DUNE's Keller
// driver does: the offset of the sensor is gone from the depth after it; a
// driver that never zeroes keeps it. DUNE's constants: 1025 kg/m³, 9.80665.
TEST(DepthDriver, ZeroesAtTheSurfaceWithItsOwnDensityAndGravity) {
  DepthProfile p;
  p.timing = rate(10.0);
  p.pressure.bias = 500.0;
  p.driver_water_density = 1025.0;
  p.driver_gravity = 9.80665;
  p.zero_at_surface_m = 0.2;
  DepthDriver zeroing(p, setup<devices::Depth>());
  DepthProfile never = p;
  never.zero_at_surface_m = 0.0;
  DepthDriver fixed(never, setup<devices::Depth>());
  Truth truth;
  truth.state.position.z() = 5.0;  // starts under water: not yet zeroed
  const double offset = 500.0 / (1025.0 * 9.80665);
  const double at5 = kRho * kG * 5.0 / (1025.0 * 9.80665);
  EXPECT_NEAR(one(zeroing, truth).as<lauv_msg_DepthSensor>().depth, at5 + offset, 1e-12);
  truth.state.position.z() = 0.1;  // surfaces: zeroes on 0.1 m of water and the offset
  EXPECT_NEAR(one(zeroing, truth, 10).as<lauv_msg_DepthSensor>().depth, 0.0, 1e-12);
  truth.state.position.z() = 5.0;
  const double after = kRho * kG * 4.9 / (1025.0 * 9.80665);
  EXPECT_NEAR(one(zeroing, truth, 20).as<lauv_msg_DepthSensor>().depth, after, 1e-12);
  EXPECT_NEAR(one(fixed, truth, 20).as<lauv_msg_DepthSensor>().depth, at5 + offset, 1e-12);
  truth.state.position.z() = 0.0;  // once only
  EXPECT_NEAR(one(zeroing, truth, 30).as<lauv_msg_DepthSensor>().depth,
              -kRho * kG * 0.1 / (1025.0 * 9.80665), 1e-12);
}

// --- GPS ---------------------------------------------------------------------

GpsProfile gps_profile() {
  GpsProfile p;
  p.timing = rate(1.0);
  p.antenna_height_m = 0.1;
  p.max_antenna_depth_m = 0.5;
  p.time_to_first_fix_s = 5.0;
  return p;
}

TEST(GpsDriver, FixOnlyAtTheSurfaceAfterTheTimeToFirstFix) {
  GpsDriver gps(gps_profile(), setup<devices::Gps>(GeodeticOrigin{41.185, -8.706, 0.0}));
  Truth truth;
  truth.state.position.z() = 0.2;  // antenna at 0.1 m
  VectorSink sink;
  auto run_to = [&](std::int64_t from, std::int64_t to) {
    for (std::int64_t t = from; t < to; ++t)
      gps.sample(truth.at(t), sink);
  };
  run_to(0, 1000);                 // t = 0..9 s at the surface from the start
  truth.state.position.z() = 1.0;  // dive: antenna at 0.9 m
  run_to(1000, 2000);
  truth.state.position.z() = 0.55;  // antenna at 0.45 m: within 0.5 m of the surface
  run_to(2000, 3000);
  ASSERT_EQ(sink.samples.size(), 30u);
  for (std::size_t i = 0; i < 30; ++i) {
    const lauv_msg_Gps& m = sink.samples[i].as<lauv_msg_Gps>();
    const bool expected = (i >= 5 && i < 10) || i >= 25;
    EXPECT_EQ(m.valid, expected) << "t = " << i << " s";
    if (expected) {
      EXPECT_EQ(m.satellites, 9u);
      EXPECT_EQ(m.hdop, 0.9);
    } else {
      EXPECT_EQ(m.satellites, 0u);
      EXPECT_EQ(m.hdop, 99.99);
    }
  }
}

// The receiver's accuracy estimates and DOPs, which a navigation filter gates
// on: the profile's 1σ unless given, and large without a fix.
TEST(GpsDriver, ReportsItsAccuracyAndDops) {
  GpsProfile p = gps_profile();
  p.time_to_first_fix_s = 0.0;
  p.horizontal.white_sigma = 0.7;
  p.horizontal.bias_sigma = 2.0;
  p.vertical.white_sigma = 1.0;
  p.vertical.bias_sigma = 3.5;
  p.hdop = 0.8;
  p.vdop = 1.4;
  GpsDriver derived(p, setup<devices::Gps>(GeodeticOrigin{41.185, -8.706, 0.0}));
  Truth truth;
  lauv_msg_Gps m = one(derived, truth).as<lauv_msg_Gps>();
  ASSERT_TRUE(m.valid);
  EXPECT_NEAR(m.horizontal_accuracy, std::sqrt(2.0 * (0.49 + 4.0)), 1e-12);
  EXPECT_NEAR(m.vertical_accuracy, std::sqrt(1.0 + 12.25), 1e-12);
  EXPECT_EQ(m.hdop, 0.8);
  EXPECT_EQ(m.vdop, 1.4);
  p.horizontal_accuracy_m = 2.5;
  p.vertical_accuracy_m = 4.0;
  GpsDriver given(p, setup<devices::Gps>(GeodeticOrigin{41.185, -8.706, 0.0}));
  m = one(given, truth).as<lauv_msg_Gps>();
  EXPECT_EQ(m.horizontal_accuracy, 2.5);
  EXPECT_EQ(m.vertical_accuracy, 4.0);
  truth.state.position.z() = 3.0;  // under water: no fix
  m = one(given, truth, 100).as<lauv_msg_Gps>();
  EXPECT_FALSE(m.valid);
  EXPECT_EQ(m.horizontal_accuracy, GpsDriver::kNoFixAccuracy);
  EXPECT_EQ(m.vdop, 99.99);
}

TEST(GpsDriver, AntennaHeightDecidesWhetherItIsOutOfTheWater) {
  GpsProfile p = gps_profile();
  p.time_to_first_fix_s = 0.0;
  GpsDriver gps(p, setup<devices::Gps>(GeodeticOrigin{}));
  Truth truth;
  truth.state.position.z() = 0.65;  // antenna at 0.55 m
  EXPECT_FALSE(one(gps, truth, 0).as<lauv_msg_Gps>().valid);
  truth.state.position.z() = 0.59;  // antenna at 0.49 m
  EXPECT_TRUE(one(gps, truth, 100).as<lauv_msg_Gps>().valid);
}

TEST(GpsDriver, PositionOfAKnownOffsetAndTheVelocity) {
  GpsProfile p = gps_profile();
  p.antenna_height_m = 0.0;
  p.time_to_first_fix_s = 0.0;
  GpsDriver gps(p, setup<devices::Gps>(GeodeticOrigin{41.185, -8.706, 0.0}));
  Truth truth;
  truth.state.position = {1000.0, 0.0, 0.0};
  truth.set_euler(0.0, 0.0, -90 * kDeg);  // heading west
  truth.state.nu << 1.2, 0, 0, 0, 0, 0;
  const lauv_msg_Gps m = one(gps, truth).as<lauv_msg_Gps>();
  ASSERT_TRUE(m.valid);
  const double rho = testing::meridian_radius(41.185 * kDeg);
  EXPECT_NEAR(m.latitude, testing::latitude_north_of(41.185, 1000.0), 1e-3 / rho / kDeg);
  EXPECT_NEAR(m.longitude, -8.706, 1e-11);
  EXPECT_NEAR(m.speed_over_ground, 1.2, 1e-12);
  EXPECT_NEAR(m.course_over_ground, 270 * kDeg, 1e-12);
}

TEST(GpsDriver, HorizontalNoiseIsInMetres) {
  GpsProfile p = gps_profile();
  p.antenna_height_m = 0.0;
  p.time_to_first_fix_s = 0.0;
  p.timing = rate(100.0);
  p.horizontal.white_sigma = 2.0;
  GpsDriver gps(p, setup<devices::Gps>(GeodeticOrigin{0.0, 0.0, 0.0}));
  const double m_per_deg_lat = testing::meridian_radius(0.0) * kDeg;
  const int n = 20000;
  double sum2 = 0.0;
  for (const OutgoingSample& s : run(gps, Truth{}, 0, n)) {
    const double north = s.as<lauv_msg_Gps>().latitude * m_per_deg_lat;
    sum2 += north * north;
  }
  EXPECT_NEAR(sum2 / n, 4.0, 5.0 * 4.0 * std::sqrt(2.0 / n));
}

// --- LBL ---------------------------------------------------------------------

LblProfile lbl_profile() {
  LblProfile p;
  p.timing.rate_hz = 0.5;  // a ping every 2 s
  p.beacons = {{7, {100.0, 0.0, 5.0}}, {9, {0.0, 200.0, 5.0}}};
  p.sound_speed = 1500.0;
  p.turnaround_s = 0.05;
  p.min_depth_m = 0.5;
  p.max_range_m = 1000.0;
  return p;
}

// The modem pings every beacon at once and reports the replies when its
// listening window (2 max_range / c + turnaround) closes: every range of a
// ping carries the report's time.
TEST(LblDriver, PingsAllBeaconsAndReportsWhenTheWindowCloses) {
  LblDriver lbl(lbl_profile(), setup<devices::Lbl>());
  Truth truth;
  truth.state.position = {0.0, 0.0, 5.0};
  const auto s = run(lbl, truth, 0, 1000);  // pings at 0, 2, 4, 6, 8 s
  ASSERT_EQ(s.size(), 10u);
  const std::int64_t window = std::llround((2.0 * 1000.0 / 1500.0 + 0.05) * 1e9);
  EXPECT_EQ(std::llround(listening_window_s(lbl_profile()) * 1e9), window);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const lauv_msg_LblRange& m = s[i].as<lauv_msg_LblRange>();
    const bool first = i % 2 == 0;  // in the order of the beacon list
    const double r = first ? 100.0 : 200.0;
    EXPECT_TRUE(m.valid);
    EXPECT_EQ(m.beacon_id, first ? 7u : 9u);
    EXPECT_NEAR(m.range, r, 1e-9);
    EXPECT_NEAR(m.travel_time, 2.0 * r / 1500.0, 1e-12);
    const std::int64_t ping = static_cast<std::int64_t>(i / 2) * 2'000'000'000;
    EXPECT_EQ(m.header.sim_time_ns, ping + window);
    EXPECT_EQ(s[i].release_ns, ping + window);
  }
}

// A transponder that does not reply gets no message, as from the modem.
TEST(LblDriver, NoMessageAtTheSurfaceOrOutOfRange) {
  Truth truth;
  truth.state.position = {0.0, 0.0, 0.3};  // above min_depth
  {
    LblDriver lbl(lbl_profile(), setup<devices::Lbl>());
    EXPECT_TRUE(run(lbl, truth, 0, 1000).empty());
  }
  LblProfile far = lbl_profile();
  far.beacons = {{3, {1500.0, 0.0, 5.0}}, {4, {0.0, 300.0, 5.0}}};
  LblDriver lbl(far, setup<devices::Lbl>());
  truth.state.position = {0.0, 0.0, 5.0};
  const OutgoingSample s = one(lbl, truth);
  EXPECT_EQ(s.as<lauv_msg_LblRange>().beacon_id, 4u);
  EXPECT_NEAR(s.as<lauv_msg_LblRange>().range, 300.0, 1e-9);
}

TEST(LblDriver, LostRepliesMakeNoMessage) {
  LblProfile p = lbl_profile();
  p.reply_loss = 1.0;
  LblDriver lbl(p, setup<devices::Lbl>());
  Truth truth;
  truth.state.position = {0.0, 0.0, 5.0};
  EXPECT_TRUE(run(lbl, truth, 0, 1000).empty());
}

// An outlier is longer than the true range, by at most outlier_max_m; with
// probability 0.3 about 30 % of the replies are.
TEST(LblDriver, OutliersAreLongerByUpToTheirMaximum) {
  LblProfile p = lbl_profile();
  p.timing.rate_hz = 1.0;
  p.max_range_m = 600.0;  // a 0.85 s window: within the 1 s period
  p.outlier_probability = 0.3;
  p.outlier_max_m = 40.0;
  LblDriver lbl(p, setup<devices::Lbl>());
  Truth truth;
  truth.state.position = {0.0, 0.0, 5.0};
  const auto s = run(lbl, truth, 0, 100 * 1000);  // 1000 pings, 2000 replies
  ASSERT_EQ(s.size(), 2000u);
  int outliers = 0;
  for (const OutgoingSample& x : s) {
    const lauv_msg_LblRange& m = x.as<lauv_msg_LblRange>();
    const double excess = m.range - (m.beacon_id == 7 ? 100.0 : 200.0);
    EXPECT_GE(excess, -1e-9);
    EXPECT_LE(excess, 40.0);
    outliers += excess > 1e-9 ? 1 : 0;
  }
  EXPECT_NEAR(outliers / 2000.0, 0.3, 5 * std::sqrt(0.3 * 0.7 / 2000.0));
}

// --- DVL and altimeter -------------------------------------------------------

TEST(DvlDriver, BottomLockOnlyWithinItsAltitudeRange) {
  DvlProfile p;
  p.timing = rate(5.0);
  p.min_altitude_m = 0.3;
  p.max_altitude_m = 110.0;
  DvlDriver dvl(p, setup<devices::Dvl>());
  Truth truth(40.0);
  truth.state.nu << 1.4, 0.1, -0.05, 0, 0, 0.1;
  struct Case {
    double depth;
    bool lock;
  };
  std::int64_t tick = 0;
  for (const Case& c : {Case{20.0, true}, Case{39.8, false}, Case{39.6, true}, Case{0.1, true}}) {
    truth.state.position.z() = c.depth;
    const lauv_msg_Dvl m = one(dvl, truth, tick).as<lauv_msg_Dvl>();
    tick += 20;
    EXPECT_EQ(m.bottom_lock, c.lock) << c.depth;
    if (c.lock) {
      EXPECT_NEAR(m.altitude, 40.0 - c.depth, 1e-12);
      EXPECT_EQ(m.velocity[0], 1.4);
      EXPECT_EQ(m.velocity[1], 0.1);
      EXPECT_EQ(m.velocity[2], -0.05);
    } else {
      EXPECT_EQ(m.altitude, 0.0);
      EXPECT_EQ(m.velocity[0], 0.0);
    }
  }
  Truth deep(200.0);
  deep.state.position.z() = 89.0;  // 111 m above the seabed
  EXPECT_FALSE(one(dvl, deep, tick).as<lauv_msg_Dvl>().bottom_lock);
  Truth open_water;  // no seabed
  EXPECT_FALSE(one(dvl, open_water, tick + 20).as<lauv_msg_Dvl>().bottom_lock);
}

TEST(AltimeterDriver, ValidWithinItsBeamRange) {
  AltimeterProfile p;
  p.timing = rate(10.0);
  p.min_range_m = 0.3;
  p.max_range_m = 50.0;
  AltimeterDriver alt(p, setup<devices::Altimeter>());
  Truth truth(40.0);
  truth.state.position.z() = 10.0;
  lauv_msg_Altimeter m = one(alt, truth, 0).as<lauv_msg_Altimeter>();
  EXPECT_TRUE(m.valid);
  EXPECT_NEAR(m.altitude, 30.0, 1e-12);
  // Pitched 60°: the beam meets the seabed at 30 / cos 60° = 60 m > 50 m.
  truth.set_euler(0.0, 60 * kDeg, 0.0);
  EXPECT_FALSE(one(alt, truth, 10).as<lauv_msg_Altimeter>().valid);
  // 45°: 42.4 m, in range; the vertical altitude is reported.
  truth.set_euler(0.0, 45 * kDeg, 0.0);
  m = one(alt, truth, 20).as<lauv_msg_Altimeter>();
  EXPECT_TRUE(m.valid);
  EXPECT_NEAR(m.altitude, 30.0, 1e-12);
  truth.set_euler(0.0, 0.0, 0.0);
  truth.state.position.z() = 39.8;  // 0.2 m: too close
  EXPECT_FALSE(one(alt, truth, 30).as<lauv_msg_Altimeter>().valid);
  Truth open_water;
  EXPECT_FALSE(one(alt, open_water, 40).as<lauv_msg_Altimeter>().valid);
}

// Level over a flat seabed each Janus beam ranges h / cos 30°; over a seabed
// rising 1 in 10 ahead the forward beams are shorter, and the reported
// altitude is the mean of the beams' vertical parts.
TEST(DvlDriver, AltitudeFromItsFourBeams) {
  DvlProfile p;
  p.timing = rate(5.0);
  DvlDriver dvl(p, setup<devices::Dvl>());
  Truth flat(40.0);
  flat.state.position.z() = 20.0;
  const lauv_msg_Dvl m = one(dvl, flat).as<lauv_msg_Dvl>();
  ASSERT_TRUE(m.bottom_lock);
  const double c30 = std::cos(30 * kDeg), s30 = std::sin(30 * kDeg);
  for (double r : m.beam_range)
    EXPECT_NEAR(r, 20.0 / c30, 1e-9);
  EXPECT_NEAR(m.altitude, 20.0, 1e-9);

  Truth slope(40.0);
  model::EnvironmentParams e = slope.environment.params();
  e.seabed_slope = {-0.1, 0.0};  // shallower northwards
  slope.environment = model::Environment(e, 0);
  slope.state.position.z() = 20.0;
  const lauv_msg_Dvl s = one(dvl, slope, 20).as<lauv_msg_Dvl>();
  ASSERT_TRUE(s.bottom_lock);
  // A beam with horizontal part (a, b) per metre meets z = 40 − 0.1 x:
  // 20 + t c30 = 40 − 0.1 t a  →  t = 20 / (c30 + 0.1 a).
  const double k = s30 / std::sqrt(2.0);
  const double fore = 20.0 / (c30 + 0.1 * k), aft = 20.0 / (c30 - 0.1 * k);
  EXPECT_NEAR(s.beam_range[0], fore, 1e-9);  // 45°: ahead, starboard
  EXPECT_NEAR(s.beam_range[1], aft, 1e-9);   // 135°: astern
  EXPECT_NEAR(s.beam_range[2], aft, 1e-9);
  EXPECT_NEAR(s.beam_range[3], fore, 1e-9);
  EXPECT_NEAR(s.altitude, c30 * (fore + aft) / 2.0, 1e-9);
  EXPECT_GT(s.altitude, 20.0 + 1e-3);  // the beams' mean reads high over a slope (1/x is convex)
}

// Two beams lost (a wall of the window) is no lock: three are needed.
TEST(DvlDriver, TwoBeamsAreNotEnoughForLock) {
  DvlProfile p;
  p.timing = rate(5.0);
  p.max_altitude_m = 20.0;
  DvlDriver dvl(p, setup<devices::Dvl>());
  Truth truth(40.0);
  truth.state.position.z() = 20.5;  // 19.5 m: every beam in the window
  EXPECT_TRUE(one(dvl, truth).as<lauv_msg_Dvl>().bottom_lock);
  // Rolled 10° (starboard down): the port beams (225°, 315°) tilt outwards
  // and see farther than 20 m vertically; the starboard ones return: two.
  truth.set_euler(10 * kDeg, 0.0, 0.0);
  const lauv_msg_Dvl m = one(dvl, truth, 20).as<lauv_msg_Dvl>();
  EXPECT_FALSE(m.bottom_lock);
  EXPECT_EQ(m.altitude, 0.0);
  int returns = 0;
  for (double r : m.beam_range)
    returns += r > 0.0 ? 1 : 0;
  EXPECT_EQ(returns, 2);
}

EchoSounderProfile echo_profile() {
  EchoSounderProfile p;
  p.timing = rate(5.0);
  p.beam_width_deg = 0.0;  // one ray: exact ranges
  p.min_range_m = 0.15;
  p.max_range_m = 30.0;
  p.min_depth_m = 0.2;
  return p;
}

// Ahead, level: an obstacle on the beam gives its near side's distance;
// nothing within the range setting reads the range setting, valid.
TEST(EchoSounderDriver, RangeToAnObstacleAheadAndItsRangeSettingWithNothing) {
  EchoSounderDriver echo(echo_profile(), setup<devices::EchoSounder>());
  Truth truth(100.0);
  truth.state.position = {0.0, 0.0, 5.0};
  lauv_msg_EchoSounder m = one(echo, truth).as<lauv_msg_EchoSounder>();
  EXPECT_TRUE(m.valid);
  EXPECT_EQ(m.range, 30.0);  // open water ahead

  model::EnvironmentParams e = truth.environment.params();
  e.obstacles = {{{22.0, 0.0, 5.0}, 2.0}};
  truth.environment = model::Environment(e, 0);
  m = one(echo, truth, 20).as<lauv_msg_EchoSounder>();
  EXPECT_TRUE(m.valid);
  EXPECT_NEAR(m.range, 20.0, 1e-12);
  // Turned 90° to starboard it no longer looks at it.
  truth.set_euler(0.0, 0.0, 90 * kDeg);
  EXPECT_EQ(one(echo, truth, 40).as<lauv_msg_EchoSounder>().range, 30.0);
}

// Looking ahead over a seabed that rises 1 in 5 from 25 m, at 5 m deep: the
// beam meets it where 25 − 0.2 x = 5, 100 m ahead: beyond the 30 m setting.
// Pitched down 30° the beam meets it at t with 5 + t/2 = 25 − 0.2 t cos 30°.
TEST(EchoSounderDriver, RangeToASlopingSeabedAlongTheBeam) {
  EchoSounderDriver echo(echo_profile(), setup<devices::EchoSounder>());
  Truth truth(25.0);
  model::EnvironmentParams e = truth.environment.params();
  e.seabed_slope = {-0.2, 0.0};
  truth.environment = model::Environment(e, 0);
  truth.state.position = {0.0, 0.0, 5.0};
  EXPECT_EQ(one(echo, truth).as<lauv_msg_EchoSounder>().range, 30.0);
  truth.set_euler(0.0, -30 * kDeg, 0.0);
  const double t = 20.0 / (0.5 + 0.2 * std::cos(30 * kDeg));
  EXPECT_NEAR(one(echo, truth, 20).as<lauv_msg_EchoSounder>().range, t, 1e-9);
}

// The beam's orientation (DUNE's "Sonar orientation"): pitch −90° looks down.
// Its cone sees what the axis misses: a small obstacle 3° off the axis of a
// 10° beam, at any bearing around it; 7° off it is outside the cone.
TEST(EchoSounderDriver, OrientationAndBeamWidth) {
  EchoSounderProfile p = echo_profile();
  p.orientation_deg = {0.0, -90.0, 0.0};
  EchoSounderDriver down(p, setup<devices::EchoSounder>());
  Truth truth(18.0);
  truth.state.position = {0.0, 0.0, 5.0};
  EXPECT_NEAR(one(down, truth).as<lauv_msg_EchoSounder>().range, 13.0, 1e-9);

  EchoSounderProfile wide = echo_profile();
  wide.beam_width_deg = 10.0;
  EchoSounderDriver cone(wide, setup<devices::EchoSounder>());
  Truth ahead(100.0);
  model::EnvironmentParams e = ahead.environment.params();
  ahead.state.position = {0.0, 0.0, 5.0};
  std::int64_t tick = 0;
  for (double bearing : {0.0, 35.0, 90.0, 160.0, 250.0}) {
    // A 0.3 m sphere 20 m away, 3° off the axis, towards `bearing` about it.
    const double off = 3 * kDeg, b = bearing * kDeg;
    const model::Vector3 dir(std::cos(off), std::sin(off) * std::cos(b),
                             std::sin(off) * std::sin(b));
    e.obstacles = {{model::Vector3(0.0, 0.0, 5.0) + 20.0 * dir, 0.3}};
    ahead.environment = model::Environment(e, 0);
    EXPECT_NEAR(one(cone, ahead, tick).as<lauv_msg_EchoSounder>().range, 19.7, 1e-9) << bearing;
    tick += 20;
  }
  e.obstacles = {{{20.0 * std::cos(7 * kDeg), 20.0 * std::sin(7 * kDeg), 5.0}, 0.3}};
  ahead.environment = model::Environment(e, 0);
  EXPECT_EQ(one(cone, ahead, tick).as<lauv_msg_EchoSounder>().range, 30.0);  // outside the cone
  EXPECT_EQ(one(down, ahead, 20).as<lauv_msg_EchoSounder>().range, 30.0);    // 95 m below: none
}

TEST(EchoSounderDriver, NothingAtTheSurfaceAndTooNearIsNoEcho) {
  EchoSounderDriver echo(echo_profile(), setup<devices::EchoSounder>());
  Truth truth(100.0);
  truth.state.position = {0.0, 0.0, 0.1};  // transducer above min_depth
  VectorSink sink;
  echo.sample(truth.at(0), sink);
  EXPECT_TRUE(sink.samples.empty());
  model::EnvironmentParams e = truth.environment.params();
  e.obstacles = {{{1.1, 0.0, 5.0}, 1.0}};  // 0.1 m ahead: nearer than min_range
  truth.environment = model::Environment(e, 0);
  truth.state.position = {0.0, 0.0, 5.0};
  EXPECT_EQ(one(echo, truth, 20).as<lauv_msg_EchoSounder>().range, 30.0);
}

}  // namespace
}  // namespace lauv::drivers

// --- CTD ---------------------------------------------------------------------

namespace lauv::drivers {
namespace {

// A truth whose water column goes from 20 °C, 34 at 0 m to 10 °C, 36 at 10 m.
Truth column_truth(double depth) {
  Truth truth;
  model::EnvironmentParams e;
  e.water_column.points = {{0.0, 20.0, 34.0}, {10.0, 10.0, 36.0}};
  truth.environment = model::Environment(e, 0);
  truth.state.position.z() = depth;
  return truth;
}

// With noise off the CTD reads the column at its depth: the temperature
// exactly, the salinity through PSS-78 and back, the hydrostatic pressure.
TEST(CtdDriver, MeasuresTheWaterColumnAtItsDepth) {
  CtdProfile p;
  p.timing = rate(5.0);
  CtdDriver ctd(p, setup<devices::Ctd>());
  const lauv_msg_Ctd m = one(ctd, column_truth(4.0)).as<lauv_msg_Ctd>();
  EXPECT_DOUBLE_EQ(m.temperature, 16.0);
  EXPECT_NEAR(m.salinity, 34.8, 1e-9);
  EXPECT_NEAR(m.pressure, 101325.0 + kRho * kG * 4.0, 1e-9);
  EXPECT_NEAR(m.conductivity, model::seawater::conductivity(34.8, 16.0, kRho * kG * 4.0 * 1e-4),
              1e-12);
  EXPECT_NEAR(m.sound_speed, model::seawater::sound_speed(16.0, 34.8, 4.0), 1e-9);
  EXPECT_EQ(ctd.topic(), "ctd");
  EXPECT_EQ(ctd.stream(), stream_id<lauv_msg_Ctd>);
}

TEST(CtdDriver, AboveTheWaterThereIsNoConductivity) {
  CtdProfile p;
  p.timing = rate(5.0);
  CtdDriver ctd(p, setup<devices::Ctd>());
  const lauv_msg_Ctd m = one(ctd, column_truth(-0.3)).as<lauv_msg_Ctd>();
  EXPECT_EQ(m.conductivity, 0.0);
  EXPECT_NEAR(m.pressure, 101325.0, 1e-9);
  EXPECT_LT(m.salinity, 0.1);
}

// The driver derives the salinity from the measured conductivity, so a
// conductivity bias shows in the salinity (here +0.01 S/m: about +0.1).
TEST(CtdDriver, SalinityIsDerivedFromTheMeasuredConductivity) {
  CtdProfile p;
  p.timing = rate(5.0);
  p.conductivity.bias = 0.01;
  CtdDriver ctd(p, setup<devices::Ctd>());
  const lauv_msg_Ctd m = one(ctd, column_truth(4.0)).as<lauv_msg_Ctd>();
  const double p_dbar = kRho * kG * 4.0 * 1e-4;
  EXPECT_NEAR(m.salinity, model::seawater::salinity(m.conductivity, 16.0, p_dbar), 1e-12);
  EXPECT_GT(m.salinity - 34.8, 0.05);
  EXPECT_LT(m.salinity - 34.8, 0.2);
}

}  // namespace
}  // namespace lauv::drivers
