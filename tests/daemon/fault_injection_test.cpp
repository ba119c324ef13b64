// Fault injection through the daemon's step (scenario → Simulation): each
// fault's effect on the stream it faults, that it ends when it should, that
// the ground truth is never faulted, and the scenario file's checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "config_text.hpp"
#include "lauv/daemon/fault_request.hpp"
#include "lauv/daemon/simulation.hpp"
#include "lauv/drivers/device_catalogue.hpp"
#include "lauv/model/yaml_reader.hpp"
#include "test_dir.hpp"

namespace lauv::daemon {
namespace {

using namespace test_support;
using drivers::OutgoingSample;
using drivers::stream_id;

constexpr std::int64_t kMs = 1'000'000;

struct Capture : drivers::SampleSink {
  std::vector<OutgoingSample> samples;
  bool push(const OutgoingSample& s) noexcept override {
    samples.push_back(s);
    return true;
  }
  template <class M>
  std::vector<OutgoingSample> of() const {
    std::vector<OutgoingSample> out;
    for (const OutgoingSample& s : samples)
      if (s.stream == stream_id<M>)
        out.push_back(s);
    return out;
  }
};

std::int64_t time_of(const OutgoingSample& s) {
  return s.header().sim_time_ns;
}
bool within(const OutgoingSample& s, std::int64_t from_ms, std::int64_t to_ms) {
  return time_of(s) >= from_ms * kMs && time_of(s) < to_ms * kMs;
}

class FaultInjection : public ::testing::Test {
 protected:
  void SetUp() override {
    config_ = parse_daemon_config(set_key(default_config_text(), "mode:", "fast"), "config.yaml",
                                  LAUV_SOURCE_DIR "/config");
  }
  // Runs `scenario` for `ticks` and keeps every sample.
  Capture run(const std::string& scenario, std::int64_t ticks) {
    scenario_ = Scenario::parse(scenario, "scenario.yaml", config_.vehicles);
    Simulation sim(config_, scenario_);
    Capture c;
    while (sim.tick() < ticks)
      sim.step({}, &c);
    hash_ = sim.state_hash().value();
    return c;
  }

