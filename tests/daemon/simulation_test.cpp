// The daemon's step: when a scenario's command takes effect (the first tick
// boundary at or after its time), the order of commands of the same time, that
// outside commands come after the scenario's, and that the commands of a tick
// are applied before its physics. Plus the state hash's definition.
#include "lauv/daemon/simulation.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <string>

#include "config_text.hpp"
#include "lauv/drivers/device_catalogue.hpp"
#include "test_dir.hpp"

namespace lauv::daemon {
namespace {

using namespace test_support;

class SimulationStep : public ::testing::Test {
 protected:
  void SetUp() override {
    config_ = parse_daemon_config(set_key(default_config_text(), "mode:", "fast"), "config.yaml",
                                  dir_.path());
    ASSERT_EQ(config_.loop.period, std::chrono::milliseconds(10));
  }
  Scenario scenario(const std::string& commands) const {
    return Scenario::parse("commands:\n" + commands, "scenario.yaml", config_.vehicles);
  }
  static void step_to(Simulation& sim, std::int64_t tick) {
    while (sim.tick() < tick)
      sim.step();
  }

  TestDir dir_;
  DaemonConfig config_;
};

TEST_F(SimulationStep, CommandAtFiveSecondsIsAppliedAtTheStartOfTick500) {
  // Tick 500 starts at sim time 500 × 10 ms = 5.0 s: it is the step that takes
  // the world from tick count 500 to 501.
  const Scenario s = scenario("  - {t: 5.0, vehicle: lauv_1, thruster: 0.5}\n");
  Simulation sim(config_, s);
  step_to(sim, 499);
  sim.step();  // tick 499, starting at 4.99 s
  EXPECT_EQ(sim.tick(), 500);
  EXPECT_EQ(sim.world().command(0).thruster, 0.0);
  EXPECT_EQ(sim.commands_applied(), 0);
  sim.step();  // tick 500
  EXPECT_EQ(sim.world().command(0).thruster, 0.5);
  EXPECT_EQ(sim.commands_applied(), 1);
}

TEST_F(SimulationStep, CommandBetweenTicksWaitsForTheNextBoundary) {
  const Scenario s = scenario("  - {t: 4.995, vehicle: lauv_1, thruster: 0.5}\n");
  Simulation sim(config_, s);
  step_to(sim, 500);  // the step starting at 4.99 s is before 4.995 s
  EXPECT_EQ(sim.world().command(0).thruster, 0.0);
  sim.step();  // the one starting at 5.00 s is the first at or after it
  EXPECT_EQ(sim.world().command(0).thruster, 0.5);
}

TEST_F(SimulationStep, CommandsOfTheSameTimeApplyInFileOrder) {
  {
    const Scenario s = scenario(
        "  - {t: 1.0, vehicle: lauv_1, thruster: 0.3}\n"
        "  - {t: 1.0, vehicle: lauv_1, thruster: 0.6}\n");
    Simulation sim(config_, s);
    step_to(sim, 101);
    EXPECT_EQ(sim.world().command(0).thruster, 0.6);
    EXPECT_EQ(sim.commands_applied(), 2);
  }
  {
    const Scenario s = scenario(
        "  - {t: 1.0, vehicle: lauv_1, thruster: 0.6}\n"
        "  - {t: 1.0, vehicle: lauv_1, thruster: 0.3}\n");
    Simulation sim(config_, s);
    step_to(sim, 101);
    EXPECT_EQ(sim.world().command(0).thruster, 0.3);
  }
}

TEST_F(SimulationStep, FinCommandKeepsTheThrusterCommand) {
  const Scenario s = scenario(
      "  - {t: 0.0, vehicle: lauv_1, thruster: 0.4}\n"
      "  - {t: 0.0, vehicle: lauv_1, fins: [0.0, 0.1, 0.0, 0.1]}\n");
  Simulation sim(config_, s);
  sim.step();
  EXPECT_EQ(sim.world().command(0).thruster, 0.4);
  EXPECT_EQ(sim.world().command(0).fin_angle[1], 0.1);
}

TEST_F(SimulationStep, ExternalCommandsComeAfterTheScenarios) {
  const Scenario s = scenario("  - {t: 0.0, vehicle: lauv_1, thruster: 0.3}\n");
  Simulation sim(config_, s);
  ActuatorCommandEvent external;
  external.vehicle = 0;
  external.has_thruster = true;
  external.thruster = 0.6;
  external.sim_time_ns = 1'000'000'000'000;  // not consulted: due now
  sim.step({&external, 1});
  EXPECT_EQ(sim.world().command(0).thruster, 0.6);
  EXPECT_EQ(sim.commands_applied(), 2);
}

// The same vehicle in a bare model::World, the command given before or after
// its one step: the Simulation's first step must match "before" bit for bit.
struct BareWorld {
  model::World world;
  explicit BareWorld(const DaemonConfig& c) : world(world_config(c)) {
    const VehicleConfig& v = c.vehicles[0];
    world.add_vehicle(v.name, v.params, v.initial.state());
  }
};

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST_F(SimulationStep, CommandsOfATickAreAppliedBeforeItsPhysics) {
  const Scenario s =
      scenario("  - {t: 0.0, vehicle: lauv_1, thruster: 1.0, fins: [0.2, 0, 0, 0]}\n");
  model::ActuatorCommand cmd;
  cmd.thruster = 1.0;
  cmd.fin_angle = {0.2, 0, 0, 0};

  BareWorld before(config_);
  before.world.set_command(0, cmd);
  before.world.step();
  BareWorld after(config_);
  after.world.step();
  after.world.set_command(0, cmd);

  Simulation sim(config_, s);
  sim.step();
  const model::ActuatorState& a = sim.world().actuator_state(0);
  EXPECT_GT(a.rpm, 0.0) << "the first step's physics did not see its command";
  EXPECT_GT(a.fin_angle[0], 0.0);
  EXPECT_TRUE(same_bits(a.rpm, before.world.actuator_state(0).rpm));
  EXPECT_TRUE(same_bits(a.fin_angle[0], before.world.actuator_state(0).fin_angle[0]));
  for (int i = 0; i < 6; ++i) {
    EXPECT_TRUE(same_bits(sim.world().state(0).nu(i), before.world.state(0).nu(i))) << i;
  }
  EXPECT_EQ(after.world.actuator_state(0).rpm, 0.0);  // the other order differs
}

TEST_F(SimulationStep, SameInputsGiveTheSameHashAndACommandChangesIt) {
  const Scenario s1 = scenario("  - {t: 0.5, vehicle: lauv_1, thruster: 0.5}\n");
  const Scenario s2 = scenario("  - {t: 0.5, vehicle: lauv_1, thruster: 0.5000001}\n");
  Simulation a(config_, s1), b(config_, s1), c(config_, s2);
  step_to(a, 50);  // the commands are applied by the step that starts at tick 50
  step_to(b, 50);
  step_to(c, 50);
  EXPECT_EQ(a.state_hash().value(), b.state_hash().value());
  EXPECT_EQ(a.state_hash().value(), c.state_hash().value()) << "nothing differs before t = 0.5 s";
  step_to(a, 100);
  step_to(b, 100);
  step_to(c, 100);
  EXPECT_EQ(a.state_hash().value(), b.state_hash().value());
  EXPECT_NE(a.state_hash().value(), c.state_hash().value());
}

TEST(StateHash, IsFnv1aOverTheLittleEndianBytes) {
  // Expected values from an independent FNV-1a (64-bit) in Python, which
  // gives the published af63dc4c8601ec8c for "a".
  StateHash h;
  EXPECT_EQ(h.hex(), "cbf29ce484222325");  // the offset basis
  h.add(std::uint64_t{0x0123456789abcdefULL});
  h.add(1.0);
  EXPECT_EQ(h.value(), 0x28aeafa11d6cfae8ULL);
  EXPECT_EQ(h.hex(), "28aeafa11d6cfae8");
}

TEST_F(SimulationStep, NonFiniteStateIsDetectedAtTheTickThatProducedIt) {
  // The configuration refuses such speeds; build one in memory that the
  // physics cannot carry (u|u| overflows to infinity in the first tick).
  config_.vehicles[0].initial.velocity(0) = 1e200;
  const Scenario none;
  Simulation sim(config_, none);
  EXPECT_FALSE(sim.failed());
  sim.step();
  EXPECT_TRUE(sim.failed());
  EXPECT_EQ(sim.failed_tick(), 1);
}

TEST_F(SimulationStep, AnOrdinaryRunNeverFails) {
  const Scenario none;
  Simulation sim(config_, none);
  step_to(sim, 1000);
  EXPECT_FALSE(sim.failed());
  EXPECT_EQ(sim.failed_tick(), -1);
}

}  // namespace
}  // namespace lauv::daemon

