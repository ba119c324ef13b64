// Fault injection at the drivers' level (vehicle_faults.hpp): what each
// sensor fault does to a sample, what each actuator fault leaves the
// actuators, and when faults start and end. Synthetic samples, no world.
#include "lauv/drivers/vehicle_faults.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lauv/drivers/device_catalogue.hpp"
#include "lauv/drivers/fault_targets.hpp"
#include "sensor_test_support.hpp"

namespace lauv::drivers {
namespace {

constexpr std::int64_t kMs = 1'000'000;

using testing::VectorSink;

FaultSpec sensor_fault(FaultKind kind, StreamId stream, std::int64_t start_ms,
                       std::int64_t end_ms) {
  FaultSpec f;
  f.kind = kind;
  f.stream = stream;
  f.start_ns = start_ms * kMs;
  f.end_ns = end_ms < 0 ? -1 : end_ms * kMs;
  return f;
}

OutgoingSample depth_sample(std::int64_t t_ns, double depth) {
  OutgoingSample s;
  s.stream = stream_id<lauv_msg_DepthSensor>;
  s.release_ns = t_ns;
  auto& m = s.as<lauv_msg_DepthSensor>();
  fill_header(m.header, "lauv_1", t_ns);
  m.depth = depth;
  m.pressure = 101325.0 + 1025.0 * 9.81 * depth;
  return s;
}

OutgoingSample imu_sample(std::int64_t t_ns) {
  OutgoingSample s;
  s.stream = stream_id<lauv_msg_Imu>;
  s.release_ns = t_ns;
  auto& m = s.as<lauv_msg_Imu>();
  fill_header(m.header, "lauv_1", t_ns);
  for (int i = 0; i < 3; ++i) {
    m.angular_velocity[i] = 0.01 * (i + 1);
    m.attitude[i] = 0.1 * (i + 1);
  }
  m.heading = 1.0;
  return s;
}

// Runs `faults` over a depth sensor sampled every 100 ms from 0 to 2 s, the
// depth rising 1 m per sample; returns what comes out (dropped ones absent).
std::vector<OutgoingSample> run_depth(const std::vector<FaultSpec>& faults,
                                      VectorSink* events = nullptr) {
  VehicleFaults vf(faults, 0, "lauv_1", 42);
  VectorSink discard;
  std::vector<OutgoingSample> out;
  model::ActuatorState cruising;  // what a sensor fault must not report as its value
  cruising.rpm = 1500;
  cruising.fin_angle = {0.1, 0.1, 0.1, 0.1};
  for (int k = 0; k <= 20; ++k) {
    const std::int64_t t = k * 100 * kMs;
    vf.advance(t, cruising, events ? *events : discard);
    OutgoingSample s = depth_sample(t, k);
    if (vf.apply(s))
      out.push_back(s);
  }
  return out;
}

double depth_of(const OutgoingSample& s) {
  return s.as<lauv_msg_DepthSensor>().depth;
}
std::int64_t time_of(const OutgoingSample& s) {
  return s.header().sim_time_ns;
}

TEST(SensorFaults, StuckRepeatsTheLastSampleBeforeItThenEnds) {
  const auto out =
      run_depth({sensor_fault(lauv_msg_FAULT_STUCK, stream_id<lauv_msg_DepthSensor>, 500, 1000)});
  ASSERT_EQ(out.size(), 21u);
  for (const OutgoingSample& s : out) {
    const std::int64_t t = time_of(s);
    if (t >= 500 * kMs && t < 1000 * kMs) {
      EXPECT_EQ(depth_of(s), 4.0) << "at " << t;  // the sample of 400 ms
      EXPECT_EQ(s.as<lauv_msg_DepthSensor>().pressure, out[4].as<lauv_msg_DepthSensor>().pressure);
    } else {
      EXPECT_EQ(depth_of(s), static_cast<double>(t / (100 * kMs))) << "at " << t;
    }
  }
  // The header stays the driver's own: stamped when published.
  EXPECT_EQ(time_of(out[7]), 700 * kMs);
}

TEST(SensorFaults, DropoutPublishesNothingForItsDuration) {
  const auto out =
      run_depth({sensor_fault(lauv_msg_FAULT_DROPOUT, stream_id<lauv_msg_DepthSensor>, 500, 1000)});
  ASSERT_EQ(out.size(), 16u);  // 500, 600, ..., 900 ms lost
  for (const OutgoingSample& s : out)
    EXPECT_TRUE(time_of(s) < 500 * kMs || time_of(s) >= 1000 * kMs) << time_of(s);
}

TEST(SensorFaults, BiasAndDriftAddToTheirFieldOnly) {
  FaultSpec bias = sensor_fault(lauv_msg_FAULT_BIAS, stream_id<lauv_msg_DepthSensor>, 500, -1);
  bias.field = fault_targets(bias.stream).field_index("depth");
  bias.has_value = true;
  bias.value = 0.25;
  FaultSpec drift = sensor_fault(lauv_msg_FAULT_DRIFT, stream_id<lauv_msg_DepthSensor>, 1000, -1);
  drift.field = fault_targets(drift.stream).field_index("depth");
  drift.has_value = true;
  drift.value = 2.0;  // m/s
  const auto out = run_depth({bias, drift});
  ASSERT_EQ(out.size(), 21u);
  EXPECT_EQ(depth_of(out[4]), 4.0);
  EXPECT_EQ(depth_of(out[5]), 5.25);
  EXPECT_EQ(depth_of(out[10]), 10.25);                       // drift 0 at its start
  EXPECT_NEAR(depth_of(out[15]), 15.0 + 0.25 + 1.0, 1e-12);  // 0.5 s × 2 m/s
  EXPECT_EQ(out[15].as<lauv_msg_DepthSensor>().pressure, 101325.0 + 1025.0 * 9.81 * 15)
      << "the pressure is another field";
}

TEST(SensorFaults, BiasOnOneElementOfAnArrayField) {
  FaultSpec f = sensor_fault(lauv_msg_FAULT_BIAS, stream_id<lauv_msg_Imu>, 0, -1);
  f.field = fault_targets(f.stream).field_index("attitude");
  f.element = 2;
  f.has_value = true;
  f.value = 0.5;
  VehicleFaults vf({f}, 0, "lauv_1", 1);
  VectorSink events;
  vf.advance(0, {}, events);
  OutgoingSample s = imu_sample(0);
  ASSERT_TRUE(vf.apply(s));
  const auto& m = s.as<lauv_msg_Imu>();
  EXPECT_EQ(m.attitude[0], 0.1);
  EXPECT_EQ(m.attitude[1], 0.2);
  EXPECT_DOUBLE_EQ(m.attitude[2], 0.8);
  EXPECT_EQ(m.heading, 1.0);
}

TEST(SensorFaults, NoiseIsDrawnFromItsOwnStreamAndRepeatsWithTheSeed) {
  FaultSpec f = sensor_fault(lauv_msg_FAULT_NOISE, stream_id<lauv_msg_DepthSensor>, 0, -1);
  f.field = 0;
  f.has_value = true;
  f.value = 0.5;
  const auto a = run_depth({f});
  const auto b = run_depth({f});
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(depth_of(a[i]), depth_of(b[i]));
    const double e = depth_of(a[i]) - static_cast<double>(i);
    EXPECT_NE(e, 0.0);
    EXPECT_LT(std::abs(e), 5 * 0.5);
    sum_sq += e * e;
  }
  EXPECT_GT(std::sqrt(sum_sq / static_cast<double>(a.size())), 0.2);
}

TEST(SensorFaults, SpikesAreRareOutliersOfTheirMagnitude) {
  FaultSpec f = sensor_fault(lauv_msg_FAULT_SPIKES, stream_id<lauv_msg_DepthSensor>, 0, -1);
  f.field = 0;
  f.has_value = true;
  f.value = 3.0;
  f.rate = 2.0;  // per second: about one in five samples at 10 Hz
  VehicleFaults vf({f}, 0, "lauv_1", 9);
  VectorSink events;
  int spikes = 0, samples = 0;
  for (int k = 0; k < 10'000; ++k) {
    const std::int64_t t = k * 100 * kMs;
    vf.advance(t, {}, events);
    OutgoingSample s = depth_sample(t, 1.0);
    ASSERT_TRUE(vf.apply(s));
    const double e = depth_of(s) - 1.0;
    ASSERT_TRUE(e == 0.0 || std::abs(e) == 3.0) << e;
    spikes += e != 0.0;
    ++samples;
  }
  // p = 1 − e^(−0.2) = 0.181 per sample (the first sample has no interval).
  EXPECT_NEAR(static_cast<double>(spikes) / samples, 0.181, 0.02);
}

TEST(SensorFaults, DelayAddsToTheReleaseTimeOnly) {
  FaultSpec f = sensor_fault(lauv_msg_FAULT_DELAY, stream_id<lauv_msg_DepthSensor>, 0, -1);
  f.has_value = true;
  f.value = 0.75;
  VehicleFaults vf({f}, 0, "lauv_1", 1);
  VectorSink events;
  vf.advance(100 * kMs, {}, events);
  OutgoingSample s = depth_sample(100 * kMs, 2.0);
  s.release_ns = 130 * kMs;  // the device's own latency
  ASSERT_TRUE(vf.apply(s));
  EXPECT_EQ(s.release_ns, 880 * kMs);
  EXPECT_EQ(time_of(s), 100 * kMs);
  EXPECT_EQ(depth_of(s), 2.0);
}

TEST(SensorFaults, InvalidClearsTheFlagAndNoFixIsWhatTheReceiverSaysWithoutFix) {
  OutgoingSample gps;
  gps.stream = stream_id<lauv_msg_Gps>;
  auto& g = gps.as<lauv_msg_Gps>();
  fill_header(g.header, "lauv_1", 0);
  g.valid = true;
  g.satellites = 9;
  g.hdop = 0.9;
  g.latitude = 41.18;
  OutgoingSample invalid = gps;
  VehicleFaults a({sensor_fault(lauv_msg_FAULT_INVALID, gps.stream, 0, -1)}, 0, "lauv_1", 1);
  VehicleFaults b({sensor_fault(lauv_msg_FAULT_NO_FIX, gps.stream, 0, -1)}, 0, "lauv_1", 1);
  VectorSink events;
  a.advance(0, {}, events);
  b.advance(0, {}, events);
  ASSERT_TRUE(a.apply(invalid));
  EXPECT_FALSE(invalid.as<lauv_msg_Gps>().valid);
  EXPECT_EQ(invalid.as<lauv_msg_Gps>().latitude, 41.18);
  ASSERT_TRUE(b.apply(gps));
  EXPECT_FALSE(g.valid);
  EXPECT_EQ(g.satellites, 0u);
  EXPECT_EQ(g.hdop, 99.99);
  EXPECT_EQ(g.latitude, 0.0);
  EXPECT_STREQ(g.header.vehicle, "lauv_1");
}

TEST(SensorFaults, AFaultOnOneDeviceLeavesTheOthersAlone) {
  VehicleFaults vf({sensor_fault(lauv_msg_FAULT_DROPOUT, stream_id<lauv_msg_DepthSensor>, 0, -1)},
                   0, "lauv_1", 1);
  VectorSink events;
  vf.advance(0, {}, events);
  OutgoingSample imu = imu_sample(0);
  const OutgoingSample before = imu;
  ASSERT_TRUE(vf.apply(imu));
  EXPECT_EQ(std::memcmp(imu.payload, before.payload, kMaxMessageBytes), 0);
}

TEST(FaultEvents, EachFaultIsAnnouncedAtItsStartAndItsEnd) {
  FaultSpec f = sensor_fault(lauv_msg_FAULT_STUCK, stream_id<lauv_msg_DepthSensor>, 500, 1000);
  f.id = 3;
  VectorSink events;
  run_depth({f}, &events);
  ASSERT_EQ(events.samples.size(), 2u);
  for (const OutgoingSample& s : events.samples)
    ASSERT_EQ(s.stream, stream_id<lauv_msg_FaultState>);
  const auto& start = events.samples[0].as<lauv_msg_FaultState>();
  const auto& end = events.samples[1].as<lauv_msg_FaultState>();
  EXPECT_TRUE(start.active);
  EXPECT_EQ(start.header.sim_time_ns, 500 * kMs);
  EXPECT_EQ(start.id, 3u);
  EXPECT_EQ(start.kind, lauv_msg_FAULT_STUCK);
  EXPECT_STREQ(start.target, "depth");
  EXPECT_EQ(start.end_ns, 1000 * kMs);
  EXPECT_EQ(start.value, 0.0) << "stuck has no parameter";
  EXPECT_FALSE(end.active);
  EXPECT_EQ(end.header.sim_time_ns, 1000 * kMs);
}

FaultSpec actuator_fault(FaultKind kind, int fin, double value, bool has_value = true) {
  FaultSpec f;
  f.kind = kind;
  f.fin = fin;
  f.value = value;
  f.has_value = has_value;
  f.start_ns = 100 * kMs;
  f.end_ns = 200 * kMs;
  return f;
}

TEST(ActuatorFaults, EachKindLowersWhatTheActuatorsCanDoWhileActive) {
  model::ActuatorState state;
  state.rpm = 1500;
  state.fin_angle = {0.01, 0.02, 0.03, 0.04};
  VehicleFaults vf({actuator_fault(lauv_msg_FAULT_FIN_STUCK, 1, 0, false),
                    actuator_fault(lauv_msg_FAULT_FIN_RANGE, 3, 0.05),
                    actuator_fault(lauv_msg_FAULT_FIN_SLOW, 0, 0.1),
                    actuator_fault(lauv_msg_FAULT_THRUSTER_EFFICIENCY, -1, 0.4),
                    actuator_fault(lauv_msg_FAULT_THRUSTER_STUCK, -1, 0, false)},
                   0, "lauv_1", 1);
  VectorSink events;
  vf.advance(0, state, events);
  EXPECT_FALSE(vf.health().fins[1].jammed);
  EXPECT_EQ(vf.health().thruster.efficiency, 1.0);
  vf.advance(100 * kMs, state, events);
  const model::ActuatorHealth& h = vf.health();
  EXPECT_TRUE(h.fins[1].jammed);
  EXPECT_EQ(h.fins[1].jam_angle, 0.02) << "stuck where it was at the start";
  EXPECT_EQ(h.fins[3].max_angle, 0.05);
  EXPECT_EQ(h.fins[0].max_rate, 0.1);
  EXPECT_FALSE(h.fins[2].jammed);
  EXPECT_EQ(h.thruster.efficiency, 0.4);
  EXPECT_TRUE(h.thruster.stuck);
  EXPECT_EQ(h.thruster.stuck_rpm, 1500);
  EXPECT_EQ(vf.active_count(), 5);
  vf.advance(200 * kMs, state, events);
  EXPECT_FALSE(vf.health().fins[1].jammed);
  EXPECT_FALSE(vf.health().thruster.stuck);
  EXPECT_EQ(vf.health().fins[3].max_angle, std::numeric_limits<double>::infinity());
  EXPECT_EQ(vf.active_count(), 0);
  EXPECT_EQ(events.samples.size(), 10u);
}

TEST(ActuatorFaults, ALeaksWaterStaysInAfterTheLeakStops) {
  FaultSpec leak = actuator_fault(lauv_msg_FAULT_LEAK, -1, 0.5);  // N/s, 100..200 ms
  VehicleFaults vf({leak}, 0, "lauv_1", 1);
  VectorSink events;
  vf.advance(100 * kMs, {}, events);
  EXPECT_EQ(vf.buoyancy_loss(), 0.0);
  vf.advance(150 * kMs, {}, events);
  EXPECT_DOUBLE_EQ(vf.buoyancy_loss(), 0.025);
  vf.advance(300 * kMs, {}, events);
  EXPECT_DOUBLE_EQ(vf.buoyancy_loss(), 0.05);
}

TEST(FaultProblems, WhatAVehicleCannotHaveIsRefusedWithItsReason) {
  model::VehicleParams p;
  p.fins.max_angle = 0.4;
  p.fins.max_rate = 1.0;
  p.thruster.max_rpm = 2000;
  p.mass.buoyancy = 180;
  FaultSpec invalid = sensor_fault(lauv_msg_FAULT_INVALID, stream_id<lauv_msg_Imu>, 0, -1);
  EXPECT_NE(fault_problem(invalid, p).find("no validity flag"), std::string::npos);
  FaultSpec no_fix = sensor_fault(lauv_msg_FAULT_NO_FIX, stream_id<lauv_msg_DepthSensor>, 0, -1);
  EXPECT_NE(fault_problem(no_fix, p).find("no fix"), std::string::npos);
  no_fix.stream = stream_id<lauv_msg_Dvl>;
  EXPECT_EQ(fault_problem(no_fix, p), "");
  FaultSpec fin = actuator_fault(lauv_msg_FAULT_FIN_STUCK, 1, 0.5);
  EXPECT_NE(fault_problem(fin, p).find("servo limit"), std::string::npos);
  fin.fin = -1;
  EXPECT_NE(fault_problem(fin, p).find("needs a fin"), std::string::npos);
  FaultSpec eff = actuator_fault(lauv_msg_FAULT_THRUSTER_EFFICIENCY, -1, 1.5);
  EXPECT_NE(fault_problem(eff, p).find("efficiency"), std::string::npos);
  FaultSpec backwards = actuator_fault(lauv_msg_FAULT_THRUSTER_LOST, -1, 0, false);
  backwards.end_ns = backwards.start_ns;
  EXPECT_NE(fault_problem(backwards, p).find("end after"), std::string::npos);
  FaultSpec element = sensor_fault(lauv_msg_FAULT_BIAS, stream_id<lauv_msg_Imu>, 0, -1);
  element.field = fault_targets(element.stream).field_index("heading");
  element.element = 1;
  element.has_value = true;
  EXPECT_NE(fault_problem(element, p).find("element"), std::string::npos);
}

}  // namespace
}  // namespace lauv::drivers