  DaemonConfig config_;
  Scenario scenario_;
  std::uint64_t hash_ = 0;
};

const char* const kDive =
    "commands:\n"
    "  - {t: 0.0, vehicle: lauv_1, thruster: 0.77}\n"
    "  - {t: 0.0, vehicle: lauv_1, fins_deg: [0, 8, 0, 8]}\n"
    "  - {t: 2.0, vehicle: lauv_1, fins_deg: [0, -8, 0, -8]}\n";

TEST_F(FaultInjection, StuckDepthRepeatsOneValueWhileTheVehicleDivesThenFollowsAgain) {
  const Capture c = run(std::string(kDive) +
                            "faults:\n"
                            "  - {t: 1.0, duration: 1.5, vehicle: lauv_1, kind: stuck, "
                            "device: depth}\n",
                        400);
  std::vector<double> before, during, after;
  for (const OutgoingSample& s : c.of<lauv_msg_DepthSensor>()) {
    const double d = s.as<lauv_msg_DepthSensor>().depth;
    (within(s, 0, 1000) ? before : within(s, 1000, 2500) ? during : after).push_back(d);
  }
  ASSERT_GT(during.size(), 10u);
  for (double d : during)
    EXPECT_EQ(d, before.back()) << "stuck: the last value before the fault, every time";
  ASSERT_GT(after.size(), 10u);
  EXPECT_NE(after.front(), before.back()) << "it ends at 2.5 s";
  EXPECT_NE(after.front(), after.back()) << "and the depth moves again";
}

TEST_F(FaultInjection, DropoutLeavesAGapInItsStreamOnly) {
  const Capture c = run(std::string(kDive) +
                            "faults:\n"
                            "  - {t: 1.0, duration: 1.0, vehicle: lauv_1, kind: dropout, "
                            "device: imu}\n",
                        300);
  int before = 0, during = 0, after = 0;
  for (const OutgoingSample& s : c.of<lauv_msg_Imu>())
    ++(within(s, 0, 1000) ? before : within(s, 1000, 2000) ? during : after);
  EXPECT_EQ(during, 0);
  EXPECT_GT(before, 10);
  EXPECT_GT(after, 10) << "it ends at 2 s";
  int depth_during = 0;
  for (const OutgoingSample& s : c.of<lauv_msg_DepthSensor>())
    depth_during += within(s, 1000, 2000);
  EXPECT_GE(depth_during, 10) << "the depth sensor (10 Hz) is not the IMU";
}

TEST_F(FaultInjection, AStuckFinHoldsItsAngleWhateverIsCommandedUntilItEnds) {
  const Capture c = run(std::string(kDive) +
                            "faults:\n"
                            "  - {t: 1.0, duration: 2.0, vehicle: lauv_1, kind: fin_stuck, "
                            "fin: 1, angle_deg: 3}\n",
                        400);
  const double three = 3.0 * M_PI / 180.0, eight = 8.0 * M_PI / 180.0;
  int held = 0;
  for (const OutgoingSample& s : c.of<lauv_msg_FinState>()) {
    const auto& m = s.as<lauv_msg_FinState>();
    if (within(s, 1100, 3000)) {  // 8° → 3° takes 15 ms at 333 °/s
      EXPECT_NEAR(m.angle[1], three, 1e-12)
          << "at " << time_of(s) << ", commanded " << m.command[1];
      EXPECT_NEAR(std::abs(m.command[1]), eight, 1e-12) << "commanded 8° and then −8°";
      ++held;
    }
    if (within(s, 3100, 4000)) {
      EXPECT_NEAR(m.angle[1], -eight, 1e-12) << "freed at 3 s, it follows again";
    }
    if (within(s, 2100, 3000)) {
      EXPECT_NEAR(m.angle[3], -eight, 1e-12) << "fin 3 is not stuck";
    }
  }
  EXPECT_GT(held, 15);
}

TEST_F(FaultInjection, ALostThrusterSpinsDownWhileStillCommanded) {
  const Capture c = run(std::string(kDive) +
                            "faults:\n"
                            "  - {t: 1.0, vehicle: lauv_1, kind: thruster_lost}\n",
                        300);
  const auto states = c.of<lauv_msg_ThrusterState>();
  ASSERT_FALSE(states.empty());
  const auto& last = states.back().as<lauv_msg_ThrusterState>();
  EXPECT_EQ(last.command, 0.77);
  EXPECT_LT(std::abs(last.rpm), 10.0);
  for (const OutgoingSample& s : states) {
    if (within(s, 500, 1000)) {
      EXPECT_GT(s.as<lauv_msg_ThrusterState>().rpm, 1000.0);
    }
  }
}

TEST_F(FaultInjection, EveryFaultIsPublishedAtItsStartAndItsEndTick) {
  const Capture c = run(kEveryFaultScenario, 200);
  std::map<std::uint32_t, std::vector<const lauv_msg_FaultState*>> by_id;
  const auto events = c.of<lauv_msg_FaultState>();
  for (const OutgoingSample& s : events)
    by_id[s.as<lauv_msg_FaultState>().id].push_back(&s.as<lauv_msg_FaultState>());
  ASSERT_EQ(by_id.size(), scenario_.faults().size()) << "one of each kind, each announced";
  for (const drivers::FaultSpec& f : scenario_.faults()) {
    const auto& e = by_id[f.id];
    ASSERT_GE(e.size(), 1u);
    EXPECT_TRUE(e[0]->active);
    EXPECT_EQ(e[0]->kind, f.kind);
    EXPECT_EQ(e[0]->header.sim_time_ns, f.start_ns) << "fault " << f.id;
    if (f.end_ns >= 0) {
      ASSERT_EQ(e.size(), 2u) << "fault " << f.id;
      EXPECT_FALSE(e[1]->active);
      EXPECT_EQ(e[1]->header.sim_time_ns, f.end_ns) << "fault " << f.id;
    } else {
      EXPECT_EQ(e.size(), 1u) << "fault " << f.id << " runs to the end";
    }
  }
}

TEST_F(FaultInjection, SensorFaultsNeverTouchTheGroundTruthNorThePhysics) {
  const std::string sensor_faults =
      std::string(kDive) +
      "faults:\n"
      "  - {t: 0.5, vehicle: lauv_1, kind: noise, device: depth, sigma: 1}\n"
      "  - {t: 0.5, vehicle: lauv_1, kind: stuck, device: imu}\n"
      "  - {t: 0.5, vehicle: lauv_1, kind: dropout, device: dvl}\n";
  const Capture faulted = run(sensor_faults, 200);
  const std::uint64_t faulted_hash = hash_;
  const Capture clean = run(kDive, 200);
  EXPECT_EQ(faulted_hash, hash_);
  const auto a = faulted.of<lauv_msg_GroundTruth>(), b = clean.of<lauv_msg_GroundTruth>();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(std::memcmp(a[i].payload, b[i].payload, drivers::kMaxMessageBytes), 0);
  // ...while the samples do differ.
  const auto da = faulted.of<lauv_msg_DepthSensor>(), db = clean.of<lauv_msg_DepthSensor>();
  ASSERT_EQ(da.size(), db.size());
  EXPECT_NE(da.back().as<lauv_msg_DepthSensor>().depth, db.back().as<lauv_msg_DepthSensor>().depth);
}

TEST_F(FaultInjection, ALeakSinksTheVehicleBelowWhereItWouldFloat) {
  // Stopped, the LAUV (B > W) floats up; 5 N/s for 4 s is 20 N of buoyancy
  // lost, more than its reserve, so it sinks instead.
  const std::string stop = "commands:\n  - {t: 0.0, vehicle: lauv_1, thruster: 0.0}\n";
  const auto depth_at_end = [](const Capture& c) {
    return c.of<lauv_msg_GroundTruth>().back().as<lauv_msg_GroundTruth>().position[2];
  };
  const double dry = depth_at_end(run(stop, 1000));
  const double wet = depth_at_end(
      run(stop + "faults:\n  - {t: 0.0, duration: 4, vehicle: lauv_1, kind: leak, leak_rate: 5}\n",
          1000));
  EXPECT_GT(wet, dry + 0.5) << "dry " << dry << " m, leaking " << wet << " m";
}

// What a scenario's faults are checked for, each error naming its key.
class FaultFile : public FaultInjection {
 protected:
  std::string error_of(const std::string& fault) {
    try {
      Scenario::parse("faults:\n  - " + fault + "\n", "scenario.yaml", config_.vehicles);
    } catch (const model::ConfigFileError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(FaultFile, EachMistakeIsRefusedAtItsKey) {
  struct Case {
    const char* fault;
    const char* key;
    const char* words;
  };
  const Case cases[] = {
      {"{t: 1, vehicle: lauv_1, kind: smoke}", "faults[0].kind", "smoke"},
      {"{t: 1, vehicle: lauv_9, kind: stuck, device: imu}", "faults[0].vehicle", "lauv_9"},
      {"{t: 1, vehicle: lauv_1, kind: stuck}", "faults[0].kind", "needs a device"},
      {"{t: 1, vehicle: lauv_1, kind: stuck, device: sonar}", "faults[0].device", "sonar"},
      {"{t: 1, vehicle: lauv_1, kind: bias, device: imu, field: yaw, bias: 1}", "faults[0].field",
       "heading"},
      {"{t: 1, vehicle: lauv_1, kind: bias, device: imu}", "faults[0].kind", "needs bias"},
      {"{t: 1, vehicle: lauv_1, kind: stuck, device: imu, bias: 1}", "faults[0].bias",
       "not a parameter of stuck"},
      {"{t: 1, vehicle: lauv_1, kind: dropout, device: imu, field: heading}", "faults[0].field",
       "whole sample"},
      {"{t: 1, vehicle: lauv_1, kind: invalid, device: depth}", "faults[0].kind",
       "no validity flag"},
      {"{t: 1, vehicle: lauv_1, kind: no_fix, device: imu}", "faults[0].kind", "no fix"},
      {"{t: 1, vehicle: lauv_1, kind: fin_stuck}", "faults[0].kind", "needs a fin"},
      {"{t: 1, vehicle: lauv_1, kind: fin_stuck, fin: 1, angle_deg: 40}", "faults[0].kind",
       "servo limit"},
      {"{t: 1, vehicle: lauv_1, kind: fin_stuck, fin: 4}", "faults[0].fin", "[-1, 3]"},
      {"{t: 1, vehicle: lauv_1, kind: leak, device: imu, leak_rate: 1}", "faults[0].device",
       "actuator fault"},
      {"{t: 1, vehicle: lauv_1, kind: thruster_efficiency, efficiency: 1.5}",
       "faults[0].efficiency", "[0, 1]"},
      {"{t: 1, duration: 0, vehicle: lauv_1, kind: thruster_lost}", "faults[0].duration", "(0, "},
      {"{t: 1, vehicle: lauv_1, kind: drift, device: dvl, field: velocity, element: 3, drift: 1}",
       "faults[0].kind", "element 3"},
  };
  for (const Case& c : cases) {
    const std::string e = error_of(c.fault);
    EXPECT_NE(e.find(c.key), std::string::npos) << c.fault << "\n -> " << e;
    EXPECT_NE(e.find(c.words), std::string::npos) << c.fault << "\n -> " << e;
  }
  EXPECT_EQ(error_of("{t: 1, vehicle: lauv_1, kind: bias, device: imu, bias: 1}"), "")
      << "the control case is accepted";
  EXPECT_EQ(error_of("{t: 1, vehicle: lauv_1, kind: bias, device: imu, element: -1, bias: 1}"), "")
      << "-1 (all elements) may be written: a negative whole number is read as itself";
}

TEST_F(FaultFile, AFaultOverBeforeTheNextTickIsRefusedWhenTheWorldIsBuilt) {
  scenario_ = Scenario::parse(
      "faults:\n  - {t: 1.001, duration: 0.005, vehicle: lauv_1, kind: thruster_lost}\n",
      "scenario.yaml", config_.vehicles);
  try {
    Simulation sim(config_, scenario_);
    FAIL() << "accepted a fault no tick sees";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("never act"), std::string::npos) << e.what();
  }
}

// Faults commanded at run time (lauvsim/fault): resolved by fault_order_of,
// ordered into the Simulation between ticks.
class CommandedFault : public FaultInjection {
 protected:
  static lauv_msg_FaultCommand command(drivers::FaultKind kind, const char* device = "") {
    lauv_msg_FaultCommand c{};
    std::strcpy(c.header.vehicle, "lauv_1");
    c.kind = kind;
    std::strcpy(c.device, device);
    c.element = -1;
    c.fin = -1;
    c.clear_id = -1;
    return c;
  }
};

TEST_F(CommandedFault, ActsFromTheNextTickForItsDurationAndIsAnnouncedAtBothEnds) {
  scenario_ = Scenario::parse(kDive, "s.yaml", config_.vehicles);
  Simulation sim(config_, scenario_);
  Capture c;
  while (sim.tick() < 100)
    sim.step({}, &c);
  lauv_msg_FaultCommand cmd = command(lauv_msg_FAULT_DROPOUT, "imu");
  cmd.duration = 0.5;
  FaultOrder order;
  ASSERT_EQ(fault_order_of(cmd, config_.vehicles, order), "");
  ASSERT_TRUE(sim.order_fault(order));
  while (sim.tick() < 200)
    sim.step({}, &c);
  const auto events = c.of<lauv_msg_FaultState>();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(time_of(events[0]), 1010 * kMs) << "the next tick boundary after it was taken";
  EXPECT_EQ(time_of(events[1]), 1510 * kMs);
  EXPECT_EQ(events[0].as<lauv_msg_FaultState>().id, 0u);
  for (const OutgoingSample& s : c.of<lauv_msg_Imu>())
    EXPECT_FALSE(within(s, 1010, 1510)) << time_of(s);
}

TEST_F(CommandedFault, ClearEndsOneAndAnUnknownIdIsRefused) {
  scenario_ = Scenario::parse(kDive, "s.yaml", config_.vehicles);
  Simulation sim(config_, scenario_);
  Capture c;
  lauv_msg_FaultCommand cmd = command(lauv_msg_FAULT_FIN_STUCK);
  cmd.fin = 1;
  FaultOrder order;
  ASSERT_EQ(fault_order_of(cmd, config_.vehicles, order), "");
  ASSERT_TRUE(sim.order_fault(order));
  while (sim.tick() < 50)
    sim.step({}, &c);
  EXPECT_EQ(sim.faults_active(), 1);
  lauv_msg_FaultCommand clear = command(lauv_msg_FAULT_STUCK);
  clear.clear_id = 0;
  ASSERT_EQ(fault_order_of(clear, config_.vehicles, order), "");
  ASSERT_TRUE(sim.order_fault(order));
  sim.step({}, &c);
  EXPECT_EQ(sim.faults_active(), 0);
  EXPECT_FALSE(sim.order_fault(order)) << "it has ended already";
  clear.clear_id = 7;
  ASSERT_EQ(fault_order_of(clear, config_.vehicles, order), "");
  EXPECT_FALSE(sim.order_fault(order)) << "there is no fault 7";
}

TEST_F(CommandedFault, AVehicleHasRoomForSixtyFourThenRefuses) {
  scenario_ = Scenario::parse(kDive, "s.yaml", config_.vehicles);
  Simulation sim(config_, scenario_);
  FaultOrder order;
  ASSERT_EQ(fault_order_of(command(lauv_msg_FAULT_THRUSTER_LOST), config_.vehicles, order), "");
  for (std::size_t i = 0; i < drivers::VehicleFaults::kCommandedCapacity; ++i)
    ASSERT_TRUE(sim.order_fault(order)) << i;
  EXPECT_FALSE(sim.order_fault(order));
  sim.step();  // and the loop goes on
  EXPECT_EQ(sim.faults_active(), 64);
}

TEST_F(CommandedFault, WhatTheReceiverRefusesSaysWhy) {
  FaultOrder order;
  lauv_msg_FaultCommand c = command(lauv_msg_FAULT_DROPOUT, "depth");
  std::strcpy(c.header.vehicle, "lauv_9");
  EXPECT_NE(fault_order_of(c, config_.vehicles, order).find("lauv_9"), std::string::npos);
  c = command(lauv_msg_FAULT_DROPOUT, "depth");
  c.duration = std::nan("");
  EXPECT_NE(fault_order_of(c, config_.vehicles, order).find("duration"), std::string::npos);
  c = command(lauv_msg_FAULT_DROPOUT, "depth");
  const std::int32_t not_a_kind = 99;  // as a peer may send it: written as bytes, not as the enum
  static_assert(sizeof c.kind == sizeof not_a_kind);
  std::memcpy(&c.kind, &not_a_kind, sizeof not_a_kind);
  EXPECT_NE(fault_order_of(c, config_.vehicles, order).find("kind 99 is not a FaultKind"),
            std::string::npos);
  c = command(lauv_msg_FAULT_BIAS, "depth");
  EXPECT_NE(fault_order_of(c, config_.vehicles, order).find("needs its parameter"),
            std::string::npos);
  c.has_value = true;
  c.value = 0.5;
  EXPECT_EQ(fault_order_of(c, config_.vehicles, order), "");
  EXPECT_EQ(order.spec.field, 0) << "the device's first field";
}

}  // namespace
}  // namespace lauv::daemon