namespace lauv::daemon {
namespace {

struct CountingSink final : drivers::SampleSink {
  std::map<drivers::StreamId, int> count;
  std::int64_t last_clock_tick = -1;
  bool push(const drivers::OutgoingSample& s) noexcept override {
    ++count[s.stream];
    if (s.stream == drivers::stream_id<lauv_msg_SimClock>)
      last_clock_tick = s.as<lauv_msg_SimClock>().tick;
    return true;
  }
};

// One second of the default LAUV: each device's samples at the rate its
// device file gives (config/devices/lauv.yaml: IMU 50 Hz, depth 10 Hz, GPS
// 1 Hz, DVL, CTD and echo sounder 5 Hz, actuator feedback 10 Hz), ground
// truth at dds.truth_rate_hz (10 Hz) and one clock mark per tick. GPS and DVL
// publish invalid samples too, as the real devices do; the LBL replies depend
// on the geometry and are not counted here; the echo sounder publishes while
// its transducer is under water (the vehicle starts 0.5 m deep). The LAUV has
// no down-looking altimeter.
TEST_F(SimulationStep, DriversQueueTheirSamplesAtTheirRates) {
  Scenario none;
  Simulation sim(config_, none);
  CountingSink sink;
  for (int i = 0; i < 100; ++i)
    sim.step({}, &sink);
  using drivers::stream_id;
  EXPECT_EQ(sink.count[stream_id<lauv_msg_Imu>], 50);
  EXPECT_EQ(sink.count[stream_id<lauv_msg_DepthSensor>], 10);
  EXPECT_EQ(sink.count[stream_id<lauv_msg_Gps>], 1);
  EXPECT_EQ(sink.count[stream_id<lauv_msg_Dvl>], 5);
  EXPECT_EQ(sink.count[stream_id<lauv_msg_EchoSounder>], 5);
  EXPECT_EQ(sink.count[stream_id<lauv_msg_Altimeter>], 0);
  EXPECT_EQ(sink.count[stream_id<lauv_msg_Ctd>], 5);
  EXPECT_EQ(sink.count[stream_id<lauv_msg_ThrusterState>], 10);
  EXPECT_EQ(sink.count[stream_id<lauv_msg_FinState>], 10);
  EXPECT_EQ(sink.count[stream_id<lauv_msg_GroundTruth>], 10);
  EXPECT_EQ(sink.count[stream_id<lauv_msg_SimClock>], 100);
  EXPECT_EQ(sink.last_clock_tick, 100);
  EXPECT_EQ(sim.samples_refused(), 0);
}

}  // namespace
}  // namespace lauv::daemon
