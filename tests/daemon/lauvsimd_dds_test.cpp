// lauvsimd seen from another process over loopback DDS, as a controller or a
// console would see it: the topics and their types and rates, the sensors'
// noise against the ground truth, GPS validity across a dive, the actuator
// failsafe, rejected commands, a killed daemon's recording. Each test has its
// own domain id, so that parallel tests never see each other.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <thread>

#include "config_text.hpp"
#include "daemon_process.hpp"
#include "dds_collector.hpp"
#include "eventually.hpp"
#include "lauv/drivers/topic_catalogue.hpp"
#include "lauv/recording/mcap_reader.hpp"
#include "test_dir.hpp"

namespace lauv::daemon {
namespace {

using namespace test_support;
using namespace std::chrono_literals;

constexpr std::int64_t kMs = 1'000'000;

class LauvsimdDds : public ::testing::Test {
 protected:
  /// The default configuration in fast mode at `speed` × real time, DDS on `domain`.
  std::string config(int domain, double speed) const {
    std::string t = with_dds(set_key(default_config_text(), "mode:", "fast"), domain);
    return set_key(t, "speed:", std::to_string(speed));
  }
  std::unique_ptr<DaemonProcess> start(const std::string& config_text,
                                       std::vector<std::string> extra = {}) {
    LaunchOptions o;
    o.args = {"--config", dir_.write("config.yaml", config_text).string()};
    o.args.insert(o.args.end(), extra.begin(), extra.end());
    return std::make_unique<DaemonProcess>(dir_.path(), o);
  }
  TestDir dir_;
};

template <class T>
void set_vehicle(T& msg, const char* name, std::int64_t sim_time_ns = 0) {
  std::strncpy(msg.header.vehicle, name, sizeof msg.header.vehicle - 1);
  msg.header.sim_time_ns = sim_time_ns;
}

// Each stream's stamps step by exactly its period (a lost best-effort sample
// leaves a gap of whole periods, never a different spacing).
template <class T>
void expect_rate(const std::vector<T>& s, double rate_hz, const char* what) {
  ASSERT_GE(s.size(), 5u) << what;
  const std::int64_t period = std::llround(1e9 / rate_hz);
  std::int64_t min_step = INT64_MAX;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const std::int64_t d = s[i].header.sim_time_ns - s[i - 1].header.sim_time_ns;
    min_step = std::min(min_step, d);
    EXPECT_EQ(d % period, 0) << what << ": stamps " << s[i - 1].header.sim_time_ns << " -> "
                             << s[i].header.sim_time_ns;
  }
  EXPECT_EQ(min_step, period) << what;
  const double span =
      static_cast<double>(s.back().header.sim_time_ns - s.front().header.sim_time_ns);
  EXPECT_GE(static_cast<double>(s.size() - 1), 0.9 * span / static_cast<double>(period))
      << what << ": more than 10 % lost on loopback";
}

TEST_F(LauvsimdDds, EveryTopicAppearsWithItsTypeAndRate) {
  constexpr int kDomain = 101;
  dds::Participant p(test_domain(kDomain));
  Collector<lauv_msg_Imu> imu(p, "lauv_1/imu");
  Collector<lauv_msg_DepthSensor> depth(p, "lauv_1/depth");
  Collector<lauv_msg_Gps> gps(p, "lauv_1/gps");
  Collector<lauv_msg_Dvl> dvl(p, "lauv_1/dvl");
  Collector<lauv_msg_EchoSounder> echo(p, "lauv_1/echo_sounder");
  Collector<lauv_msg_ThrusterState> thruster(p, "lauv_1/thruster/state");
  Collector<lauv_msg_FinState> fins(p, "lauv_1/fins/state");
  Collector<lauv_msg_GroundTruth> truth(p, "lauv_1/truth");
  Collector<lauv_msg_SimClock> clock(p, "lauvsim/clock", dds::StreamKind::kLatched);
  Collector<lauv_msg_DaemonTelemetry> telemetry(p, "lauvsim/telemetry", dds::StreamKind::kLatched);
  // What the daemon announces: every writer's topic and type, from discovery.
  dds::Entity publications(
      dds_create_reader(p.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr));
  ASSERT_TRUE(publications);

  auto d = start(config(kDomain, 2.0));
  ASSERT_TRUE(eventually([&] { return imu.size() >= 200; }, 30s)) << d->err();
  std::this_thread::sleep_for(1500ms);  // telemetry is published once per period_s (1 s)
  stop_and_expect_exit_0(*d);

  std::map<std::string, std::string> announced;  // topic -> type
  for (;;) {
    void* buf[16] = {};
    dds_sample_info_t info[16];
    const int n = dds_take(publications.handle(), buf, info, 16, 16);
    if (n <= 0)
      break;
    for (int i = 0; i < n; ++i) {
      if (!info[i].valid_data)
        continue;
      const auto* e = static_cast<const dds_builtintopic_endpoint_t*>(buf[i]);
      announced[e->topic_name] = e->type_name;
    }
    dds_return_loan(publications.handle(), buf, n);
  }
  for (const dds::TopicSpec& s : drivers::topic_catalogue()) {
    if (s.direction != dds::Direction::kDaemonPublishes)
      continue;
    const std::string name = dds::topic_name(s, "lauv_1");
    ASSERT_TRUE(announced.count(name)) << name << " was not announced";
    EXPECT_EQ(announced[name], s.idl_name) << name;
  }
  // Rates: config/devices/lauv.yaml, and the daemon's own 10 Hz truth and clock.
  expect_rate(imu.samples(), 50, "imu");
  expect_rate(depth.samples(), 10, "depth");
  expect_rate(gps.samples(), 1, "gps");
  expect_rate(dvl.samples(), 5, "dvl");
  expect_rate(echo.samples(), 5, "echo_sounder");
  expect_rate(thruster.samples(), 10, "thruster/state");
  expect_rate(fins.samples(), 10, "fins/state");
  expect_rate(truth.samples(), 10, "truth");
  expect_rate(clock.samples(), 10, "clock");
  EXPECT_GE(telemetry.size(), 1u);
  for (const auto& s : imu.samples())
    EXPECT_STREQ(s.header.vehicle, "lauv_1");
}

// The depth sensor's error against the truth at the same tick has the σ of
// its profile: white 20 Pa with 40 Pa quantisation, σ² = 20² + 40²/12 Pa²,
// in metres of water through ρ g (1000 kg/m³ in the LAUV file, g = 9.81).
// The gyro's error has the white σ of 0.00044 rad/s (its bias walk adds less
// than 2e-5 rad/s over the run). Sample σ of N samples: relative error about
// 1/√(2N), so ±20 % with N ≥ 200 is more than 4 σ of slack.
TEST_F(LauvsimdDds, SensorNoiseMatchesTheProfile) {
  constexpr int kDomain = 102;
  dds::Participant p(test_domain(kDomain));
  Collector<lauv_msg_Imu> imu(p, "lauv_1/imu");
  Collector<lauv_msg_DepthSensor> depth(p, "lauv_1/depth");
  Collector<lauv_msg_GroundTruth> truth(p, "lauv_1/truth");
  const std::string text = set_key(config(kDomain, 5.0), "  truth_rate_hz:", "100");
  auto d = start(text);
  ASSERT_TRUE(eventually([&] { return depth.size() >= 400; }, 60s)) << d->err();
  stop_and_expect_exit_0(*d);

  std::map<std::int64_t, lauv_msg_GroundTruth> at;
  for (const auto& t : truth.samples())
    at[t.header.sim_time_ns] = t;
  auto sigma = [](const std::vector<double>& e) {
    double mean = 0;
    for (double x : e)
      mean += x;
    mean /= static_cast<double>(e.size());
    double var = 0;
    for (double x : e)
      var += (x - mean) * (x - mean);
    return std::sqrt(var / static_cast<double>(e.size() - 1));
  };
  std::vector<double> depth_error, gyro_error;
  // In pressure: the driver's depth also has its zero and its own density and
  // g (tested in tests/drivers), which are no noise.
  for (const auto& s : depth.samples()) {
    auto t = at.find(s.header.sim_time_ns);
    if (t != at.end() && s.header.sim_time_ns > 5'000 * kMs)  // settled afloat
      depth_error.push_back(
          (s.pressure - 101325.0 - 1000.0 * 9.81 * std::max(t->second.position[2], 0.0)) /
          (1000.0 * 9.81));
  }
  for (const auto& s : imu.samples()) {
    auto t = at.find(s.header.sim_time_ns);
    if (t != at.end() && s.header.sim_time_ns > 5'000 * kMs)
      gyro_error.push_back(s.angular_velocity[1] - t->second.velocity[4]);
  }
  ASSERT_GE(depth_error.size(), 200u);
  ASSERT_GE(gyro_error.size(), 200u);
  const double depth_sigma = std::sqrt(20.0 * 20.0 + 40.0 * 40.0 / 12.0) / (1000.0 * 9.81);
  EXPECT_NEAR(sigma(depth_error), depth_sigma, 0.2 * depth_sigma);
  EXPECT_NEAR(sigma(gyro_error), 0.00044, 0.2 * 0.00044);
}

// A short dive to about 2.8 m, back at the surface by about 19 s: no fix
// while the antenna is more than 0.5 m deep, and a fix again only after the
// 5 s time to first fix at the surface (config/devices/lauv.yaml).
constexpr const char* kDiveAndSurface =
    "commands:\n"
    "  - {t: 0.0, vehicle: lauv_1, thruster: 0.77}\n"
    "  - {t: 6.0, vehicle: lauv_1, fins_deg: [0, 8, 0, 8]}\n"
    "  - {t: 9.0, vehicle: lauv_1, fins_deg: [0, -8, 0, -8]}\n"
    "  - {t: 20.0, vehicle: lauv_1, fins_deg: [0, 0, 0, 0]}\n"
    "  - {t: 20.0, vehicle: lauv_1, thruster: 0.0}\n";

TEST_F(LauvsimdDds, GpsIsInvalidUnderWaterAndComesBackAfterSurfacing) {
  constexpr int kDomain = 103;
  dds::Participant p(test_domain(kDomain));
  Collector<lauv_msg_Gps> gps(p, "lauv_1/gps");
  Collector<lauv_msg_GroundTruth> truth(p, "lauv_1/truth");
  std::string text = set_key(config(kDomain, 10.0), "  truth_rate_hz:", "100");
  auto d = start(
      text, {"--scenario", dir_.write("dive.yaml", kDiveAndSurface).string(), "--duration", "40"});
  const auto s = d->wait(60s);
  ASSERT_TRUE(s && s->exited && s->code == 0) << d->err();
  std::this_thread::sleep_for(200ms);

  std::map<std::int64_t, double> depth_at;
  for (const auto& t : truth.samples())
    depth_at[t.header.sim_time_ns] = t.position[2];
  ASSERT_GT(depth_at.size(), 3600u);  // 40 s at 100 Hz, a few may be lost
  bool invalid_deep = true, valid_after = false;
  std::int64_t last_deep_ns = -1;
  for (const auto& g : gps.samples()) {
    const auto it = depth_at.find(g.header.sim_time_ns);
    if (it == depth_at.end())
      continue;
    if (it->second > 1.0) {  // the antenna (0.1 m above the CB) is 0.9 m deep or more
      invalid_deep = invalid_deep && !g.valid;
      last_deep_ns = g.header.sim_time_ns;
    }
  }
  ASSERT_GT(last_deep_ns, 0) << "the vehicle never went deeper than 1 m";
  EXPECT_TRUE(invalid_deep) << "a fix with the antenna under water";
  // The first fix after the dive: at least the time to first fix after the
  // antenna was last seen deep.
  for (const auto& g : gps.samples()) {
    if (g.header.sim_time_ns > last_deep_ns && g.valid) {
      valid_after = true;
      EXPECT_GE(g.header.sim_time_ns - last_deep_ns, 5'000 * kMs);
      EXPECT_GT(g.satellites, 0u);
      EXPECT_LT(g.hdop, 10.0);
      break;
    }
  }
  EXPECT_TRUE(valid_after) << "no fix after surfacing";
}

// One thruster command, then silence: after the device file's 0.5 s command
// timeout (sim time) the thruster driver reports failsafe and applies 0.
TEST_F(LauvsimdDds, FailsafeEngagesAfterTheCommandTimeout) {
  constexpr int kDomain = 104;
  dds::Participant p(test_domain(kDomain));
  Collector<lauv_msg_ThrusterState> state(p, "lauv_1/thruster/state");
  dds::Writer<lauv_msg_ThrusterCommand> cmd(p, "lauv_1/thruster/command",
                                            dds::StreamKind::kCommand);
  auto d = start(config(kDomain, 1.0));
  ASSERT_TRUE(eventually([&] { return cmd.matched() > 0 && state.size() > 2; }, 30s)) << d->err();
  lauv_msg_ThrusterCommand c{};
  set_vehicle(c, "lauv_1");
  c.command = 0.6;
  ASSERT_TRUE(cmd.write(c));
  ASSERT_TRUE(eventually(
      [&] {
        const auto s = state.samples();
        return !s.empty() && s.back().mode == lauv_msg_ACTUATOR_FAILSAFE;
      },
      30s))
      << d->err();
  EXPECT_TRUE(d->wait_for_log("failsafe engaged")) << d->err();
  stop_and_expect_exit_0(*d);

  std::int64_t active_from = -1, failsafe_from = -1;
  for (const auto& s : state.samples()) {
    if (s.mode == lauv_msg_ACTUATOR_ACTIVE && active_from < 0) {
      active_from = s.header.sim_time_ns;
      EXPECT_DOUBLE_EQ(s.command, 0.6);
    }
    if (s.mode == lauv_msg_ACTUATOR_FAILSAFE && failsafe_from < 0) {
      failsafe_from = s.header.sim_time_ns;
      EXPECT_DOUBLE_EQ(s.command, 0.0);
    }
  }
  ASSERT_GE(active_from, 0) << "the command was never applied";
  ASSERT_GT(failsafe_from, active_from);
  // Feedback every 0.1 s: the failsafe shows in the first report after
  // 0.5 s without commands, so between 0.5 s and 0.5 + 0.1 + 0.1 s after the
  // first report of the command.
  EXPECT_GE(failsafe_from - active_from, 400 * kMs);
  EXPECT_LE(failsafe_from - active_from, 700 * kMs);
}

// NaN, infinite, out-of-range and misaddressed commands are rejected and
// counted, never applied, and logged without flooding; the daemon runs on.
TEST_F(LauvsimdDds, BadCommandsAreRejectedAndCountedWhileTheDaemonRuns) {
  constexpr int kDomain = 105;
  dds::Participant p(test_domain(kDomain));
  Collector<lauv_msg_ThrusterState> state(p, "lauv_1/thruster/state");
  Collector<lauv_msg_FinState> fins(p, "lauv_1/fins/state");
  Collector<lauv_msg_GroundTruth> truth(p, "lauv_1/truth");
  dds::Writer<lauv_msg_ThrusterCommand> thrust(p, "lauv_1/thruster/command",
                                               dds::StreamKind::kCommand);
  dds::Writer<lauv_msg_FinCommand> fin(p, "lauv_1/fins/command", dds::StreamKind::kCommand);
  auto d = start(config(kDomain, 1.0));
  ASSERT_TRUE(eventually(
      [&] { return thrust.matched() > 0 && fin.matched() > 0 && state.size() > 0; }, 30s))
      << d->err();

  auto thruster_rejected = [&] {
    const auto s = state.samples();
    return s.empty() ? 0 : s.back().rejected;
  };
  // Commands are keep-last 1 (only the latest matters), so a burst may be
  // collapsed before the driver sees it: each kind is sent alone and seen
  // counted before the next.
  lauv_msg_ThrusterCommand c{};
  set_vehicle(c, "lauv_1");
  std::uint64_t expected = 0;
  for (double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL, 1.5, -1.01}) {
    c.command = bad;
    ASSERT_TRUE(thrust.write(c));
    ++expected;
    ASSERT_TRUE(eventually([&] { return thruster_rejected() == expected; }, 30s))
        << "command " << bad << ": rejected count " << thruster_rejected();
  }
  lauv_msg_ThrusterCommand other{};
  set_vehicle(other, "lauv_9");
  other.command = 0.5;
  ASSERT_TRUE(thrust.write(other));
  ++expected;
  ASSERT_TRUE(eventually([&] { return thruster_rejected() == expected; }, 30s));
  // A flood of NaN: whatever reaches the driver is rejected, and the log
  // does not grow with it.
  constexpr int kFlood = 2000;
  c.command = std::nan("");
  for (int i = 0; i < kFlood; ++i)
    ASSERT_TRUE(thrust.write(c));
  dds_wait_for_acks(thrust.handle(), DDS_SECS(5));
  lauv_msg_FinCommand f{};
  set_vehicle(f, "lauv_1");
  f.angle[1] = 1.0;  // beyond the ±25° servo limit
  ASSERT_TRUE(fin.write(f));
  ASSERT_TRUE(eventually(
      [&] {
        const auto s = fins.samples();
        return !s.empty() && s.back().rejected == 1 && s.back().accepted == 0;
      },
      30s));
  std::this_thread::sleep_for(300ms);
  const std::uint64_t after_flood = thruster_rejected();
  EXPECT_GT(after_flood, expected);
  EXPECT_LE(after_flood, expected + kFlood);
  c.command = 0.3;  // and one good command, applied
  ASSERT_TRUE(thrust.write(c));
  ASSERT_TRUE(eventually(
      [&] {
        const auto s = state.samples();
        return !s.empty() && s.back().accepted == 1 && s.back().command == 0.3;
      },
      30s));
  EXPECT_EQ(state.samples().back().mode, lauv_msg_ACTUATOR_ACTIVE);
  for (const auto& t : truth.samples()) {
    for (double x : t.velocity)
      ASSERT_TRUE(std::isfinite(x));
  }
  stop_and_expect_exit_0(*d);
  // Logged without flooding: one line per kind, at most a summary more.
  const std::string err = d->err();
  std::size_t lines = 0;
  for (std::size_t at = 0; (at = err.find("rejected", at)) != std::string::npos; ++at)
    ++lines;
  EXPECT_GE(lines, 4u) << err;   // NaN, infinity, out of range, other vehicle, fin
  EXPECT_LE(lines, 12u) << err;  // not one per command of the flood
}

// Faults commanded at run time on lauvsim/fault (docs/faults.md): one acts
// from the next tick for its duration and is announced at both ends; one
// the daemon refuses is counted in the telemetry and announced never.
TEST_F(LauvsimdDds, ACommandedFaultActsForItsDurationAndABadOneIsRefusedAndCounted) {
  constexpr int kDomain = 229;
  dds::Participant p(test_domain(kDomain));
  Collector<lauv_msg_DepthSensor> depth(p, "lauv_1/depth");
  Collector<lauv_msg_FaultState> faults(p, "lauv_1/faults", dds::StreamKind::kEvent);
  Collector<lauv_msg_DaemonTelemetry> telemetry(p, "lauvsim/telemetry", dds::StreamKind::kLatched);
  dds::Writer<lauv_msg_FaultCommand> command(p, "lauvsim/fault", dds::StreamKind::kProtocol);
  auto d = start(config(kDomain, 2.0));
  ASSERT_TRUE(eventually([&] { return command.matched() > 0 && depth.size() > 10; }, 30s))
      << d->err();

  lauv_msg_FaultCommand bad{};
  set_vehicle(bad, "lauv_1");
  bad.kind = lauv_msg_FAULT_BIAS;
  std::strcpy(bad.device, "depth");
  std::strcpy(bad.field, "salinity");  // the depth sensor has none
  bad.has_value = true;
  bad.value = 1.0;
  bad.clear_id = -1;
  bad.element = -1;
  bad.fin = -1;
  ASSERT_TRUE(command.write(bad));
  lauv_msg_FaultCommand nan = bad;
  std::strcpy(nan.field, "depth");
  nan.value = std::nan("");
  ASSERT_TRUE(command.write(nan));
  ASSERT_TRUE(eventually(
      [&] {
        const auto t = telemetry.samples();
        return !t.empty() && t.back().fault_commands_rejected == 2;
      },
      30s))
      << d->err();

  lauv_msg_FaultCommand dropout = bad;
  dropout.kind = lauv_msg_FAULT_DROPOUT;
  std::strcpy(dropout.field, "");
  dropout.has_value = false;
  dropout.value = 0;
  dropout.duration = 1.0;
  ASSERT_TRUE(command.write(dropout));
  ASSERT_TRUE(eventually([&] { return faults.size() == 2; }, 30s)) << d->err();
  const auto events = faults.samples();
  EXPECT_TRUE(events[0].active);
  EXPECT_FALSE(events[1].active);
  EXPECT_EQ(events[0].kind, lauv_msg_FAULT_DROPOUT);
  EXPECT_STREQ(events[0].target, "depth");
  EXPECT_EQ(events[0].id, 0u) << "the first fault of a run without scenario faults";
  const std::int64_t start = events[0].header.sim_time_ns, end = events[1].header.sim_time_ns;
  EXPECT_EQ(end - start, 1'000 * kMs);
  EXPECT_EQ(events[0].end_ns, end);
  ASSERT_TRUE(eventually(
      [&] { return !depth.samples().empty() && depth.samples().back().header.sim_time_ns > end; },
      30s));
  int during = 0, after = 0;
  for (const auto& s : depth.samples()) {
    during += s.header.sim_time_ns >= start && s.header.sim_time_ns < end;
    after += s.header.sim_time_ns >= end;
  }
  EXPECT_EQ(during, 0) << "depth samples measured during the dropout";
  EXPECT_GT(after, 0);
  stop_and_expect_exit_0(*d);
  EXPECT_NE(d->err().find("no field 'salinity'"), std::string::npos) << d->err();
  EXPECT_NE(d->err().find("must be finite"), std::string::npos) << d->err();
}

// The operator's abort (from the shore through the bridge, here written
// directly on the vehicle's domain): thrust 0, fins neutral, and commands
// after it are ignored.
TEST_F(LauvsimdDds, AnAbortStopsTheThrusterAndLaterCommandsAreIgnored) {
  constexpr int kDomain = 109;
  dds::Participant p(test_domain(kDomain));
  Collector<lauv_msg_ThrusterState> state(p, "lauv_1/thruster/state");
  dds::Writer<lauv_msg_ThrusterCommand> cmd(p, "lauv_1/thruster/command",
                                            dds::StreamKind::kCommand);
  dds::Writer<lauv_msg_Abort> abort(p, "lauv_1/abort", dds::StreamKind::kLatched);
  auto d = start(config(kDomain, 1.0));
  ASSERT_TRUE(eventually([&] { return cmd.matched() > 0 && abort.matched() > 0; }, 30s))
      << d->err();
  lauv_msg_ThrusterCommand c{};
  set_vehicle(c, "lauv_1");
  c.command = 0.7;
  ASSERT_TRUE(cmd.write(c));
  ASSERT_TRUE(eventually(
      [&] {
        const auto s = state.samples();
        return !s.empty() && s.back().command == 0.7;
      },
      30s));
  lauv_msg_Abort a{};
  set_vehicle(a, "lauv_1");
  std::strcpy(a.reason, "operator abort (test)");
  ASSERT_TRUE(abort.write(a));
  ASSERT_TRUE(eventually(
      [&] {
        const auto s = state.samples();
        return !s.empty() && s.back().mode == lauv_msg_ACTUATOR_ABORTED;
      },
      30s))
      << d->err();
  c.command = 0.9;  // ignored from now on
  ASSERT_TRUE(cmd.write(c));
  const std::size_t seen = state.size();
  ASSERT_TRUE(eventually([&] { return state.size() >= seen + 5; }, 30s));
  const auto last = state.samples().back();
  EXPECT_EQ(last.mode, lauv_msg_ACTUATOR_ABORTED);
  EXPECT_DOUBLE_EQ(last.command, 0.0);
  EXPECT_TRUE(d->wait_for_log("ABORT received (operator abort (test))")) << d->err();
  stop_and_expect_exit_0(*d);
}

// A configured controller that never shows up: the lock-step run stops with
// exit 1 once the start timeout has passed, naming who it waited for.
TEST_F(LauvsimdDds, LockstepNamesTheControllerThatIsLate) {
  constexpr int kDomain = 108;
  std::string text = set_key(config(kDomain, 0.0), "mode:", "lockstep");
  text = set_key(text, "  controllers:", "[ghost]");
  text = set_key(text, "  start_timeout_s:", "1.5");
  auto d = start(text);
  const auto s = d->wait(30s);
  ASSERT_TRUE(s) << "lauvsimd did not stop";
  EXPECT_TRUE(s->exited && s->code == 1) << s->describe();
  EXPECT_NE(d->err().find("tick 0 not acknowledged within 1.5 s by: ghost (not registered)"),
            std::string::npos)
      << d->err();
}

// The shipped vehicle-local profile, named in dds.profile, is the loopback
// set-up too: a reader with the built-in profile hears the daemon.
TEST_F(LauvsimdDds, RunsWithTheShippedVehicleLocalProfile) {
  constexpr int kDomain = 107;
  dds::Participant p(test_domain(kDomain));
  Collector<lauv_msg_SimClock> clock(p, "lauvsim/clock", dds::StreamKind::kLatched);
  const std::string text =
      replace_once(config(kDomain, 1.0), "  # profile: cyclonedds/vehicle-local.xml",
                   "  profile: " LAUV_SOURCE_DIR "/config/cyclonedds/vehicle-local.xml");
  auto d = start(text);
  EXPECT_TRUE(eventually([&] { return clock.size() >= 3; }, 30s)) << d->err();
  EXPECT_TRUE(d->wait_for_log("vehicle-local.xml")) << d->err();
  stop_and_expect_exit_0(*d);
}

// The CTD on the bus and in the recording, measuring the configured water
// column: a column with a steep gradient (20 °C at the surface to 10 °C at
// 2.5 m, salinity 34 to 36) and the dive above, so the samples span the
// gradient. Each sample's temperature is the column's at the truth's depth of
// the same tick within 5 σ of the shipped temperature channel (bias σ 0.002,
// white σ 0.0005 °C); its salinity, derived by the driver from the noisy
// conductivity, temperature and pressure, within 0.05 (a conductivity error of
// 0.0003 S/m is about 0.003 of salinity).
TEST_F(LauvsimdDds, CtdMeasuresTheConfiguredWaterColumn) {
  constexpr int kDomain = 226;
  dds::Participant p(test_domain(kDomain));
  Collector<lauv_msg_Ctd> ctd(p, "lauv_1/ctd");
  Collector<lauv_msg_GroundTruth> truth(p, "lauv_1/truth");
  std::string text = set_key(config(kDomain, 10.0), "  truth_rate_hz:", "100");
  text = replace_once(text, "  seabed_depth: 40.0",
                      "  seabed_depth: 40.0\n"
                      "  water_column:\n"
                      "    - {depth: 0.0, temperature: 20.0, salinity: 34.0}\n"
                      "    - {depth: 2.5, temperature: 10.0, salinity: 36.0}\n");
  const auto file = dir_ / "ctd.mcap";
  auto d = start(text, {"--scenario", dir_.write("dive.yaml", kDiveAndSurface).string(),
                        "--duration", "20", "--record", file.string()});
  const auto s = d->wait(60s);
  ASSERT_TRUE(s && s->exited && s->code == 0) << d->err();
  std::this_thread::sleep_for(200ms);

  std::map<std::int64_t, double> depth_at;
  for (const auto& t : truth.samples())
    depth_at[t.header.sim_time_ns] = t.position[2];
  auto column = [](double z, double top, double bottom) {
    const double f = std::clamp(z / 2.5, 0.0, 1.0);
    return top + f * (bottom - top);
  };
  const double t_tolerance = 5.0 * std::hypot(0.002, 0.0005);
  double coldest = 100.0, warmest = -100.0;
  std::size_t compared = 0;
  for (const auto& c : ctd.samples()) {
    const auto it = depth_at.find(c.header.sim_time_ns);
    if (it == depth_at.end() || it->second <= 0.0)
      continue;  // no truth for that tick, or the CTD above the water
    ++compared;
    const double z = it->second;
    EXPECT_NEAR(c.temperature, column(z, 20.0, 10.0), t_tolerance) << "at " << z << " m";
    EXPECT_NEAR(c.salinity, column(z, 34.0, 36.0), 0.05) << "at " << z << " m";
    EXPECT_GT(c.conductivity, 3.0);  // S/m: sea water
    EXPECT_NEAR(c.sound_speed, 1500.0, 30.0);
    coldest = std::min(coldest, c.temperature);
    warmest = std::max(warmest, c.temperature);
  }
  EXPECT_GT(compared, 50u);              // 5 Hz for most of 20 s
  EXPECT_GT(warmest - coldest, 5.0);     // the dive crossed the gradient
  expect_rate(ctd.samples(), 5, "ctd");  // config/devices/lauv.yaml

  const recording::McapReadResult r = recording::read_mcap(file);
  ASSERT_EQ(r.status, recording::McapStatus::kClosed) << r.reason;
  std::uint64_t recorded = 0;
  for (const auto& c : r.channels) {
    if (c.topic == "lauv_1/ctd") {
      recorded = c.message_count;
      const recording::McapSchemaInfo* schema = r.schema(c.schema_id);
      ASSERT_NE(schema, nullptr);
      EXPECT_EQ(schema->name, "lauv::msg::Ctd");
    }
  }
  EXPECT_EQ(recorded, 100u);  // 20 s at 5 Hz
}

// SIGKILL while recording: the file is readable up to its last flushed chunk.
TEST_F(LauvsimdDds, AKilledDaemonLeavesAReadableRecording) {
  constexpr int kDomain = 106;
  const auto file = dir_ / "run.mcap";
  auto d = start(config(kDomain, 1.0), {"--record", file.string()});
  ASSERT_TRUE(d->wait_for_log("ready:")) << d->err();
  std::this_thread::sleep_for(3500ms);  // more than 3 flush periods (1 s)
  d->signal(SIGKILL);
  const auto s = d->wait();
  ASSERT_TRUE(s && !s->exited && s->signal == SIGKILL);

  const recording::McapReadResult r = recording::read_mcap(file);
  EXPECT_NE(r.status, recording::McapStatus::kCorrupt) << r.reason;
  EXPECT_GE(r.valid_chunks, 2u);
  std::map<std::string, std::uint64_t> counts;
  for (const auto& c : r.channels)
    counts[c.topic] = c.message_count;
  EXPECT_GT(counts["lauv_1/imu"], 50u);
  EXPECT_GT(counts["lauv_1/truth"], 10u);
  EXPECT_GT(counts["lauvsim/clock"], 10u);
}

}  // namespace
}  // namespace lauv::daemon
