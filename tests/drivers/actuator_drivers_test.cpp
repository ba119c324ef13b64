// The failsafe of the actuator drivers: armed by the first command, it
// engages once the commands have stopped for longer than the timeout (sim
// time), holds thrust 0 and neutral fins, and a new command resumes control.
#include "lauv/drivers/actuator_drivers.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "lauv/drivers/device_catalogue.hpp"

namespace lauv::drivers {
namespace {

constexpr std::int64_t kMs = 1'000'000;

struct VectorSink : SampleSink {
  std::vector<OutgoingSample> samples;
  bool push(const OutgoingSample& s) noexcept override {
    samples.push_back(s);
    return true;
  }
};

ActuatorCommandEvent thrust(double v) {
  ActuatorCommandEvent e;
  e.has_thruster = true;
  e.thruster = v;
  return e;
}

ActuatorCommandEvent fin_angles(double v) {
  ActuatorCommandEvent e;
  e.has_fins = true;
  e.fins = {v, v, v, v};
  return e;
}

TEST(ActuatorDrivers, IdleUntilTheFirstCommandAndNeverFailsafeBefore) {
  ActuatorDrivers d({}, 0, "lauv_1");
  model::ActuatorCommand cmd;
  cmd.thruster = 0.3;  // e.g. from a scenario: not cut off
  for (std::int64_t t = 0; t <= 5000 * kMs; t += 10 * kMs)
    EXPECT_FALSE(d.supervise(t, cmd));
  EXPECT_EQ(d.thruster_mode(), lauv_msg_ACTUATOR_IDLE);
  EXPECT_DOUBLE_EQ(cmd.thruster, 0.3);
}

TEST(ActuatorDrivers, FailsafeEngagesOnlyAfterTheTimeout) {
  ActuatorDriverConfig c;
  c.thruster_timeout = std::chrono::milliseconds(500);
  c.fin_timeout = std::chrono::milliseconds(500);
  ActuatorDrivers d(c, 0, "lauv_1");
  model::ActuatorCommand cmd;
  d.on_command(thrust(0.8), 100 * kMs, cmd);
  d.on_command(fin_angles(0.2), 100 * kMs, cmd);
  EXPECT_EQ(d.thruster_mode(), lauv_msg_ACTUATOR_ACTIVE);
  // 500 ms after the command is still within the timeout.
  EXPECT_FALSE(d.supervise(600 * kMs, cmd));
  EXPECT_DOUBLE_EQ(cmd.thruster, 0.8);
  EXPECT_TRUE(d.supervise(610 * kMs, cmd));
  EXPECT_EQ(d.thruster_mode(), lauv_msg_ACTUATOR_FAILSAFE);
  EXPECT_EQ(d.fin_mode(), lauv_msg_ACTUATOR_FAILSAFE);
  EXPECT_DOUBLE_EQ(cmd.thruster, 0.0);
  for (double f : cmd.fin_angle)
    EXPECT_DOUBLE_EQ(f, 0.0);
  EXPECT_FALSE(d.supervise(620 * kMs, cmd));  // engages once
  EXPECT_EQ(d.failsafe_engagements(), 2);     // thruster and fins
}

TEST(ActuatorDrivers, ANewCommandResumesControl) {
  ActuatorDrivers d({}, 0, "lauv_1");
  model::ActuatorCommand cmd;
  d.on_command(thrust(0.5), 0, cmd);
  EXPECT_TRUE(d.supervise(1000 * kMs, cmd));
  d.on_command(thrust(0.4), 1010 * kMs, cmd);
  EXPECT_FALSE(d.supervise(1010 * kMs, cmd));
  EXPECT_EQ(d.thruster_mode(), lauv_msg_ACTUATOR_ACTIVE);
  EXPECT_DOUBLE_EQ(cmd.thruster, 0.4);
}

TEST(ActuatorDrivers, ThrusterAndFinsTimeOutIndependently) {
  ActuatorDriverConfig c;
  c.thruster_timeout = std::chrono::milliseconds(200);
  c.fin_timeout = std::chrono::milliseconds(0);  // no failsafe for the fins
  ActuatorDrivers d(c, 0, "lauv_1");
  model::ActuatorCommand cmd;
  d.on_command(thrust(0.5), 0, cmd);
  d.on_command(fin_angles(0.1), 0, cmd);
  EXPECT_TRUE(d.supervise(300 * kMs, cmd));
  EXPECT_DOUBLE_EQ(cmd.thruster, 0.0);
  EXPECT_DOUBLE_EQ(cmd.fin_angle[0], 0.1);
  EXPECT_EQ(d.fin_mode(), lauv_msg_ACTUATOR_ACTIVE);
}

TEST(ActuatorDrivers, FeedbackOnItsScheduleWithStateAndMode) {
  ActuatorDriverConfig c;
  c.thruster_feedback_ticks = 5;
  c.fin_feedback_ticks = 10;
  ActuatorDrivers d(c, 3, "lauv_4");
  VectorSink sink;
  model::ActuatorState state;
  state.rpm = 1234.0;
  state.fin_angle = {0.01, 0.02, 0.03, 0.04};
  model::ActuatorCommand cmd;
  cmd.thruster = 0.25;
  for (std::int64_t tick = 1; tick <= 20; ++tick)
    EXPECT_EQ(d.sample(tick, tick * 10 * kMs, state, cmd, sink), 0);
  int thruster = 0, fins = 0;
  for (const OutgoingSample& s : sink.samples) {
    EXPECT_EQ(s.vehicle, 3);
    if (s.stream == stream_id<lauv_msg_ThrusterState>) {
      ++thruster;
      EXPECT_STREQ(s.as<lauv_msg_ThrusterState>().header.vehicle, "lauv_4");
      EXPECT_DOUBLE_EQ(s.as<lauv_msg_ThrusterState>().rpm, 1234.0);
      EXPECT_DOUBLE_EQ(s.as<lauv_msg_ThrusterState>().command, 0.25);
      EXPECT_EQ(s.as<lauv_msg_ThrusterState>().header.sim_time_ns % (50 * kMs), 0);
    } else if (s.stream == stream_id<lauv_msg_FinState>) {
      ++fins;
      EXPECT_DOUBLE_EQ(s.as<lauv_msg_FinState>().angle[2], 0.03);
      EXPECT_EQ(s.as<lauv_msg_FinState>().mode, lauv_msg_ACTUATOR_IDLE);
    }
  }
  EXPECT_EQ(thruster, 4);
  EXPECT_EQ(fins, 2);
}

}  // namespace
}  // namespace lauv::drivers

