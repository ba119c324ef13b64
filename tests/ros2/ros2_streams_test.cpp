// The daemon's ROS 2 topics (dds.ros2: true) as a ROS 2 node sees them.
// ros2_capture, a separate process, subscribes by the ROS 2 DDS names and
// types and keeps every sample's bytes; check_ros2_streams.mjs decodes them
// with ROS 2's serialisation as Foxglove's npm packages implement it (not our
// code) and holds each to the native sample of the same stream and sim time.
#include <gtest/gtest.h>
#include <stdio.h>
#include <stdlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "config_text.hpp"
#include "daemon_process.hpp"
#include "lauv/drivers/device_catalogue.hpp"
#include "lauv/drivers/device_profile.hpp"
#include "node_judge.hpp"
#include "test_dir.hpp"

namespace lauv::ros2 {
namespace {

using nlohmann::json;
using namespace test_support;
using namespace std::chrono_literals;

json noise(const drivers::NoiseProfile& n) {
  return {{"white_sigma", n.white_sigma}, {"bias", n.bias}, {"bias_sigma", n.bias_sigma}};
}

/// The device file's error terms, as the judge needs them to build each
/// covariance matrix itself (from config/devices/lauv.yaml, the default's).
std::filesystem::path write_device_noise(const TestDir& dir) {
  const drivers::DeviceProfile p = drivers::load_device_profile(kDeviceFile);
  const auto& imu = *p.sensor<drivers::devices::Imu>();
  const auto& depth = *p.sensor<drivers::devices::Depth>();
  const auto& gps = *p.sensor<drivers::devices::Gps>();
  const auto& dvl = *p.sensor<drivers::devices::Dvl>();
  const auto& echo = *p.sensor<drivers::devices::EchoSounder>();
  const json j = {
      {"imu",
       {{"gyro", noise(imu.gyro)},
        {"accelerometer", noise(imu.accelerometer)},
        {"roll_pitch", noise(imu.roll_pitch)},
        {"yaw", noise(imu.yaw)}}},
      {"depth", {{"pressure", noise(depth.pressure)}}},
      {"gps", {{"horizontal", noise(gps.horizontal)}, {"vertical", noise(gps.vertical)}}},
      {"dvl", {{"velocity", noise(dvl.velocity)}}},
      {"echo_sounder",
       {{"range", noise(echo.range)},
        {"min_range_m", echo.min_range_m},
        {"max_range_m", echo.max_range_m},
        {"beam_width_deg", echo.beam_width_deg}}}};
  return dir.write("device-noise.json", j.dump());
}

json judge(const std::filesystem::path& capture, const std::filesystem::path& device_noise) {
  const std::string cmd = "node '" LAUV_SOURCE_DIR "/tests/ros2/check_ros2_streams.mjs' '" +
                          npm_dir() + "' '" LAUV_SOURCE_DIR "/ros2/lauv_msgs/msg' '" +
                          capture.string() + "' lauv_1 '" + device_noise.string() + "'";
  const CommandOutput r = run_command(cmd);
  EXPECT_EQ(r.exit_code, 0) << cmd << " (the npm packages come from scripts/install-deps)";
  return r.out.empty() ? json() : json::parse(r.out);
}

/// ros2_capture of lauv_1 on `domain` until the sim clock reaches `until_s`
/// (at most `timeout_s` of wall time), into `out`; `reliable`: its --reliable.
LaunchOptions capture_options(int domain, const std::string& until_s, const std::string& timeout_s,
                              const std::filesystem::path& out, bool reliable) {
  LaunchOptions c;
  c.exe = ROS2_CAPTURE_EXE;
  c.name = "ros2_capture";
  c.args = {"--domain",  std::to_string(domain),
            "--vehicle", "lauv_1",
            "--until",   until_s,
            "--timeout", timeout_s,
            "--out",     out.string()};
  if (reliable)
    c.args.push_back("--reliable");
  return c;
}

// Every ROS 2 stream of a vehicle at the surface for 20 s (the GPS gets its
// fix after 5 s), fast mode at 5x real time.
TEST(Ros2Streams, EveryStreamDecodesWithRos2sOwnSerialisationAndSaysWhatTheNativeOneSays) {
  TestDir dir;
  constexpr int kDomain = 220;
  std::string text = with_acoustics_at_surface(with_dds(fast_config_text(), kDomain), dir);
  text = set_key(text, "  ros2:", "true");
  text = set_key(text, "  truth_rate_hz:", "100");
  const auto config = dir.write("config.yaml", text);
  const auto capture = dir / "capture.jsonl";
  DaemonProcess capturer(dir.path(), capture_options(kDomain, "19", "60", capture, false));
  std::this_thread::sleep_for(1s);  // its readers exist before the first sample
  const RunResult d =
      run_lauvsimd(dir.path(), {"--config", config.string(), "--duration", "20", "--speed", "5"});
  ASSERT_TRUE(d.status.exited && d.status.code == 0) << d.err;
  const auto s = capturer.wait(30s);
  ASSERT_TRUE(s && s->exited && s->code == 0) << capturer.err();

  const json r = judge(capture, write_device_noise(dir));
  ASSERT_TRUE(r.contains("streams")) << r.dump(1);
  for (const char* topic : {"rt/lauv_1/imu", "rt/lauv_1/pressure", "rt/lauv_1/gps/fix",
                            "rt/lauv_1/lbl", "rt/lauv_1/dvl/twist", "rt/lauv_1/echo_sounder",
                            "rt/lauv_1/ctd", "rt/lauv_1/thruster/state", "rt/lauv_1/fins/state",
                            "rt/lauv_1/odometry/truth", "rt/tf", "rt/clock"}) {
    SCOPED_TRACE(topic);
    ASSERT_TRUE(r["streams"].contains(topic)) << "no sample of " << topic << "\n" << r.dump(1);
    const json& t = r["streams"][topic];
    EXPECT_GT(t["messages"].get<int>(), 0);
    EXPECT_EQ(t["decoded"], t["messages"]) << t["first_error"];
    // Jazzy's definitions account for every byte (no trailing bytes).
    EXPECT_EQ(t["trailing_jazzy"].get<int>(), 0) << t.dump();
    if (std::string(topic) != "rt/clock") {
      EXPECT_GT(t["pairs"].get<int>(), 0) << "no native twin seen";
      EXPECT_EQ(t["mismatches"].get<int>(), 0) << t["first_mismatch"];
    }
  }
  // Humble's Range ends before Jazzy's variance: its readers see those 4
  // bytes more, in every message, and every other type is the same in both.
  for (const auto& [topic, t] : r["streams"].items()) {
    if (topic == "rt/lauv_1/echo_sounder") {
      EXPECT_EQ(t["trailing_humble"], t["messages"]) << topic;
      EXPECT_EQ(t["trailing_humble_bytes"], json::array({4})) << topic;
    } else {
      EXPECT_EQ(t["trailing_humble"].get<int>(), 0) << topic;
    }
  }
  // /clock every tick: steps of the 10 ms period only, and every native clock among it.
  const json& clock = r["clock"];
  EXPECT_EQ(clock["steps_ns"], json::array({"10000000"})) << clock.dump();
  EXPECT_GT(clock["native_clocks"].get<int>(), 100);
  EXPECT_EQ(clock["native_clocks_in_ros_clock"], clock["native_clocks"]);
}

// In lock-step, /clock carries every tick, the same ticks as the native
// clock, and every ROS 2 sample the native one of the same sim time: a ROS 2
// node with use_sim_time sees the simulator's time tick for tick. The reader
// is reliable and keeps all (a default subscriber keeps 10: one slower than
// a lock-step run at 40x real time loses clock messages, as ROS 2 intends).
TEST(Ros2Streams, InLockstepTheClockAndTheStampsAgreeTickForTick) {
  TestDir dir;
  constexpr int kDomain = 222;
  std::string text = with_dds(set_key(default_config_text(), "mode:", "lockstep"), kDomain);
  text = set_key(text, "  ros2:", "true");
  const auto config = dir.write("config.yaml", text);
  const auto capture = dir / "capture.jsonl";
  // 25 s: the mission lasts about 30 s, its end depending on the flight.
  DaemonProcess capturer(dir.path(), capture_options(kDomain, "25", "120", capture, true));
  std::this_thread::sleep_for(1s);
  LaunchOptions d;
  d.args = {"--config", config.string()};
  DaemonProcess daemon(dir.path(), d);
  LaunchOptions a;
  a.exe = AUTOPILOT_EXE;
  a.name = "autopilot";
  a.args = {"--domain", std::to_string(kDomain), "--lockstep", "--mission",
            LAUV_SOURCE_DIR "/config/missions/dive-turn-surface.yaml"};
  DaemonProcess controller(dir.path(), a);
  const auto s = capturer.wait(120s);
  ASSERT_TRUE(s && s->exited && s->code == 0) << capturer.err() << daemon.err();
  controller.wait(120s);
  daemon.wait(60s);

  EXPECT_NE(daemon.err().find("lauv_1: lock-step: the ROS 2 command topics are not read"),
            std::string::npos)
      << daemon.err();
  const json r = judge(capture, write_device_noise(dir));
  ASSERT_TRUE(r.contains("clock")) << r.dump(1);
  const json& clock = r["clock"];
  EXPECT_EQ(clock["steps_ns"], json::array({"10000000"})) << clock.dump();
  // The capture stops when the native clock reaches 25 s: the ROS 2 clocks
  // of the last few ticks may still be on their way (2498 under ASan).
  EXPECT_GE(clock["messages"].get<int>(), 2400) << clock.dump();
  EXPECT_EQ(clock["native_clocks"], clock["messages_to_common_end"]) << clock.dump();
  EXPECT_EQ(clock["native_clocks_in_ros_clock"], clock["native_clocks"]) << clock.dump();
  for (const auto& [topic, t] : r["streams"].items()) {
    SCOPED_TRACE(topic);
    EXPECT_EQ(t["mismatches"].get<int>(), 0) << t["first_mismatch"];
    if (topic != "rt/clock") {  // reliable both ways: every sample has its native twin
      EXPECT_EQ(t["pairs"], t["messages"]) << t.dump();
    }
  }
}

/// Column `column` of a --trace file (sim_time_s,tick,vehicle,x,y,z,...,rpm,...), row by row.
std::vector<double> trace_column(const std::filesystem::path& csv, int column) {
  std::vector<double> values;
  std::istringstream in(read_text(csv));
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (int i = 0; i <= column && std::getline(row, cell, ','); ++i) {
    }
    values.push_back(std::stod(cell));
  }
  return values;
}

// A controller that knows only the ROS 2 command topics dives the vehicle;
// its one NaN thrust is rejected and logged under the ROS 2 topic, and its
// abort stops the vehicle.
TEST(Ros2Commands, AControllerSpeakingOnlyRos2DivesTheVehicleAndItsBadCommandIsRejected) {
  TestDir dir;
  constexpr int kDomain = 221;
  std::string text = with_dds(set_key(default_config_text(), "mode:", "realtime"), kDomain);
  text = set_key(text, "  ros2:", "true");
  text = set_key(text, "  realtime:", "degrade");
  const auto config = dir.write("config.yaml", text);
  LaunchOptions d;
  d.args = {"--config", config.string(), "--duration",
            "10",       "--trace",       (dir / "truth.csv").string()};
  DaemonProcess daemon(dir.path(), d);
  ASSERT_TRUE(daemon.wait_for_log("ready:", 30s)) << daemon.err();
  LaunchOptions c;
  c.exe = ROS2_DIVE_EXE;
  c.name = "ros2_dive";
  c.args = {"--domain", std::to_string(kDomain), "--vehicle", "lauv_1", "--seconds", "7"};
  DaemonProcess controller(dir.path(), c);
  const auto cs = controller.wait(60s);
  ASSERT_TRUE(cs && cs->exited && cs->code == 0) << controller.err();
  const auto ds = daemon.wait(60s);
  ASSERT_TRUE(ds && ds->exited && ds->code == 0) << daemon.err();
  const std::vector<double> z = trace_column(dir / "truth.csv", 5);
  const std::vector<double> rpm = trace_column(dir / "truth.csv", 15);
  ASSERT_GT(z.size(), 100u);
  EXPECT_GT(z.back() - z.front(), 1.0) << "from " << z.front() << " m to " << z.back() << " m";
  EXPECT_NE(daemon.err().find("/lauv_1/thruster/command: command rejected, not finite"),
            std::string::npos)
      << daemon.err();
  EXPECT_NE(
      daemon.err().find("lauv_1: ABORT received (ros2_dive: end of the dive) on /lauv_1/abort"),
      std::string::npos)
      << daemon.err();
  EXPECT_NE(daemon.err().find("/lauv_1/abort: 1 writer(s) with a QoS this reader cannot match"),
            std::string::npos)
      << daemon.err();
  // The abort stopped the propeller, and the thrust commands after it did not
  // start it again.
  ASSERT_EQ(rpm.size(), z.size());
  const double max_rpm = *std::max_element(rpm.begin(), rpm.end());
  EXPECT_GT(max_rpm, 500.0);
  EXPECT_LT(std::abs(rpm.back()), 0.05 * max_rpm) << "rpm at the end " << rpm.back();
}

}  // namespace
}  // namespace lauv::ros2