namespace lauv::drivers {
namespace {

TEST(ActuatorDrivers, AnAbortHoldsEverythingAtRestAndIgnoresLaterCommands) {
  ActuatorDrivers d({}, 0, "lauv_1");
  model::ActuatorCommand cmd;
  d.on_command(thrust(0.9), 0, cmd);
  d.on_command(fin_angles(0.2), 0, cmd);
  ActuatorCommandEvent abort;
  abort.abort = true;
  d.on_command(abort, 10 * kMs, cmd);
  EXPECT_EQ(d.thruster_mode(), lauv_msg_ACTUATOR_ABORTED);
  EXPECT_EQ(d.fin_mode(), lauv_msg_ACTUATOR_ABORTED);
  d.on_command(thrust(0.5), 20 * kMs, cmd);
  d.on_command(fin_angles(0.3), 20 * kMs, cmd);
  EXPECT_FALSE(d.supervise(30 * kMs, cmd));  // not a failsafe engagement
  EXPECT_DOUBLE_EQ(cmd.thruster, 0.0);
  for (double f : cmd.fin_angle)
    EXPECT_DOUBLE_EQ(f, 0.0);
  EXPECT_EQ(d.thruster_mode(), lauv_msg_ACTUATOR_ABORTED);
}

}  // namespace
}  // namespace lauv::drivers
